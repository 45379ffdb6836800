within LandingGear.BondGraph;
model OneJunction "1-junction: common flow, signed efforts sum to zero"
  parameter Integer n(min=1) = 3 "number of bonds";
  parameter Real s[n](each unit="1") = cat(1, {1}, -ones(n - 1))
    "bond orientation: +1 bond points into the junction (power in), -1 bond points out of it";
  LandingGear.Interfaces.BondGraph.BondPort ports[n] "bonds" annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  Real f "common flow (flow along bonds pointing out of the junction)";
initial equation
  assert(min(abs(s)) == 1 and max(abs(s)) == 1, getInstanceName() + ": every s[i] must be +1 or -1, got s[1] = " + String(s[1]));
equation
  ports.f = s*f;
  sum(s .* ports.e) = 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-40,40},{40,-40}}, textString="1", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>1-junction with <code>n</code> bonds and bond orientations <code>s[i]</code>:</p>
<pre>  ports[i].f = s[i]*f            (common flow magnitude)
  sum(s[i]*ports[i].e) = 0      (efforts of incoming bonds = efforts of outgoing bonds)</pre>
<p>so <code>sum(ports.e*ports.f) = f*sum(s*e) = 0</code>: power is conserved. <code>s[i] = +1</code>
for a bond whose half-arrow points into the junction (source side, e.g. Se), <code>-1</code> for one
pointing out to an element (R, I, C) that then receives the flow <code>f</code>. Default: bond 1 in,
all others out, i.e. <code>e_1 = e_2 + ... + e_n</code> as in a series RLC circuit or a mass with its
forces. Seed 001 &sect;4: the spool speed junction, actuator, disc, tyre and aircraft velocities.</p>
</html>"));
end OneJunction;
