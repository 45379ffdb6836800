within LandingGear.Mechanical;
package Rotational "Rotational mechanics: inertias, springs, dampers, friction, gears, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html>
<p>One-dimensional rotational mechanics on <code>Rotational.Interfaces.Flange</code> (angle phi,
cut torque tau). Bodies: <code>Inertia</code>, <code>InertiaWithFriction</code> (bearing friction
with stiction, hybrid stuck/sliding). Massless friction (stuck/sliding hybrid, relative acceleration zero while
stuck, see <code>PartialFriction</code>): <code>BearingFriction</code> (shaft to support),
<code>Clutch</code> (between two flanges, normal-force input; a brake with one flange fixed).
Compliant: <code>Spring</code>, <code>Damper</code>,
<code>SpringDamper</code>. Transmissions: <code>IdealGear</code>, <code>IdealGearR2T</code>
(rack/screw, rotation to translation), <code>IdealRollingWheel</code> (radius R), and the support
<code>Fixed</code>. Sources: <code>Torque</code>, <code>ConstantTorque</code>, <code>Position</code>,
<code>Speed</code>. Sensors: <code>AngleSensor</code>, <code>SpeedSensor</code>,
<code>TorqueSensor</code>, <code>PowerSensor</code>.</p>
<p>Sub-packages as in the Modelica Standard Library: <code>Components</code>, <code>Sources</code>,
<code>Sensors</code>, <code>Interfaces</code> (connectors and partial models), <code>BaseClasses</code>; see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p>
<p>Verification models: <code>LandingGear.Tests.Rotational</code>.</p></html>"));
end Rotational;
