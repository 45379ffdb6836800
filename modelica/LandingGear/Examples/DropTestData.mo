within LandingGear.Examples;
record DropTestData "Parameters of the seed 000 two-body drop test that the lecture notes leave open"
  extends LandingGear.Icons.Record;
  // Masses (open): one main gear of a 9 t class regional aircraft
  parameter LandingGear.Units.Mass gearMass = 120 "unsprung mass m (wheel, tyre, brake, piston)";
  // Lift (seed 000 eq. 5.9-5.10; open values chosen so that lift falls to 1/3 of the weight, eq. 5.6)
  parameter Boolean liftFromTrajectory = true "lift from the angle of attack (seed 000 eq. 5.10)";
  parameter LandingGear.Units.Velocity forwardSpeed = 60 "forward speed at touchdown";
  parameter LandingGear.Units.Angle pitchAngle = 3.05/(2*60) "pitch attitude: lift ratio 1/3 at zero sink for 3.05 m/s";
  // Shock absorber (open): designed for a static stroke of about 65 % of the stroke (seed 000 5.5)
  parameter LandingGear.Units.Length strokeMax = 0.35 "structural stroke";
  parameter LandingGear.Units.Area pistonArea = 5.0e-3 "piston area (80 mm piston)";
  parameter LandingGear.Units.AbsolutePressure gasPressureExtended = 29e5 "gas pressure at full extension";
  parameter LandingGear.Units.Volume gasVolumeExtended = 2.1e-3 "gas volume at full extension (compression ratio 6 at full stroke)";
  parameter LandingGear.Units.PolytropicExponent polytropicExponent = 1.3 "polytropic exponent (seed 000: 1.3-1.4)";
  parameter LandingGear.Units.Area mainOrificeArea = 1.2e-4 "main orifice area (about 12 mm diameter)";
  parameter LandingGear.Units.Area mainOrificeAreaExtension = 0.4e-4 "effective orifice area in extension (recoil damping)";
  parameter LandingGear.Units.Volume oilVolume = 1.5e-3 "oil volume of the lower chamber";
  parameter Real dischargeCoefficient = 0.7 "orifice discharge coefficient";
  parameter LandingGear.Units.Density oilDensity = 850 "hydraulic oil density";
  // Tyre (open): 30 x 9.5 class, linear with bottoming (seed 004 tyre model)
  parameter LandingGear.Units.Length tyreRadius = 0.38 "unloaded tyre radius";
  parameter LandingGear.Units.TranslationalSpringConstant tyreStiffness = 1.2e6 "tyre stiffness";
  parameter LandingGear.Units.Length tyreBottomingDeflection = 0.11 "deflection at bottoming";
  parameter LandingGear.Units.TranslationalSpringConstant rimStiffness = 2e7 "stiffness after bottoming";
  annotation (Documentation(info="<html>
<p>Data of <code>DropTest</code>. Seed 000 &sect;5.6-5.8 gives the method (eq. 5.1-5.10) but no numbers
apart from the usual ranges, so the values are a plausible single main gear of a 9 t class regional
aircraft: 4000 kg on the strut (<code>aircraftMass</code> of the example), 120 kg unsprung; a strut
with 0.35 m stroke whose static position under the weight is about 65 % of the stroke (seed 000
&sect;5.5: 60-70 %), gas compression ratio 6 at full stroke, polytropic exponent 1.3 (seed 000: 1.3-1.4),
an orifice sized for a load factor near 3 at the 3.05 m/s (10 ft/s, seed 003) design sink speed, and a
tyre of 1.2 MN/m. The lift follows the trajectory (eq. 5.10) with a pitch attitude that makes it fall
from the weight to one third of it when the sink speed is zero, the assumption of eq. 5.6.</p>
</html>"));
end DropTestData;
