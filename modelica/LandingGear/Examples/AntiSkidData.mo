within LandingGear.Examples;
record AntiSkidData "Open parameters of the seed-001 business-jet anti-skid landing (values the seed leaves open)"
  extends LandingGear.Icons.Record;
  // airframe
  parameter LandingGear.Units.Area wingArea = 45 "wing reference area (Embraer Legacy 500 class: about 45 m2)";
  parameter Real CL(unit="1") = 1.3 "lift coefficient on ground, landing flaps, before the 80 % spoiler dump (chosen in 1.0-1.4 with the dry case in view)";
  parameter Real CD(unit="1") = 0.10 "drag coefficient on ground, flaps and spoilers deployed";
  parameter LandingGear.Units.Density rho = 1.225 "air density (ISA sea level)";
  // tyre and wheel
  parameter LandingGear.Units.Length R = 0.30 "rolling radius (22 in class main tyre, 0.56-0.60 m diameter)";
  parameter LandingGear.Units.Inertia J = 1.2 "polar inertia of wheel, tyre and rotors";
  parameter Real muRoll(unit="1") = 0.02 "rolling friction factor (seed 000 eq. 5.13)";
  // anti-skid and servo valve
  parameter Real kp(unit="1") = 10 "slip controller gain (valve command per unit slip error)";
  parameter Boolean withI = false "integral action of the slip controller";
  parameter LandingGear.Units.Time Ti = 1 "integral time (withI)";
  parameter LandingGear.Units.Time Td = 0 "derivative time";
  parameter LandingGear.Units.AngularFrequency wn = 2*3.14159265358979*50 "servo-valve natural frequency (50 Hz)";
  parameter LandingGear.Units.DampingRatio zeta = 0.7 "servo-valve damping ratio";
  parameter LandingGear.Units.VolumeFlowRate qNom = 1.2/60000 "servo-valve rated flow per land (1.2 L/min at 70 bar; calibrated: slip settles about 0.5 s after the control starts)";
  parameter LandingGear.Units.PressureDifference dpNom = 7e6 "servo-valve rated pressure drop";
  parameter LandingGear.Units.HydraulicResistance RSupply = 1e10 "supply and return line resistance per system";
  parameter LandingGear.Units.Volume VSupply = 2e-4 "supply and return line volume per system";
  parameter LandingGear.Units.HydraulicResistance RLine = 2e10 "actuator line resistance";
  parameter LandingGear.Units.Volume VLine = 5e-5 "actuator line volume";
  parameter LandingGear.Units.BulkModulus beta = 1.2e9 "effective bulk modulus of oil and hoses";
  parameter LandingGear.Units.Pressure pReturn = 101325 "return pressure";
  // brake actuator
  parameter LandingGear.Units.Area APiston = 6.9e-3 "total piston area per brake (calibrated: line pressure 1.24e7 Pa)";
  parameter LandingGear.Units.Volume V0 = 2e-5 "piston chamber dead volume";
  parameter LandingGear.Units.Mass mPiston = 1 "moving mass of pistons and pressure plate";
  parameter LandingGear.Units.TranslationalDampingConstant dPiston = 2e5 "piston damping: seals and pressure plate (about 1.8 x critical for the piston on its oil column, see the note)";
  parameter LandingGear.Units.TranslationalSpringConstant kSpring = 2e5 "return-spring rate";
  parameter LandingGear.Units.Force F0 = 2000 "return-spring preload";
  parameter LandingGear.Units.Length gap = 1e-3 "running clearance (seed 001 §4: 1 mm)";
  parameter LandingGear.Units.TranslationalSpringConstant kContact = 5e7 "axial disc-stack stiffness";
  // disc brake and heat sink
  parameter Integer nFaces = 4 "friction faces (2 rotors, 3 stators)";
  parameter LandingGear.Units.Length rMean = 0.10 "mean friction radius";
  parameter LandingGear.Units.FrictionCoefficient muDisc = 0.3 "disc friction coefficient (seed 000: about 0.3)";
  parameter Real fade(unit="1/K") = -5e-4 "relative friction fade per kelvin";
  parameter LandingGear.Units.Mass mSink = 232 "heat-sink mass (calibrated: disc temperature 334 K)";
  parameter LandingGear.Units.SpecificHeatCapacity cv = 460 "specific heat (steel)";
  parameter LandingGear.Units.CoefficientOfHeatTransfer H = 50 "convection coefficient";
  parameter LandingGear.Units.Area ADisc = 0.3 "disc surface area";
  parameter LandingGear.Units.Emissivity eps = 0.6 "emissivity";
  parameter LandingGear.Units.Temperature T_amb = 288.15 "ambient and initial disc temperature (ISA)";
  annotation (Documentation(info="<html>
<p>Parameters of <a href=\"modelica://LandingGear.Examples.AntiSkidLanding\">AntiSkidLanding</a> that
seed 001 does not give (it refers to Kiametis-Filho for them). The aircraft of seed 001 (13,500 kg
landing, MTOW 17,400 kg, four main wheels, two hydraulic systems of 3000 psi) is in the class of
the Embraer Legacy 450/500, whose published data set the airframe and tyre values:</p>
<ul>
<li>wing area 45 m2 and CD 0.10 on ground: typical values for a mid-size business jet with
landing flaps and spoilers deployed (drag including the spoilers); CL on ground 1.3 (before the
80 % lift dump of eq. 3), see the calibration note;</li>
<li>main tyres of about 0.6 m diameter: rolling radius 0.30 m, wheel+tyre+rotor inertia
1.2 kg.m2;</li>
<li>servo valve: 50 Hz spool bandwidth, 0.7 damping; line losses and volumes for a few metres of
3/8 in hose;</li>
<li>piston damping 2e5 N.s/m: the piston (1 kg) on the oil column of its chamber (stiffness
beta*APiston^2/V0 = 2.9e9 N/m) is an 8.6 kHz mode, far above the 50 Hz valve and the wheel
dynamics. With 2e4 N.s/m it was damped at 0.18 only, a lightly damped stiff pair that BDF
integrators such as CVODE can follow only with steps of about 20 us (fmpy stopped at mxstep); at
2e5 N.s/m (damping ratio about 1.8) the mode is two real, fast, decaying roots and the
published outputs move by less than 0.05 % (dry stop 7.408 s instead of 7.407 s);</li>
<li>brake: 2 rotors / 4 friction faces, mean radius 0.10 m, disc friction 0.3 (seed 000 &sect;5.12),
1 mm running clearance and a 2 kN return spring (seed 001 &sect;4).</li>
</ul>
<p><b>Calibrated to the dry case of seed 001 &sect;3.1</b> (and nothing else): the total piston
area <code>APiston</code> (sets the line pressure, published 1.24e7 Pa), the heat-sink mass
<code>mSink</code> (sets the disc temperature, published 334 K), the servo-valve rated flow
<code>qNom</code> = 1.2 L/min per land at 70 bar (sets how fast the brake pressure builds; chosen so
that the slip reaches the set point about 0.5-0.7 s after the control starts, as seed 001 &sect;3.1
reports) and the ground lift coefficient <code>CL</code> = 1.3 (picked in the plausible range 1.0-1.4;
with CL = 1.0 the dry run takes 7.29 s and 277 m instead of 7.41 s and 282 m). The heat capacity needed for only
46 K of heating from the 25 MJ landing energy is about 110 kJ/K per brake, far above a real
20-30 kg steel heat sink; the reference model evidently lumps a much larger thermal mass. The
remaining gap to the published stopping time (7.6 s) comes from the friction law: with the published
Burckhardt dry constants the tyres give mu = 1.16 at slip 0.14, a deceleration of about 9 m/s2,
while 7.6 s implies about 8.5 m/s2 on average. All other cases (set points, runways, masses,
failed system) are predictions with these values.</p>
</html>"));
end AntiSkidData;
