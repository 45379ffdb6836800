within LandingGear.Control.Components;
block PadeDelay "Time delay approximated by a Pade transfer function of order n (n = 1..4)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter LandingGear.Units.Time delayTime = 0.1 "delay (> 0)";
  parameter Integer n(min=1, max=4) = 2 "order of the approximation (1..4)";
  Real x[n](each start=0) "states x[k] = (k-1)-th derivative of the canonical variable v, a(s)*v = u";
protected
  parameter Real c[2, 5] = LandingGear.Control.Internal.padePolynomials(n, delayTime)
    "denominator (row 1) and numerator (row 2) coefficients of s^0 .. s^4 (zero above n)";
  parameter Real a[5] = c[1, :] "denominator coefficients of s^0 .. s^4";
  parameter Real b[5] = c[2, :] "numerator coefficients of s^0 .. s^4";
  parameter Real d = b[n + 1]/a[n + 1] "direct feedthrough";
initial equation
  assert(delayTime > 0, getInstanceName() + ": delayTime must be > 0, got " + String(delayTime));
  assert(n >= 1 and n <= 4, getInstanceName() + ": n must be in 1..4, got " + String(n));
  der(x) = zeros(n);
equation
  if n == 1 then
    der(x) = {(u - sum(a[1:n] .* x))/a[n + 1]};
  else
    der(x) = cat(1, x[2:n], {(u - sum(a[1:n] .* x))/a[n + 1]});
  end if;
  y = sum((b[1:n] - d*a[1:n]) .* x) + d*u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-20,-60},{-20,40},{20,40},{20,-60},{80,-60}}, color={0,0,127}, thickness=1),
      Text(extent={{-80,90},{80,50}}, textString="Pade %n", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Diagonal Pade approximation of exp(-s*T), T = delayTime:</p>
<pre>  exp(-sT) ~ Q(-sT)/Q(sT),  Q(z) = sum_k  (2n-k)! n! / ((2n)! k! (n-k)!) z^k</pre>
<p>realised in controllable canonical form with ascending states x[k] = v^(k-1), where a(s)v = u:
<code>der(x[k]) = x[k+1]</code>, <code>der(x[n]) = (u - sum(a[k]*x[k]))/a[n+1]</code>,
<code>y = sum((b[k] - d*a[k])*x[k]) + d*u</code>; the coefficients come from one call of
<code>Internal.padePolynomials</code>. Started in steady state. Order 1:
(1 - sT/2)/(1 + sT/2). The step response first dips (non-minimum phase) and then follows the
delayed step; the approximation is good for frequencies below about n/T. Use
<code>FixedDelay</code> (exact) when the tool supports <code>delay()</code>.</p></html>"));
end PadeDelay;
