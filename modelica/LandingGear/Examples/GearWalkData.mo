within LandingGear.Examples;
record GearWalkData "Parameters of the seed 002 half-axle main gear that the paper leaves open"
  extends LandingGear.Icons.Record;
  // Published in seed 002
  parameter LandingGear.Units.Velocity touchdownSpeed = 77 "forward speed at touchdown (seed 002 3.2)";
  parameter LandingGear.Units.Time tBrake = 1 "braking starts 1 s after touchdown (seed 002 3.2)";
  parameter LandingGear.Units.Acceleration aSet = 5 "deceleration threshold of eq. 13";
  parameter LandingGear.Units.Torque brakeTorqueOn = 13000 "torque of eq. 13";
  // Aircraft (open): a 16 t class twin with single-wheel half-axle main gears
  parameter LandingGear.Units.Mass aircraftShare = 9500 "half of the aircraft mass, decelerated by one main wheel (calibrated on the 20 s stop)";
  parameter Real mainGearShare(unit="1") = 0.9 "share of weight - lift on the main wheel (seed 000 5.12)";
  parameter LandingGear.Units.Area wingAreaShare = 30 "half wing area";
  parameter Real CD(unit="1") = 0.08 "ground drag coefficient";
  parameter Real CL(unit="1") = 0.2 "ground lift coefficient after lift dump";
  // Gear leg (stiffness published; mass and damping open)
  parameter LandingGear.Units.Mass axleMass = 200 "effective fore-aft axle mass";
  parameter LandingGear.Units.TranslationalDampingConstant legDamping = 4000
    "leg damping (14 % of critical; calibrated to the touchdown rebound of seed 002 Fig. 5)";
  // Tyre and wheel (open): 34 x 12 in class tyre, seed 002 eq. 2 for the rolling radius
  parameter LandingGear.Units.Length tyreDiameter = 0.86 "tyre outer diameter D";
  parameter LandingGear.Units.Length tyreWidth = 0.31 "tyre section width W";
  parameter LandingGear.Units.Pressure tyrePressure = 1.0e6 "inflation pressure p0 = rated pt";
  parameter LandingGear.Units.Inertia wheelInertia = 10 "wheel, tyre and rotor inertia";
  // Brake (open): 3 rotors, 6 friction surfaces
  parameter Integer nSurfaces = 6 "friction surfaces";
  parameter LandingGear.Units.Area pistonArea = 5.77e-3 "total piston area (6 pistons of 35 mm)";
  parameter LandingGear.Units.Length discOuterRadius = 0.19 "R of eq. 22";
  parameter LandingGear.Units.Length discInnerRadius = 0.12 "r of eq. 22";
  parameter LandingGear.Units.Pressure returnSpringPressure = 5e5 "P0 of eq. 22";
  parameter LandingGear.Units.Pressure maxPressure = 2.0684e7 "3000 psi supply";
  // Valve and line (open)
  parameter LandingGear.Units.Frequency valveFrequency = 40 "servo-valve natural frequency (eq. 19)";
  parameter Real valveDamping(unit="1") = 0.7 "servo-valve damping (eq. 19)";
  parameter LandingGear.Units.Time lineTimeConstant = 0.02 "line time constant (eq. 20)";
  // Controllers (open)
  parameter LandingGear.Units.Time decelerationFilter = 0.05 "filter of the measured deceleration";
  parameter LandingGear.Units.Acceleration hysteresis = 0.2 "hysteresis of the deceleration law";
  parameter Boolean decelerationFromWheel = false
    "= true: the deceleration law differentiates the braked wheel's speed instead of the aircraft ground speed";
  parameter LandingGear.Units.Acceleration aRef = 7 "reference deceleration of eq. 14";
  annotation (Documentation(info="<html><p>Data of <code>GearWalkBraking</code>. Seed 002 publishes only
the touchdown speed (77 m/s), the start of braking (1 s), the thresholds and torque of eq. 13 (5 m/s2,
13000 N.m), the strut longitudinal stiffness (1.04e6 N/m, a top-level parameter of the example) and the
disc friction (0.25, also top-level). Everything else is chosen for a 16 t class aircraft with
single-wheel half-axle main gears:</p>
<ul>
<li>aircraft share 9500 kg (a 19 t class aircraft) with 90 % of weight - lift on the main wheel (seed 000
5.12), drag and lift of a 30 m2 half-wing with spoilers out (CD 0.08, CL 0.2). <b>Calibrated</b>: the
share is chosen so that the deceleration law stops in the published 20 s (19.7 s);</li>
<li>axle mass 200 kg: Fig. 4-5 of seed 002 (touchdown: &plusmn;20 g for -0.06 m) imply a fore-aft
frequency near 10 Hz, which 200 kg on 1.04e6 N/m gives (11.5 Hz); leg damping 4000 N.s/m (14 % of
critical), <b>calibrated</b> on the +0.03 m touchdown rebound of Fig. 5;</li>
<li>tyre 0.86 m x 0.31 m at 1.0 MPa; the rolling radius is D/2 minus the eq. 2 deflection at the static load;
wheel inertia 10 kg.m2;</li>
<li>brake: 6 friction surfaces, 5.77e-3 m2 of pistons, R = 0.19 m, r = 0.12 m, P0 = 0.5 MPa, 3000 psi
supply: 13000 N.m at 9.7 MPa with mu_m = 0.25;</li>
<li>servo valve 40 Hz, damping 0.7; line 20 ms (eq. 19-20 coefficients are not published);</li>
<li>deceleration measured by a 50 ms filtered derivative of the aircraft ground speed (or of the
braked wheel's speed with <code>decelerationFromWheel = true</code>), 0.2 m/s2 hysteresis; PBM reference
deceleration 7 m/s2 (just above what the dry runway allows); PBM and fuzzy gains are the defaults of
<code>Controllers.BrakingLaws</code>.</li></ul></html>"));
end GearWalkData;
