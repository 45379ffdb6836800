within LandingGear.Examples;
model GearWalkBraking "Seed 002: gear walk of a half-axle main gear braked from 77 m/s under three control laws"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Controllers.BrakingLaws.Law law = LandingGear.Controllers.BrakingLaws.Law.deceleration
    "braking control law";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry
    "runway condition (seed 002: dry, wet, icy = ice; snow is also accepted)";
  parameter LandingGear.Units.FrictionCoefficient discFriction = 0.25 "friction coefficient of the brake discs (seed 002: 0.25)";
  parameter LandingGear.Units.TranslationalSpringConstant strutStiffness = 1.04e6
    "equivalent longitudinal stiffness of the strut (seed 002: 1.04e6 N/m)";
  parameter LandingGear.Units.Velocity stopSpeed = 1 "the aircraft counts as stopped below this ground speed";
  parameter GearWalkData data "aircraft, gear, brake and controller data"
    annotation (Placement(transformation(extent={{-140,80},{-120,100}})));
  parameter LandingGear.Units.Length waterDepth = 0
    "standing water on the runway (0: none); with runway = wet a flooded runway: zone-1 drag and grip loss of Tyres.WetRunway, >= 0";
  constant LandingGear.Units.Acceleration g = 9.80665;
  final parameter LandingGear.Units.Length rollingRadius = data.tyreDiameter/2
    - LandingGear.Tyres.Vertical.esduDeflection(data.mainGearShare*data.aircraftShare*g,
      data.tyreWidth, data.tyreDiameter, data.tyrePressure, data.tyrePressure)
    "rolling radius: D/2 minus the seed 002 eq. 2 deflection at the static load";

  LandingGear.Airframe.GearLeg.AircraftShare aircraft(m=data.aircraftShare, mainGearShare=data.mainGearShare,
    S=data.wingAreaShare, CD=data.CD, CL=data.CL, v_start=data.touchdownSpeed,
    impactLoadFactor=data.impactLoadFactor, impactDuration=data.impactDuration)
    annotation (Placement(transformation(extent={{-20,60},{20,100}})));
  LandingGear.Airframe.GearLeg.ForeAftCompliance leg(k=strutStiffness, c=data.legDamping, mAxle=data.axleMass,
    v_start=data.touchdownSpeed, useAttachmentSpeed=true)
    annotation (Placement(transformation(extent={{40,60},{80,100}})));
  LandingGear.Tyres.WheelContact wheel(law=LandingGear.Tyres.Friction.FrictionLaw.magicFormula, runway=runway,
    R=rollingRadius, J=data.wheelInertia, muRoll=0, v_eps=1, w_start=0, useAxleSpeed=true, useWetRunway=true)
    "seed 002 eq. 4-8 (magic formula eq. 5a-c, no rolling resistance), slip at the axle speed of the leg"
    annotation (Placement(transformation(extent={{80,-20},{120,20}})));
  LandingGear.Tyres.WetRunway wetRunway(waterDepth=waterDepth, tyreWidth=data.tyreWidth, tyrePressure=data.tyrePressure)
    "zone-1 drag and grip loss of standing water (none for waterDepth = 0)"
    annotation (Placement(transformation(extent={{44,30},{64,50}})));
  LandingGear.Brakes.ThresholdDiscBrake brake(nFaces=data.nSurfaces, rMean=(data.discOuterRadius + data.discInnerRadius)/2,
    muDisc=discFriction, APiston=data.pistonArea, P0=data.returnSpringPressure, w_eps=0.5)
    "seed 002 eq. 22: rotors (flange_a) on the wheel, stators (flange_b) on the axle"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=180, origin={50,0})));
  LandingGear.Mechanical.Rotational.Components.Fixed stator "the axle does not turn"
    annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  LandingGear.Thermal.Sources.FixedTemperature discTemperature(T=288.15)
    "heat sink not modelled: the disc friction does not fade (seed 002)"
    annotation (Placement(transformation(extent={{24,14},{40,30}})));
  LandingGear.Controllers.BrakingLaws.DecelerationSensor decelerationSensor(Tf=data.decelerationFilter,
    v_start=if data.decelerationSensing == 3 then 0 else data.touchdownSpeed)
    annotation (Placement(transformation(extent={{-120,20},{-100,40}})));
  LandingGear.Controllers.BrakingLaws.DecelerationLaw decelerationLaw(aSet=data.aSet,
    hysteresis=data.hysteresis, brakeTorqueOn=data.brakeTorqueOn,
    tStart=if law == LandingGear.Controllers.BrakingLaws.Law.deceleration then data.tBrake else 1e6)
    annotation (Placement(transformation(extent={{-90,20},{-70,40}})));
  LandingGear.Control.Components.Gain torqueToPressure(k=1/(0.25*data.nSurfaces*data.pistonArea
    *(data.discOuterRadius + data.discInnerRadius)/2))
    "pressure that gives the demanded torque with the nominal disc friction 0.25"
    annotation (Placement(transformation(extent={{-60,20},{-40,40}})));
  LandingGear.Controllers.BrakingLaws.ReferenceSpeedPBM pbm(aRef=data.aRef, pMax=data.maxPressure,
    tStart=if law == LandingGear.Controllers.BrakingLaws.Law.pbm then data.tBrake else 1e6, v_start=data.touchdownSpeed)
    "(the laws that are not selected stay inactive: fewer events)"
    annotation (Placement(transformation(extent={{-60,-20},{-40,0}})));
  LandingGear.Controllers.BrakingLaws.FuzzyPBM pbmFuzzy(aRef=data.aRef, pMax=data.maxPressure,
    tStart=if law == LandingGear.Controllers.BrakingLaws.Law.pbmFuzzy then data.tBrake else 1e6, v_start=data.touchdownSpeed)
    annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
  LandingGear.Controllers.BrakingLaws.LawSelector selector(law=law)
    annotation (Placement(transformation(extent={{-20,-20},{0,0}})));
  LandingGear.BrakeHydraulics.TransferFunctionBrakeLine actuator(wn=2*3.14159265358979*data.valveFrequency,
    Kv=data.valveDamping, Tu=data.lineTimeConstant) "servo valve (eq. 19) and line (eq. 20)"
    annotation (Placement(transformation(extent={{10,-40},{30,-20}})));

  output LandingGear.Units.Time stopTime "time at which the ground speed falls below stopSpeed (current time until then)";
  output LandingGear.Units.Length axleDisplacement "fore-aft deflection of the axle (aft < 0)";
  output LandingGear.Units.Acceleration axleAcceleration "fore-aft acceleration of the axle";
  output LandingGear.Units.Torque brakeTorque "brake torque";
  output LandingGear.Units.SlipRatio slip "slip ratio of the braked wheel";
  LandingGear.Units.Velocity aircraftSpeed "ground speed of the aircraft";
  LandingGear.Units.Velocity wheelSpeed "wheel linear speed omega*R";
  LandingGear.Units.Pressure brakePressure "brake pressure";
  LandingGear.Units.Acceleration deceleration "measured aircraft deceleration";
  LandingGear.Units.Force fluidDrag "zone-1 water drag on the tyre (0 without standing water)";
  Real axleAccelerationG(unit="1") "axle acceleration in g";
  Real axleAccelerationLate(unit="m/s2") "|axle acceleration| from 1 s after the start of braking (0 before)";
  LandingGear.Units.SlipRatio slipMean "mean slip while braking";
  LandingGear.Units.Length gearWalkAmplitude "mean amplitude of the axle oscillation while braking";
  LandingGear.Units.Length deflectionTrend(start=0, fixed=true) "0.3 s low-pass of the axle deflection";
  Boolean stopped(start=false, fixed=true) "ground speed has fallen below stopSpeed";
  Boolean brakingPhase "braking and not yet stopped";
  discrete LandingGear.Units.Time tStop(start=0, fixed=true) "time of stop";
  Real slipIntegral(start=0, fixed=true) "integral of the slip while braking";
  Real amplitudeIntegral(start=0, fixed=true) "integral of |deflection - trend| while braking";
  LandingGear.Units.Time brakingDuration(start=0, fixed=true) "time spent in the braking phase";
equation
  connect(aircraft.flange, leg.flange_a) annotation (Line(points={{20,80},{40,80}}, color={0,127,0}));
  connect(leg.flange_b, wheel.axle) annotation (Line(points={{80,80},{126,80},{126,12},{120,12}}, color={0,127,0}));
  connect(aircraft.speed, leg.attachmentSpeed) annotation (Line(points={{-22,92},{-30,92},{-30,56},{30,56},{30,68},{36,68}}, color={0,0,127}));
  connect(leg.axleSpeed, wheel.axleSpeed) annotation (Line(points={{82,68},{90,68},{90,30},{73,30},{73,12},{76,12}}, color={0,0,127}));
  connect(leg.axleSpeed, wetRunway.v) annotation (Line(points={{82,68},{90,68},{90,58},{38,58},{38,40},{42,40}}, color={0,0,127}));
  connect(wetRunway.frictionRatio, wheel.frictionRatio) annotation (Line(points={{65,40},{66,40},{66,-6},{76,-6}}, color={0,0,127}));
  connect(wetRunway.TF, wheel.fluidDrag) annotation (Line(points={{65,46},{68,46},{68,-16},{76,-16}}, color={0,0,127}));
  connect(aircraft.gearLoad, wheel.N) annotation (Line(points={{-22,68},{-26,68},{-26,52},{70,52},{70,-40},{100,-40},{100,-24}}, color={0,0,127}));
  connect(brake.flange_a, wheel.flange) annotation (Line(points={{60,0},{100,0}}, color={0,0,0}));
  connect(brake.flange_b, stator.flange) annotation (Line(points={{40,0},{30,0}}, color={0,0,0}));
  connect(discTemperature.port, brake.heatPort) annotation (Line(points={{40,22},{50,22},{50,10}}, color={191,0,0}));
  connect(decelerationSensor.y, decelerationLaw.u) annotation (Line(points={{-99,30},{-92,30}}, color={0,0,127}));
  connect(decelerationLaw.y, torqueToPressure.u) annotation (Line(points={{-69,30},{-62,30}}, color={0,0,127}));
  connect(torqueToPressure.y, selector.uDeceleration) annotation (Line(points={{-39,30},{-30,30},{-30,-4},{-22,-4}}, color={0,0,127}));
  connect(wheel.wheelSpeed, pbm.u) annotation (Line(points={{122,-4},{130,-4},{130,-80},{-70,-80},{-70,-10},{-62,-10}}, color={0,0,127}));
  connect(wheel.wheelSpeed, pbmFuzzy.u) annotation (Line(points={{122,-4},{130,-4},{130,-80},{-70,-80},{-70,-50},{-62,-50}}, color={0,0,127}));
  connect(pbm.y, selector.uPBM) annotation (Line(points={{-39,-10},{-22,-10}}, color={0,0,127}));
  connect(pbmFuzzy.y, selector.uFuzzy) annotation (Line(points={{-39,-50},{-30,-50},{-30,-16},{-22,-16}}, color={0,0,127}));
  connect(selector.y, actuator.u) annotation (Line(points={{1,-10},{4,-10},{4,-30},{8,-30}}, color={0,0,127}));
  connect(actuator.y, brake.p) annotation (Line(points={{31,-30},{50,-30},{50,-12}}, color={0,0,127}));

  // velocity sensor of the deceleration law (seed 002 3.1): the airframe ground speed (data.decelerationSensing
  // = 1, default), the axle's fore-aft speed (2) or the braked wheel's speed (3); Lagrange weights keep it tunable
  decelerationSensor.u = (2 - data.decelerationSensing)*(3 - data.decelerationSensing)/2*aircraft.speed
    + (data.decelerationSensing - 1)*(3 - data.decelerationSensing)*leg.vAxle
    + (data.decelerationSensing - 1)*(data.decelerationSensing - 2)/2*wheel.wheelSpeed;
  aircraftSpeed = aircraft.v;
  wheelSpeed = wheel.wheelSpeed;
  brakePressure = actuator.y;
  deceleration = decelerationSensor.y;
  axleDisplacement = leg.deflection;
  axleAcceleration = leg.aAxle;
  axleAccelerationG = axleAcceleration/g;
  brakeTorque = brake.tauMax;
  slip = wheel.slip;
  fluidDrag = wetRunway.TF;
  when aircraftSpeed < stopSpeed then
    stopped = true;
    tStop = time;
  end when;
  stopTime = if stopped then tStop else time;
  brakingPhase = time >= data.tBrake and not stopped;
  axleAccelerationLate = if time >= data.tBrake + 1 and not stopped then abs(axleAcceleration) else 0;
  der(deflectionTrend) = (axleDisplacement - deflectionTrend)/0.3;
  der(slipIntegral) = if brakingPhase then slip else 0;
  der(amplitudeIntegral) = if brakingPhase then noEvent(abs(axleDisplacement - deflectionTrend)) else 0;
  der(brakingDuration) = if brakingPhase then 1 else 0;
  slipMean = slipIntegral/max(brakingDuration, 1e-3);
  gearWalkAmplitude = 3.14159265358979/2*amplitudeIntegral/max(brakingDuration, 1e-3);
  annotation (
    experiment(StopTime=30, Interval=0.01, Tolerance=1e-6),
    Diagram(coordinateSystem(extent={{-140,-100},{140,100}})),
    Documentation(info="<html><p>Seed 002 (sections 3-6): a half-axle main landing gear braked from
77 m/s on a dry, wet or icy runway under one of three braking control laws:</p>
<ul><li><code>law = deceleration</code>: the original bang-bang law on the aircraft deceleration, eq. 13
(13000 N.m below 5 m/s2, nothing above; <code>Controllers.BrakingLaws.DecelerationLaw</code>);</li>
<li><code>law = pbm</code>: reference speed / speed difference with pressure-bias modulation,
eq. 14-18 (<code>ReferenceSpeedPBM</code>);</li>
<li><code>law = pbmFuzzy</code>: PBM plus the Mamdani fuzzy controller of Table 2 (<code>FuzzyPBM</code>).</li></ul>
<p>Plant, built from the library's parts: the aircraft share (<code>Airframe.GearLeg.AircraftShare</code>,
seed 000 eq. 5.9, drag and lift) pulls the axle through the fore-aft compliance of the leg
(<code>Airframe.GearLeg.ForeAftCompliance</code>, <code>strutStiffness</code> = 1.04e6 N/m, 200 kg axle:
11.5 Hz; its damper takes the airframe speed as a signal); the wheel (<code>Tyres.WheelContact</code>
with the magic formula, seed 002 eq. 4-8 and 5a-c, no rolling resistance, the slip taken at the
leg's axle speed, rolling radius from eq. 2 by <code>Tyres.Vertical.esduDeflection</code>) spins up
from rest at touchdown (t = 0) under the strut's impact load (a 0.2 s half sine up to 2.2 times the
static wheel load) and is braked from <code>tBrake</code> = 1 s by the disc brake of eq. 22
(<code>Brakes.ThresholdDiscBrake</code>, <code>discFriction</code> = 0.25, its stators on the fixed axle,
no fade) through the servo valve (eq. 19) and the line (eq. 20)
(<code>BrakeHydraulics.TransferFunctionBrakeLine</code>).</p>
<p><b>Runway.</b> <code>runway</code> selects the friction curve of eq. 5 (dry, wet, icy; snow and
ice as in <code>Tyres.Friction</code>). A <b>flooded</b> runway is <code>runway = wet</code> with
standing water, <code>waterDepth</code> &gt; 0 (e.g. 0.0127 m): <code>Tyres.WetRunway</code> (seed 000
&sect;5.14) adds the zone-1 displacement drag <code>0.5*rho*Cd*b*h*v^2</code> to the tyre force and the
wheel moment (eq. 5.25-5.26) and scales the friction down towards the residual grip at the dynamic
aquaplaning speed 9 sqrt(p) kn (55.8 m/s for the 1.0 MPa tyre: the touchdown at 77 m/s is above it).
With <code>waterDepth</code> = 0 (default) it adds nothing (output <code>fluidDrag</code> = 0).</p>
<p>After the impact the vertical load is the static share of
weight minus lift (no strut dynamics). Only the selected law is active (the others get a start time
of 1e6 s). The data that seed 002 leaves open are in <code>GearWalkData</code>, with their sources and
the four calibrations (aircraft share on the 20 s stop, impact load on the -0.06 m spin-up
deflection, leg damping on the +0.03 m rebound, PBM reference deceleration on the PBM slip).</p>
<p><b>Gear-walk mechanism of the deceleration law.</b> The law differentiates the airframe ground speed
(seed 002 3.1: &quot;detects the forward velocity through the velocity sensor and calculates the
deceleration&quot;) with a 10 ms filter. The airframe is pulled by the leg, so its deceleration carries the
leg-force oscillation (k x/m: 1 mm of gear walk is 0.19 m/s2 on the 5500 kg share). The brake-on
step overshoots the 5 m/s2 threshold, the torque is switched off, the axle springs forward, the
torque comes back: the relay, the valve and line lags and the 11.5 Hz leg mode form a loop that
oscillates near 10 Hz (the torque &quot;fluctuates at very high frequency&quot;, Fig. 6d) and pumps the
gear walk up during the stop: the peak axle acceleration grows from 12 g (2-5 s) to 19.5 g (15-20 s),
as in Fig. 6(f). The duty cycle of the torque is then near 0.5, which sets the share that stops in
about 20 s (21.7 s) and gives the slip of 0.03 (Fig. 6c: around 0.05). With a slower sensor (20 ms or
more) the loop does not start and the law never switches (a 9500 kg share at full torque stays below
5 m/s2); a 9500 kg share with the 10 ms sensor chatters as well but stops in 27 s.</p>
<p><b>PBM (eq. 14-18).</b> Eq. 14 makes the reference an estimate of the aircraft speed that falls at the
constant a_r and is reset only when the wheel is faster; the PBM holds the wheel near
v_r - dV_T1. The reference deceleration must lie just below the peak-friction deceleration: then
the slip settles on the stable side of the friction peak and rises during the stop (0.07 at 2-5 s,
0.11 at 5-10 s, mean 0.18, Fig. 8c &quot;keeps increasing ... 0.1 to 0.2&quot;). In the last two seconds
the constant reference gap makes the slip large and the wheel locks just before the stop.</p>
<p><b>PBM + fuzzy.</b> The fuzzy term adds release voltage whenever the speed difference or its rate
is positive; the brake torque then cycles, every release lets the wheel spin up above the reference,
which resets it to the aircraft speed (eq. 14), and the slip stays near 0.06 instead of the published
0.15 (not reproduced: the membership functions of Fig. 10 and the gains are not published). This law
is a limit cycle (25 Hz on the dry runway; Fig. 11d: 1-2 Hz): its numbers depend on the
integrator; its peak acceleration after 2 s comes from the last second of the stop (below about 3 m/s
the wheel locks and releases), 46 m/s2 in Co-Simulation. Weaker fuzzy gains raise the dry-runway slip only to about 0.11
before the wet-runway wheel locks (<code>GearWalkData</code> has the scan): in the middle of the stop the
slip is set by the eq. 14 reference deceleration, not by the fuzzy term, which can only lower it.</p>
<p>Outputs: <code>stopTime</code> (ground speed below 1 m/s), <code>axleDisplacement</code> (fore-aft
deflection, m), <code>axleAcceleration</code> (m/s2), <code>brakeTorque</code>, <code>slip</code>; for the
validation also <code>slipMean</code>, <code>gearWalkAmplitude</code> (pi/2 times the mean absolute
deviation of the deflection from its 0.3 s trend while braking) and <code>axleAccelerationLate</code>.</p>
<p>Signals (what <code>landinggear run --plot</code> draws): <code>axleDisplacement</code>,
<code>axleAcceleration</code>, <code>brakeTorque</code>, <code>slip</code>.</p></html>"));
end GearWalkBraking;
