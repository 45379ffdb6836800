within LandingGear.Examples;
model NoseGearShimmy "Shimmy of a castoring NH90-class nose gear (seed 003 trailing-wheel model, seed 004): growth rate, frequency, stability"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Velocity forwardSpeed = 26.4 "forward speed V (seed 004 table 4.1: TTH normal landing)";
  parameter LandingGear.Units.RotationalDampingConstant damperCoefficient = 0 "shimmy damper coefficient c";
  parameter LandingGear.Units.RotationalSpringConstant torsionalStiffness = 0 "torsional stiffness k about the swivel axis (0: free castor)";
  parameter LandingGear.Units.Inertia yawInertia = 1.0 "yaw inertia I_zz (seed 004 deck: WHEELNOSE INERTIA.ZZL 1.0)";
  parameter LandingGear.Units.Length trail = 0.0762 "trail e (seed 004 2.1: TTH trail 0.0762 m)";
  parameter LandingGear.Units.Length halfContactLength = 0.09 "half contact length a (Smiley-Horne footprint at the static deflection)";
  parameter LandingGear.Units.Length relaxationLength = 0.25 "relaxation length sigma (about 2.8 a)";
  parameter Real corneringStiffness(unit="N/rad") = 1.5e5 "cornering stiffness C_f of the twin tyres (6.1 Fz per rad)";
  parameter Real aligningStiffness(unit="N.m/rad") = 4.5e3 "self-aligning stiffness C_m (pneumatic trail t_p = 0.03 m = a/3)";
  parameter Boolean useMagicFormula = false "= true: lateral magic formula (limit cycle), false: linear tyre";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition (magic formula)";
  parameter LandingGear.Units.Angle yawDisturbance = 1e-3 "initial yaw angle";
  parameter LandingGear.Units.Force noseLoad = 0.2863*8700*9.80665
    "static airframe load on the nose tyres: TTH 8700 kg (seed 004 4.2), nose share 1.670/5.833 of the deck";
  parameter LandingGear.Units.Mass noseUnsprungMass = 38.4 "WHEELNOSE 27.0 + SLIDING MEMBER 11.4 (seed 004 deck)";
  parameter LandingGear.Units.Length tyreRadius = 0.258 "TIRE NOSE RADIUS (seed 004 deck)";
  parameter LandingGear.Units.TranslationalSpringConstant tyreStiffness = 5.4e5 "per tyre (NH90Data: ESDU slope)";
  parameter LandingGear.Units.TranslationalDampingConstant tyreDamping = 3000 "per tyre (vertical damping ratio about 0.47)";
  final parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
  final parameter LandingGear.Units.Length pneumaticTrail = aligningStiffness/corneringStiffness "t_p = C_m/C_f";
  // closed form (Routh-Hurwitz on the characteristic polynomial of seed 003's matrix, see the documentation)
  final parameter Real p2(unit="1/s") = forwardSpeed/relaxationLength "V/sigma";
  final parameter Real q(unit="1/s2") = torsionalStiffness/yawInertia "k/I";
  final parameter Real r(unit="1/s2") = corneringStiffness*(trail + pneumaticTrail)/yawInertia "C_f (e + t_p)/I";
  final parameter LandingGear.Units.Length b = trail - halfContactLength "e - a";
  final parameter Real hA2(unit="1/s") = p2 "coefficient of p^2 of the boundary H(p) = 0";
  final parameter Real hA1(unit="1/s2") = q + r*b/relaxationLength + p2^2 "coefficient of p";
  final parameter Real hA0(unit="1/s3") = r*p2*(b - relaxationLength)/relaxationLength "constant term";
  LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-50,70},{-30,90}})));
  LandingGear.Airframe.NoseGear.Castoring nose(yawInertia=yawInertia, trail=trail,
    torsionalStiffness=torsionalStiffness, damperCoefficient=damperCoefficient, useMagicFormula=useMagicFormula,
    runway=runway, halfContactLength=halfContactLength, relaxationLength=relaxationLength,
    corneringStiffness=corneringStiffness, aligningStiffness=aligningStiffness, psi_start=yawDisturbance)
    annotation (Placement(transformation(extent={{-50,0},{-30,20}})));
  LandingGear.Mechanical.Translational.Sources.ConstantForce load(f_constant=-noseLoad)
    annotation (Placement(transformation(origin={40,80}, extent={{-10,-10},{10,10}}, rotation=-90)));
  LandingGear.Airframe.Vertical.UnsprungMass wheels(mass=noseUnsprungMass,
    s_start=tyreRadius - (noseLoad + noseUnsprungMass*g)/(2*tyreStiffness), v_start=0)
    annotation (Placement(transformation(origin={40,40}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection tyres(nTyres=2, radius=tyreRadius, stiffness=tyreStiffness,
    damping=tyreDamping, bottomingDeflection=0.115, rimStiffness=5e6)
    annotation (Placement(transformation(origin={40,0}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{30,-50},{50,-30}})));
  LandingGear.Airframe.NoseGear.OscillationMonitor monitor(tStart=0.03)
    annotation (Placement(transformation(extent={{0,-50},{20,-30}})));
  output Real growthRate(unit="1/s") "growth rate of the yaw amplitude (time simulation)";
  output LandingGear.Units.Frequency frequency "shimmy frequency (time simulation)";
  output Boolean stable "the yaw oscillation decays";
  output LandingGear.Units.RotationalDampingConstant criticalDamperCoefficient
    "closed form: smallest damper coefficient that makes the linearised gear stable at this speed";
  output LandingGear.Units.Angle yawAngle "yaw angle of the wheel";
  output LandingGear.Units.Force sideForce "tyre side force";
equation
  connect(strut.flange, nose.flange_strut) annotation (Line(points={{-40,80},{-40,20}}, color={0,0,0}));
  connect(load.flange, wheels.flange_b) annotation (Line(points={{40,70},{40,50}}, color={0,127,0}));
  connect(wheels.flange_a, tyres.flange_b) annotation (Line(points={{40,30},{40,10}}, color={0,127,0}));
  connect(tyres.flange_a, ground.flange) annotation (Line(points={{40,-10},{40,-20},{60,-20},{60,-40},{50,-40}}, color={0,127,0}));
  nose.forwardSpeed = forwardSpeed;
  nose.normalLoad = tyres.normalForce;
  monitor.u = nose.psi;
  monitor.du = nose.psiDot;
  growthRate = monitor.growthRate;
  frequency = monitor.frequency;
  stable = monitor.stable;
  criticalDamperCoefficient = yawInertia*max(0, (-hA1 + sqrt(max(hA1^2 - 4*hA2*hA0, 0)))/(2*hA2));
  yawAngle = nose.psi;
  sideForce = nose.tyre.sideForce;
  annotation (experiment(StopTime=0.15, Interval=2e-4, Tolerance=1e-8),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,-60},{90,-90}}, textString="castoring nose gear in yaw (left), its vertical tyre load (right)")}),
    Documentation(info="<html>
<p>The seed 003 trailing-wheel model of a castoring nose gear in the time domain, started from a small yaw
disturbance, with the numbers of an NH90 TTH nose gear (seed 004 &sect;2.4: the nose gear of both NH90 versions
is shimmy-sensitive; the TTH has a free-swivelling nose gear with a shimmy damper). The yaw oscillation's
growth rate and frequency are measured from its peaks (<code>OscillationMonitor</code>), after 0.03 s so that
the non-oscillating mode has died out.</p>
<h4>Linearised system and its stability boundary</h4>
<p>With <code>x = (psi', psi, alpha')</code>, <code>p = c/I</code>, <code>q = k/I</code>,
<code>r = C_f (e + t_p)/I</code>, <code>b = e - a</code> (seed 003's system matrix):</p>
<pre>  A = [ -p   -q    -r   ]
      [  1    0     0   ]
      [ b/s  V/s  -V/s  ]     (s = sigma)

  det(lambda I - A) = lambda^3 + a2 lambda^2 + a1 lambda + a0,
  a2 = p + V/s,   a1 = q + p V/s + r b/s,   a0 = (q + r) V/s</pre>
<p>Routh-Hurwitz for a cubic: stable if and only if <code>a2 &gt; 0</code>, <code>a0 &gt; 0</code> and</p>
<pre>  H = a2 a1 - a0 = p^2 V/s + p V^2/s^2 + p q + p r b/s + (r V/s^2) (b - s) &gt; 0</pre>
<p>Without a damper (<code>p = 0</code>) <code>H = r V (e - a - sigma)/sigma^2</code>: a castoring wheel whose
trail is shorter than <code>a + sigma</code> shimmies at every speed, as the NH90 nose gear would (seed 004). The
boundary <code>H = 0</code> is quadratic in <code>p</code>: <code>(V/s) p^2 + (q + r b/s + V^2/s^2) p +
r V (b - s)/s^2 = 0</code>, whose positive root times <code>I</code> is the output
<code>criticalDamperCoefficient</code>; for a given damper it is quadratic in <code>V</code> (the critical
speeds, <code>landinggear.shimmy</code>).</p>
<h4>Numbers and where they come from</h4>
<table border=\"1\" cellpadding=\"2\">
<tr><th>quantity</th><th>value</th><th>source</th></tr>
<tr><td>trail e</td><td>0.0762 m</td><td>seed 004 &sect;2.1 (TTH free-swivelling nose gear)</td></tr>
<tr><td>yaw inertia I_zz</td><td>1.0 kg m<sup>2</sup></td><td>seed 004 deck, body WHEELNOSE INERTIA.ZZL (twin wheels 27 kg, radius 0.258 m)</td></tr>
<tr><td>unsprung mass, tyre radius</td><td>38.4 kg, 0.258 m</td><td>seed 004 deck (WHEELNOSE 27.0 + SLIDING MEMBER 11.4; TIRE NOSE RADIUS)</td></tr>
<tr><td>nose load</td><td>24.4 kN</td><td>TTH 8700 kg (seed 004 &sect;4.2) times the deck's nose share (8.470 - 6.800)/(8.470 - 2.637) = 0.2863</td></tr>
<tr><td>tyre vertical stiffness</td><td>5.4e5 N/m per tyre</td><td>NH90Data (ESDU slope of seed 002 eq. 2 at 7 bar, 0.17 m width)</td></tr>
<tr><td>half contact length a</td><td>0.09 m</td><td>Smiley-Horne footprint 2a = 1.7 D sqrt(delta/D - (delta/D)^2) at the static deflection 0.0226 m, D = 0.516 m (assumed rule, not in the seeds)</td></tr>
<tr><td>relaxation length sigma</td><td>0.25 m</td><td>about 2.8 a (assumed, typical of aircraft tyres)</td></tr>
<tr><td>cornering stiffness C_f</td><td>1.5e5 N/rad</td><td>6.1 Fz per rad (0.107 Fz per degree) for the two tyres (assumed)</td></tr>
<tr><td>aligning stiffness C_m</td><td>4.5e3 N m/rad</td><td>pneumatic trail t_p = a/3 = 0.03 m (brush model at small slip)</td></tr>
<tr><td>forward speed</td><td>26.4 m/s</td><td>seed 004 table 4.1 (TTH normal landing)</td></tr>
</table>
<p>At 26.4 m/s the undamped gear shimmies at about 15 Hz with a growth rate of about 32 1/s; the critical
damper coefficient is about 84 N m s/rad, and a 1e4 N m s/rad damper makes the gear stable (its yaw mode is
then aperiodic). The vertical tyre (two tyres, damped) carries the static load from the start, so the
normal load fed to the lateral tyre is the static one. With <code>useMagicFormula = true</code> the side force
saturates at <code>mu Fz</code> and the growth ends in a limit cycle.</p>
</html>"));
end NoseGearShimmy;
