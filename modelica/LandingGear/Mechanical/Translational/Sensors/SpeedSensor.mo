within LandingGear.Mechanical.Translational.Sensors;
model SpeedSensor "Absolute velocity of a flange"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  LandingGear.Control.Interfaces.RealOutput v(unit="m/s") "flange velocity [m/s]"
    annotation (Placement(transformation(extent={{-100,-10},{-120,10}})));
equation
  v = der(flange.s);
  flange.f = 0;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="v"),
      Line(points={{70,0},{90,0}}, color={0,127,0}), Line(points={{-70,0},{-100,0}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal sensor: <code>v = der(flange.s)</code>, no force.</p></html>"));
end SpeedSensor;
