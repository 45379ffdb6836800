within LandingGear.BondGraph;
model C "Capacitance: der(q) = f, e = q/C"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real C = 1 "capacitance (> 0), e.g. V/beta for oil, 1/k for a spring";
  parameter Real q_start = 0 "initial displacement (charge, volume, spring deflection)";
  parameter Real q_nominal = 1 "scale of q for the solver's absolute tolerance (numerics only, > 0): C times the effort scale"
    annotation (Dialog(tab="Advanced"));
  Real q(start=q_start, fixed=true, nominal=q_nominal) "generalised displacement, integral of the flow";
  Real E "stored energy q^2/(2*C)";
initial equation
  assert(C > 0, getInstanceName() + ": C must be > 0, got " + String(C));
  assert(q_nominal > 0, getInstanceName() + ": q_nominal must be > 0, got " + String(q_nominal));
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
<code>C &le; 0</code> is rejected.</p>
<p><code>q_nominal</code> (default 1) is the size of <code>q</code> the integrator scales its absolute
tolerance to (an importer's <code>atol = rtol*nominal</code>): give it C times the effort scale, e.g.
<code>V/beta*1e7</code> for an oil volume at 10 MPa, <code>F/k</code> for a spring carrying a force F.
With the unit nominal the charge of a 50 cm&sup3; oil volume (4e-14 m&sup3;/Pa, q = 8e-7 m&sup3; at
20 MPa) lies below its own absolute tolerance and its pressure is not error-controlled at all.</p></html>"));
end C;
