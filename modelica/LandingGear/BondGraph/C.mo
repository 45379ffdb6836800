within LandingGear.BondGraph;
model C "Capacitance: der(q) = f, e = q/C"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real C = 1 "capacitance (> 0), e.g. V/beta for oil, 1/k for a spring";
  parameter Real q_start = 0 "initial displacement (charge, volume, spring deflection)";
  Real q(start=q_start, fixed=true) "generalised displacement, integral of the flow";
  Real E "stored energy q^2/(2*C)";
initial equation
  assert(C > 0, getInstanceName() + ": C must be > 0, got " + String(C));
equation
  der(q) = f;
  e = q/(if C > 0 then C else 1);
  E = q^2/(2*(if C > 0 then C else 1));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="C", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Storage of potential energy: <code>der(q) = port.f</code>, <code>port.e = q/C</code>,
energy <code>q^2/(2C)</code>. Hydraulic line compressibility C = V/beta (seed 001 &sect;4: C, C6, C7),
spring compliance C = 1/k (C1, C5, C k rel), heat capacity in a thermal pseudo-bond graph.
<code>C &le; 0</code> is rejected.</p></html>"));
end C;
