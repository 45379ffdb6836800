within LandingGear.Mechanical.Rotational.Sensors;
model SpeedSensor "Absolute angular velocity of a flange"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialOneFlange;
  LandingGear.Control.Interfaces.RealOutput w(unit="rad/s") "measured value [rad/s]"
    annotation (Placement(transformation(extent={{-100,-10},{-120,10}})));
equation
  w = der(flange.phi);
  flange.tau = 0;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="w"),
      Line(points={{70,0},{90,0}}, color={0,0,0}), Line(points={{-70,0},{-100,0}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal sensor: <code>w = der(flange.phi)</code>, no torque.</p></html>"));
end SpeedSensor;
