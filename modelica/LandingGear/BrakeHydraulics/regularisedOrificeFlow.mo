within LandingGear.BrakeHydraulics;
function regularisedOrificeFlow "Turbulent orifice flow q = k*dp/(dp^2 + dpTurb^2)^(1/4), laminar near dp = 0"
  extends LandingGear.Icons.Function;
  input Real dp(unit="Pa") "pressure drop across the orifice";
  input Real k "flow gain [m3/(s.Pa^0.5)] Cd*A*sqrt(2/rho) (>= 0)";
  input Real dpTurb(unit="Pa") = 1e4 "pressure drop of the laminar-turbulent transition (> 0)";
  output Real q(unit="m3/s") "volume flow in the direction of dp";
algorithm
  q := k*dp/sqrt(sqrt(dp*dp + dpTurb*dpTurb));
  annotation (smoothOrder=2, Documentation(info="<html>
<p>Square-root orifice law <code>q = Cd*A*sqrt(2*|dp|/rho)*sign(dp)</code>, written as
<code>q = k*dp/(dp^2 + dpTurb^2)^(1/4)</code>: the same for |dp| &gt;&gt; dpTurb, linear (laminar)
with the finite conductance k/sqrt(dpTurb) near zero, smooth everywhere (no infinite derivative
at dp = 0, which would stall the solver when a valve land closes).</p>
</html>"));
end regularisedOrificeFlow;
