within LandingGear;
package Brakes "Multi-disc brakes with temperature-dependent friction and heat sink"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-62,60},{-46,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid), Rectangle(extent={{-38,70},{-22,-70}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid), Rectangle(extent={{-14,60},{2,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid), Rectangle(extent={{10,70},{26,-70}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid), Rectangle(extent={{34,60},{50,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid), Line(points={{-80,0},{80,0}}, color={0,0,0}, pattern=LinePattern.DashDot)}),
    Documentation(info="<html>
<p>Aircraft multi-disc brakes (seed 000 &sect;5.10-5.12, seed 001 &sect;2, seed 002 eq. 22):</p>
<ul>
<li><a href=\"modelica://LandingGear.Brakes.MultiDiscBrake\">MultiDiscBrake</a>: torque
mu(T)*nFaces*A*(p - P0)*rMean from the brake pressure, zero below the return-spring threshold P0;</li>
<li><a href=\"modelica://LandingGear.Brakes.ForceDiscBrake\">ForceDiscBrake</a>: the same from the
clamping force of a <a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a>;</li>
<li><a href=\"modelica://LandingGear.Brakes.ThresholdDiscBrake\">ThresholdDiscBrake</a>: seed 002 eq. 22
as written, no torque below P0 and mu(T)*nFaces*A*p*rMean from P0 on;</li>
<li><a href=\"modelica://LandingGear.Brakes.HeatSink\">HeatSink</a>: heat capacity of the disc stack
with convection and radiation to ambient (eq. 5.15-5.17).</li>
</ul>
<p>The friction torque is a Coulomb law between the wheel (rotors) and the axle (stators), with a
locked mode for a wheel at rest (<code>w_eps = 0</code>, the default) or regularised with the width
<code>w_eps &gt; 0</code> (see <a href=\"modelica://LandingGear.Brakes.BaseClasses.PartialDiscBrake\">PartialDiscBrake</a>); all its power tau*w leaves through the heat port, so the brake energy equals the heat
(checked in <code>Tests.Brakes.BrakeEnergyBalance</code>).</p>
</html>"));
end Brakes;
