within LandingGear.Controllers;
package BrakingLaws "Braking control laws of seed 002 (deceleration, reference-speed PBM, PBM + fuzzy) and auto-brake (seed 000 5.16)"
  extends LandingGear.Icons.Package;

  type Law = enumeration(
      deceleration "bang-bang on the aircraft deceleration (seed 002 eq. 13)",
      pbm "reference speed / speed difference with pressure-bias modulation (seed 002 eq. 14-18)",
      pbmFuzzy "PBM combined with the Mamdani fuzzy controller (seed 002 section 5)")
    "Braking control law of seed 002";

  type AutoBrakeLevel = enumeration(
      LOW "low preset deceleration",
      MED "medium preset deceleration",
      MAX "maximum preset deceleration")
    "Auto-brake deceleration preset selected by the crew (seed 000 5.16)";

  block DecelerationSensor "Deceleration from a speed signal: filtered derivative a = -dv/dt"
    extends LandingGear.Control.Interfaces.SISO;
    parameter LandingGear.Units.Time Tf = 0.05 "filter time constant of the derivative (> 0)";
    parameter LandingGear.Units.Velocity v_start = 0 "initial filtered speed (set it to the initial input)";
    Real vf(start=v_start, fixed=true) "filtered speed [m/s]";
  initial equation
    assert(Tf > 0, getInstanceName() + ": Tf must be > 0, got " + String(Tf));
  equation
    der(vf) = (u - vf)/Tf;
    y = -(u - vf)/Tf;
    annotation (Icon(graphics={
        Line(points={{-80,60},{-20,20},{40,-20},{80,-60}}, color={0,0,127}, thickness=0.5),
        Text(extent={{-90,-20},{90,-80}}, textString="-d/dt", textColor={0,0,0}),
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Deceleration computed from a speed signal by the filtered
derivative <code>y = -s/(Tf*s + 1) u</code>: <code>der(vf) = (u - vf)/Tf</code>,
<code>y = -(u - vf)/Tf</code>. For a speed falling at a constant rate <code>a</code> the output settles
to <code>a</code> with the time constant <code>Tf</code>; the filter starts at <code>v_start</code> (give it
the initial speed to start without a transient). This is how the deceleration braking system of
seed 002 (section 3.1) &quot;detects the forward velocity through the velocity sensor and calculates
the deceleration&quot;.</p></html>"));
  end DecelerationSensor;

  block DecelerationLaw "Seed 002 eq. 13: brake torque on/off on the deceleration error, with hysteresis"
    extends LandingGear.Control.Interfaces.SISO;
    parameter LandingGear.Units.Acceleration aSet = 5 "deceleration threshold (seed 002: 5 m/s2)";
    parameter LandingGear.Units.Acceleration hysteresis = 0.2
      "width of the hysteresis band around aSet (not published; 0 gives eq. 13 literally)";
    parameter LandingGear.Units.Torque brakeTorqueOn = 13000
      "brake torque while braking (seed 002 eq. 13: 13000 N.m; the text says 10000 N.m)";
    parameter LandingGear.Units.Time tStart = 1 "braking starts at this time (seed 002: 1 s after touchdown)";
    Boolean braking(start=true, fixed=true) "true while the torque is applied";
    LandingGear.Units.Acceleration error "deceleration error aSet - u";
  initial equation
    assert(hysteresis >= 0, getInstanceName() + ": hysteresis must be >= 0, got " + String(hysteresis));
    assert(brakeTorqueOn >= 0, getInstanceName() + ": brakeTorqueOn must be >= 0, got " + String(brakeTorqueOn));
  equation
    error = aSet - u;
    when error < -hysteresis/2 then
      braking = false;
    elsewhen error > hysteresis/2 then
      braking = true;
    end when;
    y = if braking and time >= tStart then brakeTorqueOn else 0;
    annotation (Icon(graphics={
        Line(points={{-80,-60},{0,-60},{0,60},{80,60}}, color={0,0,127}, thickness=0.5),
        Line(points={{-80,60},{-8,60},{-8,-60}}, color={0,0,127}, pattern=LinePattern.Dash),
        Text(extent={{-90,-66},{90,-96}}, textString="a < %aSet", textColor={0,0,0}),
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Deceleration braking control law of seed 002 (section 3.1, eq. 13):</p>
<pre>  Mb = brakeTorqueOn   if a &lt; aSet
  Mb = 0               if a &ge; aSet</pre>
<p>Input <code>u</code>: measured aircraft deceleration [m/s2] (see <code>DecelerationSensor</code>);
output <code>y</code>: brake torque demand [N.m]. Published values: <code>aSet = 5 m/s2</code>,
<code>brakeTorqueOn = 13000 N.m</code> (eq. 13; the sentence before it says 10000 N.m &mdash; the
equation value is used). Braking starts at <code>tStart</code> (1 s after touchdown in seed 002).</p>
<p>A pure comparator chatters at the event rate of the solver, so the law switches on when the error
<code>aSet - a</code> exceeds <code>+hysteresis/2</code> and off when it falls below
<code>-hysteresis/2</code> (on below 4.9 m/s2, off above 5.1 m/s2 with the default 0.2 m/s2). The
hysteresis is not published; <code>hysteresis = 0</code> gives eq. 13 literally.</p></html>"));
  end DecelerationLaw;

  partial block PartialReferenceSpeed "Reference speed, comparator, P and D modules and PBM integrator of seed 002 eq. 14-18"
    extends LandingGear.Control.Interfaces.SISO;
    parameter LandingGear.Units.Acceleration aRef = 7 "reference deceleration a_r (eq. 14)";
    parameter Real kTrack(unit="1/s") = 200 "tracking rate of the reference speed when the wheel is faster (eq. 14)";
    parameter Real Kc(unit="V.s/m") = 1 "comparator gain (eq. 15)";
    parameter Real Kp(unit="1") = 0.5 "proportional coefficient (eq. 16)";
    parameter LandingGear.Units.Time KD = 0.02 "differential coefficient (eq. 17)";
    parameter LandingGear.Units.Time Td = 0.01 "filter time constant of the derivative module (> 0)";
    parameter Real dVT1(unit="V") = 0.5 "PBM threshold dV_T1 (eq. 18)";
    parameter Real dVT2(unit="V") = 2 "PBM threshold dV_T2 (eq. 18)";
    parameter Real Ki(unit="1/s") = 5 "integration rate of the first PBM mode (eq. 18 has 1/s)";
    parameter Real K1(unit="V/s") = 40 "PBM release rate above dV_T2 (eq. 18)";
    parameter Real K2(unit="V/s2") = 10 "PBM re-apply acceleration at zero speed difference (eq. 18)";
    parameter Real Vmax(unit="V") = 10 "anti-skid voltage that releases the brake fully";
    parameter LandingGear.Units.Time tauReset = 0.002 "decay time of the mode-3 ramp rate outside mode 3";
    parameter LandingGear.Units.Pressure pMax = 2.0684e7
      "metered pressure at zero anti-skid voltage (B of eq. 21; 3000 psi)";
    parameter LandingGear.Units.Time tStart = 1 "braking starts at this time";
    parameter LandingGear.Units.Velocity v_start = 77 "initial reference speed";
    LandingGear.Units.Velocity vRef(start=v_start, fixed=true) "reference speed v_r (eq. 14)";
    LandingGear.Units.Velocity e "speed difference v_r - v_w";
    Real dVc(unit="V") "comparator output (eq. 15)";
    Real dVp(unit="V") "proportional module (eq. 16)";
    Real dVD(unit="V") "derivative module (eq. 17)";
    Real xD(unit="V", start=0, fixed=true) "state of the filtered derivative (the comparator output at t = 0 is 0 when v_start is the initial wheel speed)";
    Real VI(unit="V", start=Vmax, fixed=true) "PBM output V_I (eq. 18)";
    Real rateI(unit="V/s", start=0, fixed=true) "rate of the double integral of the third PBM mode";
    Real e1(unit="V") "dVc - dV_T1";
    Real mode "PBM mode: 1 integrate, 2 fast release, 3 re-apply";
    Real dVIraw(unit="V/s") "PBM rate before the voltage limits";
    Real Vextra(unit="V") "additional anti-skid voltage (fuzzy term in FuzzyPBM)";
    Real V(unit="V") "total anti-skid voltage";
    LandingGear.Units.Pressure pCommand "metered pressure command (eq. 21: B + A*V, A = -pMax/Vmax)";
    Boolean active "braking enabled (time >= tStart)";
  initial equation
    assert(aRef > 0, getInstanceName() + ": aRef must be > 0, got " + String(aRef));
    assert(Td > 0, getInstanceName() + ": Td must be > 0, got " + String(Td));
    assert(Vmax > 0, getInstanceName() + ": Vmax must be > 0, got " + String(Vmax));
    assert(dVT2 > 0, getInstanceName() + ": dVT2 must be > 0, got " + String(dVT2));
  equation
    active = time >= tStart;
    // eq. 14: the reference falls at aRef and is pulled up to the wheel speed when the wheel is faster
    der(vRef) = -aRef + kTrack*noEvent(max(u - vRef, 0));
    e = vRef - u;
    dVc = Kc*e;
    dVp = Kp*dVc;
    der(xD) = (dVc - xD)/Td;
    dVD = KD*(dVc - xD)/Td;
    e1 = dVc - dVT1;
    mode = if e1 > dVT2 then 2 elseif e1 > 0 then 1 else 3;
    dVIraw = if e1 > dVT2 then K1 elseif e1 > 0 then Ki*e1 else -rateI;
    der(VI) = if not active then 0 elseif VI <= 0 and dVIraw < 0 or VI >= Vmax and dVIraw > 0 then 0 else dVIraw;
    // double integral of mode 3; outside mode 3 the rate decays to zero within a few ms, so that it
    // restarts from zero at the next entry (continuous, instead of a reinit at every mode change)
    der(rateI) = if e1 <= 0 then (if active and VI > 0 then K2 else 0) else -rateI/tauReset;
    V = VI + dVp + dVD + Vextra;
    pCommand = if active then min(max(pMax*(1 - V/Vmax), 0), pMax) else 0;
    y = pCommand;
    annotation (Documentation(info="<html><p>Common part of the reference-speed / speed-difference
laws of seed 002 section 4.1 (input <code>u</code>: wheel linear speed [m/s]; output <code>y</code>:
metered brake-pressure command [Pa]):</p>
<ul>
<li>eq. 14, reference speed: <code>v_r</code> falls at the reference deceleration <code>aRef</code>; when the
wheel is faster it follows the wheel (<code>der(v_r) = -aRef + kTrack*max(v_w - v_r, 0)</code>, a
fast continuous tracking instead of the instantaneous reset).</li>
<li>eq. 15, comparator: <code>dVc = Kc (v_r - v_w)</code>; eq. 16 <code>dVp = Kp dVc</code>; eq. 17
<code>dVD = KD d(dVc)/dt</code> (derivative filtered with <code>Td</code>).</li>
<li>eq. 18, PBM: with <code>e1 = dVc - dV_T1</code>, <code>dV_I/dt = Ki e1</code> for
<code>0 &lt; e1 &le; dV_T2</code>, <code>dV_I/dt = K1</code> for <code>e1 &gt; dV_T2</code>, and
<code>V_I = V_0''' - &#8748;K2 dt dt</code> (a re-apply ramp whose rate grows at K2, restarted at zero
each time the mode is entered: outside mode 3 the rate decays to zero with <code>tauReset</code> = 2 ms) for <code>e1 &le; 0</code>. <code>V_I</code> is held in <code>[0, Vmax]</code>.</li>
<li>eq. 21: the anti-skid voltage <code>V = V_I + dVp + dVD</code> lowers the pressure:
<code>p = B + A V</code> with <code>B = pMax</code>, <code>A = -pMax/Vmax</code>, limited to
<code>[0, pMax]</code>. (The linear map is applied before the valve dynamics of eq. 19-20, which is the
same thing for a unit static gain.)</li></ul>
<p>The gains and thresholds are not published in seed 002; the defaults are chosen so that a skid
(speed difference above about 0.5 m/s) releases the brake within a few tenths of a second.</p></html>"));
  end PartialReferenceSpeed;

  block ReferenceSpeedPBM "Seed 002 eq. 14-18: reference speed / speed difference law with pressure-bias modulation"
    extends PartialReferenceSpeed;
  equation
    Vextra = 0;
    annotation (Icon(graphics={
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Line(points={{-80,70},{80,-50}}, color={0,0,127}, pattern=LinePattern.Dash),
        Line(points={{-80,70},{-40,40},{-30,46},{0,18},{10,24},{40,-4},{50,2},{80,-26}}, color={0,0,0}),
        Text(extent={{-90,-40},{90,-90}}, textString="PBM", textColor={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Reference-speed / speed-difference braking law with PBM
(pressure-bias modulation) of seed 002 section 4.1, eq. 14-18 and 21: see
<code>PartialReferenceSpeed</code> for the equations. Input: wheel linear speed <code>u</code> [m/s]
(eq. 7, <code>v_w = omega R_g</code>); output: metered brake-pressure command <code>y</code> [Pa] that
goes to the servo valve (eq. 19) and the line (eq. 20).</p></html>"));
  end ReferenceSpeedPBM;

  block FuzzyPBM "Seed 002 section 5: PBM law plus a Mamdani fuzzy controller on the speed difference and its rate"
    extends PartialReferenceSpeed;
    parameter Real Ke(unit="s/m") = 3 "scale of the speed difference onto the universe [-3, 3]";
    parameter Real Kde(unit="s2/m") = 0.01
      "scale of the rate of the speed difference onto [-3, 3] (the edge at 300 m/s2: see the documentation)";
    parameter Real Ku(unit="V") = 1.5 "anti-skid voltage per unit of the fuzzy output";
    parameter Real sigma(unit="1") = 0.5 "standard deviation of the Gaussian input memberships (universe units)";
    parameter Real halfWidth(unit="1") = 1 "half base of the triangular output memberships (universe units)";
    parameter Integer nGrid = 0
      "0: exact centroid of the aggregated output set (needs halfWidth <= 1); >= 3: centroid on that many points of the output universe";
    Real eN "normalised speed difference";
    Real deN "normalised rate of the speed difference";
    Real uFuzzy "defuzzified output on [-3, 3]";
  initial equation
    assert(nGrid == 0 or nGrid >= 3, getInstanceName() + ": nGrid must be 0 (exact centroid) or >= 3, got " + String(nGrid));
    assert(nGrid >= 3 or halfWidth <= 1, getInstanceName()
      + ": the exact centroid (nGrid = 0) needs halfWidth <= 1 (at most two output sets overlap), got halfWidth = "
      + String(halfWidth) + "; give nGrid >= 3 for wider sets");
    assert(halfWidth > 0, getInstanceName() + ": halfWidth must be > 0, got " + String(halfWidth));
    assert(sigma > 0, getInstanceName() + ": sigma must be > 0, got " + String(sigma));
  equation
    eN = min(max(Ke*e, -3), 3);
    deN = min(max(Kde*(dVc - xD)/(Kc*Td), -3), 3);
    uFuzzy = if active then fuzzyMamdani(eN, deN, sigma, halfWidth, nGrid) else 0;
    Vextra = Ku*uFuzzy;
    annotation (Icon(graphics={
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Line(points={{-90,-20},{-60,40},{-30,-20}}, color={0,0,0}),
        Line(points={{-50,-20},{-20,40},{10,-20}}, color={0,0,0}),
        Line(points={{-10,-20},{20,40},{50,-20}}, color={0,0,0}),
        Line(points={{30,-20},{60,40},{90,-20}}, color={0,0,0}),
        Text(extent={{-90,-40},{90,-90}}, textString="PBM+fuzzy", textColor={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Combined braking law of seed 002 section 5: the PBM law
(<code>PartialReferenceSpeed</code>, eq. 14-18) plus the output of a two-input Mamdani fuzzy
controller whose inputs are the speed difference <code>e = v_r - v_w</code> and its rate
<code>e' = de/dt</code> (section 5.1) and whose output adds to the anti-skid voltage:
<code>V = V_I + dVp + dVD + Ku*U</code>.</p>
<p>The inputs are scaled by <code>Ke</code>, <code>Kde</code> onto the universe [-3, 3] and saturated;
the inference is in <code>fuzzyMamdani</code> (seven Gaussian input sets NB..PB, seven triangular output
sets, rule base of Table 2, min implication, max aggregation, centroid, eq. 26: by default the exact
integral of the aggregated set, <code>nGrid = 0</code>). Seed 002 gives the
membership shapes only as a figure (Fig. 10); centres at -3..3, <code>sigma</code> and
<code>halfWidth</code> are our choice.</p>
<p>Reading of section 5 (checked): the fuzzy output is an anti-skid voltage like the PBM output (both are
&quot;the input of the brake apparatus&quot;, whose pressure falls as the current rises, section 4.1.2), so
the two add; Table 2 concludes PB (release) for a large positive <code>e</code> (wheel well below the
reference) at <code>e' = ZE</code>, so a positive <code>U</code> releases; the reference is the eq. 14
one of section 4 (&quot;the same as Section 4&quot;). Centring <code>e</code> on the PBM threshold
(<code>e - dV_T1/Kc</code>) instead changes nothing measurable (the integrator absorbs static offsets).</p>
<p>Gains and widths (<code>Ke</code>, <code>Kde</code>, <code>Ku</code>, <code>sigma</code>,
<code>halfWidth</code>) are not published and not calibrated: in <code>Examples.GearWalkBraking</code>
no setting gives both the slip near 0.15 and the 5 g of Fig. 11 while the wet-runway stop of section
6.1 still works (see <code>Examples.GearWalkData</code> for the scan). The defaults are strong enough
to keep the wheel rolling when <code>aRef</code> exceeds the runway's peak-friction deceleration (wet,
icy), at the price of frequent reference resets on a dry runway (slip near 0.06).</p>
<p>Scale of e' (<code>Kde</code> = 0.01 s2/m). A scaling factor maps the range an input takes onto
the universe. In <code>Examples.GearWalkBraking</code> the speed difference moves at |e'| = 35-60
m/s2 (median and 90th percentile, 3-8 s, every runway) in the regulation cycle, while a wheel
running into a lock at full pressure decelerates at several hundred m/s2 (27.7 kN.m of brake torque at
pMax against 13 kN.m of dry tyre torque, 0.8 N R with N = 42.5 kN, on J = 10 kg.m2 and R = 0.384 m:
560 m/s2). With
<code>Kde</code> = 0.01 the edge of the universe (3, PB) is at 300 m/s2: the cycle stays within the
sets NS..PS and e' reaches the outer sets only when the wheel runs into a lock. The former 0.1 s2/m
put the edge at 30 m/s2, below the cycle's own rates: e' sat on the universe's edge 7 % (dry) to 39 %
(ice) of the time and switched between the outer sets twice per cycle, which added a derivative
action of Kde*Ku = 0.15 V per m/s2 and sharpened the cycle (30 Hz on the dry runway, 163000
integrator steps in the 30 s experiment). Ke (the edge at 1 m/s; the cycle's |e| is below 0.86 m/s
99 % of the time) and Ku are unchanged: Ku = 1.5 V is what keeps the wheel rolling on the flooded
runway (with Ku = 1 V it locks there, slip 0.39-0.49; dry, wet and icy stop with Ku = 1 V too).</p>
<p>The cycle. At e = e' = 0 the rule base has a slope of 0.61 output units per input unit in each
input (sigma = 0.5, exact centroid; 0.77 at e = 1), so the fuzzy term adds a proportional gain of
0.61*Ke*Ku = 2.7 V per m/s of speed difference to the PBM's Kc*Kp = 0.5, and a derivative gain of
0.61*Kde*Ku to its Kc*KD = 0.02 V.s/m. That loop, closed through the 40 Hz servo valve (eq. 19), the
20 ms line (eq. 20) and the wheel (a lag 1/(s + a) in the wheel speed, a = N mu'(s) R^2/(J v) from the
tyre's slip stiffness), cycles until the command saturates at zero pressure, at the frequency where
its linearisation has a phase of -180 degrees: on the dry runway at 4-7 s (a = 86 1/s) 26.2 Hz
against the 25.3 Hz of the cycle (Kde = 0.1: 30.8 Hz against 29.7 Hz), a check in
<code>tests/test_gearwalk.py</code>. It is this cycle that keeps the wheel rolling on the wet and icy
runways (a_r = 6.3 m/s2 is above their peak-friction deceleration: each release lets the wheel overtake
the eq. 14 reference, which resets it): in a scan of Ke 1-4 s/m, Kde 0-0.05 s2/m, Ku 0.5-1.5 V every
setting that stops on the icy runway cycles at 17-26 Hz, and every setting without the cycle locks the
wet wheel. Seed 002 reports 1-2 Hz for its law (Fig. 11d), whose gains and membership functions are not
published; that is not reached with this rule base and reference. Results with <code>Kde</code> = 0.01
(Co-Simulation FMU, against 0.1): dry stop 14.7 s (17.4 s), mean slip 0.059 (0.043), gear-walk
amplitude 1.37 mm (1.13 mm), cycle 25 Hz (30 Hz); wet 29.4 s (31.8 s), icy 48.3 s (50.5 s),
flooded 47.1 s (49.9 s).</p>
<p>Cost of a simulation. Each cycle has two mode events (<code>e1 &gt; 0</code>), and the min/max of the
rule base (Mamdani min implication and max aggregation, as published) put kinks into the command that
reach the servo valve unfiltered; CVODE needs 150-200 steps per cycle. In the 30 s experiment that is
59000 steps on the dry runway, 146000 wet, 139000 icy (163000, 265000, 200000 with Kde = 0.1). Neither
CVODE's own settings help (maximum order 3 or 4, refactorisation at a larger change of the step size)
nor leaving the mode events to the error control (noEvent: 4 % more steps, 14 % rejected), nor
restarting the mode-3 rate at zero by a reinit at each entry (3-5 % fewer steps, more events). A smooth
min/max would change the published method: with a 0.1 rounding the dry stop moves from 17.4 to 14.4 s
(with Kde = 0.1) and still takes 7000 steps per second.</p></html>"));
  end FuzzyPBM;

  function gaussMF "Gaussian membership exp(-(x - c)^2/(2 sigma^2))"
    extends LandingGear.Icons.Function;
    input Real x "input";
    input Real c "centre";
    input Real sigma "standard deviation";
    output Real mu "membership in [0, 1]";
  algorithm
    mu := exp(-(x - c)^2/(2*sigma^2));
    annotation (Documentation(info="<html><p>Gaussian membership function
<code>mu = exp(-(x - c)^2/(2 sigma^2))</code> (the input memberships of seed 002 Fig. 10).</p></html>"));
  end gaussMF;

  function triMF "Triangular membership with peak at c and half base w"
    extends LandingGear.Icons.Function;
    input Real x "input";
    input Real c "centre (peak)";
    input Real w "half base (> 0)";
    output Real mu "membership in [0, 1]";
  protected
    Real d "1 - |x - c|/w";
  algorithm
    d := 1 - abs(x - c)/w;
    mu := if d > 0 then d else 0; // max(0, d) as an if-expression: C's fmax is a library call
    annotation (Documentation(info="<html><p>Triangular membership function
<code>mu = max(0, 1 - |x - c|/w)</code> (the output memberships of seed 002 Fig. 10).</p></html>"));
  end triMF;

  function smaller "min(a, b) as an if-expression"
    extends LandingGear.Icons.Function;
    input Real a "first value";
    input Real b "second value";
    output Real y "the smaller of a and b";
  algorithm
    y := if a < b then a else b;
    annotation (Documentation(info="<html><p><code>y = min(a, b)</code>, written as an if-expression:
the FMU's C translates <code>min</code> into a call of the C library's <code>fmin</code>, which the
compiler does not inline (the 74 min/max of the Table 2 rules in <code>fuzzyMamdani</code>).</p></html>"));
  end smaller;

  function larger "max(a, b) as an if-expression"
    extends LandingGear.Icons.Function;
    input Real a "first value";
    input Real b "second value";
    output Real y "the larger of a and b";
  algorithm
    y := if a > b then a else b;
    annotation (Documentation(info="<html><p><code>y = max(a, b)</code>, written as an if-expression
(see <code>smaller</code>).</p></html>"));
  end larger;

  function clippedMax "Max aggregation of one output set clipped at its firing strength"
    extends LandingGear.Icons.Function;
    input Real agg "aggregated membership so far";
    input Real strength "firing strength of the output set";
    input Real mu "membership of the output set at the grid point";
    input Real wMin "sets firing weaker than this are left out";
    output Real y "max(agg, min(strength, mu))";
  protected
    Real c "min(strength, mu)";
  algorithm
    // max(agg, min(strength, mu)) with if-expressions (C's fmin/fmax are library calls)
    c := if mu < strength then mu else strength;
    y := if strength > wMin and c > agg then c else agg;
    annotation (Documentation(info="<html><p>Mamdani min implication and max aggregation at one point
of the output universe: <code>y = max(agg, min(strength, mu))</code>, skipping sets that fire below
<code>wMin</code>.</p></html>"));
  end clippedMax;

  function overlapIntegral "Area of min(m, tent) where two output sets one unit apart overlap"
    extends LandingGear.Icons.Function;
    input Real m "min of the two firing strengths";
    input Real w "half base of the triangles (0 < w <= 1)";
    output Real area "integral of min(m, falling edge of the left set, rising edge of the right set)";
  protected
    Real b "half base of the tent min(left, right): w - 1/2";
    Real H "height of the tent, b/w";
  algorithm
    b := w - 0.5;
    H := if b > 0 then b/w else 0;
    area := if b <= 0 then 0 elseif m >= H then b*H else b*H - (H - m)^2*w;
    annotation (Documentation(info="<html><p>Two triangles of half base <code>w</code> whose centres
are one unit apart overlap on a tent <code>min(tri_left, tri_right)</code> of half base
<code>b = w - 1/2</code> and height <code>H = b/w</code> (slopes 1/w). Clipped at <code>m</code> its
area is <code>b H</code> for <code>m &ge; H</code>, else <code>b H - w (H - m)^2</code> (the cut-off top
is a triangle of height <code>H - m</code> and half base <code>w (H - m)</code>); no overlap for
<code>w &le; 1/2</code>. The tent is symmetric about the midpoint of the two centres, so its first
moment is the midpoint times the area.</p></html>"));
  end overlapIntegral;

  function edgeMoment "First moment about its centre of the inner half of a clipped edge set"
    extends LandingGear.Icons.Function;
    input Real s "firing strength in [0, 1]";
    input Real w "half base of the triangle";
    output Real moment "integral of u*min(s, 1 - u/w) for u from 0 to w";
  protected
    Real d "1 - s";
  algorithm
    d := 1 - s;
    moment := w*w*(1 - d*d*d)/6; // (products: C's pow(d, 3) is a library call)
    annotation (Documentation(info="<html><p>For the output sets at the ends of the universe
(centres -3 and 3) only the half inside [-3, 3] counts. With <code>u</code> the distance from the
centre, <code>int_0^w u min(s, 1 - u/w) du = w^2 (1 - (1 - s)^3)/6</code> (the plateau up to
<code>u1 = w (1 - s)</code> gives <code>s u1^2/2</code>, the falling edge the rest).</p></html>"));
  end edgeMoment;

  function fuzzyMamdani "Mamdani inference with the rule base of seed 002 Table 2 and centroid defuzzification"
    extends LandingGear.Icons.Function;
    input Real e "normalised speed difference on [-3, 3]";
    input Real de "normalised rate of the speed difference on [-3, 3]";
    input Real sigma = 0.5 "standard deviation of the Gaussian input sets";
    input Real halfWidth = 1 "half base of the triangular output sets";
    input Integer nGrid = 0
      "0: exact centroid of the aggregated set (halfWidth <= 1); >= 3: centroid on that many points of [-3, 3]";
    input Real wMin = 1e-6 "on the grid, rules that fire weaker than this are skipped (speed only)";
    output Real u "centroid of the aggregated output set";
  protected
    constant Integer rules[7, 7] = {
      {0, 0, 1, 1, 5, 0, 0},
      {0, 3, 2, 2, 5, 5, 0},
      {2, 2, 3, 3, 4, 6, 6},
      {1, 2, 3, 4, 5, 6, 7},
      {2, 2, 4, 5, 5, 6, 6},
      {0, 3, 3, 6, 6, 5, 0},
      {0, 0, 3, 7, 7, 0, 0}}
      "Table 2: rules[i, j] = output set (1 NB .. 7 PB, 0 no rule) for e' set i and e set j";
    // scalars instead of arrays: the FMU code generator turns array-filling loops into comprehensions
    // it cannot translate, and rumoca 0.10.2 rejects min/max of indexed array elements
    Real s1 "strongest firing of the rules concluding NB (max aggregation)";
    Real s2 "... NM";
    Real s3 "... NS";
    Real s4 "... ZE";
    Real s5 "... PS";
    Real s6 "... PM";
    Real s7 "... PB";
    Real mE1 "membership of e in NB";
    Real mE2 "... NM";
    Real mE3 "... NS";
    Real mE4 "... ZE";
    Real mE5 "... PS";
    Real mE6 "... PM";
    Real mE7 "... PB";
    Real mD1 "membership of e' in NB";
    Real mD2 "... NM";
    Real mD3 "... NS";
    Real mD4 "... ZE";
    Real mD5 "... PS";
    Real mD6 "... PM";
    Real mD7 "... PB";
    Real x "grid point";
    Real agg "aggregated membership at x";
    Real num;
    Real den;
    Real o1 "overlap of the clipped NB and NM sets (nGrid = 0)";
    Real o2 "... NM and NS";
    Real o3 "... NS and ZE";
    Real o4 "... ZE and PS";
    Real o5 "... PS and PM";
    Real o6 "... PM and PB";
    Real area "integral of the aggregated set over [-3, 3] (nGrid = 0)";
    Real moment "its first moment (nGrid = 0)";
    Real a "1/(2 sigma^2)";
    Real q "exp(-2 a): the factor between the ratios of successive neighbours";
    Boolean byRatioE "the memberships of e from the one at the centre 0";
    Boolean byRatioD "the memberships of e' from the one at the centre 0";
    Real rUp "ratio of the membership at centre 1 to the one at 0";
    Real rDown "ratio of the membership at centre -1 to the one at 0";
  algorithm
    // the 14 memberships once (a loop over the table evaluated them again for every rule), from
    // the one at the centre 0 by the ratios of neighbours: with a = 1/(2 sigma^2),
    // mu(c + 1)/mu(c) = exp(a (2 (x - c) - 1)) and mu(c - 1)/mu(c) = exp(-a (2 (x - c) + 1)),
    // each ratio falling by q = exp(-2 a) from one centre to the next (7 exp instead of 14).
    // Where exp(-a (|x| + 1)^2) would leave the normal doubles (sigma below about 0.11 on
    // [-3, 3]) each membership is evaluated on its own.  (Straight-line assignments with
    // if-expressions: each value is computed once in the generated C.)
    a := 1/(2*sigma*sigma);
    q := exp(-2*a);
    byRatioE := a*(abs(e) + 1)*(abs(e) + 1) < 700;
    mE4 := exp(-a*e*e);
    rUp := exp(a*(2*e - 1));
    rDown := exp(-a*(2*e + 1));
    mE5 := if byRatioE then mE4*rUp else gaussMF(e, 1, sigma);
    mE6 := if byRatioE then mE5*rUp*q else gaussMF(e, 2, sigma);
    mE7 := if byRatioE then mE6*rUp*(q*q) else gaussMF(e, 3, sigma);
    mE3 := if byRatioE then mE4*rDown else gaussMF(e, -1, sigma);
    mE2 := if byRatioE then mE3*rDown*q else gaussMF(e, -2, sigma);
    mE1 := if byRatioE then mE2*rDown*(q*q) else gaussMF(e, -3, sigma);
    byRatioD := a*(abs(de) + 1)*(abs(de) + 1) < 700;
    mD4 := exp(-a*de*de);
    rUp := exp(a*(2*de - 1));
    rDown := exp(-a*(2*de + 1));
    mD5 := if byRatioD then mD4*rUp else gaussMF(de, 1, sigma);
    mD6 := if byRatioD then mD5*rUp*q else gaussMF(de, 2, sigma);
    mD7 := if byRatioD then mD6*rUp*(q*q) else gaussMF(de, 3, sigma);
    mD3 := if byRatioD then mD4*rDown else gaussMF(de, -1, sigma);
    mD2 := if byRatioD then mD3*rDown*q else gaussMF(de, -2, sigma);
    mD1 := if byRatioD then mD2*rDown*(q*q) else gaussMF(de, -3, sigma);
    // the 37 rules of `rules` grouped by conclusion: sK = max over the rules (i, j) concluding K
    // of min(mD_i, mE_j) (min implication; rules with one conclusion merge by max aggregation;
    // larger/smaller: max/min as if-expressions)
    s1 := larger(larger(smaller(mD1, mE3), smaller(mD1, mE4)), smaller(mD4, mE1));
    s2 := larger(larger(larger(smaller(mD2, mE3), smaller(mD2, mE4)), larger(smaller(mD3, mE1), smaller(mD3, mE2))),
              larger(larger(smaller(mD4, mE2), smaller(mD5, mE1)), smaller(mD5, mE2)));
    s3 := larger(larger(larger(smaller(mD2, mE2), smaller(mD3, mE3)), larger(smaller(mD3, mE4), smaller(mD4, mE3))),
              larger(larger(smaller(mD6, mE2), smaller(mD6, mE3)), smaller(mD7, mE3)));
    s4 := larger(larger(smaller(mD3, mE5), smaller(mD4, mE4)), smaller(mD5, mE3));
    s5 := larger(larger(larger(smaller(mD1, mE5), smaller(mD2, mE5)), larger(smaller(mD2, mE6), smaller(mD4, mE5))),
              larger(larger(smaller(mD5, mE4), smaller(mD5, mE5)), smaller(mD6, mE6)));
    s6 := larger(larger(larger(smaller(mD3, mE6), smaller(mD3, mE7)), larger(smaller(mD4, mE6), smaller(mD5, mE6))),
              larger(larger(smaller(mD5, mE7), smaller(mD6, mE4)), smaller(mD6, mE5)));
    s7 := larger(larger(smaller(mD4, mE7), smaller(mD7, mE4)), smaller(mD7, mE5));
    num := 0;
    den := 0;
    for k in 1:nGrid loop
      x := -3 + 6*(k - 1)/(nGrid - 1);
      agg := clippedMax(0, s1, triMF(x, -3, halfWidth), wMin);
      agg := clippedMax(agg, s2, triMF(x, -2, halfWidth), wMin);
      agg := clippedMax(agg, s3, triMF(x, -1, halfWidth), wMin);
      agg := clippedMax(agg, s4, triMF(x, 0, halfWidth), wMin);
      agg := clippedMax(agg, s5, triMF(x, 1, halfWidth), wMin);
      agg := clippedMax(agg, s6, triMF(x, 2, halfWidth), wMin);
      agg := clippedMax(agg, s7, triMF(x, 3, halfWidth), wMin);
      num := num + x*agg;
      den := den + agg;
    end for;
    // nGrid = 0, eq. 26 exactly: for halfWidth <= 1 at most two neighbouring sets are nonzero at any
    // point, so the area of max(A_1, ..., A_7) is the sum of the clipped sets min(sK, tri_K) (area
    // w sK (2 - sK), halved at the ends of the universe) minus the overlaps of neighbours
    o1 := overlapIntegral(smaller(s1, s2), halfWidth);
    o2 := overlapIntegral(smaller(s2, s3), halfWidth);
    o3 := overlapIntegral(smaller(s3, s4), halfWidth);
    o4 := overlapIntegral(smaller(s4, s5), halfWidth);
    o5 := overlapIntegral(smaller(s5, s6), halfWidth);
    o6 := overlapIntegral(smaller(s6, s7), halfWidth);
    area := halfWidth*(s1*(2 - s1)/2 + s2*(2 - s2) + s3*(2 - s3) + s4*(2 - s4) + s5*(2 - s5)
      + s6*(2 - s6) + s7*(2 - s7)/2) - (o1 + o2 + o3 + o4 + o5 + o6);
    // first moments: the sets about their centres -3 .. 3, the overlaps about the midpoints
    moment := halfWidth*(-3*s1*(2 - s1)/2 - 2*s2*(2 - s2) - s3*(2 - s3) + s5*(2 - s5) + 2*s6*(2 - s6)
      + 3*s7*(2 - s7)/2) + edgeMoment(s1, halfWidth) - edgeMoment(s7, halfWidth)
      + 2.5*o1 + 1.5*o2 + 0.5*o3 - 0.5*o4 - 1.5*o5 - 2.5*o6;
    // (no condition on nGrid: the build folds one with the value of the caller's parameter, while
    // the loop bound stays tunable; for nGrid = 0 the loop is empty and den = 0)
    u := if den > 1e-12 then num/den elseif area > 1e-12 then moment/area else 0;
    annotation (Documentation(info="<html><p>Two-input Mamdani fuzzy controller of seed 002 section 5.1:</p>
<ul><li>seven sets NB, NM, NS, ZE, PS, PM, PB for <code>e</code>, <code>e'</code> and the output
<code>U</code>, centred at -3, -2, ..., 3;</li>
<li>Gaussian input memberships (<code>gaussMF</code>, standard deviation <code>sigma</code>), triangular
output memberships (<code>triMF</code>, half base <code>halfWidth</code>); the seven memberships of an
input are computed from the one at the centre 0 by the ratios of neighbours,
<code>mu(c+1)/mu(c) = exp(a (2 (x - c) - 1))</code> with <code>a = 1/(2 sigma^2)</code>, each ratio
falling by <code>exp(-2 a)</code> from one centre to the next (7 exponentials per call instead of 14),
and each on its own where <code>exp(-a (|x| + 1)^2)</code> would leave the normal doubles (sigma
below about 0.11);</li>
<li>rule base of Table 2 (rows <code>e'</code>, columns <code>e</code>; blank cells have no rule),
firing strength <code>min(mu_e'(i), mu_e(j))</code>, min implication, max aggregation (rules with the
same conclusion merge into the strongest one, which gives the same aggregated set);</li>
<li>centre of area (eq. 26) <code>u = int(x A(x) dx)/int(A(x) dx)</code> over [-3, 3]:
<ul><li><code>nGrid = 0</code> (default): the integrals exactly, for <code>halfWidth &le; 1</code>
(at most two neighbouring output sets overlap): the clipped sets <code>min(s_K, tri_K)</code> have the
area <code>w s_K (2 - s_K)</code> (half of it for the sets at -3 and 3, with the moment of
<code>edgeMoment</code>), and where two neighbours overlap the smaller of them is subtracted once
(<code>overlapIntegral</code>). The result is continuous with a continuous derivative in the firing
strengths except where two neighbouring strengths cross (the max aggregation itself);</li>
<li><code>nGrid &ge; 3</code>: the sums on <code>nGrid</code> equally spaced points of [-3, 3], sets
firing below <code>wMin</code> left out (a speed-up that changes the centroid by less than about wMin).
Every grid point at which a clipped set meets its strength is a kink of the centroid in the inputs
(with 61 points several hundred per second in <code>Examples.GearWalkBraking</code>, each one a
shorter step of the integrator), and the 61-point sums differ from the integrals by up to 0.09 (they
weight the ends of the universe as a whole grid interval; median 0.003 over the inputs).</li></ul></li></ul></html>"));
  end fuzzyMamdani;

  block AutoBrake "Auto-brake (seed 000 5.16): PI control of the aircraft deceleration to a crew-selected preset"
    extends LandingGear.Control.Interfaces.SISO;
    parameter AutoBrakeLevel level = AutoBrakeLevel.MED "preset selected before landing";
    parameter LandingGear.Units.Acceleration aLow = 1.7 "LOW deceleration";
    parameter LandingGear.Units.Acceleration aMed = 3.0 "MED deceleration";
    parameter LandingGear.Units.Acceleration aMax = 6.0 "MAX deceleration";
    parameter Real jerk(unit="m/s3") = 3 "rate at which the set-point rises after activation";
    parameter LandingGear.Units.Time tStart = 2 "activation time (a few seconds after touchdown)";
    parameter Real kP(unit="Pa.s2/m") = 1e6 "proportional gain";
    parameter Real kI(unit="Pa.s/m") = 5e6 "integral gain";
    parameter LandingGear.Units.Pressure pMax = 2.0684e7 "maximum pressure command";
    final parameter LandingGear.Units.Acceleration aPreset =
      if level == AutoBrakeLevel.LOW then aLow elseif level == AutoBrakeLevel.MED then aMed else aMax
      "selected deceleration";
    LandingGear.Units.Acceleration aTarget "ramped set-point";
    LandingGear.Units.Acceleration error "aTarget - measured deceleration";
    Real xI(unit="Pa", start=0, fixed=true) "integral part";
    LandingGear.Units.Pressure pUnlimited "PI output before the limits";
  initial equation
    assert(aLow > 0 and aMed >= aLow and aMax >= aMed, getInstanceName()
      + ": presets must satisfy 0 < aLow <= aMed <= aMax, got aLow = " + String(aLow) + ", aMed = "
      + String(aMed) + ", aMax = " + String(aMax));
    assert(kI >= 0, getInstanceName() + ": kI must be >= 0, got " + String(kI));
  equation
    aTarget = if time < tStart then 0 else min(aPreset, jerk*(time - tStart));
    error = aTarget - u;
    pUnlimited = kP*error + xI;
    der(xI) = if time < tStart then 0 elseif pUnlimited >= pMax and error > 0 or pUnlimited <= 0 and error < 0 then 0 else kI*error;
    y = if time < tStart then 0 else min(max(pUnlimited, 0), pMax);
    annotation (Icon(graphics={
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Text(extent={{-90,70},{90,10}}, textString="AUTO", textColor={0,0,127}),
        Text(extent={{-90,-10},{90,-70}}, textString="%level", textColor={0,0,0}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Auto-brake of seed 000 section 5.16: &quot;a pre-set braking
deceleration is automatically applied&quot; a few seconds after touchdown, with the intensity preset by
the crew. Input <code>u</code>: measured aircraft deceleration [m/s2]; output <code>y</code>: brake
pressure command [Pa] (the anti-skid stays in series downstream).</p>
<p>Set-point <code>aTarget</code> rises at <code>jerk</code> from <code>tStart</code> to the preset
(<code>LOW</code> 1.7, <code>MED</code> 3.0, <code>MAX</code> 6.0 m/s2 by default &mdash; typical
airliner presets, not from the seeds). PI law <code>p = kP e + kI &int;e dt</code> with
<code>e = aTarget - a</code>, limited to <code>[0, pMax]</code> with conditional integration
(anti-windup). In steady state the deceleration equals the preset.</p></html>"));
  end AutoBrake;

  block LawSelector "Selects the pressure command of the active braking law"
    extends LandingGear.Control.Interfaces.Block;
    parameter Law law = Law.deceleration "active braking law";
    final parameter Integer lawIndex = Integer(law) "index of the law: 1 deceleration, 2 pbm, 3 pbmFuzzy";
    // Lagrange weights of the index (1 for the selected law, 0 for the others): keeps `law` a tunable
    // parameter in rumoca 0.10.2 (an if-expression on it is structural) and exports to C
    final parameter Real w1(unit="1") = (2 - lawIndex)*(3 - lawIndex)/2 "weight of the deceleration law";
    final parameter Real w2(unit="1") = (lawIndex - 1)*(3 - lawIndex) "weight of the PBM law";
    final parameter Real w3(unit="1") = (lawIndex - 1)*(lawIndex - 2)/2 "weight of the PBM + fuzzy law";
    LandingGear.Control.Interfaces.RealInput uDeceleration "command of the deceleration law"
      annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    LandingGear.Control.Interfaces.RealInput uPBM "command of the PBM law"
      annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    LandingGear.Control.Interfaces.RealInput uFuzzy "command of the PBM + fuzzy law"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Control.Interfaces.RealOutput y "command of the active law"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  equation
    y = w1*uDeceleration + w2*uPBM + w3*uFuzzy;
    annotation (Icon(graphics={
        Line(points={{-100,60},{-40,60},{40,0},{100,0}}, color={0,0,127}, thickness=0.5),
        Line(points={{-100,0},{-40,0}}, color={0,0,127}),
        Line(points={{-100,-60},{-40,-60}}, color={0,0,127}),
        Ellipse(extent={{36,4},{44,-4}}, lineColor={0,0,127}, fillColor={0,0,127}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>y</code> = the input of the law selected by the parameter
<code>law</code> (deceleration, pbm, pbmFuzzy), written as <code>y = w1 u1 + w2 u2 + w3 u3</code> with
the Lagrange weights of <code>Integer(law)</code> (exactly 1 for the selected law and 0 for the others)
so that the law stays a tunable parameter. All three laws are in the model, so the law can be changed
without recompiling.</p></html>"));
  end LawSelector;

  annotation (Documentation(info="<html><p>The braking control laws compared in seed 002 (deceleration
bang-bang law, eq. 13; reference-speed / speed-difference law with pressure-bias modulation,
eq. 14-18; PBM combined with a Mamdani fuzzy controller, section 5, Table 2) and the auto-brake of
seed 000 section 5.16.</p></html>"));
end BrakingLaws;
