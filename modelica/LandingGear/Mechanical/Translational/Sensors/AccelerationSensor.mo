within LandingGear.Mechanical.Translational.Sensors;
model AccelerationSensor "Absolute acceleration of a flange"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  LandingGear.Control.Interfaces.RealOutput a(unit="m/s2") "flange acceleration [m/s2]"
    annotation (Placement(transformation(extent={{-100,-10},{-120,10}})));
  LandingGear.Units.Velocity v "flange velocity";
equation
  v = der(flange.s);
  a = der(v);
  flange.f = 0;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="a"),
      Line(points={{70,0},{90,0}}, color={0,127,0}), Line(points={{-70,0},{-100,0}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal sensor: <code>a = der(der(flange.s))</code>, no force.</p></html>"));
end AccelerationSensor;
