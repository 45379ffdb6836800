within LandingGear.BondGraph;
model I "Inertance: der(p) = e, f = p/I"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real I = 1 "inertance (> 0): mass, moment of inertia, fluid inertance";
  parameter Real p_start = 0 "initial momentum";
  parameter Real p_nominal = 1 "scale of p for the solver's absolute tolerance (numerics only, > 0): I times the flow scale"
    annotation (Dialog(tab="Advanced"));
  Real p(start=p_start, fixed=true, nominal=p_nominal) "generalised momentum, integral of the effort";
  Real E "stored energy p^2/(2*I)";
initial equation
  assert(I > 0, getInstanceName() + ": I must be > 0, got " + String(I));
  assert(p_nominal > 0, getInstanceName() + ": p_nominal must be > 0, got " + String(p_nominal));
equation
  der(p) = e;
  f = p/(if I > 0 then I else 1);
  E = p^2/(2*(if I > 0 then I else 1));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="I", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Storage of kinetic energy: <code>der(p) = port.e</code>, <code>port.f = p/I</code>,
energy <code>p^2/(2I)</code>. Seed 001 &sect;4: spool mass I1, actuator I2, disc inertia I, tyre I3,
aircraft I5. <code>I &le; 0</code> is rejected.</p>
<p><code>p_nominal</code> (default 1) is the size of <code>p</code> the integrator scales its absolute
tolerance to: give it I times the flow scale (a normalised spool of natural frequency w_n, I = 1/w_n^2,
moving a full stroke in 1/w_n: <code>p_nominal = 1/w_n</code>).</p></html>"));
end I;
