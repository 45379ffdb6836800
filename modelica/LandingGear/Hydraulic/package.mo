within LandingGear;
package Hydraulic "Hydraulic components: sources, volumes, orifices, lines, valves, actuators, accumulators"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Polygon(points={{0,76},{-46,6},{-52,-24},{-40,-52},{-16,-66},{16,-66},{40,-52},{52,-24},{46,6},{0,76}}, lineColor={0,0,160}, fillColor={0,128,255}, fillPattern=FillPattern.Solid, smooth=Smooth.Bezier), Ellipse(extent={{-30,-14},{-12,-40}}, lineColor={200,230,255}, fillColor={200,230,255}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Lumped hydraulic components in the style of Amesim / hydraulic bond graphs (effort: pressure,
flow: volume flow rate). Conventions:</p>
<ul>
<li>Port pressures are <b>absolute</b> [Pa]; <code>Tank</code> defaults to 101325 Pa; components that
need an ambient pressure (actuator, air in a volume) have a parameter for it.</li>
<li>Flows are positive into a component (<code>Hydraulic.Interfaces.Port</code>).</li>
<li>Every component takes the fluid as <code>parameter Hydraulic.OilProperties oil</code>
(MIL-H-5606 defaults).</li>
<li>Storage (C): <code>Volume</code>, <code>Line</code>, <code>GasAccumulator</code>, the actuator
chamber; they fix their initial pressure unless <code>fixInitialPressure = false</code> (needed when
a pressure source is connected to them directly).</li>
<li>Resistance (R): <code>Orifice</code>, <code>VariableOrifice</code>, <code>LaminarResistance</code>,
valves; the orifice law with a smooth laminar transition is the function <code>orificeFlow</code>.
Dissipated power goes to the optional heat port.</li>
</ul>
<p>Sub-packages as in the Modelica Standard Library: <code>Components</code>, <code>Sources</code>,
<code>Sensors</code>, <code>Interfaces</code> (connectors and partial models); see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p>
<p>Verification models: <code>LandingGear.Tests.Hydraulic</code>.</p></html>"));
end Hydraulic;
