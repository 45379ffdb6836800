within LandingGear;
package Units "SI units with the display units engineers use (bar, psi, km/h, degC, kN, mm, L/min)"
  extends LandingGear.Icons.UnitsPackage;

  // Mechanics
  type Time = Real (final quantity="Time", final unit="s");
  type Frequency = Real (final quantity="Frequency", final unit="Hz");
  type AngularFrequency = Real (final quantity="AngularFrequency", final unit="rad/s");
  type Length = Real (final quantity="Length", final unit="m", displayUnit="mm");
  type Position = Real (final quantity="Length", final unit="m", displayUnit="mm");
  type Distance = Real (final quantity="Length", final unit="m", min=0);
  type Area = Real (final quantity="Area", final unit="m2", displayUnit="cm2");
  type Volume = Real (final quantity="Volume", final unit="m3", displayUnit="l");
  type Velocity = Real (final quantity="Velocity", final unit="m/s", displayUnit="km/h");
  type Acceleration = Real (final quantity="Acceleration", final unit="m/s2");
  type Mass = Real (final quantity="Mass", final unit="kg", min=0);
  type Force = Real (final quantity="Force", final unit="N", displayUnit="kN");
  type Pressure = Real (final quantity="Pressure", final unit="Pa", displayUnit="bar", nominal=1e5);
  type PressureDifference = Real (final quantity="Pressure", final unit="Pa", displayUnit="bar", nominal=1e5);
  type AbsolutePressure = Real (final quantity="Pressure", final unit="Pa", displayUnit="bar", min=0, nominal=1e5);
  type PressurePsi = Real (final quantity="Pressure", final unit="Pa", displayUnit="psi", nominal=1e7)
    "Pressure shown in psi (aircraft hydraulic supply and brake pressures)";
  type TranslationalSpringConstant = Real (final quantity="TranslationalSpringConstant", final unit="N/m");
  type TranslationalDampingConstant = Real (final quantity="TranslationalDampingConstant", final unit="N.s/m");
  type Angle = Real (final quantity="Angle", final unit="rad", displayUnit="deg");
  type AngularVelocity = Real (final quantity="AngularVelocity", final unit="rad/s", displayUnit="rev/min");
  type AngularAcceleration = Real (final quantity="AngularAcceleration", final unit="rad/s2");
  type Torque = Real (final quantity="Torque", final unit="N.m");
  type Inertia = Real (final quantity="MomentOfInertia", final unit="kg.m2", min=0);
  type RotationalSpringConstant = Real (final quantity="RotationalSpringConstant", final unit="N.m/rad");
  type RotationalDampingConstant = Real (final quantity="RotationalDampingConstant", final unit="N.m.s/rad");
  type Power = Real (final quantity="Power", final unit="W", displayUnit="kW");
  type Energy = Real (final quantity="Energy", final unit="J", displayUnit="kJ");
  type Density = Real (final quantity="Density", final unit="kg/m3", displayUnit="g/cm3", min=0);

  // Hydraulics
  type VolumeFlowRate = Real (final quantity="VolumeFlowRate", final unit="m3/s", displayUnit="l/min");
  type BulkModulus = Real (final quantity="Pressure", final unit="Pa", displayUnit="bar", min=0, nominal=1e9);
  type DynamicViscosity = Real (final quantity="DynamicViscosity", final unit="Pa.s", min=0);
  type KinematicViscosity = Real (final quantity="KinematicViscosity", final unit="m2/s", displayUnit="mm2/s", min=0);
  type HydraulicConductance = Real (final quantity="HydraulicConductance", final unit="m3/(s.Pa)");
  type HydraulicResistance = Real (final quantity="HydraulicResistance", final unit="Pa.s/m3");
  type HydraulicInertance = Real (final quantity="HydraulicInertance", final unit="kg/m4");

  // Thermal
  type Temperature = Real (final quantity="ThermodynamicTemperature", final unit="K", displayUnit="degC",
    min=0, start=288.15, nominal=300);
  type TemperatureDifference = Real (final quantity="ThermodynamicTemperature", final unit="K");
  type HeatFlowRate = Real (final quantity="Power", final unit="W", displayUnit="kW");
  type HeatCapacity = Real (final quantity="HeatCapacity", final unit="J/K");
  type SpecificHeatCapacity = Real (final quantity="SpecificHeatCapacity", final unit="J/(kg.K)");
  type ThermalConductance = Real (final quantity="ThermalConductance", final unit="W/K");
  type ThermalConductivity = Real (final quantity="ThermalConductivity", final unit="W/(m.K)");
  type CoefficientOfHeatTransfer = Real (final quantity="CoefficientOfHeatTransfer", final unit="W/(m2.K)");
  type Emissivity = Real (final quantity="Emissivity", final unit="1", min=0, max=1);

  // Dimensionless
  type DimensionlessRatio = Real (final quantity="DimensionlessRatio", final unit="1");
  type FrictionCoefficient = Real (final quantity="FrictionCoefficient", final unit="1", min=0);
  type SlipRatio = Real (final quantity="SlipRatio", final unit="1");
  type PolytropicExponent = Real (final quantity="PolytropicExponent", final unit="1", min=1);
  type DampingRatio = Real (final quantity="DampingRatio", final unit="1", min=0);
  type LoadFactor = Real (final quantity="LoadFactor", final unit="1");

  package Conversions "Conversions from the non-SI units engineers quote into SI"
    extends LandingGear.Icons.Package;
    constant Pressure psi = 6894.757293168 "1 psi in Pa";
    constant Pressure bar = 1e5 "1 bar in Pa";
    constant Velocity kmh = 1/3.6 "1 km/h in m/s";
    constant VolumeFlowRate litrePerMinute = 1e-3/60 "1 L/min in m3/s";
    constant Temperature degC0 = 273.15 "0 degC in K";
    constant AngularVelocity rpm = 2*3.14159265358979323846/60 "1 rev/min in rad/s";
    constant Length inch = 0.0254 "1 in in m";
    constant Force lbf = 4.4482216152605 "1 lbf in N";
    constant Velocity knot = 1852/3600 "1 kn in m/s";

    function from_psi "Pressure in psi to Pa"
      extends LandingGear.Icons.Function;
      input Real p_psi "pressure [psi]";
      output Pressure p "pressure [Pa]";
    algorithm
      p := p_psi*psi;
      annotation (Documentation(info="<html><p>1 psi = 6894.757 Pa.</p></html>"));
    end from_psi;

    function from_bar "Pressure in bar to Pa"
      extends LandingGear.Icons.Function;
      input Real p_bar "pressure [bar]";
      output Pressure p "pressure [Pa]";
    algorithm
      p := p_bar*bar;
      annotation (Documentation(info="<html><p>1 bar = 1e5 Pa.</p></html>"));
    end from_bar;

    function from_kmh "Speed in km/h to m/s"
      extends LandingGear.Icons.Function;
      input Real v_kmh "speed [km/h]";
      output Velocity v "speed [m/s]";
    algorithm
      v := v_kmh*kmh;
      annotation (Documentation(info="<html><p>1 km/h = 1/3.6 m/s.</p></html>"));
    end from_kmh;

    function from_degC "Temperature in degC to K"
      extends LandingGear.Icons.Function;
      input Real T_degC "temperature [degC]";
      output Temperature T "temperature [K]";
    algorithm
      T := T_degC + degC0;
      annotation (Documentation(info="<html><p>T[K] = T[degC] + 273.15.</p></html>"));
    end from_degC;

    function from_Lpmin "Volume flow in L/min to m3/s"
      extends LandingGear.Icons.Function;
      input Real q_Lpmin "volume flow [L/min]";
      output VolumeFlowRate q "volume flow [m3/s]";
    algorithm
      q := q_Lpmin*litrePerMinute;
      annotation (Documentation(info="<html><p>1 L/min = 1.6667e-5 m3/s.</p></html>"));
    end from_Lpmin;

    annotation (Documentation(info="<html><p>Constants and functions that turn the units quoted in
the seeds (psi, bar, km/h, degC, L/min, in, lbf, kn) into SI. Use them in parameter defaults, e.g.
<code>parameter Units.Pressure pSupply = Units.Conversions.from_psi(3000)</code>.</p></html>"));
  end Conversions;

  annotation (Documentation(info="<html>
<p>Real types with SI units (the <code>unit</code> attribute, always final) and the display units
engineers use for them (<code>displayUnit</code>: bar and psi for pressure, km/h for speed,
degC for temperature, kN for force, mm for stroke, l/min for flow). Every parameter and variable with
a physical meaning in the library uses one of these types, so OMEdit shows and converts units.</p>
</html>"));
end Units;
