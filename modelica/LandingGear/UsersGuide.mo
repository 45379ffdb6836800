within LandingGear;
package UsersGuide "User's guide: conventions, references, release notes"
  extends LandingGear.Icons.Information;

  class Conventions "Conventions: package layout, sign conventions, units, connector pairs"
    extends LandingGear.Icons.Information;
    annotation (Documentation(info="<html>
<h4>Package layout</h4>
<p>The domain packages are laid out as the packages of the Modelica Standard Library
(<code>Modelica.Mechanics.Translational</code>, <code>Modelica.Thermal.HeatTransfer</code>):</p>
<table border=\"1\" cellpadding=\"3\">
<tr><th>sub-package</th><th>contents</th></tr>
<tr><td><code>Components</code></td><td>the elements of the domain: storage, resistance, transmission, valves, bodies</td></tr>
<tr><td><code>Sources</code></td><td>prescribed efforts or flows (fixed or from a signal)</td></tr>
<tr><td><code>Sensors</code></td><td>ideal measurements that draw no power</td></tr>
<tr><td><code>Interfaces</code></td><td>the connectors of the domain and the partial models that declare them</td></tr>
<tr><td><code>BaseClasses</code></td><td>other partial models the components extend (not for use in a diagram)</td></tr>
</table>
<p>with <code>Hydraulic</code>, <code>Mechanical.Translational</code>, <code>Mechanical.Rotational</code>,
<code>Thermal</code> and <code>Control</code> (signal blocks: <code>Components</code>, <code>Sources</code>,
<code>Interfaces</code> with the signal connectors <code>RealInput</code>, <code>RealOutput</code>, ...).
<code>BondGraph.Interfaces</code> holds the bond port. The landing-gear packages (<code>ShockAbsorbers</code>,
<code>Tyres</code>, <code>Brakes</code>, <code>BrakeHydraulics</code>, <code>Controllers</code>,
<code>Steering</code>, <code>Retraction</code>, <code>Airframe</code>) are built from them. A class name does
not repeat the name of its package (the renames of version 0.2.0 are listed in
<a href=\"modelica://LandingGear.UsersGuide.ReleaseNotes\">ReleaseNotes</a>).</p>

<h4>Connectors and their power pairs</h4>
<p>Every physical connector carries an effort (potential variable) and a flow (flow variable) whose
product is the power that enters the component through it. Flow variables are positive when they
enter the component. The filled (<code>_a</code>) and hollow (<code>_b</code>) variants of a connector
are the same connector drawn differently (MSL style); a component with two ports names them
<code>port_a</code>/<code>port_b</code> or <code>flange_a</code>/<code>flange_b</code>.</p>
<table border=\"1\" cellpadding=\"3\">
<tr><th>domain</th><th>connectors</th><th>effort</th><th>flow</th><th>power into the component</th></tr>
<tr><td>hydraulic</td><td><code>Hydraulic.Interfaces.Port</code>, <code>Port_a</code>, <code>Port_b</code></td>
<td>pressure <code>p</code> [Pa] (absolute)</td><td>volume flow <code>q</code> [m3/s]</td><td><code>p*q</code></td></tr>
<tr><td>translational</td><td><code>Mechanical.Translational.Interfaces.Flange</code>, <code>Flange_a</code>, <code>Flange_b</code></td>
<td>position <code>s</code> [m]</td><td>cut force <code>f</code> [N], along +s on the component</td><td><code>f*der(s)</code></td></tr>
<tr><td>rotational</td><td><code>Mechanical.Rotational.Interfaces.Flange</code>, <code>Flange_a</code>, <code>Flange_b</code></td>
<td>angle <code>phi</code> [rad]</td><td>cut torque <code>tau</code> [N.m]</td><td><code>tau*der(phi)</code></td></tr>
<tr><td>thermal</td><td><code>Thermal.Interfaces.HeatPort</code>, <code>HeatPort_a</code>, <code>HeatPort_b</code></td>
<td>temperature <code>T</code> [K]</td><td>heat flow <code>Q_flow</code> [W]</td><td><code>Q_flow</code> (the flow is the power)</td></tr>
<tr><td>bond graph</td><td><code>BondGraph.Interfaces.BondPort</code></td>
<td>effort <code>e</code></td><td>flow <code>f</code></td><td><code>e*f</code> (half-arrow in the direction of positive power)</td></tr>
<tr><td>signals</td><td><code>Control.Interfaces.RealInput</code>, <code>RealOutput</code>, <code>BooleanInput</code>, ...</td>
<td colspan=\"3\">causal, no power</td></tr>
</table>
<p>The bond-graph adapters (<code>BondGraph.HydraulicAdapter</code>, <code>TranslationalAdapter</code>,
<code>RotationalAdapter</code>, <code>ThermalAdapter</code>) map each pair onto a bond with the same
power.</p>

<h4>Sign conventions</h4>
<ul>
<li>Vertical motion (<code>Airframe.Vertical</code>, <code>ShockAbsorbers</code>, <code>Tyres.Vertical</code>):
positions and speeds up positive; a sink speed is a negative <code>v_start</code>.
Strut stroke and tyre deflection are positive in compression.</li>
<li>Longitudinal motion (<code>Airframe.Longitudinal</code>, <code>Tyres.WheelContact</code>): ground speed
forward positive; slip ratio <code>s = (V - omega*R)/V</code> (seed 001 eq. 1, seed 002 eq. 4,
seed 000 eq. 5.22), positive when braking, 1 for a locked wheel.</li>
<li>Friction, brake and heat flows: a dissipated power leaves through the optional heat port
(<code>Thermal.Interfaces.PartialConditionalHeatPort</code>) as a negative <code>Q_flow</code> of the
component, i.e. a heat flow into the thermal network.</li>
<li>Hydraulic pressures are absolute; the tank and the return line are sources of a fixed pressure.</li>
</ul>

<h4>Units and names</h4>
<p>All variables are SI (<code>LandingGear.Units</code>, each type with the display unit engineers use:
bar, psi, km/h, degC, kN, mm, l/min); <code>Units.Conversions</code> converts quoted values
(<code>from_psi</code>, <code>from_kmh</code>, ...). Parameters of generic signal blocks and bond-graph
elements take the unit of the signal they are used with. Start values and qualifiers are written with an
underscore, as in the MSL: <code>s_start</code>, <code>v_start</code>, <code>phi_start</code>,
<code>T_start</code>, <code>p_start</code>, natural frequency <code>w_n</code> and <code>f_n</code>.</p>
<p>Equations are cited as <i>seed 00x eq. n</i>; the seeds are listed in
<a href=\"modelica://LandingGear.UsersGuide.References\">References</a>.</p>
</html>"));
  end Conventions;

  class References "References: the five seed documents the library cites as seed 000 ... seed 004"
    extends LandingGear.Icons.Information;
    annotation (Documentation(info="<html>
<p>The classes cite equations, figures and tables of five documents, the seeds of the project, as
<i>seed 000</i> ... <i>seed 004</i>. Authors are given as far as the copies the project holds state
them.</p>
<table border=\"1\" cellpadding=\"3\">
<tr><th>cited as</th><th>reference</th><th>used for</th></tr>
<tr><td>seed 000</td><td>P. Astori (contact): <i>Numerical Models for Aircraft Systems</i>, lecture notes,
version 2009, chapter 5 <i>Landing gear system</i>. Politecnico di Milano, Dipartimento di Ingegneria
Aerospaziale, Milan, Italy (free for educational use).</td>
<td>shock-absorber efficiency and stroke estimate (eq. 5.1-5.7), two-mass drop test (eq. 5.8-5.10),
tyre models (eq. 5.12, 5.22-5.25), retraction and steering (§5.3, fig. 5.6, 5.8), wet runway (§5.14),
braking and pilot braking (5.16, eq. 5.28): <code>ShockAbsorbers</code>, <code>Examples.DropTest</code>,
<code>Tyres.Sideslip</code>, <code>Tyres.WetRunway</code>, <code>Retraction</code>, <code>Steering</code>,
<code>Controllers.PilotBraking</code>, <code>Controllers.BrakingEfficiency</code></td></tr>
<tr><td>seed 001</td><td><i>Aircraft anti-skid system modeling and simulation during landing runway path using
Simcenter Amesim&reg; and Bond Graphs for failure condition performance evaluation</i>, paper (authors not
stated in the project's copy; its reference data are those of Kiametis-Filho, its ref. [1]).</td>
<td>anti-skid landing of a 13.5 t business jet with four braked wheels, Burckhardt friction law (eq. 2),
aircraft (eq. 3-5), servo-valve brake channel, bond-graph model (§4): <code>Examples.AntiSkidLanding</code>,
<code>Examples.AntiSkidLandingBondGraph</code>, <code>BrakeHydraulics</code>, <code>Controllers.AntiSkid</code></td></tr>
<tr><td>seed 002</td><td><i>Analysis of the influence of braking control laws on gear walk</i>, journal paper
(the copy is headed &quot;2004.&quot;; authors not stated in the project's copy).</td>
<td>half-axle main gear, magic-formula friction (eq. 1, 5a-5c), ESDU tyre (eq. 2-3), deceleration,
reference-speed PBM and PBM + fuzzy braking laws (eq. 13-18, Table 2), servo valve and brake line
(eq. 19-22): <code>Examples.GearWalkBraking</code>, <code>Controllers.BrakingLaws</code>,
<code>Airframe.GearLeg</code></td></tr>
<tr><td>seed 003</td><td><i>AE 407 &ndash; Modelling and Simulation: Landing Gear</i>, course slides
(institution not stated in the project's copy).</td>
<td>oleo-strut nonlinearities, gear walk / chatter / squeal, trailing-wheel shimmy model with
straight-tangent tyre: <code>Airframe.NoseGear</code>, <code>Tyres.Lateral</code>,
<code>Examples.NoseGearShimmy</code>, <code>Tyres.RunwayProfile</code></td></tr>
<tr><td>seed 004</td><td><i>Development of a helicopter landing gear simulation model in DADS</i>, report on
the NH90 landing gear developed at DAF Special Products (authors not stated in the project's copy).</td>
<td>NH90 shock absorbers with emergency valve and crash tube, tyre with bottoming, hard and crash
landings: <code>Examples.NH90HardLanding</code>, <code>Examples.NH90CrashLanding</code>,
<code>ShockAbsorbers.CrashTube</code></td></tr>
</table>
<p>The published values the examples are checked against are in
<code>python/landinggear/data/cases/*.toml</code> (<code>landinggear validate</code>).</p>
</html>"));
  end References;

  class ReleaseNotes "Release notes"
    extends LandingGear.Icons.Information;
    annotation (Documentation(info="<html>
<h4>Version 0.2.0</h4>
<p>The library is laid out as the Modelica Standard Library (see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">Conventions</a>): the domain packages have
<code>Components</code>, <code>Sources</code>, <code>Sensors</code>, <code>Interfaces</code> and
<code>BaseClasses</code> sub-packages; the top-level <code>Interfaces</code> package is gone (its
packages are the domains' <code>Interfaces</code>); names that repeated their package are shorter;
parameter names follow one convention (<code>w_n</code>, <code>v_start</code>); the runway enumeration
has one literal for ice (<code>icy</code> is gone; it gave the same results as <code>ice</code>).
Models of 0.1.0 convert with the conversion script
<code>Resources/Scripts/Conversion/ConvertLandingGear_from_0.1.0_to_0.2.0.mos</code>, referenced by the
<code>conversion</code> annotation of the library (MLS 18.8). The renames (old name, new name):</p>
<!-- relayout:begin -->
<table border=\"1\" cellpadding=\"2\">
<tr><th>0.1.0</th><th>0.2.0</th></tr>
<tr><td>Interfaces.Hydraulic</td><td>Hydraulic.Interfaces</td></tr>
<tr><td>Interfaces.Hydraulic.PortA</td><td>Hydraulic.Interfaces.Port_a</td></tr>
<tr><td>Interfaces.Hydraulic.PortB</td><td>Hydraulic.Interfaces.Port_b</td></tr>
<tr><td>Interfaces.Translational</td><td>Mechanical.Translational.Interfaces</td></tr>
<tr><td>Interfaces.Rotational</td><td>Mechanical.Rotational.Interfaces</td></tr>
<tr><td>Interfaces.Thermal</td><td>Thermal.Interfaces</td></tr>
<tr><td>Interfaces.Signals</td><td>Control.Interfaces</td></tr>
<tr><td>Interfaces.BondGraph</td><td>BondGraph.Interfaces</td></tr>
<tr><td>Hydraulic.PressureSource</td><td>Hydraulic.Sources.PressureSource</td></tr>
<tr><td>Hydraulic.FlowSource</td><td>Hydraulic.Sources.FlowSource</td></tr>
<tr><td>Hydraulic.Tank</td><td>Hydraulic.Sources.Tank</td></tr>
<tr><td>Hydraulic.PressureSensor</td><td>Hydraulic.Sensors.PressureSensor</td></tr>
<tr><td>Hydraulic.FlowSensor</td><td>Hydraulic.Sensors.FlowSensor</td></tr>
<tr><td>Hydraulic.Volume</td><td>Hydraulic.Components.Volume</td></tr>
<tr><td>Hydraulic.Orifice</td><td>Hydraulic.Components.Orifice</td></tr>
<tr><td>Hydraulic.VariableOrifice</td><td>Hydraulic.Components.VariableOrifice</td></tr>
<tr><td>Hydraulic.LaminarResistance</td><td>Hydraulic.Components.LaminarResistance</td></tr>
<tr><td>Hydraulic.Line</td><td>Hydraulic.Components.Line</td></tr>
<tr><td>Hydraulic.CheckValve</td><td>Hydraulic.Components.CheckValve</td></tr>
<tr><td>Hydraulic.ReliefValve</td><td>Hydraulic.Components.ReliefValve</td></tr>
<tr><td>Hydraulic.ServoValve3Way</td><td>Hydraulic.Components.ServoValve3Way</td></tr>
<tr><td>Hydraulic.SingleActingActuator</td><td>Hydraulic.Components.SingleActingActuator</td></tr>
<tr><td>Hydraulic.DoubleActingActuator</td><td>Hydraulic.Components.DoubleActingActuator</td></tr>
<tr><td>Hydraulic.SelectorValve</td><td>Hydraulic.Components.SelectorValve</td></tr>
<tr><td>Hydraulic.GasAccumulator</td><td>Hydraulic.Components.GasAccumulator</td></tr>
<tr><td>Mechanical.Translational.Mass</td><td>Mechanical.Translational.Components.Mass</td></tr>
<tr><td>Mechanical.Translational.Spring</td><td>Mechanical.Translational.Components.Spring</td></tr>
<tr><td>Mechanical.Translational.Damper</td><td>Mechanical.Translational.Components.Damper</td></tr>
<tr><td>Mechanical.Translational.SpringDamper</td><td>Mechanical.Translational.Components.SpringDamper</td></tr>
<tr><td>Mechanical.Translational.Fixed</td><td>Mechanical.Translational.Components.Fixed</td></tr>
<tr><td>Mechanical.Translational.ElastoGap</td><td>Mechanical.Translational.Components.ElastoGap</td></tr>
<tr><td>Mechanical.Translational.MassWithStops</td><td>Mechanical.Translational.Components.MassWithStops</td></tr>
<tr><td>Mechanical.Translational.MassWithFriction</td><td>Mechanical.Translational.Components.MassWithFriction</td></tr>
<tr><td>Mechanical.Translational.CoulombFriction</td><td>Mechanical.Translational.Components.CoulombFriction</td></tr>
<tr><td>Mechanical.Translational.Force</td><td>Mechanical.Translational.Sources.Force</td></tr>
<tr><td>Mechanical.Translational.ConstantForce</td><td>Mechanical.Translational.Sources.ConstantForce</td></tr>
<tr><td>Mechanical.Translational.Position</td><td>Mechanical.Translational.Sources.Position</td></tr>
<tr><td>Mechanical.Translational.Speed</td><td>Mechanical.Translational.Sources.Speed</td></tr>
<tr><td>Mechanical.Translational.PositionSensor</td><td>Mechanical.Translational.Sensors.PositionSensor</td></tr>
<tr><td>Mechanical.Translational.SpeedSensor</td><td>Mechanical.Translational.Sensors.SpeedSensor</td></tr>
<tr><td>Mechanical.Translational.AccelerationSensor</td><td>Mechanical.Translational.Sensors.AccelerationSensor</td></tr>
<tr><td>Mechanical.Translational.ForceSensor</td><td>Mechanical.Translational.Sensors.ForceSensor</td></tr>
<tr><td>Mechanical.Rotational.Inertia</td><td>Mechanical.Rotational.Components.Inertia</td></tr>
<tr><td>Mechanical.Rotational.Spring</td><td>Mechanical.Rotational.Components.Spring</td></tr>
<tr><td>Mechanical.Rotational.Damper</td><td>Mechanical.Rotational.Components.Damper</td></tr>
<tr><td>Mechanical.Rotational.SpringDamper</td><td>Mechanical.Rotational.Components.SpringDamper</td></tr>
<tr><td>Mechanical.Rotational.TorsionFreePlay</td><td>Mechanical.Rotational.Components.TorsionFreePlay</td></tr>
<tr><td>Mechanical.Rotational.ShimmyDamper</td><td>Mechanical.Rotational.Components.ShimmyDamper</td></tr>
<tr><td>Mechanical.Rotational.Fixed</td><td>Mechanical.Rotational.Components.Fixed</td></tr>
<tr><td>Mechanical.Rotational.InertiaWithFriction</td><td>Mechanical.Rotational.Components.InertiaWithFriction</td></tr>
<tr><td>Mechanical.Rotational.BearingFriction</td><td>Mechanical.Rotational.Components.BearingFriction</td></tr>
<tr><td>Mechanical.Rotational.Clutch</td><td>Mechanical.Rotational.Components.Clutch</td></tr>
<tr><td>Mechanical.Rotational.IdealGear</td><td>Mechanical.Rotational.Components.IdealGear</td></tr>
<tr><td>Mechanical.Rotational.IdealRollingWheel</td><td>Mechanical.Rotational.Components.IdealRollingWheel</td></tr>
<tr><td>Mechanical.Rotational.IdealGearR2T</td><td>Mechanical.Rotational.Components.IdealGearR2T</td></tr>
<tr><td>Mechanical.Rotational.PartialFriction</td><td>Mechanical.Rotational.BaseClasses.PartialFriction</td></tr>
<tr><td>Mechanical.Rotational.Torque</td><td>Mechanical.Rotational.Sources.Torque</td></tr>
<tr><td>Mechanical.Rotational.ConstantTorque</td><td>Mechanical.Rotational.Sources.ConstantTorque</td></tr>
<tr><td>Mechanical.Rotational.Position</td><td>Mechanical.Rotational.Sources.Position</td></tr>
<tr><td>Mechanical.Rotational.Speed</td><td>Mechanical.Rotational.Sources.Speed</td></tr>
<tr><td>Mechanical.Rotational.AngleSensor</td><td>Mechanical.Rotational.Sensors.AngleSensor</td></tr>
<tr><td>Mechanical.Rotational.SpeedSensor</td><td>Mechanical.Rotational.Sensors.SpeedSensor</td></tr>
<tr><td>Mechanical.Rotational.TorqueSensor</td><td>Mechanical.Rotational.Sensors.TorqueSensor</td></tr>
<tr><td>Mechanical.Rotational.PowerSensor</td><td>Mechanical.Rotational.Sensors.PowerSensor</td></tr>
<tr><td>Thermal.HeatCapacitor</td><td>Thermal.Components.HeatCapacitor</td></tr>
<tr><td>Thermal.ThermalConductor</td><td>Thermal.Components.ThermalConductor</td></tr>
<tr><td>Thermal.Convection</td><td>Thermal.Components.Convection</td></tr>
<tr><td>Thermal.BodyRadiation</td><td>Thermal.Components.BodyRadiation</td></tr>
<tr><td>Thermal.FixedTemperature</td><td>Thermal.Sources.FixedTemperature</td></tr>
<tr><td>Thermal.PrescribedTemperature</td><td>Thermal.Sources.PrescribedTemperature</td></tr>
<tr><td>Thermal.FixedHeatFlow</td><td>Thermal.Sources.FixedHeatFlow</td></tr>
<tr><td>Thermal.PrescribedHeatFlow</td><td>Thermal.Sources.PrescribedHeatFlow</td></tr>
<tr><td>Thermal.TemperatureSensor</td><td>Thermal.Sensors.TemperatureSensor</td></tr>
<tr><td>Thermal.HeatFlowSensor</td><td>Thermal.Sensors.HeatFlowSensor</td></tr>
<tr><td>Control.Constant</td><td>Control.Sources.Constant</td></tr>
<tr><td>Control.Step</td><td>Control.Sources.Step</td></tr>
<tr><td>Control.Ramp</td><td>Control.Sources.Ramp</td></tr>
<tr><td>Control.Sine</td><td>Control.Sources.Sine</td></tr>
<tr><td>Control.TimeTable</td><td>Control.Sources.TimeTable</td></tr>
<tr><td>Control.ContinuousClock</td><td>Control.Sources.ContinuousClock</td></tr>
<tr><td>Control.BooleanConstant</td><td>Control.Sources.BooleanConstant</td></tr>
<tr><td>Control.BooleanStep</td><td>Control.Sources.BooleanStep</td></tr>
<tr><td>Control.Gain</td><td>Control.Components.Gain</td></tr>
<tr><td>Control.Add</td><td>Control.Components.Add</td></tr>
<tr><td>Control.Sum</td><td>Control.Components.Sum</td></tr>
<tr><td>Control.Product</td><td>Control.Components.Product</td></tr>
<tr><td>Control.Feedback</td><td>Control.Components.Feedback</td></tr>
<tr><td>Control.Integrator</td><td>Control.Components.Integrator</td></tr>
<tr><td>Control.Derivative</td><td>Control.Components.Derivative</td></tr>
<tr><td>Control.PID</td><td>Control.Components.PID</td></tr>
<tr><td>Control.Limiter</td><td>Control.Components.Limiter</td></tr>
<tr><td>Control.DeadZone</td><td>Control.Components.DeadZone</td></tr>
<tr><td>Control.FirstOrder</td><td>Control.Components.FirstOrder</td></tr>
<tr><td>Control.SecondOrder</td><td>Control.Components.SecondOrder</td></tr>
<tr><td>Control.TransferFunction</td><td>Control.Components.TransferFunction</td></tr>
<tr><td>Control.Hysteresis</td><td>Control.Components.Hysteresis</td></tr>
<tr><td>Control.SampleHold</td><td>Control.Components.SampleHold</td></tr>
<tr><td>Control.FixedDelay</td><td>Control.Components.FixedDelay</td></tr>
<tr><td>Control.PadeDelay</td><td>Control.Components.PadeDelay</td></tr>
<tr><td>Control.Table1D</td><td>Control.Components.Table1D</td></tr>
<tr><td>Control.GreaterThreshold</td><td>Control.Components.GreaterThreshold</td></tr>
<tr><td>Control.LessThreshold</td><td>Control.Components.LessThreshold</td></tr>
<tr><td>Control.Greater</td><td>Control.Components.Greater</td></tr>
<tr><td>Control.And</td><td>Control.Components.And</td></tr>
<tr><td>Control.Or</td><td>Control.Components.Or</td></tr>
<tr><td>Control.Not</td><td>Control.Components.Not</td></tr>
<tr><td>Control.Switch</td><td>Control.Components.Switch</td></tr>
<tr><td>Control.Timer</td><td>Control.Components.Timer</td></tr>
<tr><td>Control.OnDelay</td><td>Control.Components.OnDelay</td></tr>
<tr><td>Tyres.Vertical.TyreVertical</td><td>Tyres.Vertical.LoadDeflection</td></tr>
<tr><td>Tyres.BondGraphTyreContact</td><td>Tyres.BondGraphContact</td></tr>
<tr><td>Airframe.Vertical.VerticalAirframe</td><td>Airframe.Vertical.SprungMass</td></tr>
<tr><td>Airframe.Longitudinal.LongitudinalAircraft</td><td>Airframe.Longitudinal.Aircraft</td></tr>
<tr><td>Airframe.GearLeg.GearLegForeAft</td><td>Airframe.GearLeg.ForeAftCompliance</td></tr>
<tr><td>Airframe.NoseGear.CastoringNoseGear</td><td>Airframe.NoseGear.Castoring</td></tr>
<tr><td>BrakeHydraulics.BrakeServoValve</td><td>BrakeHydraulics.ServoValve</td></tr>
<tr><td>BrakeHydraulics.BrakeLine</td><td>BrakeHydraulics.Line</td></tr>
<tr><td>BrakeHydraulics.BrakeActuator</td><td>BrakeHydraulics.Actuator</td></tr>
<tr><td>Brakes.PartialDiscBrake</td><td>Brakes.BaseClasses.PartialDiscBrake</td></tr>
<tr><td>BrakeHydraulics.BrakeServoValve.wn</td><td>BrakeHydraulics.BrakeServoValve.w_n (element)</td></tr>
<tr><td>BrakeHydraulics.AntiSkidBrakeChannel.wn</td><td>BrakeHydraulics.AntiSkidBrakeChannel.w_n (element)</td></tr>
<tr><td>BrakeHydraulics.BondGraphBrakeChannel.wn</td><td>BrakeHydraulics.BondGraphBrakeChannel.w_n (element)</td></tr>
<tr><td>Airframe.GearLeg.BrakeActuator.wn</td><td>Airframe.GearLeg.BrakeActuator.w_n (element)</td></tr>
<tr><td>Controllers.BrakingLaws.DecelerationSensor.vStart</td><td>Controllers.BrakingLaws.DecelerationSensor.v_start (element)</td></tr>
<tr><td>Controllers.BrakingLaws.PartialReferenceSpeed.vStart</td><td>Controllers.BrakingLaws.PartialReferenceSpeed.v_start (element)</td></tr>
<tr><td>Airframe.GearLeg.GearLegForeAft.vStart</td><td>Airframe.GearLeg.GearLegForeAft.v_start (element)</td></tr>
<tr><td>Airframe.GearLeg.AircraftShare.vStart</td><td>Airframe.GearLeg.AircraftShare.v_start (element)</td></tr>
<tr><td>Tyres.Friction.RunwayCondition.icy</td><td>Tyres.Friction.RunwayCondition.ice (literal)</td></tr>
<tr><td>Airframe.GearLeg.frictionSeed002</td><td>removed (a private stand-in): use LandingGear.Tyres.Friction.magicFormulaFriction (convertMessage)</td></tr>
<tr><td>Airframe.GearLeg.tyreDeflectionSeed002</td><td>removed (a private stand-in): use LandingGear.Tyres.Vertical.esduDeflection (convertMessage)</td></tr>
<tr><td>Airframe.GearLeg.HalfAxleWheel</td><td>removed (a private stand-in): use LandingGear.Tyres.WheelContact (convertMessage)</td></tr>
<tr><td>Airframe.GearLeg.BrakeActuator</td><td>removed (a private stand-in): use LandingGear.BrakeHydraulics.TransferFunctionBrakeLine (convertMessage)</td></tr>
<tr><td>Airframe.GearLeg.DiscBrakeTorque</td><td>removed (a private stand-in): use LandingGear.Brakes.ThresholdDiscBrake (convertMessage)</td></tr>
<tr><td>BrakeHydraulics.regularisedOrificeFlow</td><td>removed (a copy of the orifice law): use LandingGear.Hydraulic.orificeFlow with dpTransition (convertMessage)</td></tr>
<tr><td>ShockAbsorbers.Utilities.orificeFlow</td><td>removed (a copy of the orifice law): orificeFlow(dp, A, Cd, rho, dpLaminar) is LandingGear.Hydraulic.orificeFlow(dp, A, Cd, rho, nu, lambda_crit, dpTransition=dpLaminar), nu and lambda_crit unused (convertMessage)</td></tr>
</table>
<!-- relayout:end -->
<p>What the conversion does not do by itself, and how each case is written in the script (checked
against the specification's rules and both library versions by <code>tests/test_conversion_script.py</code>):</p>
<ul>
<li><b>The runway literal</b> <code>RunwayCondition.icy</code> is converted to <code>RunwayCondition.ice</code>
with <code>convertClass</code> on the literal's full name. The specification has no conversion rule of
its own for enumeration literals (<code>convertElement</code> renames components and class parameters,
<code>convertModifiers</code> rewrites modifiers only, not other uses of a literal); the full-name form is
the one the Modelica Standard Library uses in its 4.0.0 script
(<code>Modelica.Blocks.Types.Init.DoNotUse_InitialIntegratorState</code> to <code>...Init.NoInit</code>).
A tool that does not apply it to literals leaves <code>icy</code> in place: replace it by
<code>ice</code> by hand (the results are the same).</li>
<li><b>Removed classes</b> (the private stand-ins of <code>Airframe.GearLeg</code> and the copies of the
orifice law, listed above with their replacement) have no class that takes their place one to one:
the script reports each use with <code>convertMessage</code>. Replace them as the message says;
<code>ShockAbsorbers.Utilities.orificeFlow(dp, A, Cd, rho, dpLaminar)</code> is
<code>Hydraulic.orificeFlow(dp, A, Cd, rho, nu, lambda_crit, dpTransition=dpLaminar)</code> with any
<code>nu</code> and <code>lambda_crit</code> (not used when <code>dpTransition &gt; 0</code>), and it
clips a negative area to zero.</li>
<li><b>Element renames</b> (<code>wn</code>, <code>vStart</code>) are listed for every class of 0.1.0 that
had the element, its subclasses included, because a conversion does not follow the library's
inheritance; a model of your own that extends one of them is converted with it.</li>
</ul>
<p>The classes of <code>Examples</code> and <code>Tests</code> keep their names, and the examples'
outputs keep their FMU variable names. Parameters of components inside the examples that were renamed
(<code>valve.wn</code>, <code>aircraft.vStart</code>, ...) carry the new names in the FMUs.</p>
<p><b>Results that change.</b> The magic formula on snow
(<code>Tyres.Friction.magicFormulaConstants</code>, <code>Tyres.FrictionCurve</code>; seed 002 has no
snow curve) is B = 26.44, C = 1.558, D = 0.19 instead of B = 16.67, C = 2: fitted to the Burckhardt snow
curve at its peak (0.19 at slip 0.06) and at lock (0.130, where the former curve gave 0.023, less than
the icy runway's 0.030). Models with <code>law = magicFormula</code> and <code>runway = snow</code> brake
harder once the wheel slips past the peak (<code>Examples.GearWalkBraking</code> on snow: the deceleration
law stops in 58.7 s, the PBM + fuzzy law in 45.4 s; before, neither within 120 s).</p>

<h4>Version 0.1.0 (history)</h4>
<ul>
<li>Domain packages: Units, Interfaces, Icons; Thermal, Control, Hydraulic, translational and rotational
mechanics, BondGraph, each with verification models in <code>Tests</code>.</li>
<li>Landing-gear packages: ShockAbsorbers (oleo-pneumatic strut, crash tube, efficiency), Tyres (vertical,
friction laws, wheel contact, lateral, runway profile, sideslip, wet runway), Brakes, BrakeHydraulics,
Controllers (anti-skid, braking laws of seed 002, auto-brake, pilot braking), Steering, Retraction,
Airframe.</li>
<li>Examples of the seeds: DropTest, AntiSkidLanding and its bond-graph version, GearWalkBraking,
NH90HardLanding and NH90CrashLanding, PilotBrakingLanding, NoseGearSteering, NoseGearShimmy and
NoseGearShimmyLimitCycle, TaxiBump, co-simulation split models.</li>
<li>Toolchain: rumoca FMI 2.0 target (Model Exchange and Co-Simulation with CVODE and Rosenbrock
solvers), sweeps, co-simulation with SSP, validation against the published cases, conformance of
the backends, robustness sweeps, diagram checks.</li>
</ul>
</html>"));
  end ReleaseNotes;

  annotation (DocumentationClass=true, Documentation(info="<html>
<p>The user's guide of the LandingGear library:</p>
<ul>
<li><a href=\"modelica://LandingGear.UsersGuide.Conventions\">Conventions</a>: package layout, connector
pairs and their power, sign conventions, units and names;</li>
<li><a href=\"modelica://LandingGear.UsersGuide.References\">References</a>: the five seed documents
(<i>seed 000</i> ... <i>seed 004</i>) the classes cite;</li>
<li><a href=\"modelica://LandingGear.UsersGuide.ReleaseNotes\">ReleaseNotes</a>: the changes of each
version and the renames with their conversion script.</li>
</ul>
</html>"));
end UsersGuide;
