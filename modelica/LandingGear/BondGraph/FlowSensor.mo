within LandingGear.BondGraph;
model FlowSensor "Measures the flow through a bond (inserted in series, no effort drop)"
  LandingGear.BondGraph.Interfaces.BondPort port_a "bond in" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.BondGraph.Interfaces.BondPort port_b "bond out" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Control.Interfaces.RealOutput f "flow from port_a to port_b"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-110})));
equation
  port_a.e = port_b.e;
  port_a.f + port_b.f = 0;
  f = port_a.f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-40,40},{40,-40}}, textString="f", textColor={0,0,0}), Line(points={{-90,0},{-60,0}}),
      Line(points={{60,0},{90,0}}), Line(points={{0,-60},{0,-100}}, color={0,0,127}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Flow detector in series: same effort on both sides, the flow
<code>f</code> entering <code>port_a</code> leaves at <code>port_b</code>.</p></html>"));
end FlowSensor;
