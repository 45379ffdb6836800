within LandingGear.Mechanical.Translational.Sensors;
model ForceSensor "Force transmitted from flange_a to flange_b"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialTwoFlanges;
  LandingGear.Control.Interfaces.RealOutput f(unit="N") "force in the cut, acting on flange_a's side from flange_b [N]"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-110})));
equation
  flange_a.s = flange_b.s;
  flange_a.f + flange_b.f = 0;
  f = flange_a.f;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="f"),
      Line(points={{-100,0},{-70,0}}, color={0,127,0}), Line(points={{70,0},{100,0}}, color={0,127,0}),
      Line(points={{0,-70},{0,-100}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal force sensor in a rigid cut: <code>f = flange_a.f</code>,
the force the component at <code>flange_a</code> exerts in the +s direction on what is connected at
<code>flange_b</code> (positive when flange_a pushes flange_b forward).</p></html>"));
end ForceSensor;
