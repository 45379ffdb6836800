within LandingGear.Examples;
model AntiSkidLanding "Seed 001: anti-skid landing run of a 13.5 t business jet, four braked wheels, two hydraulic systems"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Mass aircraftMass = 13500 "landing mass (seed 001: 13,500 kg; MTOW 17,400 kg)";
  parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "anti-skid slip set point (seed 001 §3.1: 0.14)";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition (dry, wet, snow, ice)";
  parameter Integer failedSystem = 0 "failed hydraulic system: 0 none, 1 (inner wheels) or 2 (outer wheels)";
  parameter LandingGear.Units.Pressure supplyPressure = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Velocity touchdownSpeed = 61.7 "ground speed at touchdown";
  parameter LandingGear.Units.Velocity stopSpeed = 15/3.6 "stop condition (seed 001: 15 km/h)";
  parameter Boolean terminateAtStop = true "true: the run ends by terminate() below stopSpeed; false: no terminate(), the output stopped turns true instead (for importers that treat terminate() as an error)";
  output Boolean stopped "the aircraft is below stopSpeed: the run is over (the summary outputs hold their values)";
  parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "tyre-runway friction law (seed 001: Burckhardt)";
  parameter LandingGear.Units.Length waterDepth = 0 "standing water on the runway (seed 000 5.14): 0 none, above 2.5 mm flooded; with runway = wet"
    annotation (Dialog(group="Wet runway"));
  parameter LandingGear.Units.Pressure tyrePressure = 1e6 "main tyre inflation pressure (assumed 10 bar: aquaplaning at 9*sqrt(145 psi) kn = 55.8 m/s)"
    annotation (Dialog(group="Wet runway"));
  parameter LandingGear.Units.Length tyreWidth = 0.17 "main tyre width (assumed, 26x6.6 class tyre)"
    annotation (Dialog(group="Wet runway"));
  parameter AntiSkidData data "open parameters (see AntiSkidData)"
    annotation (Placement(transformation(extent={{-90,70},{-70,90}})));

  output LandingGear.Units.Time stopTime "time from touchdown to 15 km/h";
  output LandingGear.Units.Distance stopDistance "distance from touchdown to 15 km/h";
  output LandingGear.Units.Velocity finalSpeed "aircraft speed at the end of the run";
  output LandingGear.Units.Pressure linePressureMax "highest brake line pressure of the four brakes";
  output LandingGear.Units.Temperature discTemperatureMax "highest disc temperature of the four brakes";
  output LandingGear.Units.SlipRatio slipMean "mean slip of the four wheels while controlled";
  output LandingGear.Units.Velocity aircraftSpeed "aircraft ground speed";
  output LandingGear.Units.Velocity wheelSpeed "circumferential speed of the left inner wheel";
  output LandingGear.Units.SlipRatio slip "slip ratio of the left inner wheel";
  output LandingGear.Units.Pressure linePressure "brake line pressure of the left inner wheel";
  output LandingGear.Units.Temperature discTemperature "disc temperature of the left inner wheel";
  output LandingGear.Units.Acceleration deceleration "aircraft deceleration";
  output LandingGear.Units.Force fluidDrag "zone-1 fluid drag of the four tyres (seed 000 5.14; 0 without standing water)";
  output Real frictionRatio(unit="1") "available friction of the left inner tyre over its dry-of-water value (1 without standing water)";
  output Real brakingEfficiency(unit="1") "braking efficiency of seed 000 eq. 5.28 while controlled: integral of the tyre forces over integral of mu_max*N";

  LandingGear.Airframe.Longitudinal.Aircraft aircraft(M=aircraftMass, v_start=touchdownSpeed,
    S=data.wingArea, CL=data.CL, CD=data.CD, rho=data.rho, nWheels=4, vStop=stopSpeed) "aircraft mass, lift and drag (seed 001 eq. 3-5)"
    annotation (Placement(transformation(extent={{60,-10},{80,10}})));
  LandingGear.Hydraulic.Sources.PressureSource supply1(p=if failedSystem == 1 then data.pReturn else supplyPressure)
    "hydraulic system 1 (inner wheels)"
    annotation (Placement(transformation(extent={{-100,30},{-80,50}})));
  LandingGear.Hydraulic.Sources.PressureSource supply2(p=if failedSystem == 2 then data.pReturn else supplyPressure)
    "hydraulic system 2 (outer wheels)"
    annotation (Placement(transformation(extent={{-100,-50},{-80,-30}})));
  LandingGear.Hydraulic.Sources.Tank tank1(p=data.pReturn) "return of system 1"
    annotation (Placement(transformation(extent={{-100,0},{-80,20}})));
  LandingGear.Hydraulic.Sources.Tank tank2(p=data.pReturn) "return of system 2"
    annotation (Placement(transformation(extent={{-100,-80},{-80,-60}})));
  LandingGear.BrakeHydraulics.Line supplyLine1(R=data.RSupply, V=data.VSupply, beta=data.beta, p_start=supply1.p, layout=2) "supply line 1"
    annotation (Placement(transformation(extent={{-70,30},{-50,50}})));
  LandingGear.BrakeHydraulics.Line supplyLine2(R=data.RSupply, V=data.VSupply, beta=data.beta, p_start=supply2.p, layout=2) "supply line 2"
    annotation (Placement(transformation(extent={{-70,-50},{-50,-30}})));
  LandingGear.BrakeHydraulics.Line returnLine1(R=data.RSupply, V=data.VSupply, beta=data.beta, p_start=data.pReturn, layout=1) "return line 1"
    annotation (Placement(transformation(extent={{-50,10},{-70,30}})));
  LandingGear.BrakeHydraulics.Line returnLine2(R=data.RSupply, V=data.VSupply, beta=data.beta, p_start=data.pReturn, layout=1) "return line 2"
    annotation (Placement(transformation(extent={{-50,-70},{-70,-50}})));
  LandingGear.BrakeHydraulics.AntiSkidBrakeChannel innerLeft(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll,
    slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta,
    qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, APiston=data.APiston,
    V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap,
    kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade,
    mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb,
    waterDepth=waterDepth, tyreWidth=tyreWidth, tyrePressure=tyrePressure) "left inner wheel (system 1)"
    annotation (Placement(transformation(extent={{-20,40},{0,60}})));
  LandingGear.BrakeHydraulics.AntiSkidBrakeChannel innerRight(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll,
    slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta,
    qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, APiston=data.APiston,
    V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap,
    kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade,
    mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb,
    waterDepth=waterDepth, tyreWidth=tyreWidth, tyrePressure=tyrePressure) "right inner wheel (system 1)"
    annotation (Placement(transformation(extent={{-20,10},{0,30}})));
  LandingGear.BrakeHydraulics.AntiSkidBrakeChannel outerLeft(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll,
    slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta,
    qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, APiston=data.APiston,
    V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap,
    kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade,
    mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb,
    waterDepth=waterDepth, tyreWidth=tyreWidth, tyrePressure=tyrePressure) "left outer wheel (system 2)"
    annotation (Placement(transformation(extent={{-20,-30},{0,-10}})));
  LandingGear.BrakeHydraulics.AntiSkidBrakeChannel outerRight(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll,
    slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta,
    qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, APiston=data.APiston,
    V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap,
    kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade,
    mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb,
    waterDepth=waterDepth, tyreWidth=tyreWidth, tyrePressure=tyrePressure) "right outer wheel (system 2)"
    annotation (Placement(transformation(extent={{-20,-60},{0,-40}})));
  LandingGear.Units.Time tRun(start=0, fixed=true) "time run while above the stop speed";
  LandingGear.Units.Distance sRun(start=0, fixed=true) "distance run while above the stop speed";
  Real slipIntegral(start=0, fixed=true, unit="s") "time integral of the mean slip while controlled";
  LandingGear.Units.Time tControlled(start=0, fixed=true) "time under anti-skid control";
  LandingGear.Units.Pressure pTrackMax(start=data.pReturn, fixed=true) "running maximum of the line pressures";
  LandingGear.Units.Temperature TTrackMax(start=data.T_amb, fixed=true) "running maximum of the disc temperatures";
  LandingGear.Units.Pressure pMaxNow "largest of the four line pressures now";
  LandingGear.Units.Temperature TMaxNow "largest of the four disc temperatures now";
  Boolean running "aircraft still above the stop speed";
  Real brakingImpulse(start=0, fixed=true, unit="N.s") "time integral of the four tyre braking forces while controlled";
  Real brakingImpulseMax(start=0, fixed=true, unit="N.s") "time integral of mu_max times the four normal forces while controlled";
protected
  parameter LandingGear.Units.Time tTrack = 1e-3 "time constant of the running-maximum trackers";
  parameter LandingGear.Units.SlipRatio slipPeak = if innerLeft.wheel.curve.c3 > 0 then min(1.0, log(innerLeft.wheel.curve.c1*innerLeft.wheel.curve.c2/innerLeft.wheel.curve.c3)/innerLeft.wheel.curve.c2) else 1.0
    "slip of the Burckhardt friction peak";
  parameter LandingGear.Units.FrictionCoefficient muPeak = innerLeft.wheel.curve.scale*(innerLeft.wheel.curve.wBurckhardt*(innerLeft.wheel.curve.c1*(1 - exp(-innerLeft.wheel.curve.c2*slipPeak)) - innerLeft.wheel.curve.c3*slipPeak)
    + (1 - innerLeft.wheel.curve.wBurckhardt)*innerLeft.wheel.curve.D) "peak mu_max of the friction law (eq. 5.23a)";
initial equation
  assert(failedSystem >= 0 and failedSystem <= 2, getInstanceName() + ": failedSystem must be 0, 1 or 2, got " + String(failedSystem));
  assert(aircraftMass > 0, getInstanceName() + ": aircraftMass must be > 0, got " + String(aircraftMass));
  assert(waterDepth == 0 or runway == LandingGear.Tyres.Friction.RunwayCondition.wet,
    getInstanceName() + ": standing water needs runway = wet, got waterDepth = " + String(waterDepth) + " on another runway");
  assert(touchdownSpeed > stopSpeed, getInstanceName() + ": touchdownSpeed must be > stopSpeed, got " + String(touchdownSpeed));
equation
  connect(supply1.port, supplyLine1.port_a) annotation (Line(points={{-80,40},{-70,40}}, color={0,0,255}));
  connect(supply2.port, supplyLine2.port_a) annotation (Line(points={{-80,-40},{-70,-40}}, color={0,0,255}));
  connect(returnLine1.port_b, tank1.port) annotation (Line(points={{-70,20},{-90,20}}, color={0,0,255}));
  connect(returnLine2.port_b, tank2.port) annotation (Line(points={{-70,-60},{-90,-60}}, color={0,0,255}));
  connect(supplyLine1.port_b, innerLeft.port_P) annotation (Line(points={{-50,40},{-38,40},{-38,44},{-20,44}}, color={0,0,255}));
  connect(supplyLine1.port_b, innerRight.port_P) annotation (Line(points={{-50,40},{-38,40},{-38,14},{-20,14}}, color={0,0,255}));
  connect(returnLine1.port_a, innerLeft.port_T) annotation (Line(points={{-50,20},{-44,20},{-44,41},{-20,41}}, color={0,0,255}));
  connect(returnLine1.port_a, innerRight.port_T) annotation (Line(points={{-50,20},{-44,20},{-44,11},{-20,11}}, color={0,0,255}));
  connect(supplyLine2.port_b, outerLeft.port_P) annotation (Line(points={{-50,-40},{-38,-40},{-38,-26},{-20,-26}}, color={0,0,255}));
  connect(supplyLine2.port_b, outerRight.port_P) annotation (Line(points={{-50,-40},{-38,-40},{-38,-56},{-20,-56}}, color={0,0,255}));
  connect(returnLine2.port_a, outerLeft.port_T) annotation (Line(points={{-50,-60},{-44,-60},{-44,-29},{-20,-29}}, color={0,0,255}));
  connect(returnLine2.port_a, outerRight.port_T) annotation (Line(points={{-50,-60},{-44,-60},{-44,-59},{-20,-59}}, color={0,0,255}));
  connect(innerLeft.axle, aircraft.flange) annotation (Line(points={{0,50},{40,50},{40,0},{60,0}}, color={0,127,0}));
  connect(innerRight.axle, aircraft.flange) annotation (Line(points={{0,20},{40,20},{40,0},{60,0}}, color={0,127,0}));
  connect(outerLeft.axle, aircraft.flange) annotation (Line(points={{0,-20},{40,-20},{40,0},{60,0}}, color={0,127,0}));
  connect(outerRight.axle, aircraft.flange) annotation (Line(points={{0,-50},{40,-50},{40,0},{60,0}}, color={0,127,0}));
  connect(aircraft.normalForce, innerLeft.N) annotation (Line(points={{81,6},{90,6},{90,70},{-26,70},{-26,56},{-22,56}}, color={0,0,127}));
  connect(aircraft.normalForce, innerRight.N) annotation (Line(points={{81,6},{90,6},{90,70},{-26,70},{-26,26},{-22,26}}, color={0,0,127}));
  connect(aircraft.normalForce, outerLeft.N) annotation (Line(points={{81,6},{90,6},{90,70},{-26,70},{-26,-14},{-22,-14}}, color={0,0,127}));
  connect(aircraft.normalForce, outerRight.N) annotation (Line(points={{81,6},{90,6},{90,70},{-26,70},{-26,-44},{-22,-44}}, color={0,0,127}));
  running = aircraft.v > stopSpeed;
  der(tRun) = if running then 1 else 0;
  der(sRun) = if running then aircraft.v else 0;
  der(slipIntegral) = if running and innerLeft.active then (innerLeft.slip + innerRight.slip + outerLeft.slip + outerRight.slip)/4 else 0;
  der(tControlled) = if running and innerLeft.active then 1 else 0;
  pMaxNow = max(max(innerLeft.pressure, innerRight.pressure), max(outerLeft.pressure, outerRight.pressure));
  TMaxNow = max(max(innerLeft.discTemperature, innerRight.discTemperature), max(outerLeft.discTemperature, outerRight.discTemperature));
  der(pTrackMax) = noEvent(if pMaxNow > pTrackMax then (pMaxNow - pTrackMax)/tTrack else 0);
  der(TTrackMax) = noEvent(if TMaxNow > TTrackMax then (TMaxNow - TTrackMax)/tTrack else 0);
  stopTime = tRun;
  stopDistance = sRun;
  finalSpeed = aircraft.v;
  linePressureMax = pTrackMax;
  discTemperatureMax = TTrackMax;
  slipMean = slipIntegral/noEvent(max(tControlled, 1e-6));
  aircraftSpeed = aircraft.v;
  wheelSpeed = innerLeft.wheelSpeed;
  slip = innerLeft.slip;
  linePressure = innerLeft.pressure;
  discTemperature = innerLeft.discTemperature;
  deceleration = -aircraft.a;
  fluidDrag = innerLeft.wet.TF + innerRight.wet.TF + outerLeft.wet.TF + outerRight.wet.TF;
  frictionRatio = innerLeft.wheel.gripRatio;
  // seed 000 eq. 5.28: T_M,mean/T_M,max with T_M,max = mu_max*N_M at the current load
  der(brakingImpulse) = if running and innerLeft.active then innerLeft.wheel.Fx + innerRight.wheel.Fx + outerLeft.wheel.Fx + outerRight.wheel.Fx else 0;
  der(brakingImpulseMax) = if running and innerLeft.active then muPeak*(innerLeft.wheel.N + innerRight.wheel.N + outerLeft.wheel.N + outerRight.wheel.N) else 0;
  brakingEfficiency = brakingImpulse/noEvent(max(brakingImpulseMax, 1e-6));
  stopped = not running;
  when not running and terminateAtStop then
    terminate("aircraft below the stop speed (seed 001: 15 km/h)");
  end when;
  annotation (experiment(StopTime=60, Interval=0.01, Tolerance=1e-6),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Text(extent={{-60,98},{60,88}}, textString="Seed 001: 4 braked wheels, systems 1 (inner) and 2 (outer)")}),
    Documentation(info="<html>
<p>Landing run of the business jet of seed 001 (&sect;2, &sect;3): a 13,500 kg aircraft touches down at
61.7 m/s on four braked main wheels. Hydraulic system 1 (3000 psi) feeds the inner wheels, system 2
the outer wheels, each through its own supply and return lines. Each wheel has its own anti-skid
channel (<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>):
slip controller starting 1 s after touchdown (pilot reaction), 3-way servo valve, line, actuator with
return spring and 1 mm gap, multi-disc brake with temperature-dependent friction and heat sink, and
the tyre with the Burckhardt friction law (seed 001 eq. 2). The aircraft
(<a href=\"modelica://LandingGear.Airframe.Longitudinal.Aircraft\">Aircraft</a>)
carries 85 % of its weight on the main gear, lift reduced to 20 % by the spoilers (eq. 3), drag
(eq. 4) and the constant friction force of eq. 5. The run ends (terminate) when the speed falls
below 15 km/h; the outputs hold their values at that moment. With <code>terminateAtStop = false</code> the model does not call terminate(): the output <code>stopped</code> turns true when the speed falls below <code>stopSpeed</code> and the simulation goes on to the stop time, for importers that treat terminate() as an error (some co-simulation masters; OpenModelica releases before late 2026, which turn terminate() in FMUs into fmi2Error).</p>
<p>Parameters: <code>aircraftMass</code>, <code>slipSetpoint</code>, <code>runway</code> (dry, wet,
snow, ice), <code>failedSystem</code> (0 none; 1 or 2: that system's supply pressure drops to the
return pressure), <code>supplyPressure</code>, <code>touchdownSpeed</code>. The values the seed
leaves open are in <a href=\"modelica://LandingGear.Examples.AntiSkidData\">AntiSkidData</a> (with
their sources; the piston area and heat-sink mass are calibrated to the dry case).</p>
<p>Outputs: <code>stopTime</code>, <code>stopDistance</code> (time and distance to 15 km/h),
<code>finalSpeed</code>, <code>linePressureMax</code>, <code>discTemperatureMax</code>,
<code>slipMean</code> (mean of the four wheel slips while controlled), <code>brakingEfficiency</code>
(seed 000 eq. 5.28 while controlled: the integral of the four tyre forces over the integral of
mu_max*N, mu_max the peak of the friction law; the seed gives about 90 % for a modern adaptive
anti-skid system, 50-60 % for a well trained pilot), and the time histories
<code>aircraftSpeed</code>, <code>wheelSpeed</code>, <code>slip</code>, <code>linePressure</code>,
<code>discTemperature</code> of the left inner wheel.</p>
<p><b>Standing water</b> (seed 000 &sect;5.14): with <code>runway = wet</code> and
<code>waterDepth</code> &gt; 0 each tyre gets the zone-1 fluid drag 1/2*rho*Cd*b*h*v^2 and its friction
falls with speed to 5 % at the dynamic aquaplaning speed 9*sqrt(p[psi]) kn (NASA TN D-2056; 55.8 m/s at
the assumed 10 bar, below the touchdown speed), in full above 2.5 mm of water (flooded) and in
proportion below (<a href=\"modelica://LandingGear.Tyres.WetRunway\">Tyres.WetRunway</a>, in each brake
channel). Outputs <code>fluidDrag</code> (four tyres) and <code>frictionRatio</code> (left inner tyre).
With the default <code>waterDepth = 0</code> the runs are those of the table below; standing water on
another runway than <code>wet</code> is rejected.</p>
<p>Signals (what <code>landinggear run --plot</code> draws): <code>aircraftSpeed</code>,
<code>wheelSpeed</code>, <code>slip</code>, <code>linePressure</code>, <code>discTemperature</code>.</p>
<p>Published (seed 001 &sect;3.1, dry, set point 0.14): 7.6 s and 287 m (Amesim reference of
Kiametis-Filho: 7.6 s and 279 m), line pressure about 1.24e7 Pa (1800 psi), disc temperature about
334 K. Tables 1-3 and &sect;3.5 (set points, runways, masses, failed system) are withheld in the seed
and are predictions of this model.</p>
<p><b>Results</b> (rumoca, and the FMU in co-simulation gives the same numbers):</p>
<table border=\"1\" cellpadding=\"2\">
<tr><th>case</th><th>stopTime</th><th>stopDistance</th><th>linePressureMax</th><th>discTemperatureMax</th><th>slipMean</th></tr>
<tr><td>dry, 0.14 (published 7.6 s, 287 m, 1.24e7 Pa, 334 K)</td><td>7.41 s</td><td>282 m</td><td>1.242e7 Pa</td><td>333.9 K</td><td>0.127</td></tr>
<tr><td>wet, 0.08</td><td>10.3 s</td><td>376 m</td><td>8.3e6 Pa</td><td>335 K</td><td>0.075</td></tr>
<tr><td>snow, 0.03</td><td>32.7 s</td><td>1065 m</td><td>2.1e6 Pa</td><td>324 K</td><td>0.030</td></tr>
<tr><td>17,400 kg</td><td>7.42 s</td><td>&ndash;</td><td>1.60e7 Pa</td><td>&ndash;</td><td>0.124</td></tr>
<tr><td>30,000 kg</td><td>9.11 s</td><td>&ndash;</td><td>2.07e7 Pa (supply)</td><td>&ndash;</td><td>0.050</td></tr>
<tr><td>system 1 failed</td><td>12.7 s</td><td>453 m</td><td>1.26e7 Pa</td><td>373 K</td><td>0.067</td></tr>
</table>
<p>With the set point the stopping distance falls from 310 m (0.08) to 281 m (0.15): the dry
Burckhardt curve peaks at slip 0.17, so all set points up to 0.15 are on its stable side. The mass has
little effect on the stopping time while the brakes can follow (the tyre force grows with the
weight); at 30 t the line pressure saturates at the supply and the slip falls to 0.05, so the run is
brake-torque limited. With one system failed the two braked wheels carry the whole load at the same
slip, so the stop takes about 1.7 times longer and their discs heat more.</p>
</html>"));
end AntiSkidLanding;
