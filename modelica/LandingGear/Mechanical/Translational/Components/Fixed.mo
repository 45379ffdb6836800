within LandingGear.Mechanical.Translational.Components;
model Fixed "Flange fixed at a position in the inertial frame"
  parameter LandingGear.Units.Position s0 = 0 "fixed position of the flange";
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flange "fixed flange"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
equation
  flange.s = s0;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-40},{80,-40}}, color={0,0,0}),
      Line(points={{80,-40},{40,-80}}, color={0,0,0}),
      Line(points={{40,-40},{0,-80}}, color={0,0,0}),
      Line(points={{0,-40},{-40,-80}}, color={0,0,0}),
      Line(points={{-40,-40},{-80,-80}}, color={0,0,0}),
      Line(points={{0,-40},{0,-10}}, color={0,0,0}),
      Text(extent={{-150,60},{150,20}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ground: <code>flange.s = s0</code>; the flange takes whatever
reaction force the connected components need.</p></html>"));
end Fixed;
