within LandingGear;
package Brakes "Multi-disc brakes with temperature-dependent friction and heat sink"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html>
<p>Aircraft multi-disc brakes (seed 000 &sect;5.10-5.12, seed 001 &sect;2, seed 002 eq. 22):</p>
<ul>
<li><a href=\"modelica://LandingGear.Brakes.MultiDiscBrake\">MultiDiscBrake</a>: torque
mu(T)*nFaces*A*(p - P0)*rMean from the brake pressure, zero below the return-spring threshold P0;</li>
<li><a href=\"modelica://LandingGear.Brakes.ForceDiscBrake\">ForceDiscBrake</a>: the same from the
clamping force of a <a href=\"modelica://LandingGear.BrakeHydraulics.BrakeActuator\">BrakeActuator</a>;</li>
<li><a href=\"modelica://LandingGear.Brakes.HeatSink\">HeatSink</a>: heat capacity of the disc stack
with convection and radiation to ambient (eq. 5.15-5.17).</li>
</ul>
<p>The friction torque is a regularised Coulomb law between the wheel (rotors) and the axle
(stators); all its power tau*w leaves through the heat port, so the brake energy equals the heat
(checked in <code>Tests.Brakes.BrakeEnergyBalance</code>).</p>
</html>"));
end Brakes;
