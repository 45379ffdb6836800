within LandingGear;
package Thermal "Lumped thermal components: capacitors, conduction, convection, radiation, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-12,70},{12,-30}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=10), Rectangle(extent={{-6,30},{6,-40}}, lineColor={191,0,0}, fillColor={191,0,0}, fillPattern=FillPattern.Solid), Ellipse(extent={{-28,-30},{28,-80}}, lineColor={0,0,0}, fillColor={191,0,0}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Lumped-parameter heat transfer with the connector <code>Thermal.Interfaces.HeatPort</code>
(temperature T [K], heat flow Q_flow [W] positive into the component):</p>
<ul>
<li><code>HeatCapacitor(C, T_start)</code>: C*der(T) = port.Q_flow (brake heat sink, disc stack);</li>
<li><code>ThermalConductor(G)</code>: Q_flow = G*(T_a - T_b);</li>
<li><code>Convection(h, A | useGcInput, Gc_in)</code>: Q_flow = Gc*(T_solid - T_fluid), Gc = h*A;</li>
<li><code>BodyRadiation(eps, A)</code>: Q_flow = eps*sigma*A*(T_a^4 - T_b^4);</li>
<li><code>FixedTemperature(T)</code>, <code>PrescribedTemperature</code> (input T),
<code>FixedHeatFlow(Q_flow)</code>, <code>PrescribedHeatFlow</code> (input Q_flow): boundaries; the
heat-flow sources push Q_flow into the connected component;</li>
<li><code>TemperatureSensor</code> (output T), <code>HeatFlowSensor</code> (output Q_flow, in series).</li>
</ul>
<p>Sub-packages as in the Modelica Standard Library: <code>Components</code>, <code>Sources</code>,
<code>Sensors</code>, <code>Interfaces</code> (connectors and partial models); see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p>
<p>Seed 001 &sect;4 models the disc temperature with exactly these elements: disc body heat capacity
(C), convection with air (R) and the braking heat input. Verified in
<code>LandingGear.Tests.Thermal</code> (tests/test_thermal.py).</p>
</html>"));
end Thermal;
