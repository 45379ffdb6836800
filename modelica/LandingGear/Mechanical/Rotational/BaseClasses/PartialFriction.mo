within LandingGear.Mechanical.Rotational.BaseClasses;
partial model PartialFriction "Massless stick/slip friction logic on a relative rotation (stuck: relative acceleration zero, torque unknown)"
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 0 "viscous friction coefficient while sliding";
  LandingGear.Units.Angle phi_rel "relative angle of the two friction surfaces";
  LandingGear.Units.AngularVelocity w_rel "relative angular velocity der(phi_rel)";
  LandingGear.Units.AngularAcceleration a_rel "relative angular acceleration der(w_rel)";
  LandingGear.Units.Torque tau "friction torque transmitted (acts against w_rel)";
  LandingGear.Units.Torque tau_coulomb_used "sliding (Coulomb) friction torque in use, >= 0";
  LandingGear.Units.Torque tau_static_used "break-away (static) friction torque in use, >= tau_coulomb_used";
  Real sa(unit="1") "mode curve parameter: torque [N.m] while stuck, relative acceleration [rad/s2] while sliding";
  Boolean stuck(start=true) "= true while the surfaces stick";
  Integer dir(start=0) "sliding direction: +1 forward (w_rel > 0), -1 backward, 0 stuck";
protected
  // the mode conditions as Boolean variables used by the when-condition AND its body: at an event
  // located exactly on |tau| = tau_static the body must see the condition that fired it (a
  // comparison written again in the body would be evaluated on the boundary and keep the mode)
  Boolean breakForward "stuck and the holding torque above +tau_static";
  Boolean breakBackward "stuck and the holding torque below -tau_static";
  Boolean sticks "sliding, and w_rel reverses while decelerating";
  constant LandingGear.Units.Torque unitTorque = 1 "1 N.m";
  constant LandingGear.Units.AngularAcceleration unitAngularAcceleration = 1 "1 rad/s2";
  parameter LandingGear.Units.Time t_check = 1e-9 "time of the start-up break-away check";
initial equation
  // stuck at the start if the surfaces start at the same speed, else sliding
  pre(stuck) = not (w_rel > 0 or w_rel < 0);
  pre(dir) = if w_rel > 0 then 1 elseif w_rel < 0 then -1 else 0;
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  w_rel = der(phi_rel);
  a_rel = der(w_rel);
  a_rel = if stuck then 0 else sa*unitAngularAcceleration;
  tau = if stuck then sa*unitTorque else tau_coulomb_used*dir + d*w_rel;
  // break-away: the holding torque leaves [-tau_static, tau_static]; sticking: w_rel reverses while
  // decelerating (the acceleration condition keeps the mode from switching back at break-away);
  // the time event just after the start re-checks break-away under a load present from t = 0
  breakForward = pre(stuck) and sa*unitTorque > tau_static_used;
  breakBackward = pre(stuck) and sa*unitTorque < -tau_static_used;
  sticks = not pre(stuck) and pre(dir)*w_rel < 0 and pre(dir)*a_rel < 0;
  when {breakForward, breakBackward, sticks, time >= t_check} then
    stuck = if pre(stuck) then not (breakForward or breakBackward) else sticks;
    dir = if pre(stuck) then (if breakForward then 1 elseif breakBackward then -1 else 0)
          elseif sticks then 0 else pre(dir);
  end when;
  lossPower = tau*w_rel;
  annotation (Documentation(info="<html><p>Common stick/slip logic of the massless rotational
friction elements (<code>BearingFriction</code>, <code>Clutch</code>). The extending model defines
<code>phi_rel</code>, the connector torques from <code>tau</code>, and the friction limits
<code>tau_coulomb_used</code> and <code>tau_static_used</code>.</p>
<ul>
<li><b>Stuck</b> (<code>stuck = true</code>): <code>a_rel = 0</code>; the friction torque
<code>tau</code> is an unknown, whatever keeps the surfaces together.</li>
<li><b>Break-away</b> when <code>|tau| &gt; tau_static</code>; sliding starts in the direction of
<code>tau</code>.</li>
<li><b>Sliding</b> (<code>dir = sign(w_rel)</code>): <code>tau = tau_coulomb*dir + d*w_rel</code>,
<code>a_rel</code> follows from the rest of the system.</li>
<li><b>Sticking</b> when <code>w_rel</code> crosses zero while decelerating
(<code>dir*w_rel &lt; 0</code> and <code>dir*a_rel &lt; 0</code>). If the holding torque is then
above <code>tau_static</code> the surfaces slide on in the other direction at the same instant.</li>
</ul>
<p>One curve parameter <code>sa</code> (torque while stuck, relative acceleration while sliding,
the formulation of the MSL friction elements reduced to two explicit modes) keeps the equation
structure fixed; only the if-expressions switch. No chattering: break-away needs
<code>|tau| &gt; tau_static</code>, sliding ends only at a reversal of <code>w_rel</code> with a
deceleration, and at break-away the relative acceleration has the sliding direction (the torque
drops from <code>tau_static</code> to <code>tau_coulomb</code>), so a mode is never left in the
instant it is entered. At the start the surfaces stick if their relative speed is zero, else they
slide; a time event at <code>t_check</code> = 1 ns re-checks break-away for a load that is already
above <code>tau_static</code> at t = 0 (a when-clause does not fire on a condition that is already
true at the start, MLS 8.3.5). While stuck <code>lossPower = 0</code>; sliding, the friction power <code>tau*w_rel</code>
leaves through the heat port. Limitation (as in the MSL): two stuck friction elements in a rigid
loop or in parallel make the holding torques indeterminate (singular system).</p></html>"));
end PartialFriction;
