within LandingGear.Hydraulic.Sensors;
model PressureSensor "Pressure at a port (absolute)"
  LandingGear.Hydraulic.Interfaces.Port_a port "measured port"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
  LandingGear.Control.Interfaces.RealOutput p(unit="Pa") "pressure [Pa]"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  p = port.p;
  port.q = 0;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Components.Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="p"),
      Components.Line(points={{0,-70},{0,-90}}, color={0,0,255}), Components.Line(points={{70,0},{100,0}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal sensor: <code>p = port.p</code>, no flow.</p></html>"));
end PressureSensor;
