within LandingGear.BondGraph;
model MR "Modulated resistance: e = u*f"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  LandingGear.Control.Interfaces.RealInput u "resistance (>= 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  Real P_loss "dissipated power e*f";
equation
  e = u*f;
  P_loss = e*f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="MR", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Resistance set by a signal: <code>port.e = u*port.f</code>. Seed 001 &sect;4: the
Stribeck friction of the disc (MR). Keep u &ge; 0 for a passive element.</p></html>"));
end MR;
