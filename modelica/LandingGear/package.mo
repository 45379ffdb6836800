within;
package LandingGear "Acausal library for aircraft landing-gear and braking systems"
  extends LandingGear.Icons.Library;

  annotation (
    version="0.2.0",
    uses(),
    conversion(from(version="0.1.0",
      script="modelica://LandingGear/Resources/Scripts/Conversion/ConvertLandingGear_from_0.1.0_to_0.2.0.mos")),
    preferredView="info",
    Documentation(info="<html>
<p><b>LandingGear</b> is an acausal Modelica&nbsp;3 library for aircraft landing-gear and
braking systems, written in the spirit of Amesim and of bond graphs: every physical connector
carries a power pair.</p>
<table border=\"1\" cellpadding=\"3\">
<tr><th>Domain</th><th>Connector</th><th>Effort (potential)</th><th>Flow</th></tr>
<tr><td>Hydraulic</td><td>Hydraulic.Interfaces.Port</td><td>pressure p [Pa]</td><td>volume flow q [m3/s]</td></tr>
<tr><td>Translational</td><td>Mechanical.Translational.Interfaces.Flange</td><td>position s [m]</td><td>force f [N]</td></tr>
<tr><td>Rotational</td><td>Mechanical.Rotational.Interfaces.Flange</td><td>angle phi [rad]</td><td>torque tau [N.m]</td></tr>
<tr><td>Thermal</td><td>Thermal.Interfaces.HeatPort</td><td>temperature T [K]</td><td>heat flow Q_flow [W]</td></tr>
<tr><td>Bond graph</td><td>BondGraph.Interfaces.BondPort</td><td>effort e</td><td>flow f</td></tr>
</table>
<p>Flow variables are positive when they enter the component. The library depends on nothing
but itself (own <code>Units</code>, interfaces and blocks), so it loads in OpenModelica, OMEdit and
any Modelica&nbsp;3 tool without the Modelica Standard Library.</p>
<p>The examples in <code>LandingGear.Examples</code> reproduce the published cases the project
was founded on (drop test, anti-skid landing of a business jet, gear walk under braking control,
NH90 hard and crash landings).</p>
</html>"));
end LandingGear;
