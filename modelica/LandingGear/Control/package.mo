within LandingGear;
package Control "Signal blocks: math, continuous, discrete, nonlinear, sources, logical"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-70,70},{-70,-70},{74,-70}}, color={0,0,0}), Line(points={{-70,-70},{-40,-70},{-40,30},{74,30}}, color={0,0,127}, pattern=LinePattern.Dash), Line(points={{-40,-70},{-28,0},{-16,40},{-2,44},{14,30},{30,26},{50,30},{74,30}}, color={0,0,127}, thickness=0.5, smooth=Smooth.Bezier)}),
    Documentation(info="<html>
<p>Causal blocks on <code>Control.Interfaces</code> connectors (u, u1, u2, y):</p>
<ul>
<li>math: <code>Gain(k)</code>, <code>Add(k1, k2)</code>, <code>Sum(nin, k)</code>, <code>Product</code>,
<code>Feedback</code> (y = u1 - u2);</li>
<li>continuous: <code>Integrator(k, y_start, useLimits, yMax, yMin, useReset, y_reset)</code>,
<code>Derivative(k, T)</code>, <code>PID(kp, withI, Ti, Td, withD, N, yMax, yMin, Ni, wp, wd)</code> with
inputs u_s/u_m, <code>FirstOrder(k, T)</code>, <code>SecondOrder(k, w, D)</code>,
<code>TransferFunction(b, a)</code>;</li>
<li>nonlinear: <code>Limiter(uMax, uMin)</code>, <code>DeadZone(uMax, uMin)</code>,
<code>Hysteresis(uLow, uHigh)</code> (Boolean y and Real y_real), <code>Table1D(table)</code>;</li>
<li>discrete and delays: <code>SampleHold(samplePeriod, startTime)</code>,
<code>FixedDelay(delayTime)</code> (exact, <code>delay()</code>), <code>PadeDelay(delayTime, n)</code>;</li>
<li>sources: <code>Constant</code>, <code>Step</code>, <code>Ramp</code>, <code>Sine</code>,
<code>TimeTable</code>, <code>ContinuousClock</code> (not <code>Clock</code>: a built-in type name of
Modelica 3.3);</li>
<li>logic: <code>GreaterThreshold</code>, <code>LessThreshold</code>, <code>Greater</code>,
<code>And</code>, <code>Or</code>, <code>Not</code>, <code>Switch</code> (y = if u2 then u1 else u3),
<code>BooleanConstant</code>, <code>BooleanStep</code>, <code>Timer</code>, <code>OnDelay</code>
(the 1 s pilot reaction time of seed 001).</li>
</ul>
<p>Sub-packages: <code>Sources</code> (the sources), <code>Components</code> (all other blocks) and
<code>Interfaces</code> (the signal connectors and partial blocks); see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p>
<p>Verified in <code>LandingGear.Tests.Control</code> (tests/test_control.py).</p>
</html>"));
end Control;
