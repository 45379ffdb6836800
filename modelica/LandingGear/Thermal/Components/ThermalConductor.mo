within LandingGear.Thermal.Components;
model ThermalConductor "Lumped conduction: Q_flow = G*(T_a - T_b)"
  extends LandingGear.Thermal.Interfaces.PartialElement1D;
  parameter LandingGear.Units.ThermalConductance G = 1 "thermal conductance k*A/L (>= 0)";
initial equation
  assert(G >= 0, getInstanceName() + ": G must be >= 0, got " + String(G));
equation
  Q_flow = G*dT;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,40},{90,-40}}, lineColor={191,0,0}, fillColor={192,192,192},
      fillPattern=FillPattern.Backward), Text(extent={{-60,20},{60,-20}}, textString="G=%G", textColor={0,0,0}),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Conduction through a body with no heat capacity:</p>
<pre>  Q_flow = G*(port_a.T - port_b.T),  G = lambda*A/L</pre>
<p>Q_flow flows from <code>port_a</code> to <code>port_b</code>. Negative <code>G</code> is rejected.</p>
</html>"));
end ThermalConductor;
