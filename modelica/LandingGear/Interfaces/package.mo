within LandingGear;
package Interfaces "Connectors (power pairs and signals) and the partial models components share"
  extends LandingGear.Icons.InterfacesPackage;
  annotation (Documentation(info="<html>
<p>One sub-package per domain. Every physical connector carries a power pair: an effort
(potential variable) and a flow (<code>flow</code> variable, positive into the component), whose
product is the power entering the component:</p>
<ul>
<li><code>Hydraulic.Port</code>: pressure p [Pa] and volume flow q [m3/s] (power p&middot;q);</li>
<li><code>Translational.Flange</code>: position s [m] and force f [N] (power f&middot;der(s));</li>
<li><code>Rotational.Flange</code>: angle phi [rad] and torque tau [N.m] (power tau&middot;der(phi));</li>
<li><code>Thermal.HeatPort</code>: temperature T [K] and heat flow Q_flow [W];</li>
<li><code>BondGraph.BondPort</code>: effort e and flow f (power e&middot;f).</li>
</ul>
<p>The partial models give components one shape: two-port resistive elements, compliant and rigid
mechanical elements, and an optional (conditional) heat port through which dissipated power leaves.</p>
</html>"));
end Interfaces;
