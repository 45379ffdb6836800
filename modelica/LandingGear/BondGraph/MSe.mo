within LandingGear.BondGraph;
model MSe "Modulated effort source e = u"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  LandingGear.Control.Interfaces.RealInput u "imposed effort"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  e = u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="MSe", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Modulated effort source: <code>port.e = u</code> (e.g. the motor force of seed 001 &sect;4
driven by the PID current).</p></html>"));
end MSe;
