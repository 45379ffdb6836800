within LandingGear.Examples;
record NH90Data "NH90 tricycle landing gear: DADS deck values (seed 004) and the open strut and tyre data"
  extends LandingGear.Icons.Record;
  // ---- Seed 004 appendix A (2D_TTH_1100 input deck) ----
  parameter LandingGear.Units.Length yCG = 6.800 "FUSELAGE CENTER.OF.GRAVITY (0, 6.800, 2.793) (DADS y, aft positive)";
  parameter LandingGear.Units.Length yNoseWheel = 2.637 "WHEELNOSE / REV WHEELNOSE (0, 2.637, 0.232): 0.076 m behind the oleo axis y = 2.561 (TTH trail 0.0762, seed 004 2.1)";
  parameter LandingGear.Units.Length yMainWheel = 8.470 "WHEELMAIN / REV WHEELMAIN (0, 8.470, 0.413)";
  parameter LandingGear.Units.Inertia pitchInertia = 50000 "FUSELAGE INERTIA.XXL 50000 (x is the lateral axis of the deck, so XX is pitch)";
  parameter LandingGear.Units.Mass noseUnsprungMass = 27.0 + 11.4 "WHEELNOSE 27.0 (twin wheels) + SLIDING MEMBER 11.4";
  parameter LandingGear.Units.Mass innerCylinderMass = 1.0 "INNER CYLINDER 1.0 (between TR CRASHTUBE and TR OLEONOSE)";
  parameter LandingGear.Units.Mass mainWheelMass = 60.6 "WHEELMAIN 60.6 (both main wheels in the 2-D model)";
  parameter LandingGear.Units.Mass trailingArmMass = 43.2 "TRAILINGARM 43.2, CG (8.292, 0.565), INERTIA 1.0";
  parameter LandingGear.Units.Mass mainPistonMass = 11.4 "LOWERMAIN 11.4 (main oleo piston)";
  parameter LandingGear.Units.Length noseTyreRadius = 0.258 "TIRE NOSE RADIUS 0.258 (= IC_Z_WHEELNOSE: touching at t = 0)";
  parameter LandingGear.Units.Length mainTyreRadius = 0.334 "TIRE MAIN RADIUS 0.334 (= IC Z WHEELMAIN: touching at t = 0)";
  parameter LandingGear.Units.DimensionlessRatio leverRatio = 1.282
    "main wheel travel / main oleo stroke, from the trailing-arm joint coordinates";
  parameter LandingGear.Units.Mass upperMainMass = 24.2 "upper main (oleo cylinder, pivots on the fuselage at (8.813, 2.600))";
  // Kinetic energy of the trailing-arm bodies per unit axle vertical speed, T = 1/2 m_eff v_axle^2, with
  // v_axle = 0.590*w for an arm rate w about the pivot REV TRAILINGARM (7.880, 1.065). The tyre has
  // FRICTION.COEFF 0.0 in TIRE MAIN, so the axle also moves fore-aft (0.652*w) and that motion has mass too.
  parameter LandingGear.Units.DimensionlessRatio wheelMassFactor = 2.221
    "|r|^2/r_y^2 = (0.590^2 + 0.652^2)/0.590^2: axle (8.470, 0.413) moves 0.590 up and 0.652 aft per unit arm rotation";
  parameter LandingGear.Units.DimensionlessRatio armMassFactor = 1.272
    "TRAILINGARM CG (8.292, 0.565): (0.412^2 + 0.500^2)/0.590^2 = 1.206, plus INERTIA 1.0/(43.2*0.590^2) = 0.067";
  parameter LandingGear.Units.DimensionlessRatio pistonMassFactor = 0.836
    "LOWERMAIN moves with REV LOWERMAIN (8.242, 0.665): (0.362^2 + 0.400^2)/0.590^2";
  parameter LandingGear.Units.DimensionlessRatio upperMainMassFactor = 0.068
    "UPPERMAIN swings about its pivot at 0.139*w (CG 1.102 m from it): 24.2*(0.1536/0.590)^2/24.2";
  parameter LandingGear.Units.PressureDifference reliefValvePressures[:] = {0, 17e6, 19e6, 50e6}
    "PRESSCU: P1 - P2 of the nose relief valve table";
  parameter LandingGear.Units.Area reliefValveAreas[size(reliefValvePressures, 1)] = {0, 0, 150e-6, 150e-6}
    "PRESSCU: nose relief valve areas";
  parameter LandingGear.Units.PressureDifference emergencyValvePressures[:] = {0, 23e6, 28e6, 30e6, 35e6, 50e6}
    "EMERCU: P1 of the main emergency valve table";
  parameter LandingGear.Units.Area emergencyValveAreas[size(emergencyValvePressures, 1)] = {0, 0, 100e-6, 100e-6, 499e-6, 499e-6}
    "EMERCU: main emergency valve areas (two stages)";
  parameter LandingGear.Units.Force crushForce = 130e3 "NORMAL FORCE spring 2.6e6 N/m x (500 - 499.5) m = 1.3 MN times FRIC CRASHTUBE 0.1 = 130 kN (seed 004 3.5, 4.2)";
  parameter LandingGear.Units.Length crushStrokeMax = 0.23 "real effective crash tube stroke (seed 004 4.2)";
  // ---- Open values (not in seed 004): design rules stated in the documentation ----
  parameter LandingGear.Units.Mass designMass = 9100 "mass for which the struts are designed (NFH, heaviest)";
  parameter LandingGear.Units.AbsolutePressure staticPressure = 60e5 "oleo pressure at the static position (design rule)";
  parameter Real staticStrokeFraction = 0.65 "static stroke / stroke (seed 000 5.5: 60-70 %)";
  parameter Real compressionRatio = 4 "gas volume ratio extended / fully closed";
  parameter LandingGear.Units.PolytropicExponent polytropicExponent = 1.35 "separated gas and oil: almost adiabatic (seed 004 2.2)";
  parameter LandingGear.Units.PressureDifference designDampingPressure = 300e5
    "orifice pressure drop at a closing speed equal to the 4 m/s hard-landing sink speed";
  parameter LandingGear.Units.AbsolutePressure noseStaticPressure = 50e5 "nose oleo pressure at the static position (larger piston than the main oleos)";
  parameter Real noseCompressionRatio = 5 "nose gas volume ratio extended / fully closed (steep end of the gas curve, seed 004 4.2)";
  parameter LandingGear.Units.PressureDifference noseDesignDampingPressure = 144.5e5
    "nose orifice pressure drop at a closing speed of 4 m/s with the full-extension (metering-pin) area: CALIBRATED to the 6 m/s crash-tube crush (nearly 10 mm)";
  parameter Boolean noseMeteringPin = true
    "= true: nose orifice area follows the constant-load metering-pin law of NH90PartialLanding; false: fixed orifice (the previous formulation)";
  parameter LandingGear.Units.Force noseMeteringPinLoad = crushForce
    "design load F_L of the nose metering pin: the crash-tube load (design rule, not calibrated; see the documentation)";
  parameter Integer noseMeteringPinPoints(min=2) = 21 "points of the metering-pin area table (denser towards full stroke)";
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
  parameter LandingGear.Units.Pressure mainTyrePressure = 11e5 "main tyre inflation pressure (= rated)";
  parameter Real sectionAspectRatio = 0.9 "section height / width";
  parameter Real bottomingFraction = 0.75 "bottoming deflection / section height";
  parameter LandingGear.Units.TranslationalSpringConstant rimStiffness = 5e6 "stiffness after bottoming, per tyre (rim and tyre material)";
  annotation (Documentation(info="<html>
<p>Data of the NH90 landing examples.</p>
<h4>Checked against the seed 004 input deck (appendix A, 2D_TTH_1100)</h4>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>deck</th><th>value</th><th>in the model</th></tr>
<tr><td>SYSTEM.DATA GRAVITY.SEA.LEVEL, Z.GRAVITY</td><td>9.80665, -1</td><td>g = 9.80665 downwards</td></tr>
<tr><td>ENDING.TIME (the 11 m/s deck)</td><td>0.1 s</td><td>11 m/s cases evaluated up to 0.1 s</td></tr>
<tr><td>FUSELAGE MASS, CG, INERTIA.XXL</td><td>8500 kg, y = 6.800 m, 50000 kg m<sup>2</sup></td><td>pitch inertia 50000 about the CG at 6.800 m;
sprung mass = helicopter mass - unsprung masses (MAIN FITTING 26.6, DUMMY1/2, UPPERMAIN move with the fuselage)</td></tr>
<tr><td>sum of all body masses</td><td>8707.4 kg</td><td>TTH 8700 kg (seed 004 4.2)</td></tr>
<tr><td>WHEELNOSE, SLIDING MEMBER, INNER CYLINDER</td><td>27.0, 11.4, 1.0 kg</td><td>nose unsprung 38.4 kg below the oleo, 1 kg between oleo and crash tube</td></tr>
<tr><td>nose axle / oleo axis</td><td>y = 2.637 / 2.561</td><td>ground force at 2.637 (trail 0.076 m = the TTH trail of seed 004 2.1); the deck wheelbase is 8.470 - 2.637 = 5.833 m (not the 6.10 m of 2.1: the deck is used)</td></tr>
<tr><td>TR OLEONOSE, OLEO1 free length, IC DIS OLEONOSE</td><td>vertical, 0.400 m, 0.400 m</td><td>vertical nose oleo fully extended at touchdown; the TSDA is 0.400 m long, so the stroke is below 0.40 m (noseStrokeMax 0.40 is that bound)</td></tr>
<tr><td>DRAGBRACE TSDA</td><td>1e7 N/m, 1e6 N s/m</td><td>not modelled: with the axle 0.092 m ahead of REV MAIN FITTING (2.545, 1.046) and the brace 0.265 m above it, 130 kN moves the axle 0.16 mm</td></tr>
<tr><td>NORMAL FORCE TSDA, FRIC CRASHTUBE</td><td>2.6e6 N/m x 0.5 m, mu 0.1 static = dynamic</td><td>crush force 130 kN; the deck tube is rigid-plastic (stiction), ours has a 5e7 N/m elastic part (2.6 mm)</td></tr>
<tr><td>trailing arm: REV TRAILINGARM, REV LOWERMAIN, REV WHEELMAIN, REV UPPERMAIN</td><td>(7.880, 1.065), (8.242, 0.665), (8.470, 0.413), (8.813, 2.600)</td><td>lever ratio 0.590/0.4604 = 1.282 (<code>TrailingArm</code>); the oleo line passes through all three of its points</td></tr>
<tr><td>WHEELMAIN, TRAILINGARM, LOWERMAIN, UPPERMAIN</td><td>60.6, 43.2, 11.4, 24.2 kg</td><td><b>corrected</b>: main unsprung mass at the axle with the same kinetic energy as the deck bodies.
TIRE MAIN has FRICTION.COEFF 0, so the axle moves 0.652 aft for 0.590 up and that motion counts:
2.221*60.6 + 1.272*43.2 + 0.836*11.4 + 0.068*24.2 = 200.7 kg (was 88.7 kg, vertical motion only)</td></tr>
<tr><td>TIRE NOSE / TIRE MAIN</td><td>RADIUS 0.258 / 0.334, VERTICAL.STIFF and DAMPING.CONSTANT 0</td><td>radii used; stiffness in the user tyre subroutine (open), no tyre damping (seed 004 3.3)</td></tr>
<tr><td>IC Z WHEELMAIN, IC_Z_WHEELNOSE</td><td>0.334, 0.258 with TIME.DERIVATIVE -11.0</td><td>both tyres touch at t = 0, every body at the sink speed; the drawn axle heights (0.232, 0.413) imply about 1 deg nose-up at assembly, neglected (level landing)</td></tr>
<tr><td>OLEO2 free length, IC DIS OLEOMAIN</td><td>0.73504 m</td><td>main oleo fully extended at touchdown</td></tr>
<tr><td>PRESSCU (SCALE.X 1e6, SCALE.Y 1e-6)</td><td>0/0, 17/0, 19/150, 50/150</td><td>nose relief valve: area (m<sup>2</sup>) vs P1 - P2 (Pa)</td></tr>
<tr><td>EMERCU</td><td>0/0, 23/0, 28/100, 30/100, 35/499, 50/499</td><td>main emergency valve: area vs P1; its oil leaves into the retract-actuator cavity and the travel adds to the strut stroke (fig. 3.2: <code>emergencyStrokeExtendsStop</code>, <b>corrected</b>: the stop used to stay at 0.35 m)</td></tr>
<tr><td>FRC48 lift at the fuselage CG</td><td>ratio x weight</td><td><code>liftRatio*helicopterMass*g</code> at the CG</td></tr>
</table>
<p>The 8.5 m/s of the 11 m/s case is the sink speed of the fuselage centre of gravity (&sect;4.2: 'to decelerate
the fuselage to 8.5 m/s takes about 0.064 seconds'). Gear of each published statement: relief valve and crash
tube = nose gear; emergency valve and 'no bottoming at 6.0 m/s' = main gear (fig. 4.3a); the 6.0 m/s crush is
reached 'due to a combination of tire bottoming and the steep gas spring', so the nose tyre bottoms at 6 m/s.</p>
<h4>Not in seed 004 (the strut data are in the user subroutine UFRC10, the tyre data in TIRE)</h4>
<ul>
<li>main oleos designed for the heaviest version (9100 kg): 60 bar static at 65 % of a 0.35 m stroke
(seed 000 &sect;5.5), compression ratio 4, n = 1.35 (separator: almost adiabatic, seed 004 &sect;2.2), orifice
for 300 bar at a closing speed of 4 m/s/1.282, extension area 30 %;</li>
<li>nose oleo: stroke 0.40 m (the deck bound), 50 bar static at 65 % (a larger piston than the main oleos:
the nose has to take the kinetic energy of its 2160 kg effective mass, 1/(1/M + x<sub>nose</sub><sup>2</sup>/J), on its own,
because the main gear sits near the centre of percussion of the nose point), compression ratio 5 (the steep
end of the gas curve, &sect;4.2), main orifice shaped by a <b>metering pin</b> with the constant-load law below
(design load = the 130 kN crash-tube load, not fitted), its full-extension area <b>calibrated</b>: 144.5 bar at a
closing speed of 4 m/s (a<sub>0</sub> = 159 mm<sup>2</sup>, 256 mm<sup>2</sup> at full stroke), fitted to the one
number 'nearly 10 mm' of crush at 6 m/s; all other results, the 11 m/s crush included, are predictions;</li>
<li>tyres: linear stiffness from the ESDU slope of seed 002 eq. 2, <code>2.4 (p0 + 0.08 pr) sqrt(W D)</code>,
widths 0.17/0.21 m, pressures 7/11 bar (5.4e5 and 1.07e6 N/m per tyre), bottoming at 75 % of a section height
of 0.9 W (nose 61.7 kN, main 152 kN per tyre), rim stiffness 5e6 N/m per tyre (seed 004 &sect;3.3 law). The main
tyre must carry the main gear load of the emergency-valve pressure without bottoming at 6 m/s
(2 x A x 230 bar / 1.282 = 244 kN plus the unsprung inertia), which 8 bar (bottoming at 220 kN) did not;</li>
<li>crash tube elastic stiffness 5e7 N/m, oil density 850 kg/m<sup>3</sup>, Cd 0.7, bulk modulus 1.5 GPa.</li>
</ul>
<h4>Nose metering pin: constant-load law (design rule)</h4>
<p>Seed 004 &sect;4.2 asks two things of the nose gear that pull the orifice in opposite directions: at 6 m/s the
strut must absorb about 40 kJ in 0.40 m with P1 - P2 below the 170 bar of PRESSCU (relief closed) and the force
below 130 kN except for 'nearly 10 mm' of crush at the end; at 11 m/s the same strut must let the crash tube crush
only 65 mm before the fuselage is down to 8.5 m/s. Measured sensitivities (+10 % orifice area in one band of stroke,
everything else as with the former fixed orifice) show that the two cases depend on different parts of the stroke:</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>+10 % area over the stroke band</th><th>0 - 0.1 m</th><th>0.1 - 0.2 m</th><th>0.2 - 0.3 m</th><th>0.3 - 0.4 m</th></tr>
<tr><td>6 m/s crush</td><td>+5.1 mm</td><td>+5.0 mm</td><td>+3.7 mm</td><td>+1.4 mm</td></tr>
<tr><td>11 m/s crush at 8.5 m/s</td><td>-2.1 mm</td><td>+0.3 mm</td><td>+0.1 mm</td><td>-5.1 mm</td></tr>
</table>
<p>At 6 m/s (and 4 m/s) the strut reaches the last quarter of its stroke slowly (below 3.7 m/s), so the area there
costs little energy; at 11 m/s the strut runs into that quarter at 4 - 9 m/s with its force held at 130 kN by the
crash tube, while the gas pressure rises and closes the relief valve (P1 - P2 = 130 kN/A - P2 falls below 170 bar),
so the main orifice alone sets how fast the strut can stroke and how much is left for the tube. A fixed orifice
cannot serve both; a metering pin, the standard way of shaping an oleo's orifice along the stroke (seed 003 slides
'Telescopic landing gear': orifice plate and metering pin, and 'velocity squared damping, variable area orifice'),
can. The design rule for the pin profile is the classical flat-load one of oleo design practice (not spelled out in the seeds): choose the area so that the strut load
gas force + hydraulic force equals a design load at a design closing speed. Here the design case is the crash:
the nose gear, limited to 130 kN on a 2160 kg effective mass, slows the fuselage by only about 60 m/s<sup>2</sup>
(11 to 8.5 m/s before fuselage contact), so the design closing speed is constant, and the design load is the load
the strut must not exceed, the crash-tube load F<sub>L</sub> = 130 kN. With the hydraulic force of seed 002 eq. 11,
F<sub>h</sub> = rho A<sup>3</sup> v<sup>2</sup>/(2 Cd<sup>2</sup> a<sup>2</sup>), constant v and
F<sub>h</sub> = F<sub>L</sub> - F<sub>g</sub>(s):</p>
<pre>  a(s) = a0*sqrt((F_L - Fg(0))/(F_L - Fg(s))),   Fg(s) = A*(P0*(V0/(V0 - A*s))^n - pAtm)</pre>
<p>(<code>NH90PartialLanding.noseMeteringPinAreas</code>, 21 points, linear interpolation; the area grows by 1 % to
0.1 m, 4 % to 0.2 m, 11 % to 0.3 m and 61 % to 0.40 m, where the gas force is 83 kN). The pin leaves only its scale
a<sub>0</sub> free, which is calibrated on the one number as before (6 m/s crush); F<sub>L</sub> is the deck's
130 kN (120 kN would give 65.6 mm at 11 m/s instead of 66.9 mm: the result does not hang on it). The NFH strut
has the same pin (commonality of the two versions, &sect;2.1). The 6 m/s P1 - P2 peak is 168.5 bar, 1.5 bar under
the relief cracking pressure: the valve is meant to open only beyond the 6 m/s emergency case, so a design
with the 6 m/s damping just under PRESSCU is what &sect;4.2 describes, but the margin is small.</p>
<h4>Other formulations measured (each with the 6 m/s crush recalibrated to 10 mm unless said)</h4>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>formulation</th><th>6 m/s crush</th><th>6 m/s max P1 - P2</th><th>11 m/s crush at 8.5 m/s</th></tr>
<tr><td>fixed orifice, 133 bar at 4 m/s (the former formulation)</td><td>10.2 mm</td><td>164 bar</td><td>75.5 mm</td></tr>
<tr><td>fixed orifice, other nose static pressures, orifices and nose tyre pressures (former table)</td><td>10.4 - 14 mm</td><td>164 - 170 bar</td><td>62 - 77 mm, each time one of the 6 m/s statements lost</td></tr>
<tr><td>metering pin with the area decreasing linearly along the stroke, +-10 % / +-20 %</td><td>10.2 / 9.9 mm</td><td>158 / 155 bar</td><td>78.2 / 81.7 mm</td></tr>
<tr><td>flat-load pin designed on the 6 m/s landing (decelerating closing speed)</td><td colspan=\"3\">its area falls from 167 to 134 mm<sup>2</sup> between 0.2 and 0.38 m: the decreasing kind of the row above</td></tr>
<tr><td>area increasing linearly along the stroke, +-10 % / +-20 %</td><td>10.1 / 10.1 mm</td><td>169.3 / 172.3 bar (relief opens)</td><td>72.3 / 70.3 mm</td></tr>
<tr><td>area increasing linearly over the last quarter only, to 1.4 times (a second free number)</td><td>10.0 mm</td><td>166 bar</td><td>66.2 mm</td></tr>
<tr><td>bearing friction 5 kN, not recalibrated</td><td>0.1 mm</td><td>161 bar</td><td>89.2 mm (friction takes part of the 130 kN)</td></tr>
<tr><td>seal friction 5 % of A (P1 - pAtm), not recalibrated</td><td>2.6 mm</td><td>160 bar</td><td>93.2 mm</td></tr>
<tr><td>rigid-plastic crash tube as the deck's friction element (2e8 N/m, same overstress)</td><td>10.1 mm</td><td>165 bar</td><td>77.0 mm</td></tr>
<tr><td>relief valve poppet lag 1 ms / 3 ms</td><td>unchanged</td><td>unchanged</td><td>74.5 / 74.8 mm</td></tr>
<tr><td>relief valve reseating 10 / 20 / 30 bar below the PRESSCU curve (hysteresis, not in the deck)</td><td>unchanged</td><td>unchanged</td><td>71.4 / 68.5 / 63.6 mm</td></tr>
<tr><td>steeper nose gas spring, compression ratio 6 / 8 / 10</td><td>10.2 / 10.1 / 9.9 mm</td><td>164 / 162 / 167 bar</td><td>78.7 / 82.3 / 86.7 mm</td></tr>
<tr><td><b>constant-load metering pin, F<sub>L</sub> = 130 kN (chosen)</b></td><td><b>10.05 mm</b></td><td>168.5 bar</td><td><b>66.9 mm</b></td></tr>
</table>
<p>A velocity-dependent discharge coefficient does not separate the cases: the orifice Reynolds number
(14 mm orifice, jet speed sqrt(2 dp/rho) = 110 - 240 m/s, MIL-PRF-5606 about 1.4e-5 m<sup>2</sup>/s) is 1e5 - 2.4e5 in
both landings, where the Cd of a sharp-edged orifice is constant; cavitation choking at the highest pressure drops
would lower the flow at 11 m/s and raise the crush. The recoil areas do not act in compression ('P3 equal to P1,
the recoil orifice area is very large', &sect;4.1). Relief-valve hysteresis would work too, but PRESSCU gives one
curve and the reseat pressure would be a second fitted number; the metering pin needs none.</p>
<h4>Remaining differences</h4>
<p>The time to 8.5 m/s is 0.058 s (published about 0.064 s): it is set by the 130 kN crash load and the main gear
at the emergency-valve pressure, and the crush is taken at that moment (the nose strut has 0.388 m of stroke and
the tyres 0.117 m of deflection then). At 6 m/s our nose strut touches its 0.40 m stop (0.4005 m) while the tyres
bottom, and the stop carries part of the 130 kN; table 4.1 permits shock-absorber or tyre bottoming at 6 m/s, not
both at once. A steeper gas spring avoids the stop (compression ratio 10: 0.392 m) but raises the 11 m/s crush
(table above); the UFRC10 gas data that would settle this are not in the seed.</p>
</html>"));
end NH90Data;
