within LandingGear.Hydraulic;
record OilProperties "Hydraulic fluid properties (default: MIL-H-5606 at about 40 degC)"
  extends LandingGear.Icons.Record;
  parameter LandingGear.Units.Density rho = 850 "density";
  parameter LandingGear.Units.BulkModulus beta = 1.5e9 "isothermal bulk modulus of the air-free oil";
  parameter LandingGear.Units.KinematicViscosity nu = 1.4e-5 "kinematic viscosity";
  annotation (Documentation(info="<html><p>One record for the oil that every hydraulic component
takes as <code>parameter Hydraulic.OilProperties oil</code>. Defaults are those of MIL-H-5606
(aircraft hydraulic fluid, the oil of the shock absorbers and brake circuits in the seeds):
&rho; = 850 kg/m3, &beta; = 1.5e9 Pa, &nu; = 1.4e-5 m2/s. Change them with a modifier, e.g.
<code>oil(beta=1.2e9)</code>.</p></html>"));
end OilProperties;
