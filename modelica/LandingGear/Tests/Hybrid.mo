within LandingGear.Tests;
package Hybrid "Hybrid test models for the FMU export (events, reinit, sampling, hysteresis, stiction, relief valve, terminate, algebraic loop)"
  extends LandingGear.Icons.Package;

  model BouncingBall "Ball bouncing on the ground: state event with reinit(v, -e*pre(v)) and a bounce counter"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Length h0 = 1 "drop height";
    parameter Real e(unit="1") = 0.8 "coefficient of restitution (0 < e <= 1)";
    parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
    output LandingGear.Units.Position h(start=h0, fixed=true) "height of the ball";
    output LandingGear.Units.Velocity v(start=0, fixed=true) "velocity of the ball (up positive)";
    output Integer bounces(start=0, fixed=true) "number of bounces so far";
    output Boolean falling "true while the ball moves down";
  initial equation
    assert(e > 0 and e <= 1, getInstanceName() + ": e must be in (0, 1], got " + String(e));
  equation
    der(h) = v;
    der(v) = -g;
    falling = v < 0;
    when h < 0 then
      reinit(v, -e*pre(v));
      bounces = pre(bounces) + 1;
    end when;
    annotation (experiment(StopTime=2.5, Interval=0.005),
      Icon(graphics={Ellipse(extent={{-30,70},{30,10}}, lineColor={0,0,0}, fillColor={255,0,0}, fillPattern=FillPattern.Solid),
        Line(points={{-80,-60},{80,-60}}, color={0,0,0}, thickness=1),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Free fall <code>der(h) = v, der(v) = -g</code> from <code>h0</code>; at each
contact (<code>h &lt; 0</code>, a state event) the velocity is reinitialised to <code>-e*pre(v)</code>.
Closed form: first impact at <code>t1 = sqrt(2 h0/g)</code> with speed <code>v1 = g t1</code>; the
n-th flight after it lasts <code>2 e^n v1/g</code>. <code>e</code> outside (0, 1] fails at initialization.</p></html>"));
  end BouncingBall;

  model SampledPI "First-order plant under a sampled PI controller (sample(), pre(), discrete Real states)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Time Ts = 0.05 "sample period (> 0)";
    parameter Real kp(unit="1") = 2 "proportional gain";
    parameter LandingGear.Units.Time Ti = 0.5 "integral time (> 0)";
    parameter LandingGear.Units.Time tau = 0.2 "plant time constant (> 0)";
    parameter Real ref(unit="1") = 1 "set-point (the plant output is dimensionless)";
    output Real y(start=0, fixed=true) "plant output";
    discrete output Real u(start=0, fixed=true) "controller output (held between samples)";
    discrete Real integral(start=0, fixed=true) "integral of the sampled error";
    discrete Integer ticks(start=0, fixed=true) "number of samples taken";
  initial equation
    assert(Ts > 0, getInstanceName() + ": Ts must be > 0, got " + String(Ts));
  equation
    tau*der(y) = -y + u;
    when sample(0, Ts) then
      integral = pre(integral) + Ts*(ref - y);
      u = kp*((ref - y) + integral/Ti);
      ticks = pre(ticks) + 1;
    end when;
    annotation (experiment(StopTime=2, Interval=0.01),
      Icon(graphics={Line(points={{-80,-40},{-40,-40},{-40,0},{0,0},{0,30},{40,30},{40,40},{80,40}}, color={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Plant <code>tau*der(y) = -y + u</code>; every <code>Ts</code> the controller
samples <code>e = ref - y</code>, integrates <code>I := pre(I) + Ts*e</code> and holds
<code>u = kp*(e + I/Ti)</code> until the next sample. With integral action the output settles at
<code>ref</code>.</p></html>"));
  end SampledPI;

  model HysteresisRelay "Thermostat: heater switched on below T_low and off above T_high (when/elsewhen with hysteresis)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.HeatCapacity C = 1000 "heat capacity (> 0)";
    parameter LandingGear.Units.ThermalConductance G = 10 "loss conductance to ambient";
    parameter LandingGear.Units.HeatFlowRate Qheat = 500 "heater power";
    parameter LandingGear.Units.Temperature Tamb = 280 "ambient temperature";
    parameter LandingGear.Units.Temperature Tlow = 290 "switch-on temperature";
    parameter LandingGear.Units.Temperature Thigh = 300 "switch-off temperature (> Tlow)";
    output LandingGear.Units.Temperature T(start=285, fixed=true) "temperature";
    output Boolean on(start=true, fixed=true) "heater state";
    output Integer switches(start=0, fixed=true) "number of switchings";
  initial equation
    assert(Thigh > Tlow, getInstanceName() + ": Thigh must be > Tlow, got " + String(Thigh));
  equation
    C*der(T) = (if on then Qheat else 0) - G*(T - Tamb);
    when T > Thigh then
      on = false;
      switches = pre(switches) + 1;
    elsewhen T < Tlow then
      on = true;
      switches = pre(switches) + 1;
    end when;
    annotation (experiment(StopTime=2000, Interval=2, Tolerance=1e-8),
      Icon(graphics={Line(points={{-60,-40},{20,-40},{20,40},{60,40}}, color={0,0,127}),
        Line(points={{-20,-40},{-20,40},{60,40}}, color={0,0,127}, pattern=LinePattern.Dash),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>C*der(T) = Q - G*(T - Tamb)</code>, <code>Q = Qheat</code> while
<code>on</code>. The heater switches off when <code>T &gt; Thigh</code> and on again when
<code>T &lt; Tlow</code>. Heating from Tlow to Thigh takes
<code>C/G*ln((Tss - Tlow)/(Tss - Thigh))</code> with <code>Tss = Tamb + Qheat/G</code>, cooling from
Thigh to Tlow <code>C/G*ln((Thigh - Tamb)/(Tlow - Tamb))</code>: with the defaults 40 switches in
2000 s, the last at 1973.44 s and the next at 2002.21 s. The experiment asks for a tolerance of
1e-8: the temperature is near 300 K while the band is 10 K wide, so a relative 1e-5 (fmpy's default
for Model Exchange) lets the switch times drift by about 1 s a cycle and gives a 41st switch.</p></html>"));
  end HysteresisRelay;

  model StickSlip "Mass on a moving belt held by a spring: Coulomb stick-slip with stuck/sliding mode logic"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass m = 1 "mass (> 0)";
    parameter LandingGear.Units.TranslationalSpringConstant k = 100 "spring to the wall";
    parameter LandingGear.Units.Velocity vBelt = 0.2 "belt speed";
    parameter LandingGear.Units.Force Fs = 10 "static friction limit";
    parameter LandingGear.Units.Force Fc = 6 "sliding (Coulomb) friction";
    output LandingGear.Units.Position x(start=0, fixed=true) "position of the mass";
    output LandingGear.Units.Velocity v(start=0.2, fixed=true) "velocity of the mass";
    output Boolean stuck(start=true, fixed=true) "true while the mass moves with the belt";
    LandingGear.Units.Velocity vrel "velocity relative to the belt";
    LandingGear.Units.Force f "friction force on the mass";
  initial equation
    assert(Fc <= Fs, getInstanceName() + ": Fc must be <= Fs, got " + String(Fc));
  equation
    vrel = v - vBelt;
    der(x) = v;
    m*der(v) = if stuck then 0 else -k*x + f;
    f = if stuck then k*x else -Fc*(if vrel > 0 then 1 else -1);
    when {pre(stuck) and k*x > Fs, pre(stuck) and k*x < -Fs} then
      stuck = false;
    elsewhen not pre(stuck) and vrel > 0 then
      stuck = true;
    end when;
    when stuck then
      reinit(v, vBelt);
    end when;
    annotation (experiment(StopTime=3, Interval=0.005),
      Icon(graphics={Rectangle(extent={{-30,20},{30,-20}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Line(points={{-90,-30},{90,-30}}, color={0,0,0}, thickness=1),
        Line(points={{-90,0},{-30,0}}, color={0,0,0}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>A mass on a belt moving at <code>vBelt</code>, tied to a wall by a spring
<code>k</code>. While <b>stuck</b> it moves with the belt until the spring force exceeds the static limit
<code>|k x| &gt; Fs</code> (first break-away at <code>t = Fs/(k vBelt)</code>); while <b>sliding</b>,
<code>m der(v) = -k x - Fc sign(v - vBelt)</code> until the relative speed returns to zero, when it
sticks again (<code>reinit(v, vBelt)</code>).</p></html>"));
  end StickSlip;

  model ReliefVolume "Pumped oil volume with a pressure relief valve (stiff: bulk modulus 1.5e9 Pa)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Volume V = 1e-3 "oil volume (> 0)";
    parameter LandingGear.Units.BulkModulus beta = 1.5e9 "oil bulk modulus";
    parameter LandingGear.Units.VolumeFlowRate qPump = 1e-4 "pump flow";
    parameter LandingGear.Units.Pressure pCrack = 2e7 "relief valve cracking pressure";
    parameter Real kValve(unit="m3/(s.Pa)") = 1e-10 "relief valve gain above cracking";
    parameter Real kLeak(unit="m3/(s.Pa)") = 1e-13 "laminar leakage";
    output LandingGear.Units.Pressure p(start=1e5, fixed=true) "pressure in the volume";
    output LandingGear.Units.VolumeFlowRate qRelief "flow through the relief valve";
    output Boolean open "true while the relief valve is open";
  initial equation
    assert(V > 0, getInstanceName() + ": V must be > 0, got " + String(V));
  equation
    open = p > pCrack;
    qRelief = if open then kValve*(p - pCrack) else 0;
    V/beta*der(p) = qPump - qRelief - kLeak*p;
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Icon(graphics={Rectangle(extent={{-60,40},{60,-40}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
        Polygon(points={{60,0},{90,20},{90,-20},{60,0}}, lineColor={0,0,0}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>V/beta der(p) = qPump - qRelief - kLeak p</code>, relief flow
<code>qRelief = kValve (p - pCrack)</code> while <code>p &gt; pCrack</code> (a state event). The valve cracks
at about <code>t = V/beta (pCrack - p0)/qPump</code> (leakage aside) and the pressure settles at
<code>p = (qPump + kValve pCrack)/(kValve + kLeak)</code>. The time constant <code>V/(beta kValve)</code>
is 6.7 ms against a 0.5 s run: a stiff system.</p></html>"));
  end ReliefVolume;

  model TerminateOnGround "Projectile whose simulation ends by terminate() when it hits the ground"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 10 "initial upward speed";
    parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
    output LandingGear.Units.Position h(start=0.5, fixed=true) "height";
    output LandingGear.Units.Velocity v(start=v0, fixed=true) "velocity";
  equation
    der(h) = v;
    der(v) = -g;
    when h < 0 then
      terminate("projectile hit the ground");
    end when;
    annotation (experiment(StopTime=5, Interval=0.01),
      Icon(graphics={Line(points={{-80,-60},{-40,20},{0,50},{40,20},{80,-60}}, color={0,0,0}, smooth=Smooth.Bezier),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Ballistic flight from <code>h = 0.5</code> m with <code>v0</code>; the run
ends by <code>terminate()</code> at <code>t = (v0 + sqrt(v0^2 + 2 g 0.5))/g</code>, before StopTime.</p></html>"));
  end TerminateOnGround;

  model AlgebraicLoop "Nonlinear algebraic loop (solved by Newton in the FMU) coupled to a state"
    extends LandingGear.Icons.TestCase;
    parameter Real a(unit="1") = 2 "loop coupling";
    output Real x(start=1, fixed=true) "state";
    output Real y "first loop unknown";
    output Real z "second loop unknown";
  equation
    der(x) = -x + 0.5*y;
    y + a*sin(z) = x;
    z - 0.3*y^3 = 0.2*x;
    annotation (experiment(StopTime=3, Interval=0.01),
      Icon(graphics={Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,0}),
        Polygon(points={{50,0},{40,20},{60,20},{50,0}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>y + a sin(z) = x</code> and <code>z - 0.3 y^3 = 0.2 x</code> form a
nonlinear algebraic loop in (y, z) solved at every evaluation; <code>der(x) = -x + 0.5 y</code>.
The residuals of both loop equations must vanish along the trajectory.</p></html>"));
  end AlgebraicLoop;

  model TimeEventParameters "Time events whose thresholds are parameters: when time >= tStop terminate, if time >= tOn, sample(tStart, period)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Time tOn = 0.2 "switch-on time of the rate of x";
    parameter LandingGear.Units.Time delay = 0.1 "delay after tOn at which the rate of z switches on";
    parameter LandingGear.Units.Time tStop = 0.9 "the simulation ends by terminate() here";
    parameter LandingGear.Units.Time tStart = 0.25 "first sample instant";
    parameter LandingGear.Units.Time period = 0.1 "sample period (> 0)";
    output Real x(start=0, fixed=true) "max(0, time - tOn)";
    output Real z(start=0, fixed=true) "max(0, time - tOn - delay)";
    discrete output Integer ticks(start=0, fixed=true) "number of samples taken";
    discrete output Real lastTick(start=-1, fixed=true) "time of the last sample";
  initial equation
    assert(period > 0, getInstanceName() + ": period must be > 0, got " + String(period));
  equation
    der(x) = if time >= tOn then 1 else 0;
    der(z) = if time - tOn >= delay then 1 else 0;
    when sample(tStart, period) then
      ticks = pre(ticks) + 1;
      lastTick = time;
    end when;
    when time >= tStop then
      terminate("tStop reached");
    end when;
    annotation (experiment(StopTime=2, Interval=0.01),
      Icon(graphics={Line(points={{-80,-60},{-20,-60},{-20,40},{80,40}}, color={0,0,127}),
        Line(points={{40,-80},{40,80}}, color={255,0,0}, pattern=LinePattern.Dash),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Every time event here has a <em>parameter</em> threshold, so an FMU must
evaluate the event instants from the parameter values set before initialization, not from the
compiled defaults. Closed form: <code>x = max(0, t - tOn)</code>, <code>z = max(0, t - tOn - delay)</code>,
samples at <code>tStart + k*period</code> (<code>ticks</code> counts them, <code>lastTick</code> is the
latest), and the run ends at <code>t = tStop</code> by <code>terminate()</code>.</p></html>"));
  end TimeEventParameters;

  function rampOfTime "k*t (a relation on it is a state event: the FMU finds it by root finding)"
    extends LandingGear.Icons.Function;
    input Real t "time";
    input Real k "slope";
    output Real y "k*t";
  algorithm
    y := k*t;
    annotation (Documentation(info="<html><p><code>y = k t</code>, used inside a relation of
<a href=\"modelica://LandingGear.Tests.Hybrid.AffineTimeThresholds\">AffineTimeThresholds</a>.</p></html>"));
  end rampOfTime;

  model AffineTimeThresholds "Time events written k*time >= p and p - time < q, and a relation on a function of time"
    extends LandingGear.Icons.TestCase;
    parameter Real k(unit="1/s") = 2 "slope of the scaled time";
    parameter Real p(unit="1") = 1 "threshold of k*time";
    parameter LandingGear.Units.Time tp = 1 "time of p - time < q";
    parameter LandingGear.Units.Time q = 0.5 "threshold of tp - time";
    output Real a(start=0, fixed=true) "max(0, t - p/k)";
    output Real b(start=0, fixed=true) "max(0, t - q/k)";
    output Real c(start=0, fixed=true) "max(0, t - (tp - q))";
  initial equation
    assert(k > 0, getInstanceName() + ": k must be > 0, got " + String(k));
  equation
    der(a) = if k*time >= p then 1 else 0;
    der(b) = if rampOfTime(time, k) >= q*1 then 1 else 0;
    der(c) = if tp - time < q then 1 else 0;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Line(points={{-80,-60},{0,-60},{0,40},{80,40}}, color={0,0,127}),
        Line(points={{-80,-80},{80,80}}, color={255,0,0}, pattern=LinePattern.Dash),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Relations on affine functions of time are time events whose instants
depend on parameters: <code>k*time &gt;= p</code> at <code>p/k</code>, <code>tp - time &lt; q</code> from
<code>tp - q</code> on. The relation on <code>rampOfTime(time, k)</code> is a state event at
<code>q/k</code>. Closed form: <code>a = max(0, t - p/k)</code>, <code>b = max(0, t - q/k)</code>,
<code>c = max(0, t - (tp - q))</code>; an FMU evaluates the continuous equations at the left
limit up to a pending time event and at the right limit from it on, so a, b, c are exact.</p></html>"));
  end AffineTimeThresholds;

  model TouchAndReturn "A signal that dips just below its threshold and comes straight back: two state events 20 us apart"
    extends LandingGear.Icons.TestCase;
    parameter Real K(unit="1/s2") = 1e6 "curvature of y at its minimum";
    parameter Real depth(unit="1") = 1e-4 "how far y dips below the threshold 1";
    Real y "1 + K (t - 0.5)^2 - depth";
    output Real above(start=0, fixed=true) "time spent with y >= 1";
    discrete output Integer changes(start=0, fixed=true) "number of changes of y >= 1";
  equation
    y = 1 + K*(time - 0.5)^2 - depth;
    der(above) = if y >= 1 then 1 else 0;
    when {y < 1, y >= 1} then
      changes = pre(changes) + 1;
    end when;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Line(points={{-80,60},{-40,0},{-20,-10},{0,0},{40,60}}, color={0,0,127}, smooth=Smooth.Bezier),
        Line(points={{-80,-4},{80,-4}}, color={255,0,0}, pattern=LinePattern.Dash),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>y &lt; 1</code> for <code>|t - 0.5| &lt; sqrt(depth/K)</code>
(20 us): the event of the first crossing leaves its indicator next to zero and the second crossing
follows within the next integrator step (as a brake pressure that touches its threshold and rises
again). Closed form: <code>above(1) = 1 - 2 sqrt(depth/K)</code> = 0.99998, <code>changes = 2</code>.</p></html>"));
  end TouchAndReturn;

  model LargeEffortDifference "Small differences of large pressures: ps = p + dp (linear) and ps = pn + dn + dn^3/c^2 (nonlinear), dp and dn crossing zero"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure P0 = 2e7 "mean supply pressure";
    parameter LandingGear.Units.Pressure A = 1e3 "amplitude of the supply pressure";
    parameter LandingGear.Units.Frequency f = 1 "frequency of the supply pressure";
    parameter Real k(unit="1/s") = 10 "relaxation rate of p and pn";
    parameter LandingGear.Units.Pressure c = 1e3 "pressure scale of the cubic term";
    LandingGear.Units.Pressure ps "supply pressure P0 + A sin(2 pi f t)";
    output LandingGear.Units.Pressure p(start=2e7, fixed=true) "pressure following ps through the linear difference";
    output LandingGear.Units.Pressure dp "ps - p (a linear equation in dp)";
    output LandingGear.Units.Pressure pn(start=2e7, fixed=true) "pressure following ps through the cubic difference";
    output LandingGear.Units.Pressure dn "solves ps = pn + dn + dn^3/c^2 (a nonlinear equation in dn)";
  initial equation
    assert(c > 0, getInstanceName() + ": c must be > 0, got " + String(c));
  equation
    ps = P0 + A*sin(2*3.14159265358979*f*time);
    ps = p + dp;
    der(p) = k*dp;
    ps = pn + dn + dn^3/c^2;
    der(pn) = k*dn;
    annotation (experiment(StopTime=2, Interval=0.005, Tolerance=1e-9),
      Icon(graphics={Line(points={{-80,0},{-40,40},{0,0},{40,-40},{80,0}}, color={0,0,127}, smooth=Smooth.Bezier),
        Line(points={{-80,-60},{80,-60}}, color={0,0,0}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Two algebraic unknowns that are small differences of large efforts
(2e7 Pa supply, differences of 1e3 Pa crossing zero twice a period). A finite-difference Newton
step scaled by the unknown alone (about 1e-12 Pa near zero) cannot be seen against the 2e7 Pa terms
(their rounding is 4e-9 Pa). Closed form of the linear branch, with w = 2 pi f and p(0) = P0:
<code>p = P0 + A k/(k^2 + w^2) (k sin wt - w cos wt + w e^(-kt))</code>, <code>dp = ps - p</code>.
The nonlinear branch must satisfy <code>ps = pn + dn + dn^3/c^2</code> to rounding along the run.
The experiment asks for a tolerance of 1e-9: <code>dp</code> is the difference of two 2e7 Pa
values, so its error is about the tolerance times 2e7 Pa (20 Pa at 1e-6).</p></html>"));
  end LargeEffortDifference;

  model ParameterStarts "Discrete Boolean, Integer and Real variables whose start values are parameters (start = p, fixed = true)"
    extends LandingGear.Icons.TestCase;
    parameter Boolean startLocked = true "start value of closed";
    parameter Integer n0 = 3 "start value of count";
    parameter Real r0(unit="1") = 2.5 "start value of level";
    parameter Integer nNext = n0 + 1 "a parameter bound to n0";
    parameter LandingGear.Units.Time tSwitch = 0.5 "time of the one event";
    parameter LandingGear.Units.Time tRelease = 2 "latched opens and following drops to 0 from here on (after StopTime: never)";
    discrete output Boolean closed(start=startLocked, fixed=true) "not startLocked from tSwitch on";
    discrete output Integer count(start=n0, fixed=true) "n0, then n0 + 1 from tSwitch on";
    discrete output Integer twice(start=2*n0, fixed=true) "2 n0, then 2 n0 + 5 from tSwitch on (start bound to a parameter expression)";
    discrete output Real level(start=r0, fixed=true) "r0, then 2 r0 from tSwitch on";
    discrete output Integer following(start=nNext, fixed=true) "nNext = n0 + 1 until tRelease (start bound to a bound parameter)";
    discrete output Boolean latched(start=startLocked, fixed=true) "startLocked until tRelease (its when-clause does not fire before)";
    output Real x(start=0, fixed=true) "integral of (if closed then level else -level)";
  equation
    when time >= tSwitch then
      closed = not pre(closed);
      count = pre(count) + 1;
      twice = pre(twice) + 5;
      level = 2*pre(level);
    end when;
    when time >= tRelease then
      latched = false;
      following = 0;
    end when;
    der(x) = if closed then level else -level;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Line(points={{-80,-40},{0,-40},{0,40},{80,40}}, color={255,0,255}),
        Ellipse(extent={{-90,-30},{-70,-50}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Discrete variables of each type whose start value is a parameter or a
parameter expression, with <code>fixed = true</code>: their value before the first event is that
parameter's value (the one set before initialisation, not the compiled default), as for the latch of
<a href=\"modelica://LandingGear.Retraction.Latch\">Retraction.Latch</a> whose <code>startLocked</code>
gives the state of the latch at t = 0. Closed form, with s = startLocked:
<code>closed = s</code>, <code>count = n0</code>, <code>twice = 2 n0</code>, <code>level = r0</code> before
<code>tSwitch</code>; <code>closed = not s</code>, <code>count = n0 + 1</code>, <code>twice = 2 n0 + 5</code>,
<code>level = 2 r0</code> from it on; <code>latched = s</code> and <code>following = n0 + 1</code> until
<code>tRelease</code>;
<code>x = &plusmn;r0 tSwitch &plusmn; 2 r0 (t - tSwitch)</code> (+ while closed): for the defaults
<code>x(1) = 2.5*0.5 - 5*0.5 = -1.25</code>.</p></html>"));
  end ParameterStarts;

  model LatchAtStart "A latch closed at the start whose release condition passes through true while the initial event iteration settles"
    extends LandingGear.Icons.TestCase;
    parameter Boolean startLocked = true "latch closed at t = 0";
    parameter LandingGear.Units.Time tRelease = 0.5 "the lever is released here";
    parameter LandingGear.Units.Time tCapture = 0.75 "the latch is captured again here";
    discrete output Boolean lever "true until tRelease";
    discrete output Boolean release "not lever";
    discrete output Boolean closed(start=startLocked, fixed=true) "state of the latch";
    output Real closedTime(start=0, fixed=true) "time spent closed";
  equation
    lever = not time >= tRelease;
    release = not lever;
    when release then
      closed = false;
    elsewhen time >= tCapture then
      closed = true;
    end when;
    der(closedTime) = if closed then 1 else 0;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Rectangle(extent={{-60,40},{40,-40}}, lineColor={0,0,0}),
        Line(points={{-40,20},{20,20},{20,-20},{-40,-20}}, color={0,0,0}, thickness=1),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>The pattern of
<a href=\"modelica://LandingGear.Retraction.Latch\">Retraction.Latch</a> in
<a href=\"modelica://LandingGear.Examples.GearRetraction\">Examples.GearRetraction</a>: the release
command is computed from another discrete variable (<code>lever</code>), which holds its start value
(false) until the equations of the initial event have been solved, so a solver that sweeps the
discrete equations sees <code>release = true</code> once on the way to the solution. A when-equation
keeps <code>pre(closed)</code> unless its condition becomes true at the solution of the event (MLS
8.3.5 and appendix B), so the latch stays closed. Closed form: <code>closed</code> = startLocked on
[0, tRelease), false on [tRelease, tCapture), true from tCapture on;
<code>closedTime(1) = tRelease + 1 - tCapture</code> = 0.75 (0.25 with startLocked = false).</p></html>"));
  end LatchAtStart;

  annotation (Documentation(info="<html><p>Small hybrid models exercising the FMU export: state events
with reinit, sampled control, hysteresis, stick-slip friction, a stiff relief-valve volume, terminate()
and a nonlinear algebraic loop. The FMU tests (tests/test_fmu_*.py) compare Model Exchange and
Co-Simulation results with rumoca's own simulation.</p></html>"));
end Hybrid;
