within LandingGear.Examples;
record NH90Data "NH90 tricycle landing gear: DADS deck values (seed 004) and the open strut and tyre data"
  extends LandingGear.Icons.Record;
  // ---- Seed 004 appendix A (2D_TTH_1100 input deck) ----
  parameter LandingGear.Units.Length yCG = 6.800 "fuselage centre of gravity (DADS y, aft positive)";
  parameter LandingGear.Units.Length yNoseWheel = 2.637 "nose wheel axle";
  parameter LandingGear.Units.Length yMainWheel = 8.470 "main wheel axle";
  parameter LandingGear.Units.Inertia pitchInertia = 50000 "fuselage pitch inertia (INERTIA.XXL)";
  parameter LandingGear.Units.Mass noseUnsprungMass = 27.0 + 11.4 "nose wheels + sliding member";
  parameter LandingGear.Units.Mass innerCylinderMass = 1.0 "inner cylinder between crash tube and nose oleo";
  parameter LandingGear.Units.Mass mainWheelMass = 60.6 "main wheels (both main gears in the 2D model)";
  parameter LandingGear.Units.Mass trailingArmMass = 43.2 "trailing arms";
  parameter LandingGear.Units.Mass mainPistonMass = 11.4 "lower main (oleo piston)";
  parameter LandingGear.Units.Length noseTyreRadius = 0.258 "nose tyre radius (TIRE NOSE)";
  parameter LandingGear.Units.Length mainTyreRadius = 0.334 "main tyre radius (TIRE MAIN)";
  parameter LandingGear.Units.DimensionlessRatio leverRatio = 1.282
    "main wheel travel / main oleo stroke, from the trailing-arm joint coordinates";
  parameter LandingGear.Units.DimensionlessRatio armMassFactor = 0.49
    "(lever of the arm CG / lever of the axle)^2 = (0.412/0.590)^2, arm mass seen at the axle";
  parameter LandingGear.Units.DimensionlessRatio pistonMassFactor = 0.61
    "(1/leverRatio)^2, piston mass seen at the axle";
  parameter LandingGear.Units.PressureDifference reliefValvePressures[:] = {0, 17e6, 19e6, 50e6}
    "PRESSCU: P1 - P2 of the nose relief valve table";
  parameter LandingGear.Units.Area reliefValveAreas[size(reliefValvePressures, 1)] = {0, 0, 150e-6, 150e-6}
    "PRESSCU: nose relief valve areas";
  parameter LandingGear.Units.PressureDifference emergencyValvePressures[:] = {0, 23e6, 28e6, 30e6, 35e6, 50e6}
    "EMERCU: P1 of the main emergency valve table";
  parameter LandingGear.Units.Area emergencyValveAreas[size(emergencyValvePressures, 1)] = {0, 0, 100e-6, 100e-6, 499e-6, 499e-6}
    "EMERCU: main emergency valve areas (two stages)";
  parameter LandingGear.Units.Force crushForce = 130e3 "crash tube collapse load (seed 004 3.5, 4.2)";
  parameter LandingGear.Units.Length crushStrokeMax = 0.23 "real effective crash tube stroke (seed 004 4.2)";
  // ---- Open values (not in seed 004): design rules stated in the documentation ----
  parameter LandingGear.Units.Mass designMass = 9100 "mass for which the struts are designed (NFH, heaviest)";
  parameter LandingGear.Units.AbsolutePressure staticPressure = 60e5 "oleo pressure at the static position (design rule)";
  parameter Real staticStrokeFraction = 0.65 "static stroke / stroke (seed 000 5.5: 60-70 %)";
  parameter Real compressionRatio = 4 "gas volume ratio extended / fully closed";
  parameter LandingGear.Units.PolytropicExponent polytropicExponent = 1.35 "separated gas and oil: almost adiabatic (seed 004 2.2)";
  parameter LandingGear.Units.PressureDifference designDampingPressure = 300e5
    "orifice pressure drop at a closing speed equal to the 4 m/s hard-landing sink speed";
  parameter LandingGear.Units.Velocity designSinkSpeed = 4.0 "hard-landing limit sink speed (seed 004 table 4.1)";
  parameter Real extensionAreaRatio = 0.3 "extension / compression orifice area (recoil valve)";
  parameter LandingGear.Units.Length noseStrokeMax = 0.40 "nose oleo stroke";
  parameter LandingGear.Units.Length mainStrokeMax = 0.35 "main oleo stroke (wheel travel 0.45 m)";
  parameter LandingGear.Units.Volume noseOilVolume = 1.0e-3 "nose lower-chamber oil volume";
  parameter LandingGear.Units.Volume mainOilVolume = 1.5e-3 "main lower-chamber oil volume (per strut)";
  parameter LandingGear.Units.BulkModulus bulkModulus = 1.5e9 "oil bulk modulus";
  parameter Real dischargeCoefficient = 0.7 "orifice and valve discharge coefficient";
  parameter LandingGear.Units.Density oilDensity = 850 "hydraulic oil density";
  parameter LandingGear.Units.TranslationalSpringConstant crashTubeStiffness = 5e7 "crash tube elastic stiffness";
  parameter LandingGear.Units.Length noseTyreWidth = 0.17 "nose tyre section width";
  parameter LandingGear.Units.Length mainTyreWidth = 0.21 "main tyre section width";
  parameter LandingGear.Units.Pressure noseTyrePressure = 7e5 "nose tyre inflation pressure (= rated)";
  parameter LandingGear.Units.Pressure mainTyrePressure = 8e5 "main tyre inflation pressure (= rated)";
  parameter Real sectionAspectRatio = 0.9 "section height / width";
  parameter Real bottomingFraction = 0.75 "bottoming deflection / section height";
  parameter LandingGear.Units.TranslationalSpringConstant rimStiffness = 2e7 "stiffness after bottoming, per tyre";
  annotation (Documentation(info="<html>
<p>Data of the NH90 landing examples. <b>From seed 004</b> (appendix A, 2D_TTH_1100): the 2-D geometry
(CG 6.800 m, nose axle 2.637 m, main axle 8.470 m), fuselage pitch inertia 50000 kg m<sup>2</sup>, the body
masses (nose wheels 27 kg, sliding member 11.4 kg, inner cylinder 1 kg, main wheels 60.6 kg, trailing
arms 43.2 kg, lower main 11.4 kg), tyre radii 0.258/0.334 m, the trailing-arm joints (lever ratio
1.282, see <code>Airframe.Vertical.TrailingArm</code>), the PRESSCU and EMERCU valve curves
(x scaled 1e6 to Pa, y scaled 1e-6 to m<sup>2</sup>), the crash-tube load 130 kN and its real stroke 230 mm.</p>
<p><b>Not in seed 004</b> (the strut data sit in the user subroutine UFRC10, the tyre data in the TIRE
subroutine). They are chosen with textbook design rules, not fitted to the published results:</p>
<ul>
<li>struts designed for the heaviest version (9100 kg): static pressure 80 bar at 65 % of the stroke
(seed 000 &sect;5.5), gas compression ratio 6 over the stroke, n = 1.35 (separator, seed 004 &sect;2.2);
stroke 0.30 m for both oleos (main wheel travel 0.385 m);</li>
<li>main orifice sized for a 100 bar pressure drop at a closing speed equal to the 4 m/s hard-landing
sink speed (wheel speed divided by the lever ratio on the main gear), extension area 30 % of it;</li>
<li>tyres: linear stiffness from the ESDU slope of seed 002 eq. 2, <code>2.4 (p0 + 0.08 pr) sqrt(W D)</code>,
with assumed widths 0.17/0.21 m and pressures 7/8 bar (5.4e5 and 7.8e5 N/m per tyre), bottoming at 75 % of
a section height of 0.9 W, rim stiffness 2e7 N/m (seed 004 &sect;3.3 model);</li>
<li>crash tube elastic stiffness 5e7 N/m (2.6 mm elastic deflection at 130 kN), oil density 850 kg/m<sup>3</sup>,
Cd 0.7, bulk modulus 1.5 GPa.</li>
</ul>
<p>Sensitivity of the crash results to the open data (one change at a time; published 0.064 s, 65 mm,
nearly 10 mm):</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>change</th><th>11 m/s: time to 8.5 m/s</th><th>11 m/s: crush</th><th>6 m/s: crush</th></tr>
<tr><td>none</td><td>0.058 s</td><td>62 mm</td><td>3.6 mm</td></tr>
<tr><td>static pressure 50 / 70 bar</td><td>0.052 / 0.062 s</td><td>86 / 106 mm</td><td>0 / 28 mm</td></tr>
<tr><td>orifice sized for 200 / 400 bar</td><td>0.059 / 0.058 s</td><td>77 / 59 mm</td><td>15 / 1.6 mm</td></tr>
<tr><td>tyre pressures -20 / +20 %</td><td>0.059 / 0.057 s</td><td>70 / 57 mm</td><td>18 / 4.8 mm</td></tr>
<tr><td>crash tube stiffness 2.5e7 N/m</td><td>0.058 s</td><td>59 mm</td><td>3.0 mm</td></tr>
<tr><td>polytropic exponent 1.2</td><td>0.058 s</td><td>61 mm</td><td>3.2 mm</td></tr>
<tr><td>bottoming at 85 % of the section</td><td>0.059 s</td><td>52 mm</td><td>2.0 mm</td></tr>
</table>
<p>The time to 8.5 m/s is robust (it is set by the 130 kN crash load and the main-gear energy absorption);
the crush at 6 m/s, which happens only when the nose oleo reaches the end of its stroke, is not: it
depends on strut data the seed does not give. The hard-landing flags stay as published in every variant
except the 400 bar orifice, which opens the nose relief valve.</p>
</html>"));
end NH90Data;
