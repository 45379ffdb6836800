within LandingGear.BondGraph;
model MSf "Modulated flow source: delivers the flow u into the graph"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  LandingGear.Control.Interfaces.RealInput u "flow delivered into the graph"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  f = -u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="MSf", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Modulated flow source: <code>port.f = -u</code>, the flow <code>u</code> enters the graph.
Seed 001 &sect;4: MSf1 sets the actuator contact-patch speed (zero once the 1 mm gap has closed).</p></html>"));
end MSf;
