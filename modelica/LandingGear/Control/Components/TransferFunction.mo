within LandingGear.Control.Components;
block TransferFunction "Linear transfer function (b[1]*s^m + ... + b[m+1])/(a[1]*s^n + ... + a[n+1])"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real b[:] = {1} "numerator coefficients, highest power first";
  parameter Real a[:] = {1, 1} "denominator coefficients, highest power first (size(a, 1) >= 2, a[1] <> 0)";
  parameter Boolean steadyStateInit = false "= true: start in steady state der(x) = 0; false: x = x_start";
  parameter Real x_start[size(a, 1) - 1] = zeros(size(a, 1) - 1) "initial state (steadyStateInit = false)";
  Real x[nx](each start=0) "states of the controllable canonical form (x[nx] is the lowest derivative)";
protected
  parameter Integer na = size(a, 1) "denominator size";
  parameter Integer nb = size(b, 1) "numerator size";
  parameter Integer nx = na - 1 "order";
  parameter Real bb[na] = cat(1, zeros(max(0, na - nb)), b) "numerator padded to the size of a";
  parameter Real d = bb[1]/a[1] "direct feedthrough";
  parameter Real c[nx] = bb[2:na] - d*a[2:na] "output row";
initial equation
  assert(na >= 2, getInstanceName() + ": a must have at least 2 coefficients, got " + String(na));
  assert(nb <= na, getInstanceName() + ": the transfer function must be proper, size(b) = " + String(nb)
    + " > size(a) = " + String(na));
  assert(abs(a[1]) > 0, getInstanceName() + ": a[1] must be non-zero, got " + String(a[1]));
  if steadyStateInit then
    der(x) = zeros(nx);
  else
    x = x_start;
  end if;
equation
  if nx == 1 then
    der(x) = {(u - sum(a[2:na] .* x))/a[1]};
  else
    der(x) = cat(1, {(u - sum(a[2:na] .* x))/a[1]}, x[1:nx - 1]);
  end if;
  y = sum(c .* x) + d*u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,0},{80,0}}, color={0,0,127}),
      Text(extent={{-90,70},{90,10}}, textString="b(s)", textColor={0,0,0}),
      Text(extent={{-90,-10},{90,-70}}, textString="a(s)", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Proper transfer function y/u = b(s)/a(s) with coefficients in
descending powers, realised in controllable canonical form: with <code>v</code> defined by
a(s)&middot;v = u and states <code>x = {v^(n-1), ..., v', v}</code>,</p>
<pre>  der(x[1]) = (u - a[2:n+1]*x)/a[1],   der(x[i]) = x[i-1] (i = 2..n)
  y = (bb[2:n+1] - d*a[2:n+1])*x + d*u,   d = bb[1]/a[1]</pre>
<p>where <code>bb</code> is b padded with leading zeros to the size of a. Written as one vector equation for
<code>der(x)</code> with element-wise products (no algorithm loops, no matrix products). Example: b = {1}, a = {T, 1} is a first-order lag with time constant T.</p></html>"));
end TransferFunction;
