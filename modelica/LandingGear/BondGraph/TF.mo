within LandingGear.BondGraph;
model TF "Transformer: e1 = m*e2, f2 = m*f1"
  extends LandingGear.BondGraph.Interfaces.PartialTwoPort;
  parameter Real m = 1 "transformer modulus";
equation
  e1 = m*e2;
  f2 = m*f1;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="TF", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Power-conserving transformer: <code>e1 = m*e2</code>, <code>f2 = m*f1</code>, so
<code>e1*f1 = e2*f2</code>. Power enters at <code>port_a</code> and leaves at <code>port_b</code>.
Seed 001 &sect;4: piston area (pressure to force), disc arm radius (force to torque), tyre radius.</p></html>"));
end TF;
