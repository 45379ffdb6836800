within LandingGear.Tests;
package Harness "Tiny models for the harness tests: run, sweep, failures, timeouts, terminate()"
  extends LandingGear.Icons.Package;

  type Surface = enumeration(
      dry "dry runway",
      wet "wet runway",
      ice "icy runway") "Runway surface of the harness test model (exposed as an enumeration parameter)";

  model DampedDrop "Mass on a linear spring-damper released with an initial speed (harness test model)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass m = 100 "mass (> 0)";
    parameter LandingGear.Units.TranslationalSpringConstant k = 1e5 "spring stiffness (> 0)";
    parameter LandingGear.Units.TranslationalDampingConstant d = 2e3 "damping coefficient (>= 0)";
    parameter LandingGear.Units.Velocity v0 = 3 "initial velocity";
    parameter Surface runway = Surface.dry "runway surface; selects the friction coefficient mu";
    parameter Boolean flag = false "a Boolean parameter (output flagOut mirrors it; tests Boolean parameter handling)";
    parameter LandingGear.Units.Time tStop = 1e10 "terminate() the simulation when time reaches tStop";
    parameter LandingGear.Units.AngularFrequency wHang = 0 "frequency of a forcing of z; 1e6 rad/s makes every integrator crawl (timeout tests)";
    output LandingGear.Units.Position x(start=0, fixed=true) "position of the mass";
    output LandingGear.Units.Velocity v(start=v0, fixed=true) "velocity of the mass";
    output LandingGear.Units.FrictionCoefficient mu "friction coefficient of the selected runway";
    output LandingGear.Units.Energy energy "mechanical energy m*v^2/2 + k*x^2/2";
    LandingGear.Units.Time clock(start=0, fixed=true) "time as a state (a state event: the threshold tStop stays tunable)";
    LandingGear.Units.Position z(start=0, fixed=true) "state driven by the hang forcing (zero unless hang)";
    output Real flagOut "1 if flag else 0";
  initial equation
    assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
    assert(k > 0, getInstanceName() + ": k must be > 0, got " + String(k));
    assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
  equation
    der(x) = v;
    m*der(v) = -k*x - d*v;
    der(z) = wHang*cos(wHang*time);
    flagOut = if flag then 1 else 0;
    mu = if runway == Surface.dry then 0.8 elseif runway == Surface.wet then 0.5 else 0.05;
    energy = 0.5*m*v^2 + 0.5*k*x^2;
    der(clock) = 1;
    when clock >= tStop then
      terminate("DampedDrop reached tStop");
    end when;
    annotation (experiment(StopTime=0.2, Interval=0.002),
      Icon(graphics={Line(points={{0,60},{0,20}}, color={0,0,0}),
        Line(points={{-20,20},{20,20}}, color={0,0,0}),
        Rectangle(extent={{-30,0},{30,-50}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>A mass <code>m</code> on a linear spring <code>k</code> and damper <code>d</code>, released from
<code>x = 0</code> with velocity <code>v0</code>:</p>
<pre>  m*der(v) = -k*x - d*v,   der(x) = v</pre>
<p>Closed form (underdamped, zeta = d/(2 sqrt(k m)) &lt; 1): with w0 = sqrt(k/m), wd = w0 sqrt(1 - zeta^2),
<code>x(t) = v0/wd exp(-zeta w0 t) sin(wd t)</code>. The harness tests compare the FMU's final
<code>x</code> with it. <code>runway</code> is an enumeration parameter (dry 0.8, wet 0.5, ice 0.05 for
<code>mu</code>) to test that the harness maps literal names. <code>wHang = 1e6</code> (1e7 for the timeout tests) adds the forcing
<code>der(z) = wHang cos(wHang t)</code>, which forces any error-controlled integrator into steps of
a few 1e-8 s, so a run of 0.2 s takes tens of seconds (the sweep timeout test). <code>flag</code> is a Boolean
parameter mirrored by <code>flagOut</code>.
<code>tStop</code> ends the run by <code>terminate()</code> (compared with the state <code>clock</code>,
a state event; the FMU target also places a time event <code>time &gt;= tStop</code> from the value of
<code>tStop</code> set before initialization). <code>m &le; 0</code>, <code>k &le; 0</code>
or <code>d &lt; 0</code> fail at initialization with an assert (the failing-run test).</p>
</html>"));
  end DampedDrop;

  model CoupledLag "First-order part der(x) = a*x + b*u with an input u and the output x (co-simulation test part)"
    extends LandingGear.Icons.TestCase;
    parameter Real a(unit="1/s") = -1 "rate coefficient of x";
    parameter Real b(unit="1/s") = 1 "gain of the input u (x and u dimensionless signals)";
    parameter Real x0(unit="1") = 0 "initial value of x";
    input Real u(unit="1") "input (another part's output in a co-simulation system)";
    output Real x(unit="1", start=x0, fixed=true) "state and output";
  equation
    der(x) = a*x + b*u;
    annotation (experiment(StopTime=1, Interval=0.001),
      Icon(graphics={Rectangle(extent={{-60,40},{60,-40}}, lineColor={0,0,0}, fillColor={255,255,255},
          fillPattern=FillPattern.Solid),
        Line(points={{-40,-20},{-20,10},{10,22},{40,26}}, color={0,0,0}),
        Line(points={{-100,0},{-60,0}}, color={0,0,127}),
        Line(points={{60,0},{100,0}}, color={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Diagram(graphics={Text(extent={{-80,20},{80,-20}}, textString="der(x) = a*x + b*u")}),
      Documentation(info="<html>
<p>One part of a co-simulation test system: <code>der(x) = a*x + b*u</code>, <code>x(0) = x0</code>,
with the input <code>u</code> and the output <code>x</code>. Two parts coupled both ways
(<code>u1 = x2</code>, <code>u2 = x1</code>) with <code>a = 0</code>, <code>b1 = 1</code>,
<code>b2 = -w^2</code> make the harmonic oscillator split across two FMUs:
<code>x1(t) = x0 cos(w t)</code>. With the input held over each communication step
<code>h</code> (zero-order hold) a part advances exactly as
<code>x(t+h) = exp(a h) x(t) + b u (exp(a h) - 1)/a</code> (<code>x + b u h</code> for <code>a = 0</code>),
which is the closed form of the co-simulation the tests compare with
(<code>tests/test_cosim_fmi3.py</code>).</p>
</html>"));
  end CoupledLag;

  annotation (Documentation(info="<html><p>Tiny models that the harness tests (run, sweep, co-simulation
plumbing) build to FMUs: cheap to build and to run, with an enumeration parameter, a parameter that
fails an assert, a parameter that makes the run hang, and a terminate().</p></html>"));
end Harness;
