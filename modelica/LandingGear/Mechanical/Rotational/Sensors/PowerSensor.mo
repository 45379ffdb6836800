within LandingGear.Mechanical.Rotational.Sensors;
model PowerSensor "Power transmitted from flange_a to flange_b"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialTwoFlanges;
  LandingGear.Control.Interfaces.RealOutput power(unit="W") "power in the cut, tau*w [W]"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-110})));
equation
  flange_a.phi = flange_b.phi;
  flange_a.tau + flange_b.tau = 0;
  power = flange_a.tau*der(flange_a.phi);
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="P"),
      Line(points={{-100,0},{-70,0}}, color={0,0,0}), Line(points={{70,0},{100,0}}, color={0,0,0}),
      Line(points={{0,-70},{0,-100}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal power sensor: <code>power = flange_a.tau*der(flange_a.phi)</code>.</p></html>"));
end PowerSensor;
