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
<code>Controllers.BrakingLaws</code>.</li>
<li>fuzzy gains of the combined law (<code>FuzzyPBM</code>: input scales <code>Ke</code> = 3 s/m,
<code>Kde</code> = 0.01 s2/m, output gain <code>Ku</code> = 1.5 V, Gaussian width <code>sigma</code> = 0.5,
triangle half base <code>halfWidth</code> = 1; Fig. 10 gives neither universes nor gains): <b>not
calibrated</b>. <code>Kde</code> puts the edge of the e' universe at 300 m/s2, above the 35-60 m/s2
of the regulation cycle and below the rate of a wheel running into a lock (see
<code>Controllers.BrakingLaws.FuzzyPBM</code>); the scan below was made with the former 0.1 s2/m.
With 0.01 (FMU, Co-Simulation): dry slip 0.059, 46 m/s2, 1.37 mm, stop 14.7 s; wet 29.4 s, icy 48.3 s,
flooded 47.1 s. A sequential scan against the two published numbers of Fig. 11 (mean slip 0.15 &plusmn;
0.03, peak axle acceleration after 2 s 49 m/s2 &plusmn; 25 %) found no setting that meets both and
still stops on the wet runway (seed 002 6.1). Dry-runway results (rumoca; slip mean, late peak, gear-walk
amplitude), Ke = 3 and Kde = 0.1 unless stated: Ku = 1.5 (kept): 0.043, 33 m/s2, 1.1 mm;
Ku = 1.0: 0.061, 32 m/s2; Ku = 0.75: 0.073, 54 m/s2; Ku = 0.5: 0.087, 69 m/s2; Ku = 0.4: 0.095, 60 m/s2,
1.7 mm; Ku = 0.3: 0.107, 58 m/s2; Ku = 0.3 with Kde = 0.06: 0.118, 61 m/s2, 2.0 mm (FMU: 0.107); Ku = 0.3
with Kde &le; 0.045 or Ku &le; 0.15: 0.178 and 6.7 m/s2 (the fuzzy term is inactive, as the PBM law);
Ku = 1.5 with Kde = 0.01, with Ke = 1 or with sigma = 0.7: slip 0.048-0.059, 40-41 m/s2. On the wet
runway the wheel stops in 25-33 s for Ku &ge; 0.4 and locks for Ku = 0.3 (slip 0.84, no stop in 45 s:
the PBM alone lets the reference run away, a_r = 6.3 m/s2 being far above the wet peak-friction
deceleration). Reasons: between 3 and 8 s the slip is 0.088 for every gain set that does not chatter,
because the PBM integrator absorbs any static fuzzy voltage and the slip is set by a_r and the friction
curve (eq. 14 holds the wheel at v_r - dV_T1 with v_r falling at a_r); the fuzzy term can only lower it,
since each release that lets the wheel overtake the reference resets it (eq. 14). A mean above 0.12 then
comes only from the last seconds, where either the wheel locks as with the PBM law (0.178, no
acceleration peak) or the fuzzy term catches the runaway near 12 m/s (0.10-0.12, with wheel lock/release
spikes of 57-74 m/s2 below 3 m/s, which depend on the integrator) - a switch between Kde = 0.045 and
0.05, not a trend to calibrate on. The defaults are kept: they stop the aircraft on the wet and
icy runways too (seed 002 6.1).</li></ul></html>"));
end GearWalkData;
