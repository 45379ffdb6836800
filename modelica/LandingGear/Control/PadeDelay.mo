within LandingGear.Control;
block PadeDelay "Time delay approximated by a Pade transfer function of order n (n = 1..4)"
  extends LandingGear.Interfaces.Signals.SISO;
  parameter LandingGear.Units.Time delayTime = 0.1 "delay (> 0)";
  parameter Integer n(min=1, max=4) = 2 "order of the approximation (1..4)";
  Real x[n](each start=0) "states (controllable canonical form)";
protected
  parameter Real a[n + 1] = LandingGear.Control.Internal.padeCoefficients(n, delayTime, false) "denominator";
  parameter Real b[n + 1] = LandingGear.Control.Internal.padeCoefficients(n, delayTime, true) "numerator";
  parameter Real d = b[1]/a[1] "direct feedthrough";
  parameter Real c[n] = b[2:n + 1] - d*a[2:n + 1] "output row";
initial equation
  assert(delayTime > 0, getInstanceName() + ": delayTime must be > 0, got " + String(delayTime));
  assert(n >= 1 and n <= 4, getInstanceName() + ": n must be in 1..4, got " + String(n));
  der(x) = zeros(n);
equation
  if n == 1 then
    der(x) = {(u - sum(a[2:n + 1] .* x))/a[1]};
  else
    der(x) = cat(1, {(u - sum(a[2:n + 1] .* x))/a[1]}, x[1:n - 1]);
  end if;
  y = sum(c .* x) + d*u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-20,-60},{-20,40},{20,40},{20,-60},{80,-60}}, color={0,0,127}, thickness=1),
      Text(extent={{-80,90},{80,50}}, textString="Pade %n", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Diagonal Pade approximation of exp(-s*T), T = delayTime:</p>
<pre>  exp(-sT) ~ Q(-sT)/Q(sT),  Q(z) = sum_k  (2n-k)! n! / ((2n)! k! (n-k)!) z^k</pre>
<p>realised like <code>TransferFunction</code> and started in steady state. Order 1:
(1 - sT/2)/(1 + sT/2). The step response first dips (non-minimum phase) and then follows the
delayed step; the approximation is good for frequencies below about n/T. Use
<code>FixedDelay</code> (exact) when the tool supports <code>delay()</code>.</p></html>"));
end PadeDelay;
