within LandingGear.Tests;
package Switching "Components resting on a switching boundary or driven slowly across it: one event per physical switch"
  extends LandingGear.Icons.TestsPackage;

  model PadContactAtRest "Bond-graph brake channel held at a constant brake pressure: the pad at rest on the disc stack (seed 001 section 4, MSf1)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pTest = 520165.58 "brake pressure (supply = return), 0.1 MPa above the contact pressure";
    final parameter LandingGear.Units.Pressure pContact = ch.pReturn + (ch.F0 + ch.kSpring*ch.gap)/ch.APiston
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.BrakeHydraulics.BondGraphBrakeChannel ch(pilotDelay=100, RLine=2e8, qNom=2e-3) "one channel: vented valve with wide lands, short line"
      annotation (Placement(transformation(origin={0,0}, extent={{-20,-20},{20,20}})));
    LandingGear.BondGraph.Se supply(e0=pTest) "supply at the test pressure"
      annotation (Placement(transformation(origin={-60,10}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Se ret(e0=pTest) "return at the test pressure"
      annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Sf ground(f0=0) "aircraft at rest (axle speed 0)"
      annotation (Placement(transformation(origin={60,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Units.Force fClampExpected "closed form: ((p - pReturn)*A - F0 - kSpring*gap)/(1 + kSpring/kContact), 0 below pContact";
    discrete Integer nSwitch(start=0, fixed=true) "changes of ch.inContact";
  equation
    ch.N = 1e4;
    ch.v = 0;
    fClampExpected = max(0, ((pTest - ch.pReturn)*ch.APiston - ch.F0 - ch.kSpring*ch.gap)/(1 + ch.kSpring/ch.kContact));
    when change(ch.inContact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, ch.supply) annotation (Line(points={{-50,10},{-20,10}}, color={255,170,0}));
    connect(ret.port, ch.ret) annotation (Line(points={{-50,-30},{-30,-30},{-30,-10},{-20,-10}}, color={255,170,0}));
    connect(ground.port, ch.axle) annotation (Line(points={{50,0},{20,0}}, color={255,170,0}));
    annotation (experiment(StopTime=3, Interval=0.01), Documentation(info="<html>
<p>The supply and the return of the channel are held at the same pressure <code>pTest</code>, so the
valve passes it to the piston whatever the spool does; the aircraft stands still. With the line
resistance 2e8 Pa.s/m3 the free piston settles with the time constant R*A^2/kSpring = 48 ms.
Static equilibrium (pReturn = 101325 Pa, A = 6.9e-3 m2, F0 = 2000 N, kSpring = 2e5 N/m, gap = 1 mm,
kContact = 5e7 N/m): contact pressure <code>pContact = pReturn + (F0 + kSpring*gap)/A</code> =
420165.58 Pa; above it the pad rests on the discs with</p>
<pre>  fClamp = ((p - pReturn)*A - F0 - kSpring*gap)/(1 + kSpring/kContact),  stroke = gap + fClamp/kContact</pre>
<p>at the default p = pContact + 0.1 MPa: 690/1.004 = 687.25 N, stroke 1.0000137 mm. Below it the pad
stays off the discs, stroke = ((p - pReturn)*A - F0)/kSpring. At p = pContact the pad comes to rest on
the discs with zero force: the boundary of the MSf1 switch. In every case the pad switches at most
once (<code>nSwitch</code> &le; 1).</p></html>"));
  end PadContactAtRest;

  model PadContactDriven "Bond-graph brake channel driven by a brake pressure oscillating about the contact pressure: two switches of MSf1 per period"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pAmplitude = 2e4 "amplitude of the pressure about pContact";
    parameter LandingGear.Units.Frequency f = 1 "frequency of the pressure";
    final parameter LandingGear.Units.Pressure pContact = ch.pReturn + (ch.F0 + ch.kSpring*ch.gap)/ch.APiston
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.BrakeHydraulics.BondGraphBrakeChannel ch(pilotDelay=100, RLine=2e8, qNom=2e-3) "one channel: vented valve with wide lands, short line"
      annotation (Placement(transformation(origin={0,0}, extent={{-20,-20},{20,20}})));
    LandingGear.BondGraph.MSe supply "supply at the test pressure"
      annotation (Placement(transformation(origin={-60,10}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.MSe ret "return at the test pressure"
      annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Sf ground(f0=0) "aircraft at rest (axle speed 0)"
      annotation (Placement(transformation(origin={60,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Units.Pressure p "brake pressure applied (supply = return)";
    discrete Integer nSwitch(start=0, fixed=true) "changes of ch.inContact";
  equation
    p = pContact + pAmplitude*sin(2*3.14159265358979*f*time);
    supply.u = p;
    ret.u = p;
    ch.N = 1e4;
    ch.v = 0;
    when change(ch.inContact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, ch.supply) annotation (Line(points={{-50,10},{-20,10}}, color={255,170,0}));
    connect(ret.port, ch.ret) annotation (Line(points={{-50,-30},{-30,-30},{-30,-10},{-20,-10}}, color={255,170,0}));
    connect(ground.port, ch.axle) annotation (Line(points={{50,0},{20,0}}, color={255,170,0}));
    annotation (experiment(StopTime=5, Interval=0.01), Documentation(info="<html>
<p>As <a href=\"modelica://LandingGear.Tests.Switching.PadContactAtRest\">PadContactAtRest</a>, with
the pressure <code>p = pContact + pAmplitude*sin(2 pi f t)</code>: the free equilibrium of the piston
moves &plusmn;pAmplitude*A/kSpring = &plusmn;0.69 mm about the gap, slowly against the piston's time
constant of 48 ms, and the body force at the contact passes zero at pAmplitude*A*2 pi f = 867 N/s. The
pad closes once and opens once in every period: <code>nSwitch</code> = 2*f*StopTime = 10 after 5 s
(the clamp force amplitude pAmplitude*A = 138 N exceeds the release band fRelease = 10 N).</p></html>"));
  end PadContactDriven;

  model ActuatorContactAtRest "Single-acting hydraulic actuator held at a constant pressure near the one at which the piston just reaches its load: at rest on the contact boundary"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.PressureDifference dpTest = 0.1 "chamber pressure above pTouch (0.1 Pa: a contact force of 1e-4 N)";
    final parameter LandingGear.Units.AbsolutePressure pTouch = actuator.p_ambient
      + (actuator.F_preload + actuator.k_spring*actuator.gap)/actuator.A_p
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.Hydraulic.Sources.PressureSource supply(p=pTouch + dpTest) "supply at the test pressure"
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Orifice restrictor(A=1e-5) "inlet restrictor"
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Hydraulic.Components.SingleActingActuator actuator(A_p=1e-3, F_preload=500, k_spring=1e4, gap=0.005,
      c_contact=1e7, m_piston=0.1, d_piston=200) "brake piston, 5 mm from its load"
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Sensors.ForceSensor forceSensor "force on the load"
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed wall "load at rest"
      annotation (Placement(transformation(extent={{50,-10},{70,10}})));
    final parameter LandingGear.Units.Force forceExpected = max(0, dpTest*actuator.A_p)/(1 + actuator.k_spring/actuator.c_contact)
      "closed form of the force on the load at rest";
    final parameter LandingGear.Units.Position xExpected = if dpTest > 0 then actuator.gap + forceExpected/actuator.c_contact
      else actuator.gap + dpTest*actuator.A_p/actuator.k_spring "closed form of the rest position";
    discrete Integer nSwitch(start=0, fixed=true) "changes of actuator.contact";
  equation
    when change(actuator.contact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, restrictor.port_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,255}));
    connect(restrictor.port_b, actuator.port) annotation (Line(points={{-30,0},{-26,0},{-26,-20},{-18,-20},{-18,-10}}, color={0,0,255}));
    connect(actuator.flange, forceSensor.flange_a) annotation (Line(points={{0,0},{20,0}}, color={0,127,0}));
    connect(forceSensor.flange_b, wall.flange) annotation (Line(points={{40,0},{60,0}}, color={0,127,0}));
    annotation (experiment(StopTime=10, Interval=0.001, Tolerance=1e-10), Documentation(info="<html>
<p>The actuator of <a href=\"modelica://LandingGear.Tests.Hydraulic.ActuatorStatic\">Tests.Hydraulic.ActuatorStatic</a>
(A_p = 10 cm2, preload 500 N, spring 1e4 N/m, gap 5 mm, contact stiffness 1e7 N/m) fed through the
restrictor at the constant pressure <code>pTouch + dpTest</code>, where <code>pTouch = p_ambient +
(F_preload + k_spring*gap)/A_p</code> = 651325 Pa (5.5 bar above ambient) holds the piston exactly at
the load. Static equilibrium <code>(p - p_ambient)*A_p = F_preload + k_spring*x + F_contact</code>
with <code>F_contact = c_contact*(x - gap)</code> in contact:</p>
<pre>  F_contact = max(0, (p - pTouch)*A_p)/(1 + k_spring/c_contact),   x = gap + F_contact/c_contact
  x = gap + (p - pTouch)*A_p/k_spring                              below pTouch (no contact)</pre>
<p>At the default dpTest = 0.1 Pa the piston rests on the load with 1e-4/1.001 N, 1e-11 m into
it: on the boundary of the contact switch. The contact switches at most once
(<code>nSwitch</code> &le; 1), whatever dpTest.</p>
<p><b>Tolerance 1e-10.</b> The piston creeps to its rest <code>x = gap + 1e-11 m</code> as
exp(-t/T), T &asymp; 0.03 s, so the instant the contact closes (and the contact force steps from 0 to
1e-4 N) moves by about T*&epsilon;/1e-11 m for an error &epsilon; of x. At the tolerance 1e-6
(&epsilon; of order rtol*nominal = 5e-9 m) it is not determined: three simulators closed it at 0.59,
0.63 and 0.66 s. At 1e-10 they agree within 2 ms (the comparison of <code>landinggear conform</code>).
The rest values and the switch counts do not depend on it.</p></html>"));
  end ActuatorContactAtRest;

  model ActuatorContactDriven "Single-acting hydraulic actuator driven by a pressure oscillating about the one at which the piston just reaches its load: two switches of the contact per period"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.PressureDifference pAmplitude = 2e4 "amplitude of the pressure about pTouch";
    parameter LandingGear.Units.Frequency f = 1 "frequency of the pressure";
    final parameter LandingGear.Units.AbsolutePressure pTouch = actuator.p_ambient
      + (actuator.F_preload + actuator.k_spring*actuator.gap)/actuator.A_p
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.Hydraulic.Sources.PressureSource supply(useInput=true) "supply at the test pressure"
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Orifice restrictor(A=1e-5) "inlet restrictor"
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Hydraulic.Components.SingleActingActuator actuator(A_p=1e-3, F_preload=500, k_spring=1e4, gap=0.005,
      c_contact=1e7, m_piston=0.1, d_piston=200) "brake piston, 5 mm from its load"
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Sensors.ForceSensor forceSensor "force on the load"
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed wall "load at rest"
      annotation (Placement(transformation(extent={{50,-10},{70,10}})));
    LandingGear.Control.Sources.Sine pressure(amplitude=pAmplitude, f=f, offset=pTouch) "supply pressure pTouch + pAmplitude*sin(2 pi f t)"
      annotation (Placement(transformation(extent={{-80,30},{-60,50}})));
    LandingGear.Units.AbsolutePressure p "supply pressure applied";
    discrete Integer nSwitch(start=0, fixed=true) "changes of actuator.contact";
  equation
    p = pressure.y;
    connect(pressure.y, supply.p_in) annotation (Line(points={{-59,40},{-50,40},{-50,20},{-90,20},{-90,0},{-82,0}}, color={0,0,127}));
    when change(actuator.contact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, restrictor.port_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,255}));
    connect(restrictor.port_b, actuator.port) annotation (Line(points={{-30,0},{-26,0},{-26,-20},{-18,-20},{-18,-10}}, color={0,0,255}));
    connect(actuator.flange, forceSensor.flange_a) annotation (Line(points={{0,0},{20,0}}, color={0,127,0}));
    connect(forceSensor.flange_b, wall.flange) annotation (Line(points={{40,0},{60,0}}, color={0,127,0}));
    annotation (experiment(StopTime=5, Interval=0.001, Tolerance=1e-8), Documentation(info="<html>
<p>As <a href=\"modelica://LandingGear.Tests.Switching.ActuatorContactAtRest\">ActuatorContactAtRest</a>,
with the supply pressure <code>p = pTouch + pAmplitude*sin(2 pi f t)</code>: the free equilibrium of
the piston moves &plusmn;pAmplitude*A_p/k_spring = &plusmn;2 mm about the gap, slowly against the
time constant of the piston behind its restrictor (about 0.04 s). The piston reaches the load once and
leaves it once in every period, <code>nSwitch</code> = 2*f*StopTime = 10 after 5 s, and presses it
with up to pAmplitude*A_p/(1 + k_spring/c_contact) = 19.98 N at the pressure peaks.</p>
<p><b>Tolerance 1e-8.</b> Inside the release band the contact force <code>max(0, fHeld)</code> has a
kink without an event where the piston starts to lift off (t &asymp; 0.5 s, 1.5 s, ...), which the
integrators step over. At the tolerance 1e-6 they place the lift-off up to 2 ms apart (the piston
speed just after it differs by 1.8e-3 m/s at 0.507 s, 12 times the limit of <code>landinggear
conform</code>); at 1e-8 the three simulators agree within 5e-4 of that limit.</p></html>"));
  end ActuatorContactDriven;

  model EfficiencyLatch "Strut efficiency block on a decaying stroke oscillation: the first compression is latched once, later reversals and the strut at rest leave it alone"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Length s0 = 0.2 "stroke at rest";
    parameter LandingGear.Units.Time tau = 0.5 "decay time of the oscillation";
    parameter LandingGear.Units.AngularFrequency w = 2*3.14159265358979*2 "angular frequency of the oscillation";
    parameter LandingGear.Units.TranslationalSpringConstant k = 1e5 "strut stiffness (linear spring)";
    final parameter LandingGear.Units.Time tFirst = (3.14159265358979 - atan(1/(w*tau)))/w "time of the first reversal";
    final parameter LandingGear.Units.Length sFirst = s0*(1 - exp(-tFirst/tau)*cos(w*tFirst)) "stroke of the first reversal";
    LandingGear.ShockAbsorbers.StrutEfficiency eff "efficiency of the first compression"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Units.Length s "stroke";
    LandingGear.Units.Velocity v "stroke rate";
    discrete Integer nReversal(start=0, fixed=true) "compression strokes that have ended (v from > 0 to < 0)";
  equation
    s = s0*(1 - exp(-time/tau)*cos(w*time));
    v = s0*exp(-time/tau)*(cos(w*time)/tau + w*sin(w*time));
    eff.force = k*s;
    eff.stroke = s;
    eff.strokeRate = v;
    when v < 0 then
      nReversal = pre(nReversal) + 1;
    end when;
    annotation (experiment(StopTime=3, Interval=1e-3), Documentation(info="<html>
<p>A prescribed stroke <code>s = s0*(1 - exp(-t/tau)*cos(w t))</code> (s0 = 0.2 m, tau = 0.5 s,
w = 2 pi 2 rad/s), the motion of a strut that lands, rebounds and settles at rest, with the force of
a linear spring <code>F = k*s</code>. The stroke rate <code>v = s0*exp(-t/tau)*(cos(w t)/tau + w sin(w t))</code>
first changes sign at <code>tan(w t) = -1/(w tau)</code>, t1 = 0.23744 s, at the stroke
s1 = 0.32285 m; the next reversals, 0.5 s apart, come at lower strokes (0.24519 m at 0.73744 s).
Closed form of the block: <code>strokeMax</code> = s1, <code>forceMax</code> = k*s1, the work of the
first compression k*s1^2/2 and <code>efficiency</code> = 0.5 (a linear spring), unchanged by the six
later reversals (<code>nReversal</code> = 6 after 3 s).</p></html>"));
  end EfficiencyLatch;

  annotation (Documentation(info="<html><p>Components at rest on a switching boundary, or driven
slowly across it, must switch once per physical switch and not at every integrator step (issue 9);
checked by <code>tests/test_switching.py</code>.</p></html>"));
end Switching;
