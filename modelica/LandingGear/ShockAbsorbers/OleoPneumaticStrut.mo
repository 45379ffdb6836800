within LandingGear.ShockAbsorbers;
model OleoPneumaticStrut
  "Oleo-pneumatic shock absorber: polytropic gas spring, compressible oil chamber, main/recoil orifices, metering pin, relief and emergency valves, end stops, seal friction"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliant;
  import SI = LandingGear.Units;

  parameter Integer nParallel(min=1) = 1 "number of identical struts lumped in parallel (forces are multiplied)";
  parameter SI.Length lengthExtended = 0 "flange_b.s - flange_a.s at full extension (stroke = lengthExtended - s_rel)";
  parameter SI.Length strokeMax = 0.3 "structural stroke (compression end stop)";
  parameter SI.Area pistonArea = 5e-3 "piston area pushing the oil (and the gas), A in seed 002 eq. 10";
  parameter SI.AbsolutePressure gasPressureExtended = 30e5 "gas pressure at full extension (absolute), P0";
  parameter SI.Volume gasVolumeExtended = 2e-3 "gas volume at full extension, V0";
  parameter SI.PolytropicExponent polytropicExponent = 1.3 "polytropic exponent n (1 isothermal .. 1.4 adiabatic)";
  parameter SI.AbsolutePressure pAtm = 101325 "atmospheric pressure on the outside of the piston";
  parameter SI.Density oilDensity = 850 "oil density rho (MIL-PRF-5606 about 850 kg/m3)";
  parameter Real dischargeCoefficient(unit="1") = 0.7 "discharge coefficient Cd of the main orifice and valves";
  parameter SI.BulkModulus bulkModulus = 1.5e9 "effective bulk modulus of the oil in the lower chamber";
  parameter SI.Volume oilVolume = 1e-3 "oil volume of the lower chamber (compressibility)";
  parameter SI.Area mainOrificeArea = 1e-4 "main orifice area in compression (without metering pin)";
  parameter SI.Area mainOrificeAreaExtension = mainOrificeArea "effective main orifice area in extension (direction-dependent valve)";
  parameter Boolean useMeteringPin = false "= true: compression orifice area from meteringPinAreas(stroke)";
  parameter SI.Length meteringPinStrokes[:] = {0, 1} "metering pin table: strokes";
  parameter SI.Area meteringPinAreas[size(meteringPinStrokes, 1)] = {1e-4, 1e-4} "metering pin table: orifice areas at those strokes";
  parameter SI.Area recoilArea = 0 "annular area of the recoil/snubber chamber (0: none), A_hs in seed 002 eq. 11";
  parameter SI.Area recoilOrificeAreaCompression = 1e-3 "recoil (snubber) orifice area when the strut closes";
  parameter SI.Area recoilOrificeAreaExtension = 5e-5 "recoil (snubber) orifice area when the strut extends";
  parameter Real recoilDischargeCoefficient(unit="1") = 0.7 "discharge coefficient of the recoil orifices";
  parameter Boolean useReliefValve = false "= true: pressure-relief valve in parallel with the main orifice";
  parameter SI.PressureDifference reliefValvePressures[:] = {0, 17e6, 19e6, 50e6}
    "relief valve table: P1 - P2 (seed 004 PRESSCU, x scaled 1e6)";
  parameter SI.Area reliefValveAreas[size(reliefValvePressures, 1)] = {0, 0, 150e-6, 150e-6}
    "relief valve table: open areas (seed 004 PRESSCU, y scaled 1e-6)";
  parameter Boolean useEmergencyValve = false "= true: emergency valve from the lower chamber into a cavity";
  parameter SI.PressureDifference emergencyValvePressures[:] = {0, 23e6, 28e6, 30e6, 35e6, 50e6}
    "emergency valve table: P1 - pAtm (seed 004 EMERCU, x scaled 1e6)";
  parameter SI.Area emergencyValveAreas[size(emergencyValvePressures, 1)] = {0, 0, 100e-6, 100e-6, 499e-6, 499e-6}
    "emergency valve table: open areas, two stages (seed 004 EMERCU, y scaled 1e-6)";
  parameter Boolean emergencyStrokeExtendsStop = false
    "= true: the emergency-valve stroke is extra travel of a unit in series (retract actuator, seed 004 fig. 3.2): compression stop at strokeMax + emergencyStroke"
    annotation (Dialog(enable=useEmergencyValve));
  parameter SI.PressureDifference dpLaminar = 1e5 "laminar-turbulent transition pressure drop of the orifices";
  parameter SI.TranslationalSpringConstant stopStiffness = 1e8 "structural end-stop stiffness k_l (seed 002 eq. 12)";
  parameter Real stopDampingRatio(unit="1") = 0.2
    "damping ratio zeta_l of the end-stop mode (stopMass on stopStiffness): coefficient of restitution exp(-pi*zeta_l/sqrt(1 - zeta_l^2)) = 0.53";
  parameter SI.Mass stopMass = 100
    "mass of one strut's end-stop mode: the reduced mass m*M/(m + M) of the bodies on the two flanges (about the unsprung mass seen at the strut), divided by nParallel";
  parameter SI.Length stopDampingPenetration = 1e-5
    "penetration of a stop over which its damping rises linearly from zero to d_l (the stop force is continuous at contact)";
  final parameter SI.TranslationalDampingConstant stopDamping = 2*stopDampingRatio*sqrt(stopStiffness*stopMass)
    "end-stop damping coefficient d_l = 2*zeta_l*sqrt(k_l*stopMass)";
  parameter SI.Force frictionForce = 0 "constant bearing friction force";
  parameter Real sealFrictionCoefficient(unit="1") = 0 "seal friction as a fraction of the pressure force A*(P1 - pAtm)";
  parameter SI.Velocity frictionVelocity = 0.01 "regularisation speed of the friction (tanh)";

  SI.Length stroke "compression from full extension (> 0 closing)";
  SI.Velocity strokeRate "der(stroke), > 0 in compression";
  SI.AbsolutePressure chamberPressure(start=gasPressureExtended, fixed=true) "oil pressure P1 in the lower chamber";
  SI.AbsolutePressure gasPressure "gas pressure P2";
  SI.Volume gasVolume "gas volume";
  SI.Volume oilTransferred(start=0, fixed=true, nominal=if pistonArea*strokeMax > 0 then pistonArea*strokeMax else 1)
    "oil volume that has flowed into the gas chamber (nominal: the swept volume A*s_max)";
  SI.Volume emergencyVolume(start=0, fixed=true, nominal=if pistonArea*strokeMax > 0 then pistonArea*strokeMax else 1)
    "oil volume discharged through the emergency valve (nominal: the swept volume A*s_max)";
  SI.Length emergencyStroke "extra stroke given by the emergency valve, emergencyVolume/pistonArea";
  SI.Area orificeArea "active main orifice area";
  SI.Area reliefValveArea "open area of the relief valve";
  SI.Area emergencyValveArea "open area of the emergency valve";
  SI.VolumeFlowRate mainFlow "flow through the main orifice into the gas chamber";
  SI.VolumeFlowRate reliefFlow "flow through the relief valve into the gas chamber";
  SI.VolumeFlowRate emergencyFlow "flow through the emergency valve";
  SI.Force gasForce "gas spring force nParallel*A*(P2 - pAtm) (seed 002 eq. 10)";
  SI.Force dampingForce "hydraulic damping force (main orifice, valves, recoil chamber)";
  SI.Force recoilForce "damping force of the recoil/snubber chamber";
  SI.Force stopForce "structural end-stop force (seed 002 eq. 12)";
  SI.Length strokeLimit "stroke of the compression end stop (strokeMax, plus emergencyStroke if it extends the stop)";
  SI.Velocity strokeLimitRate "rate of change of strokeLimit";
  SI.Length extensionPenetration "penetration of the extension stop, max(-stroke, 0)";
  SI.Length compressionPenetration "penetration of the compression stop, max(stroke - strokeLimit, 0)";
  SI.Force frictionForceActual "seal and bearing friction force";
  SI.Force force "total strut force, > 0 pushing the flanges apart";
  Boolean reliefValveOpen "relief valve currently open";
  Boolean reliefValveOpened(start=false, fixed=true) "relief valve has opened at least once";
  Boolean emergencyValveOpen "emergency valve currently open";
  Boolean emergencyValveOpened(start=false, fixed=true) "emergency valve has opened at least once";
protected
  parameter SI.PressureDifference reliefCracking = Utilities.firstOpening(reliefValvePressures, reliefValveAreas) "relief valve cracking pressure";
  parameter SI.PressureDifference emergencyCracking = Utilities.firstOpening(emergencyValvePressures, emergencyValveAreas) "emergency valve cracking pressure";
  SI.PressureDifference dpMain "P1 - P2";
  SI.Force f1 "force of one strut";
initial equation
  assert(nParallel >= 1, getInstanceName() + ": nParallel must be >= 1, got " + String(nParallel));
  assert(pistonArea > 0, getInstanceName() + ": pistonArea must be > 0, got " + String(pistonArea));
  assert(gasVolumeExtended > 0, getInstanceName() + ": gasVolumeExtended must be > 0, got " + String(gasVolumeExtended));
  assert(gasVolumeExtended > pistonArea*strokeMax, getInstanceName()
    + ": gasVolumeExtended must exceed pistonArea*strokeMax (gas volume left at full stroke), got "
    + String(gasVolumeExtended) + " <= " + String(pistonArea*strokeMax));
  assert(gasPressureExtended > 0, getInstanceName() + ": gasPressureExtended must be > 0, got " + String(gasPressureExtended));
  assert(polytropicExponent >= 1, getInstanceName() + ": polytropicExponent must be >= 1, got " + String(polytropicExponent));
  assert(strokeMax > 0, getInstanceName() + ": strokeMax must be > 0, got " + String(strokeMax));
  assert(oilDensity > 0, getInstanceName() + ": oilDensity must be > 0, got " + String(oilDensity));
  assert(dischargeCoefficient > 0 and dischargeCoefficient <= 1, getInstanceName()
    + ": dischargeCoefficient must be in (0, 1], got " + String(dischargeCoefficient));
  assert(bulkModulus > 0, getInstanceName() + ": bulkModulus must be > 0, got " + String(bulkModulus));
  assert(oilVolume > 0, getInstanceName() + ": oilVolume must be > 0, got " + String(oilVolume));
  assert(mainOrificeArea > 0, getInstanceName() + ": mainOrificeArea must be > 0, got " + String(mainOrificeArea));
  assert(mainOrificeAreaExtension > 0, getInstanceName() + ": mainOrificeAreaExtension must be > 0, got "
    + String(mainOrificeAreaExtension));
  assert(recoilArea >= 0, getInstanceName() + ": recoilArea must be >= 0, got " + String(recoilArea));
  assert(recoilOrificeAreaCompression > 0 and recoilOrificeAreaExtension > 0, getInstanceName()
    + ": recoil orifice areas must be > 0, got " + String(recoilOrificeAreaCompression) + ", "
    + String(recoilOrificeAreaExtension));
  assert(dpLaminar > 0, getInstanceName() + ": dpLaminar must be > 0, got " + String(dpLaminar));
  assert(stopStiffness > 0, getInstanceName() + ": stopStiffness must be > 0, got " + String(stopStiffness));
  assert(stopDampingRatio >= 0 and stopDampingRatio < 1, getInstanceName()
    + ": stopDampingRatio must be in [0, 1) (an underdamped stop mode), got " + String(stopDampingRatio));
  assert(stopMass > 0, getInstanceName() + ": stopMass must be > 0, got " + String(stopMass));
  assert(stopDampingPenetration > 0, getInstanceName() + ": stopDampingPenetration must be > 0, got "
    + String(stopDampingPenetration));
  assert(frictionVelocity > 0, getInstanceName() + ": frictionVelocity must be > 0, got " + String(frictionVelocity));
equation
  // kinematics
  stroke = lengthExtended - s_rel;
  strokeRate = der(stroke);
  // polytropic gas spring (seed 002 eq. 10, seed 000 eq. 5.1, seed 004 P_ext*V_ext^n = P2*V2^n)
  gasVolume = gasVolumeExtended - oilTransferred;
  gasPressure = gasPressureExtended*(gasVolumeExtended/gasVolume)^polytropicExponent;
  // orifices and valves between lower chamber (P1) and gas chamber (P2) (seed 004 Bernoulli law): the
  // library's orifice law with the fixed transition dpLaminar (nu and lambda_crit unused when dpTransition > 0)
  dpMain = chamberPressure - gasPressure;
  orificeArea = noEvent(if dpMain >= 0 then (if useMeteringPin then Utilities.interpolate(meteringPinStrokes, meteringPinAreas, stroke)
    else mainOrificeArea) else mainOrificeAreaExtension);
  mainFlow = LandingGear.Hydraulic.orificeFlow(dpMain, orificeArea, dischargeCoefficient, oilDensity,
    nu=0, lambda_crit=0, dpTransition=dpLaminar);
  reliefValveArea = if useReliefValve then Utilities.interpolate(reliefValvePressures, reliefValveAreas, dpMain) else 0;
  reliefFlow = LandingGear.Hydraulic.orificeFlow(dpMain, reliefValveArea, dischargeCoefficient, oilDensity,
    nu=0, lambda_crit=0, dpTransition=dpLaminar);
  emergencyValveArea = if useEmergencyValve then Utilities.interpolate(emergencyValvePressures, emergencyValveAreas, chamberPressure - pAtm) else 0;
  emergencyFlow = LandingGear.Hydraulic.orificeFlow(chamberPressure - pAtm, emergencyValveArea, dischargeCoefficient,
    oilDensity, nu=0, lambda_crit=0, dpTransition=dpLaminar);
  der(oilTransferred) = mainFlow + reliefFlow;
  der(emergencyVolume) = emergencyFlow;
  emergencyStroke = emergencyVolume/pistonArea;
  // mass balance of the compressible lower chamber
  der(chamberPressure) = bulkModulus/oilVolume*(pistonArea*strokeRate - mainFlow - reliefFlow - emergencyFlow);
  // recoil / snubber chamber: direction-dependent quadratic damping (seed 002 eq. 11, second term; seed 003)
  recoilForce = noEvent(if strokeRate >= 0 then
      oilDensity*recoilArea^3*strokeRate*abs(strokeRate)/(2*recoilDischargeCoefficient^2*recoilOrificeAreaCompression^2)
    else
      oilDensity*recoilArea^3*strokeRate*abs(strokeRate)/(2*recoilDischargeCoefficient^2*recoilOrificeAreaExtension^2));
  // structural end stops (seed 002 eq. 12)
  strokeLimit = if emergencyStrokeExtendsStop then strokeMax + emergencyStroke else strokeMax;
  strokeLimitRate = if emergencyStrokeExtendsStop then emergencyFlow/pistonArea else 0;
  // The stop force is continuous in the stroke (zero at both stop positions), so the stops are written
  // without events: an event on `stroke < 0` fires again and again where the stroke, a difference of
  // flange positions of order 1 m, is exactly 0.0 in floating point for a while (a strut that leaves its
  // extension stop slowly, DropTest at low sink speed and high mass), or where the strut rests with its
  // preload equal to the load. The kink is integrated by the step-size control; there is no regularisation.
  // Seed 002 eq. 12 is the elastic term k_l*penetration; the damping d_l*der(penetration) added to it is
  // weighted by min(penetration/stopDampingPenetration, 1), so the force is zero at contact and
  // continuous, and the max(.., 0) lets a stop push only (it never holds a strut that leaves it fast).
  extensionPenetration = noEvent(max(-stroke, 0));
  compressionPenetration = noEvent(max(stroke - strokeLimit, 0));
  stopForce = -Utilities.endStopForce(extensionPenetration, -strokeRate, stopStiffness, stopDamping,
      stopDampingPenetration)
    + Utilities.endStopForce(compressionPenetration, strokeRate - strokeLimitRate, stopStiffness, stopDamping,
      stopDampingPenetration);
  // seal (pressure dependent) and bearing friction, regularised Coulomb law
  frictionForceActual = (frictionForce + sealFrictionCoefficient*pistonArea*abs(chamberPressure - pAtm))
    *tanh(strokeRate/frictionVelocity);
  f1 = pistonArea*(chamberPressure - pAtm) + recoilForce + stopForce + frictionForceActual;
  force = nParallel*f1;
  gasForce = nParallel*pistonArea*(gasPressure - pAtm);
  dampingForce = nParallel*(pistonArea*dpMain + recoilForce);
  f = -force;
  // valve flags
  reliefValveOpen = reliefValveArea > 0;
  emergencyValveOpen = emergencyValveArea > 0;
  when useReliefValve and dpMain > reliefCracking then
    reliefValveOpened = true;
  end when;
  when useEmergencyValve and chamberPressure - pAtm > emergencyCracking then
    emergencyValveOpened = true;
  end when;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={
      Rectangle(extent={{-90,40},{20,-40}}, lineColor={0,0,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-88,38},{-30,-38}}, lineColor={0,0,0}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-30,38},{18,-38}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-34,36},{-26,-36}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-4,14},{90,-14}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
      Line(points={{-100,0},{-90,0}}, color={0,127,0}),
      Text(extent={{-86,30},{-34,-30}}, textString="N2", textColor={0,0,127}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Oleo-pneumatic shock absorber between <code>flange_a</code> (piston / axle side) and
<code>flange_b</code> (cylinder / airframe side). Stroke <code>s = lengthExtended - (flange_b.s - flange_a.s)</code>,
positive when the strut closes; the strut force <code>force</code> (positive pushing the flanges apart)
acts on both flanges.</p>
<h4>Gas spring (seed 002 eq. 10, seed 000 eq. 5.1, seed 004 &sect;2.2)</h4>
<pre>  P2 = P0*(V0/(V0 - V_t))^n,   gasForce = A*(P2 - pAtm)</pre>
<p>where <code>V_t</code> is the oil volume that has passed from the lower chamber into the gas chamber
(equal to <code>A*s</code> in the incompressible limit, so this is <code>P0*(V0/(V0 - A*s))^n</code>).</p>
<h4>Oil damping (seed 002 eq. 11, seed 004 Bernoulli law)</h4>
<p>The lower chamber pressure <code>P1</code> is a state of a compressible oil volume
(bulk modulus, <code>oilVolume</code>):</p>
<pre>  der(P1) = beta/V1*(A*der(s) - Q_main - Q_relief - Q_emergency)
  Q = Cd*A_o*sqrt(2*|dp|/rho)*sign(dp)          (regularised below dpLaminar)</pre>
<p>The flows are the library's orifice law
<a href=\"modelica://LandingGear.Hydraulic.orificeFlow\">Hydraulic.orificeFlow</a> with the transition
pressure drop <code>dpTransition = dpLaminar</code>:
<code>Q = Cd*A_o*sqrt(2/rho)*dp/(dp^2 + dpLaminar^2)^(1/4)</code>, linear (laminar) around zero.</p>
<p>so that at a steady closing speed <code>v</code> the damping force is exactly the quadratic law of
seed 002 eq. 11, <code>F_h = rho*A^3*v|v|/(2*Cd^2*A_o^2)</code>, with <code>A_o</code> the
compression area (<code>mainOrificeArea</code>, or <code>meteringPinAreas(stroke)</code> with the
metering pin) and <code>mainOrificeAreaExtension</code> in extension (the direction-dependent valve of
the NH90 struts, seed 004). The recoil / snubber chamber (seed 003, seed 002 eq. 11 second term)
adds <code>rho*A_hs^3*v|v|/(2*Cd_s^2*A_n^2)</code> with different areas for closing and extending.</p>
<h4>Valves (seed 004 fig. 2.3b PRESSCU, fig. 2.4b EMERCU)</h4>
<p>The pressure-relief valve is a second orifice in parallel with the main orifice whose area is a
table of <code>P1 - P2</code> (default PRESSCU: closed up to 170 bar, 150 mm<sup>2</sup> from 190 bar).
The emergency valve (main gear retract actuator, reduced to extra stroke of the strut as in
seed 004 fig. 3.2) discharges oil from the lower chamber into a cavity at <code>pAtm</code>; its area is
a table of <code>P1 - pAtm</code> (default EMERCU: opens at 230 bar, first stage 100 mm<sup>2</sup> at
280 bar, second stage 499 mm<sup>2</sup> from 350 bar). The discharged volume gives stroke that does not
compress the gas and never comes back (<code>emergencyStroke</code>). <code>reliefValveOpened</code>
and <code>emergencyValveOpened</code> latch once the cracking pressure has been exceeded.</p>
<h4>End stops and friction</h4>
<p>Structural stops (seed 002 eq. 12): <code>F_l = k_l*s</code> for <code>s &lt; 0</code>,
<code>k_l*(s - s_max)</code> for <code>s &gt; s_max</code>, zero in between, with a damping term added
(below). The force is a continuous
function of the stroke, so the stops switch without events (<code>noEvent</code>; the force is exact,
not regularised): a strut that leaves its extension stop slowly, or rests where its preload equals
the load, would otherwise sit on the event surface <code>s = 0</code>, where the stroke (a difference of
flange positions of order 1 m) is exactly zero in floating point for many steps and the event fires
again at each of them. With <code>emergencyStrokeExtendsStop</code>
the compression stop moves to <code>s_max + emergencyStroke</code> (the emergency valve empties a unit in
series, the NH90 main-gear retract actuator, whose travel adds to that of the strut: seed 004 &sect;3.3,
fig. 3.2).</p>
<p>Stop damping. Seed 002 eq. 12 is a spring only. With it (and tyres without damping, as in the
NH90 deck of seed 004) the stop mode, the unsprung mass ringing on <code>k_l = 1e8 N/m</code> at
100-300 Hz, is undamped: a strut resting on its extension stop, or touching it in each bounce of
the aircraft on its tyres, rings for the whole run and the integrator follows the ringing
(NH90 at rest with lift 2/3: 5.8k steps per simulated second, 79k over 10 s). Each stop therefore
has a damper in parallel with its spring, with penetration <code>delta</code> (<code>-s</code> at the
extension stop, <code>s - strokeLimit</code> at the compression stop):</p>
<pre>  F_stop = max(k_l*delta + d_l*min(delta/delta_d, 1)*der(delta), 0),   d_l = 2*zeta_l*sqrt(k_l*m_l)</pre>
<p>The weight <code>min(delta/delta_d, 1)</code> (<code>delta_d = stopDampingPenetration</code>,
10 &micro;m: the stop carries k_l*delta_d = 1 kN when it is fully damped) makes the force zero at
contact and continuous, and the <code>max(.., 0)</code> lets the stop only push: a strut that
leaves its stop faster than the spring relaxes is not held back. At rest on a stop (penetration above
<code>delta_d</code>) the stop mode of a mass <code>m_l</code> is the linear oscillator
<code>m_l*der(delta, 2) + d_l*der(delta) + k_l*delta = F</code>: static deflection <code>F/k_l</code>,
damping ratio <code>zeta_l</code>, logarithmic decrement <code>2*pi*zeta_l/sqrt(1 - zeta_l^2)</code>
(<code>Tests.ShockAbsorbers.StopDamping</code>). The static equilibria are those of the spring alone.
The default <code>zeta_l = 0.2</code> (coefficient of restitution 0.53 for an impact on the stop) is
that of a metal stop cushioned by the oil trapped between the bearings, between a bare steel contact
(restitution about 0.9, <code>zeta_l</code> about 0.03) and a critically damped one; it damps the stop
mode within a few periods (time constant <code>1/(zeta_l*w_l)</code>, 3-10 ms), far faster than the
body modes on the tyres (1-3 Hz), so the motion of the bodies is that of the undamped stop except for
the ringing. <code>stopMass</code> is the mass of the mode per strut: the reduced mass of the bodies
on the two flanges (about the unsprung mass seen at the strut, times the square of a lever ratio if
the strut acts through one), divided by <code>nParallel</code>; the examples set it from their masses.
Seal and bearing friction
<code>(F_f0 + mu_seal*A*|P1 - pAtm|)*tanh(v/v_f)</code> (a regularised Coulomb law; stiction of the
strut is not modelled).</p>
<p>Scaling: the oil volumes <code>oilTransferred</code> and <code>emergencyVolume</code> have the
nominal <code>A*s_max</code>, the volume the piston sweeps (1.5e-3 m3 for the defaults), instead of 1
m3: an importer that takes its absolute tolerances from the nominals (atol = rtol*nominal) held them
to 1e-6 m3 at rtol 1e-6, 0.06 % of the 1.55e-3 m3 of DropTest, which allows a local error of
0.24 % in its gas pressure <code>P0*(V0/(V0 - V_t))^n</code> near full stroke
(<code>V0 - V_t</code> = 0.55e-3 m3).</p>
<p><code>nParallel</code> identical struts can be lumped into one element (e.g. both main gears of a
planar model). Cavitation of the oil in fast extension is not modelled.</p>
<p>Invalid parameters (areas, volumes or pressures &le; 0, <code>n &lt; 1</code>,
<code>V0 &le; A*s_max</code>, <code>Cd</code> outside (0, 1], <code>zeta_l</code> outside [0, 1),
<code>stopMass</code> or <code>stopDampingPenetration</code> &le; 0) stop the simulation at initialisation.</p>
</html>"));
end OleoPneumaticStrut;
