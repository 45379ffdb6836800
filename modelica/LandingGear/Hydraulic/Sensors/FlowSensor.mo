within LandingGear.Hydraulic.Sensors;
model FlowSensor "Volume flow from port_a to port_b"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  LandingGear.Control.Interfaces.RealOutput q_out(unit="m3/s") "volume flow port_a -> port_b [m3/s]"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-110})));
equation
  dp = 0;
  q_out = q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Components.Line(points={{0,0},{40,40}}, color={0,0,0}), Text(extent={{-40,-10},{40,-50}}, textString="q"),
      Components.Line(points={{-100,0},{-70,0}}, color={0,0,255}), Components.Line(points={{70,0},{100,0}}, color={0,0,255}),
      Components.Line(points={{0,-70},{0,-100}}, color={0,0,127}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal flow sensor (no pressure drop): <code>q_out = port_a.q</code>.</p></html>"));
end FlowSensor;
