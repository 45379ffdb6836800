within LandingGear.Mechanical;
package Translational "Translational mechanics: masses, springs, dampers, stops, friction, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html>
<p>One-dimensional translational mechanics on <code>Translational.Interfaces.Flange</code>
(position s, cut force f, positive along +s acting on the component). Bodies: <code>Mass</code>,
<code>MassWithStops</code> (elastic end stops), <code>MassWithFriction</code> (Coulomb friction with
stiction, hybrid stuck/sliding). Massless friction between two flanges: <code>CoulombFriction</code>
(stuck/sliding hybrid, relative acceleration zero while stuck, optional normal-force input). Compliant: <code>Spring</code>, <code>Damper</code>,
<code>SpringDamper</code>, <code>ElastoGap</code> (one-sided contact), and the support <code>Fixed</code>.
Sources: <code>Force</code>, <code>ConstantForce</code>, <code>Position</code>, <code>Speed</code>. Sensors:
<code>PositionSensor</code>, <code>SpeedSensor</code>, <code>AccelerationSensor</code>,
<code>ForceSensor</code>. Rotation-translation transmissions (rack, wheel) are in
<code>Mechanical.Rotational</code> (<code>IdealGearR2T</code>, <code>IdealRollingWheel</code>).</p>
<p>Sub-packages as in the Modelica Standard Library: <code>Components</code>, <code>Sources</code>,
<code>Sensors</code>, <code>Interfaces</code> (connectors and partial models); see
<a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p>
<p>Verification models: <code>LandingGear.Tests.Translational</code>.</p></html>"));
end Translational;
