within LandingGear.Examples;
model GearRetraction "Seed 000 5.3: gear retraction, powered extension and free-fall extension (hydraulic actuator, selector valve, four-bar linkage, uplock and downlock)"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Pressure supplyPressure = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Pressure returnPressure = 3e5 "return (reservoir) pressure";
  parameter LandingGear.Units.Velocity airspeed = 80 "true airspeed during the gear cycle (155 kn)";
  parameter LandingGear.Units.Time tRetract = 1 "lever up: retraction";
  parameter LandingGear.Units.Time tExtend = 9 "lever down: powered extension";
  parameter LandingGear.Units.Time tRetract2 = 15 "lever up again";
  parameter LandingGear.Units.Time tFreeFall = 23 "hydraulic supply lost, emergency (free-fall) extension";
  parameter LandingGear.Units.Angle phiUp = 1.5707963267948966 "leg angle of the retracted position (90 deg)";
  parameter LandingGear.Units.Mass legMass = 150 "mass of the moving gear";
  parameter LandingGear.Units.Area dragArea = 0.4 "drag area CdA of the extended gear";
  parameter LandingGear.Units.Length anchorX = -0.8 "actuator anchor on the airframe, forward of the pivot";
  parameter LandingGear.Units.Length anchorY = -0.4 "actuator anchor on the airframe, above the pivot";
  parameter LandingGear.Units.Length armLength = 0.2 "pivot to actuator attachment on the leg";
  parameter LandingGear.Units.Angle armAngle = -0.5235987756 "attachment 30 deg behind the leg axis";
  parameter LandingGear.Units.Area valveArea = 1.2e-6 "selector valve: area of each land in up/down";
  parameter LandingGear.Units.Area floatArea = 3e-6 "selector valve: area of A->T and B->T in neutral (free-fall restrictor)";
  final parameter LandingGear.Units.Length L0 = sqrt((armLength*sin(-0.0174532925 + armAngle) - anchorX)^2 + (-armLength*cos(-0.0174532925 + armAngle) - anchorY)^2)
    "actuator length at -1 deg: closed length (the stop lies 1 deg past the downlock, within its capture tolerance)";
  final parameter LandingGear.Units.Length Lup = sqrt((armLength*sin(phiUp + 0.0174532925 + armAngle) - anchorX)^2 + (-armLength*cos(phiUp + 0.0174532925 + armAngle) - anchorY)^2)
    "actuator length 1 deg past the uplock: open length (within the capture tolerance)";
  output LandingGear.Units.Time retractionTime "lever up to uplock captured";
  output LandingGear.Units.Time extensionTime "lever down to downlock captured (powered)";
  output LandingGear.Units.Time freeFallExtensionTime "uplock released with no supply to downlock captured (gravity and drag)";
  output LandingGear.Units.Force actuatorForceMax "largest hydraulic force of the actuator during the powered retraction";
  output Real kinematicEfficiency(unit="1") "area under the load-stroke line over max load x stroke (seed 000 fig. 5.7: 70-80 % usual)";
  output Boolean downlocked "downlock closed";
  output Boolean uplocked "uplock closed";
  output LandingGear.Units.Angle legAngle "leg angle (0 down, phiUp retracted)";
  output LandingGear.Units.Length actuatorStroke "actuator piston travel";
  output LandingGear.Units.Force actuatorForce "force of the actuator on the leg";
  output LandingGear.Units.Force loadForce "static load of gravity and drag reduced to the actuator, F = -(tauGravity + tauDrag)/h (fig. 5.7)";
  output LandingGear.Units.Pressure capPressure "cap chamber pressure";
  output LandingGear.Units.Pressure rodPressure "rod chamber pressure";
  output LandingGear.Units.Energy actuatorWork "work of the actuator on the leg, integral of F*dL";
  output LandingGear.Units.Energy hydraulicWork "hydraulic work into the actuator ports (gauge pressures)";
  output LandingGear.Units.Energy frictionWork "work dissipated in the actuator seals";
  output LandingGear.Units.Energy dragWork "work done against the aerodynamic drag";
  output LandingGear.Units.Energy latchWork "work done against the latches";
  output LandingGear.Units.Energy potentialEnergy "potential energy of the gear above the extended position";
  output LandingGear.Units.Energy kineticEnergy "kinetic energy of the gear";
  LandingGear.Control.Sources.Step supplyLoss(height=returnPressure - supplyPressure, offset=supplyPressure, startTime=tFreeFall) "supply pressure, lost at tFreeFall"
    annotation (Placement(transformation(extent={{-100,-50},{-80,-30}})));
  LandingGear.Hydraulic.Sources.PressureSource supply(useInput=true) "hydraulic system"
    annotation (Placement(transformation(extent={{-70,-50},{-50,-30}})));
  LandingGear.Hydraulic.Sources.Tank tank(p=returnPressure) "reservoir"
    annotation (Placement(transformation(extent={{-10,-70},{10,-50}})));
  LandingGear.Hydraulic.Components.SelectorValve valve(A_max=valveArea, A_float=floatArea) "selector valve"
    annotation (Placement(transformation(extent={{-40,0},{-20,20}})));
  LandingGear.Hydraulic.Components.CheckValve refill(A_max=2e-5, dp_crack=2e4, dp_open=1e5) "anti-cavitation: refills the down line from the return"
    annotation (Placement(transformation(extent={{-4,0},{16,20}})));
  LandingGear.Retraction.GearSelector selector "lever logic"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  LandingGear.Mechanical.Translational.Components.Fixed anchor "actuator anchor on the airframe (s = 0)"
    annotation (Placement(transformation(extent={{-10,60},{10,80}})));
  LandingGear.Hydraulic.Components.DoubleActingActuator actuator(L0=L0, stroke=Lup - L0, p_a_start=returnPressure, p_b_start=returnPressure)
    "gear actuator, 50 mm bore, 30 mm rod"
    annotation (Placement(transformation(extent={{20,60},{40,80}})));
  LandingGear.Retraction.Leg leg(m=legMass, lcg=1.0, J=180, ax=anchorX, ay=anchorY, b=armLength, gamma=armAngle, CdA=dragArea, lcp=1.2)
    "gear leg on its linkage"
    annotation (Placement(transformation(extent={{60,20},{80,40}})));
  LandingGear.Retraction.Latch uplock(phiLock=phiUp) "uplock"
    annotation (Placement(transformation(extent={{30,20},{50,40}})));
  LandingGear.Retraction.Latch downlock(phiLock=0, startLocked=true) "downlock"
    annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  LandingGear.Units.Force forceTrack(start=0, fixed=true) "running maximum of the actuator force while retracting";
  LandingGear.Units.Force loadTrack(start=0, fixed=true) "running maximum of the load line while retracting";
  LandingGear.Units.Energy loadWork(start=0, fixed=true) "area under the load-stroke line of the first retraction";
  discrete LandingGear.Units.Length Lstart(start=0, fixed=true) "actuator length at the start of the first retraction";
  discrete LandingGear.Units.Length Lend(start=0, fixed=true) "actuator length at the uplock capture of the first retraction";
  LandingGear.Units.Energy workAct(start=0, fixed=true) "integral of F*dL/dt";
  LandingGear.Units.Energy workHyd(start=0, fixed=true) "integral of the hydraulic power";
  LandingGear.Units.Energy workFric(start=0, fixed=true) "integral of the friction power";
  LandingGear.Units.Energy workDrag(start=0, fixed=true) "integral of -tauDrag*w";
  LandingGear.Units.Energy workLatch(start=0, fixed=true) "integral of -tauLatches*w";
  discrete LandingGear.Units.Time tUp(start=-1, fixed=true) "time of the first uplock capture";
  discrete LandingGear.Units.Time tDown(start=-1, fixed=true) "time of the powered downlock capture";
  discrete LandingGear.Units.Time tDownFree(start=-1, fixed=true) "time of the free-fall downlock capture";
  Boolean retracting "first retraction under way (lever up, not yet locked)";
protected
  parameter LandingGear.Units.Time tTrack = 1e-3 "time constant of the running-maximum trackers";
equation
  selector.gearDown = not (time >= tRetract and time < tExtend or time >= tRetract2 and time < tFreeFall);
  selector.freeFall = time >= tFreeFall;
  leg.airspeed = airspeed;
  retracting = time >= tRetract and time < tExtend and not uplock.locked;
  when time >= tRetract then
    Lstart = leg.L;
  end when;
  when uplock.locked and time < tExtend then
    tUp = time;
    Lend = leg.L;
  end when;
  when downlock.locked and time > tExtend and time < tRetract2 then
    tDown = time;
  end when;
  when downlock.locked and time > tFreeFall then
    tDownFree = time;
  end when;
  der(forceTrack) = noEvent(if retracting and actuator.F_p > forceTrack then (actuator.F_p - forceTrack)/tTrack else 0);
  der(loadTrack) = noEvent(if retracting and loadForce > loadTrack then (loadForce - loadTrack)/tTrack else 0);
  der(loadWork) = if retracting then loadForce*leg.h*leg.w else 0;
  der(workAct) = actuator.F*leg.h*leg.w;
  der(workHyd) = actuator.hydraulicPower;
  der(workFric) = actuator.frictionPower;
  der(workDrag) = -leg.tauDrag*leg.w;
  der(workLatch) = -leg.pivot.tau*leg.w;
  retractionTime = if tUp > 0 then tUp - tRetract else 0;
  extensionTime = if tDown > 0 then tDown - tExtend else 0;
  freeFallExtensionTime = if tDownFree > 0 then tDownFree - tFreeFall else 0;
  actuatorForceMax = forceTrack;
  kinematicEfficiency = if tUp > 0 then loadWork/noEvent(max(loadTrack*(Lend - Lstart), 1e-9)) else 0;
  downlocked = downlock.locked;
  uplocked = uplock.locked;
  legAngle = leg.phi;
  actuatorStroke = actuator.x;
  actuatorForce = actuator.F;
  loadForce = -(leg.tauGravity + leg.tauDrag)/leg.h;
  capPressure = actuator.p_a;
  rodPressure = actuator.p_b;
  actuatorWork = workAct;
  hydraulicWork = workHyd;
  frictionWork = workFric;
  dragWork = workDrag;
  latchWork = workLatch;
  potentialEnergy = leg.potentialEnergy;
  kineticEnergy = 0.5*leg.J*leg.w^2;
  connect(selector.u, valve.u) annotation (Line(points={{-59,56},{-50,56},{-50,10},{-42,10}}, color={0,0,127}));
  connect(selector.releaseUplock, uplock.release) annotation (Line(points={{-59,50},{24,50},{24,30},{28,30}}, color={255,0,255}));
  connect(selector.releaseDownlock, downlock.release) annotation (Line(points={{-59,44},{22,44},{22,0},{28,0}}, color={255,0,255}));
  connect(uplock.locked, selector.upLocked) annotation (Line(points={{40,19},{40,15},{56,15},{56,-16},{-90,-16},{-90,48},{-82,48}}, color={255,0,255}));
  connect(downlock.locked, selector.downLocked) annotation (Line(points={{40,-11},{40,-20},{-94,-20},{-94,44},{-82,44}}, color={255,0,255}));
  connect(supplyLoss.y, supply.p_in) annotation (Line(points={{-79,-40},{-72,-40}}, color={0,0,127}));
  connect(supply.port, valve.port_P) annotation (Line(points={{-50,-40},{-36,-40},{-36,0}}, color={0,0,255}));
  connect(valve.port_T, tank.port) annotation (Line(points={{-24,0},{-24,-44},{0,-44},{0,-50}}, color={0,0,255}));
  connect(refill.port_a, tank.port) annotation (Line(points={{-4,10},{-10,10},{-10,-44},{0,-44},{0,-50}}, color={0,0,255}));
  connect(valve.port_A, actuator.port_a) annotation (Line(points={{-36,20},{-36,54},{24,54},{24,60}}, color={0,0,255}));
  connect(valve.port_B, actuator.port_b) annotation (Line(points={{-24,20},{-24,57},{36,57},{36,60}}, color={0,0,255}));
  connect(refill.port_b, actuator.port_b) annotation (Line(points={{16,10},{26,10},{26,57},{36,57},{36,60}}, color={0,0,255}));
  connect(anchor.flange, actuator.flange_a) annotation (Line(points={{0,70},{20,70}}, color={0,127,0}));
  connect(actuator.flange_b, leg.rod) annotation (Line(points={{40,70},{86,70},{86,36},{80,36}}, color={0,127,0}));
  connect(uplock.flange, leg.pivot) annotation (Line(points={{50,30},{70,30}}, color={0,0,0}));
  connect(downlock.flange, leg.pivot) annotation (Line(points={{50,0},{70,0},{70,30}}, color={0,0,0}));
  annotation (experiment(StopTime=30, Interval=0.005, Tolerance=1e-6),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Text(extent={{-60,98},{60,88}}, textString="Seed 000 5.3: gear extension and retraction"),
        Text(extent={{-100,-80},{100,-94}}, textString="lever up 1 s, down 9 s, up 15 s; supply lost and free fall 23 s")}),
    Documentation(info="<html>
<p>The extension and retraction system of seed 000 &sect;5.3 (figs. 5.6 and 5.7): a gear leg pivoting
on the airframe (<a href=\"modelica://LandingGear.Retraction.Leg\">Retraction.Leg</a>, 150 kg at 1 m,
drag area 0.4 m2 at 1.2 m) moved by a double-acting hydraulic actuator
(<a href=\"modelica://LandingGear.Hydraulic.Components.DoubleActingActuator\">Hydraulic.Components.DoubleActingActuator</a>,
50 mm bore, 30 mm rod) between an anchor on the airframe and an arm on the leg: airframe, leg and
actuator form the four-bar linkage of fig. 5.6 (case B, the actuator its bar of variable length). A
selector valve (<a href=\"modelica://LandingGear.Hydraulic.Components.SelectorValve\">Hydraulic.Components.SelectorValve</a>:
up, neutral with both lines to return, down) is driven by the lever logic
(<a href=\"modelica://LandingGear.Retraction.GearSelector\">Retraction.GearSelector</a>); the uplock and
the downlock (<a href=\"modelica://LandingGear.Retraction.Latch\">Retraction.Latch</a>, capture within
2&deg;) hold the gear at 90&deg; and 0&deg;; the actuator's end stops lie 1&deg; beyond them, so that a gear
pushed onto a stop (by drag at the extended end, by the actuator at the retracted end) is within reach of
its lock. A check valve refills the down line from the return when the
gear falls freely (anti-cavitation).</p>
<p>Sequence: lever up at 1 s (retraction), down at 9 s (powered extension), up at 15 s, and at 23 s the
hydraulic supply is lost and the uplock released with the selector in neutral: gravity and drag alone
bring the gear down, throttled by the float path of the selector, and the downlock captures it.</p>
<p><b>Linkage.</b> Anchor A = (-0.8, -0.4) m from the pivot, arm b = 0.2 m at 30&deg; behind the leg
axis. Gravity m*g*lcg*sin(phi) and drag q*CdA*lcp*cos(phi)^2 both act towards extension, so the load
line of fig. 5.7 keeps one sign (case C of the notes); reduced to the actuator it is
F(phi) = (m*g*lcg*sin(phi) + q*CdA*lcp*cos(phi)^2)/h(phi). The area under it is the work
m*g*lcg*(1 - cos(phi)) + q*CdA*lcp*(phi/2 + sin(2*phi)/4) (virtual work, F*dL = tau*dphi):
1471.5 + 1477.8 = 2949.3 J to 90&deg; at 80 m/s; the largest load, about 14.0 kN, is at the extended
end (drag), the stroke 0.283 m, so the kinematic efficiency is close to 0.74 (the notes: 70-80 %
usual). The geometry was chosen for it: the default linkage of Leg (anchor ahead of the pivot, near its
dead centre at full retraction) gives 0.24.</p>
<p>Outputs: <code>retractionTime</code>, <code>extensionTime</code> (powered),
<code>freeFallExtensionTime</code> (no supply), <code>actuatorForceMax</code> (largest hydraulic force
of the actuator in the powered retraction, the end-stop reaction excluded: the start, when the supply
pressure meets the gear still at rest, gives about twice the static load; the times are 0 when the gear did not
reach its lock, e.g. a supply too weak for the drag), <code>kinematicEfficiency</code> (load line of the first retraction),
<code>downlocked</code>, <code>uplocked</code>; histories <code>legAngle</code>,
<code>actuatorStroke</code>, <code>actuatorForce</code>, <code>loadForce</code>,
<code>capPressure</code>, <code>rodPressure</code>; and the energy bookkeeping
<code>actuatorWork</code> = <code>potentialEnergy</code> + <code>dragWork</code> +
<code>latchWork</code> + <code>kineticEnergy</code>, with <code>hydraulicWork</code> =
actuatorWork + <code>frictionWork</code> + the compression energy of the oil
(<code>tests/test_retraction.py</code>).</p>
<p>Signals (what <code>landinggear run --plot</code> draws): <code>legAngle</code>,
<code>actuatorForce</code>, <code>capPressure</code>, <code>rodPressure</code>.</p>
</html>"));
end GearRetraction;
