within LandingGear.Examples;
record GearWalkData "Parameters of the seed 002 half-axle main gear that the paper leaves open"
  extends LandingGear.Icons.Record;
  // Published in seed 002
  parameter LandingGear.Units.Velocity touchdownSpeed = 77 "forward speed at touchdown (seed 002 3.2)";
  parameter LandingGear.Units.Time tBrake = 1 "braking starts 1 s after touchdown (seed 002 3.2)";
  parameter LandingGear.Units.Acceleration aSet = 5 "deceleration threshold of eq. 13";
  parameter LandingGear.Units.Torque brakeTorqueOn = 13000 "torque of eq. 13";
  // Aircraft (open): an 11 t class twin with single-wheel half-axle main gears
  parameter LandingGear.Units.Mass aircraftShare = 5500
    "half of the aircraft mass, decelerated by one main wheel (calibrated on the 20 s stop of the chattering eq. 13 law)";
  parameter Real mainGearShare(unit="1") = 0.9 "share of weight - lift on the main wheel (seed 000 5.12)";
  parameter LandingGear.Units.Area wingAreaShare = 17.4 "half wing area (wing loading 316 kg/m2)";
  parameter Real CD(unit="1") = 0.08 "ground drag coefficient";
  parameter Real CL(unit="1") = 0.2 "ground lift coefficient after lift dump";
  parameter Real impactLoadFactor(unit="1") = 2.2
    "peak wheel load of the touchdown impact / static wheel load (calibrated on the -0.06 m spin-up deflection of Fig. 5)";
  parameter LandingGear.Units.Time impactDuration = 0.2 "duration of the half-sine touchdown impact of the strut";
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
  parameter LandingGear.Units.Time decelerationFilter = 0.01 "filter of the differentiated speed (100 Hz sensor bandwidth)";
  parameter LandingGear.Units.Acceleration hysteresis = 0.2 "hysteresis of the deceleration law";
  parameter Integer decelerationSensing = 1
    "velocity the deceleration law differentiates: 1 airframe ground speed, 2 axle (gear) fore-aft speed, 3 braked wheel speed omega*R";
  parameter LandingGear.Units.Acceleration aRef = 6.3
    "reference deceleration of eq. 14 (just below the dry-runway peak-friction deceleration, about 6.6 m/s2)";
  annotation (Documentation(info="<html><p>Data of <code>GearWalkBraking</code>. Seed 002 publishes only
the touchdown speed (77 m/s), the start of braking (1 s), the thresholds and torque of eq. 13 (5 m/s2,
13000 N.m), the strut longitudinal stiffness (1.04e6 N/m, a top-level parameter of the example) and the
disc friction (0.25, also top-level). Everything else is chosen for an 11 t class aircraft with
single-wheel half-axle main gears:</p>
<ul>
<li>aircraft share 5500 kg with 90 % of weight - lift on the main wheel (seed 000 5.12), drag and lift
of a 17.4 m2 half-wing (wing loading 316 kg/m2) with spoilers out (CD 0.08, CL 0.2). <b>Calibrated</b>
on the 20 s stop of the deceleration law (21.7 s). Eq. 13 is a regulator of 5 m/s2: it only works
if 13000 N.m (36 kN at the 0.36 m rolling radius) can decelerate the share faster than 5 m/s2, i.e.
below about 7500 kg; the published chattering torque then has a duty cycle near 0.5 (the torque is
switched by the gear-walk oscillation of the sensed deceleration), and 20 s at a mean of about
4 m/s2 needs a share near 5500 kg. The slip around 0.05 of Fig. 6(c) (mu N = 36 kN at slip 0.05
means N of about 55 kN) points to the same share. (The previous 9500 kg was calibrated on the same stop
time with a law that never switched.)</li>
<li>touchdown impact: at touchdown the wheel load is not the static weight minus lift but the strut's
impact load; it is modelled as a half sine of 0.2 s peaking at 2.2 times the static wheel load
(a main-gear impact load factor of about 2 with lift still near the weight; 2.1 gives -0.059 m and -14.8 g, 2.2 gives -0.060 m and -15.5 g), <b>calibrated</b> on the
-0.06 m spin-up deflection of Fig. 5 (spin-up drag 0.8 N(t) on the 1.04e6 N/m leg);</li>
<li>axle mass 200 kg: Fig. 4-5 of seed 002 (touchdown: &plusmn;20 g for -0.06 m) imply a fore-aft
frequency near 10 Hz, which 200 kg on 1.04e6 N/m gives (11.5 Hz; typical gear-walk frequencies are
5-20 Hz; the 72-92 Hz of Table 1 are flexible-structure modes); leg damping 4000 N.s/m (14 % of
critical), <b>calibrated</b> on the +0.03 m touchdown rebound of Fig. 5;</li>
<li>tyre 0.86 m x 0.31 m at 1.0 MPa; the rolling radius is D/2 minus the eq. 2 deflection at the static load;
wheel inertia 10 kg.m2;</li>
<li>brake: 6 friction surfaces, 5.77e-3 m2 of pistons, R = 0.19 m, r = 0.12 m, P0 = 0.5 MPa, 3000 psi
supply: 13000 N.m at 9.7 MPa with mu_m = 0.25;</li>
<li>servo valve 40 Hz, damping 0.7; line 20 ms (eq. 19-20 coefficients are not published);</li>
<li>deceleration law: the airframe ground speed (<code>decelerationSensing = 1</code>; 2 = the axle's
fore-aft speed, 3 = the braked wheel's speed) differentiated with a 10 ms filter (100 Hz bandwidth,
so the sensed deceleration carries the 10 Hz leg force oscillation; with 50 ms the law never
switches), 0.2 m/s2 hysteresis (no influence found between 0 and 1 m/s2);</li>
<li>PBM reference deceleration 6.3 m/s2, <b>calibrated</b> on the slip of Fig. 8(c): eq. 14 holds the
wheel at v_r - dV_T1, so the aircraft is held near a_r if a_r is below the peak-friction
deceleration (about 6.6 m/s2 here) and the slip rises as the reference gap stays while the speed falls;
with a_r above it (7 m/s2) the reference drifts below the aircraft speed and the wheel locks, with
6.0 m/s2 the slip stays near 0.08. PBM and fuzzy gains are the defaults of
<code>Controllers.BrakingLaws</code>.</li></ul></html>"));
end GearWalkData;
