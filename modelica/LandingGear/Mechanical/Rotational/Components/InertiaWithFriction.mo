within LandingGear.Mechanical.Rotational.Components;
model InertiaWithFriction "Inertia with Coulomb friction and stiction against ground (stuck/sliding hybrid model)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialRigid;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.Inertia J(min=0) = 1 "moment of inertia";
  parameter LandingGear.Units.Torque tau_coulomb(min=0) = 10 "sliding (Coulomb) friction torque";
  parameter LandingGear.Units.Torque tau_static(min=0) = 12 "break-away (static) friction torque, >= tau_coulomb";
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 0 "viscous friction while sliding";
  LandingGear.Units.AngularVelocity w(start=0) "absolute angular velocity";
  LandingGear.Units.AngularAcceleration a "absolute angular acceleration";
  LandingGear.Units.Torque tau_ext "sum of the flange torques on the body";
  LandingGear.Units.Torque tau_fric "friction torque on the body";
  LandingGear.Units.Torque sa "mode curve parameter: friction torque when stuck, J*a when sliding";
  Boolean stuck(start=true) "= true while the body sticks";
  Integer dir(start=0) "sliding direction: +1 forward, -1 backward, 0 stuck";
protected
  // the mode conditions as Boolean variables used by the when-condition AND its body: at an event
  // located exactly on the break-away limit the body must see the condition that fired it (a
  // comparison written again in the body is evaluated on the boundary and keeps the old mode)
  Boolean breakForward "stuck and the holding torque above +tau_static";
  Boolean breakBackward "stuck and the holding torque below -tau_static";
  Boolean sticks "sliding, and w reverses while decelerating";
  parameter LandingGear.Units.Time t_check = 1e-9 "time of the start-up break-away check";
initial equation
  pre(stuck) = abs(w) <= 0;
  pre(dir) = if w > 0 then 1 elseif w < 0 then -1 else 0;
  assert(J > 0, getInstanceName() + ": J must be > 0, got " + String(J));
  assert(tau_static >= tau_coulomb, getInstanceName() + ": tau_static must be >= tau_coulomb, got tau_static=" + String(tau_static));
equation
  w = der(phi);
  a = der(w);
  tau_ext = flange_a.tau + flange_b.tau;
  J*a = tau_ext + tau_fric;
  a = if stuck then 0 else sa/J;
  tau_fric = if stuck then sa else -tau_coulomb*dir - d*w;
  // the time event just after the start re-checks break-away for a body that starts at rest
  // under a force above the static limit (no edge would be seen otherwise)
  breakForward = pre(stuck) and sa > tau_static;
  breakBackward = pre(stuck) and sa < -tau_static;
  sticks = not pre(stuck) and pre(dir)*w < 0 and pre(dir)*a < 0;
  when {breakForward, breakBackward, sticks, time >= t_check} then
    stuck = if pre(stuck) then not (breakForward or breakBackward) else sticks;
    dir = if pre(stuck) then (if breakForward then -1 elseif breakBackward then 1 else 0)
          elseif sticks then 0 else pre(dir);
  end when;
  lossPower = -tau_fric*w;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,10},{-50,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{50,10},{100,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-50,50},{50,-50}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-60,-55},{60,-70}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Inertia in a bearing with dry friction, the rotational counterpart
of <code>Translational.Components.MassWithFriction</code>: stuck (<code>a = 0</code>, friction torque holds the
body up to <code>tau_static</code>), sliding (<code>J*a = tau_ext - tau_coulomb*dir - d*w</code>),
sticking again when <code>w</code> crosses zero while decelerating. One curve parameter
<code>sa</code> for both modes keeps the equation structure fixed. Initially stuck if it starts at rest with |tau_ext| &le; tau_static, else sliding.
Friction power <code>-tau_fric*w</code> goes to the heat port.</p></html>"));
end InertiaWithFriction;
