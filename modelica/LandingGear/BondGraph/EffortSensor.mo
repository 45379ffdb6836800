within LandingGear.BondGraph;
model EffortSensor "Measures the effort at a bond node (draws no flow)"
  LandingGear.BondGraph.Interfaces.BondPort port "measured node" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Control.Interfaces.RealOutput e "effort at the node" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  e = port.e;
  port.f = 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-40,40},{40,-40}}, textString="e", textColor={0,0,0}), Line(points={{60,0},{100,0}}, color={0,0,127}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Effort detector: <code>e = port.e</code>, <code>port.f = 0</code>.</p></html>"));
end EffortSensor;
