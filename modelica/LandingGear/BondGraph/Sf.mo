within LandingGear.BondGraph;
model Sf "Flow source: delivers the flow f0 into the graph"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real f0 = 1 "flow delivered into the graph";
equation
  f = -f0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="Sf", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Flow source: the flow <code>f0</code> leaves the source into the graph
(<code>port.f = -f0</code>, since port flows are positive into the element). Power delivered to the
graph: <code>port.e*f0</code>.</p></html>"));
end Sf;
