within LandingGear.BondGraph;
model OneJunction "1-junction: common flow, signed efforts sum to zero"
  parameter Integer n(min=1) = 3 "number of bonds";
  parameter Real s[n](each unit="1") = cat(1, {1}, -ones(n - 1))
    "bond orientation: +1 bond points into the junction (power in), -1 bond points out of it";
  parameter Integer strongBond(min=0) = 0
    "bond that sets the common flow (the causal stroke of the 1-junction: e.g. an I, or an R fed by efforts); 0: not given"
    annotation (Evaluate=true);
  LandingGear.BondGraph.Interfaces.BondPort ports[n] "bonds" annotation (Placement(transformation(extent={{-10,-10},{10,10}}), iconTransformation(extent={{-5,-5},{5,5}})));
  Real f "common flow (flow along bonds pointing out of the junction)";
initial equation
  assert(max(abs(abs(s) - ones(n))) < 1e-12, getInstanceName() + ": every s[i] must be +1 or -1, got s[1] = " + String(s[1]));
  assert(strongBond >= 0 and strongBond <= n, getInstanceName() + ": strongBond must be in 0..n, got " + String(strongBond));
equation
  for i in 1:n loop
    ports[i].f = s[i]*f;
  end for;
  // the balance sum(s[i]*e[i]) = 0, solved for the effort of the strong bond k when it is given
  // (s[k] = 1/s[k]), so that a tool assigns that effort directly instead of iterating on it
  if strongBond < 1 or strongBond > n then
    sum(s[i]*ports[i].e for i in 1:n) = 0;
  elseif strongBond == 1 then
    ports[1].e = -s[1]*sum(s[i]*ports[i].e for i in 2:n);
  elseif strongBond == n then
    ports[n].e = -s[n]*sum(s[i]*ports[i].e for i in 1:n - 1);
  else
    ports[strongBond].e = -s[strongBond]*(sum(s[i]*ports[i].e for i in 1:strongBond - 1)
      + sum(s[i]*ports[i].e for i in strongBond + 1:n));
  end if;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-36,58},{36,6}}, textString="1", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>1-junction with <code>n</code> bonds and bond orientations <code>s[i]</code>:</p>
<pre>  ports[i].f = s[i]*f            (common flow magnitude)
  sum(s[i]*ports[i].e) = 0      (efforts of incoming bonds = efforts of outgoing bonds)</pre>
<p>so <code>sum(ports.e*ports.f) = f*sum(s*e) = 0</code>: power is conserved. <code>s[i] = +1</code>
for a bond whose half-arrow points into the junction (source side, e.g. Se), <code>-1</code> for one
pointing out to an element (R, I, C) that then receives the flow <code>f</code>. Default: bond 1 in,
all others out, i.e. <code>e_1 = e_2 + ... + e_n</code> as in a series RLC circuit or a mass with its
forces. Seed 001 &sect;4: the spool speed junction, actuator, disc, tyre and aircraft velocities.</p>
<p><b>Strong bond.</b> In a causal bond graph exactly one bond of a 1-junction sets the common
flow (the I whose momentum is a state, or an R that receives its effort); the effort of that bond
is then the signed sum of the others. <code>strongBond = k</code> writes the balance in that form,
<pre>  ports[k].e = -s[k]*sum(s[i]*ports[i].e, i &lt;&gt; k)</pre>
(the same equation, since s[k]^2 = 1), so that a tool assigns the effort directly. This matters
when that effort is small against the others, e.g. the pressure drop across a line loss between two
200 bar nodes: solved by a Newton iteration with a difference-quotient Jacobian it is lost in the
round-off of the large efforts. <code>strongBond = 0</code> (default) keeps the symmetric form.
The equations are scalar for-equations and reductions only, so that the FMU export
(<code>landinggear build</code>) translates them.</p>
</html>"));
end OneJunction;
