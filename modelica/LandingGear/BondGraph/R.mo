within LandingGear.BondGraph;
model R "Resistance: e = R*f"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real R = 1 "resistance (>= 0)";
  Real P_loss "dissipated power e*f";
initial equation
  assert(R >= 0, getInstanceName() + ": R must be >= 0, got " + String(R));
equation
  e = R*f;
  P_loss = e*f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="R", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Linear dissipation <code>port.e = R*port.f</code>, power <code>R*f^2 &ge; 0</code>.
Seed 001 &sect;4: line losses R2, R3, R8, damping R1, R4, R5, R7. <code>R &lt; 0</code> is rejected.</p></html>"));
end R;
