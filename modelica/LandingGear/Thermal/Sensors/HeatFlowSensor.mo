within LandingGear.Thermal.Sensors;
model HeatFlowSensor "Ideal heat flow sensor (in series, no temperature drop)"
  LandingGear.Thermal.Interfaces.HeatPort_a port_a annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Thermal.Interfaces.HeatPort_b port_b annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Control.Interfaces.RealOutput Q_flow(unit="W") "heat flow from port_a to port_b [W]"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-110})));
equation
  port_a.T = port_b.T;
  port_a.Q_flow + port_b.Q_flow = 0;
  Q_flow = port_a.Q_flow;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={191,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-90,0},{90,0}}, color={191,0,0}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{0,-60},{0,-100}}, color={0,0,127}), Text(extent={{-40,50},{40,10}}, textString="Q", textColor={0,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Measures the heat flow <code>Q_flow</code> [W] passing from
<code>port_a</code> to <code>port_b</code>; both ports have the same temperature.</p></html>"));
end HeatFlowSensor;
