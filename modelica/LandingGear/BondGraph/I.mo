within LandingGear.BondGraph;
model I "Inertance: der(p) = e, f = p/I"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real I = 1 "inertance (> 0): mass, moment of inertia, fluid inertance";
  parameter Real p_start = 0 "initial momentum";
  Real p(start=p_start, fixed=true) "generalised momentum, integral of the effort";
  Real E "stored energy p^2/(2*I)";
initial equation
  assert(I > 0, getInstanceName() + ": I must be > 0, got " + String(I));
equation
  der(p) = e;
  f = p/(if I > 0 then I else 1);
  E = p^2/(2*(if I > 0 then I else 1));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="I", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Storage of kinetic energy: <code>der(p) = port.e</code>, <code>port.f = p/I</code>,
energy <code>p^2/(2I)</code>. Seed 001 &sect;4: spool mass I1, actuator I2, disc inertia I, tyre I3,
aircraft I5. <code>I &le; 0</code> is rejected.</p></html>"));
end I;
