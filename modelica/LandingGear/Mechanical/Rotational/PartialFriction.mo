within LandingGear.Mechanical.Rotational;
partial model PartialFriction "Massless stick/slip friction logic on a relative rotation (stiction spring while stuck)"
  extends LandingGear.Interfaces.Thermal.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 0 "viscous friction coefficient while sliding";
  parameter LandingGear.Units.RotationalSpringConstant c_stick(min=0) = 1e5
    "stiffness of the stiction spring while stuck (max. elastic deflection tau_static/c_stick)";
  parameter LandingGear.Units.RotationalDampingConstant d_stick(min=0) = 100
    "damping of the stiction spring while stuck (about 2*sqrt(c_stick*J_eff) for critical damping)";
  LandingGear.Units.Angle phi_rel "relative angle of the two friction surfaces";
  LandingGear.Units.AngularVelocity w_rel "relative angular velocity der(phi_rel)";
  LandingGear.Units.Torque tau "friction torque transmitted (acts against w_rel)";
  LandingGear.Units.Torque tau_coulomb_used "sliding (Coulomb) friction torque in use, >= 0";
  LandingGear.Units.Torque tau_static_used "break-away (static) friction torque in use, >= tau_coulomb_used";
  LandingGear.Units.Torque tau_spring "elastic part of the stiction torque";
  LandingGear.Units.Torque tau_stick "stiction torque (spring and damper), the friction torque while stuck";
  Boolean stuck(start=true) "= true while the surfaces stick";
  Integer dir(start=0) "sliding direction: +1 forward (w_rel > 0), -1 backward, 0 stuck";
  discrete LandingGear.Units.Angle phi_0(start=0) "anchor of the stiction spring, from phi_rel_start (set when sticking)";
protected
  parameter LandingGear.Units.Angle phi_rel_start(fixed=false) "relative angle at the start (origin of phi_0)";
initial equation
  // stuck at the start if the surfaces start at the same speed, else sliding; spring unloaded
  pre(stuck) = not (w_rel > 0 or w_rel < 0);
  pre(dir) = if w_rel > 0 then 1 elseif w_rel < 0 then -1 else 0;
  pre(phi_0) = 0;
  phi_rel_start = phi_rel;
  assert(c_stick > 0, getInstanceName() + ": c_stick must be > 0, got " + String(c_stick));
  assert(d_stick >= 0, getInstanceName() + ": d_stick must be >= 0, got " + String(d_stick));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  w_rel = der(phi_rel);
  tau_spring = c_stick*(phi_rel - phi_rel_start - phi_0);
  tau_stick = tau_spring + d_stick*w_rel;
  tau = if stuck then tau_stick else tau_coulomb_used*dir + d*w_rel;
  // break-away needs the relative speed in the direction of the torque (hysteresis: no switch back
  // in the same instant); sticking needs a reversal of the relative speed
  when {pre(stuck) and tau_stick > tau_static_used and w_rel > 0,
        pre(stuck) and tau_stick < -tau_static_used and w_rel < 0,
        not pre(stuck) and pre(dir)*w_rel < 0} then
    stuck = not pre(stuck);
    dir = if pre(stuck) then (if tau_stick > 0 then 1 else -1) else 0;
    phi_0 = if pre(stuck) then pre(phi_0) else phi_rel - phi_rel_start - pre(dir)*tau_coulomb_used/c_stick;
  end when;
  lossPower = tau*w_rel;
  annotation (Documentation(info="<html><p>Common stick/slip logic of the massless rotational
friction elements (<code>BearingFriction</code>, <code>Clutch</code>). The extending model defines
<code>phi_rel</code>, the connector torques from <code>tau</code>, and the friction limits
<code>tau_coulomb_used</code> and <code>tau_static_used</code>. At the start the surfaces stick
(spring unloaded) if their relative speed is zero, else they slide. (The anchor is counted from the
initial relative angle <code>phi_rel_start</code>, a parameter with <code>fixed=false</code>: rumoca
0.10.2 does not initialise a discrete variable from a continuous one, <code>pre(phi_0) = phi_rel</code>.)</p>
<ul>
<li><b>Sliding</b> (<code>stuck = false</code>, <code>dir = sign(w_rel)</code>):
<code>tau = tau_coulomb*dir + d*w_rel</code>.</li>
<li><b>Sticking</b> begins when <code>w_rel</code> reverses (crosses zero against <code>dir</code>).
The surfaces are then held by a stiff spring-damper anchored at the sticking point,
<code>tau = c_stick*(phi_rel - phi_rel_start - phi_0) + d_stick*w_rel</code>; the anchor is set so that the torque
is continuous (<code>tau_coulomb*dir</code>) at the change.</li>
<li><b>Break-away</b> when the stiction torque <code>|tau|</code> exceeds <code>tau_static</code>
while the surfaces creep in its direction; sliding starts in that direction.</li>
</ul>
<p>Why a stiction spring: the ideal formulation (relative acceleration zero while stuck, friction
torque an unknown) changes the index of the system at every mode change and rumoca 0.10.2 does not
converge its event iteration on it; this formulation has a fixed equation structure and each
equation is explicit in the states. Error bound: while stuck the surfaces deflect by at most
<code>tau_static/c_stick</code> (default 1e5 N.m/rad: 1e-4 rad at 10 N.m), so the positions differ from
the ideal rigid lock by less than that; the stuck oscillation has the frequency
<code>sqrt(c_stick/J_eff)</code> and is damped by <code>d_stick</code> (choose
<code>d_stick &asymp; 2*sqrt(c_stick*J_eff)</code>). While stuck under a torque that rises at the
rate <code>dtau/dt</code> the surfaces creep at <code>w_rel = (dtau/dt)/c_stick</code>. Hysteresis:
break-away needs <code>|tau| &gt; tau_static</code> with <code>w_rel</code> in the sliding direction,
sticking needs a reversal of <code>w_rel</code>, so the mode cannot switch back in the same instant;
between break-away (<code>tau_static</code>) and the sliding torque (<code>tau_coulomb</code>) there
is a torque band, so it does not chatter. Power <code>tau*w_rel</code> (including the small stiction-spring power) goes to the
heat port; the elastic energy stored while stuck is at most <code>tau_static^2/(2*c_stick)</code>.</p></html>"));
end PartialFriction;
