within LandingGear.Mechanical.Translational.Components;
model CoulombFriction "Massless Coulomb friction with stiction between two flanges (stuck/sliding hybrid)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialTwoFlanges;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter Boolean useNormalForceInput = false
    "= true: friction forces are mu*fN with the normal force from the input fN"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.Force F_coulomb(min=0) = 10 "sliding (Coulomb) friction force (useNormalForceInput = false)"
    annotation (Dialog(enable=not useNormalForceInput));
  parameter LandingGear.Units.Force F_static(min=0) = 12 "break-away (static) friction force, >= F_coulomb (useNormalForceInput = false)"
    annotation (Dialog(enable=not useNormalForceInput));
  parameter LandingGear.Units.FrictionCoefficient mu_coulomb(min=0) = 0.3 "sliding friction coefficient (useNormalForceInput = true)"
    annotation (Dialog(enable=useNormalForceInput));
  parameter LandingGear.Units.FrictionCoefficient mu_static(min=0) = 0.4 "static friction coefficient, >= mu_coulomb (useNormalForceInput = true)"
    annotation (Dialog(enable=useNormalForceInput));
  parameter LandingGear.Units.TranslationalDampingConstant d(min=0) = 0 "viscous friction coefficient while sliding";
  LandingGear.Control.Interfaces.RealInput fN(unit="N") if useNormalForceInput
    "normal force pressing the surfaces (negative values count as 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  LandingGear.Units.Length s_rel "relative position flange_b.s - flange_a.s";
  LandingGear.Units.Velocity v_rel "relative speed der(s_rel)";
  LandingGear.Units.Force f "friction force transmitted, acting on flange_b (opposite on flange_a)";
  LandingGear.Units.Force F_coulomb_used "sliding friction force in use";
  LandingGear.Units.Force F_static_used "break-away friction force in use";
  LandingGear.Units.Acceleration a_rel "relative acceleration der(v_rel)";
  Real sa(unit="1") "mode curve parameter: force [N] while stuck, relative acceleration [m/s2] while sliding";
  Boolean stuck(start=true) "= true while the surfaces stick";
  Integer dir(start=0) "sliding direction: +1 forward (v_rel > 0), -1 backward, 0 stuck";
protected
  // the mode conditions as Boolean variables used by the when-condition AND its body: at an event
  // located exactly on the break-away limit the body must see the condition that fired it (a
  // comparison written again in the body is evaluated on the boundary and keeps the old mode)
  Boolean breakForward "stuck and the holding force above +F_static";
  Boolean breakBackward "stuck and the holding force below -F_static";
  Boolean sticks "sliding, and v_rel reverses while decelerating";
  constant LandingGear.Units.Force unitForce = 1 "1 N";
  constant LandingGear.Units.Acceleration unitAcceleration = 1 "1 m/s2";
  parameter LandingGear.Units.Time t_check = 1e-9 "time of the start-up break-away check";
  LandingGear.Control.Interfaces.RealInput fN_internal(unit="N") "fN, or 1 without the input";
initial equation
  // stuck at the start if the surfaces start at the same speed, else sliding
  pre(stuck) = not (v_rel > 0 or v_rel < 0);
  pre(dir) = if v_rel > 0 then 1 elseif v_rel < 0 then -1 else 0;
  assert(useNormalForceInput or F_static >= F_coulomb, getInstanceName() + ": F_static must be >= F_coulomb, got F_static=" + String(F_static));
  assert(useNormalForceInput or F_coulomb >= 0, getInstanceName() + ": F_coulomb must be >= 0, got " + String(F_coulomb));
  assert(not useNormalForceInput or mu_static >= mu_coulomb, getInstanceName() + ": mu_static must be >= mu_coulomb, got mu_static=" + String(mu_static));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  connect(fN, fN_internal);
  if not useNormalForceInput then
    fN_internal = 1;
  end if;
  F_coulomb_used = if useNormalForceInput then mu_coulomb*max(fN_internal, 0) else F_coulomb;
  F_static_used = if useNormalForceInput then mu_static*max(fN_internal, 0) else F_static;
  s_rel = flange_b.s - flange_a.s;
  v_rel = der(s_rel);
  flange_b.f = f;
  flange_a.f = -f;
  a_rel = der(v_rel);
  a_rel = if stuck then 0 else sa*unitAcceleration;
  f = if stuck then sa*unitForce else F_coulomb_used*dir + d*v_rel;
  // break-away: the holding force leaves [-F_static, F_static]; sticking: v_rel reverses while
  // decelerating (the acceleration condition keeps the mode from switching back at break-away);
  // the time event just after the start re-checks break-away under a load present from t = 0
  breakForward = pre(stuck) and sa*unitForce > F_static_used;
  breakBackward = pre(stuck) and sa*unitForce < -F_static_used;
  sticks = not pre(stuck) and pre(dir)*v_rel < 0 and pre(dir)*a_rel < 0;
  when {breakForward, breakBackward, sticks, time >= t_check} then
    stuck = if pre(stuck) then not (breakForward or breakBackward) else sticks;
    dir = if pre(stuck) then (if breakForward then 1 elseif breakBackward then -1 else 0)
          elseif sticks then 0 else pre(dir);
  end when;
  lossPower = f*v_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0},{-60,40},{60,40}}, color={0,127,0}),
      Line(points={{100,0},{60,0},{60,-40},{-60,-40}}, color={0,127,0}),
      Rectangle(extent={{-60,40},{60,10}}, lineColor={0,0,0}, fillColor={160,215,160}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-60,-10},{60,-40}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Line(points={{0,100},{0,40}}, color={0,0,127}),
      Text(extent={{-150,-50},{150,-80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Massless dry friction between <code>flange_a</code> and
<code>flange_b</code> (seed: Coulomb friction with stiction of the gear and brake elements).
<code>f</code> acts on <code>flange_b</code>, <code>-f</code> on <code>flange_a</code>;
<code>v_rel = der(flange_b.s - flange_a.s)</code>.</p>
<ul>
<li><b>Stuck</b>: <code>a_rel = 0</code>; the friction force <code>f</code> is an unknown, whatever
keeps the surfaces together.</li>
<li><b>Break-away</b> when <code>|f| &gt; F_static</code>; sliding starts in the direction of
<code>f</code>.</li>
<li><b>Sliding</b> (<code>dir = sign(v_rel)</code>): <code>f = F_coulomb*dir + d*v_rel</code>.</li>
<li><b>Sticking</b> when <code>v_rel</code> crosses zero while decelerating; if the holding force is
then above <code>F_static</code> the surfaces slide on in the other direction at the same instant.</li>
</ul>
<p>With <code>useNormalForceInput = true</code>: <code>F_coulomb = mu_coulomb*max(fN,0)</code>,
<code>F_static = mu_static*max(fN,0)</code>.</p>
<p>One curve parameter <code>sa</code> (force while stuck, relative acceleration while sliding;
the MSL friction formulation reduced to two explicit modes) keeps the equation structure fixed. No
chattering: break-away needs <code>|f| &gt; F_static</code>, sliding ends only at a reversal of
<code>v_rel</code> with a deceleration, and at break-away the relative acceleration has the sliding
direction. At the start the surfaces stick if their relative speed is zero, else they slide; a time
event at <code>t_check</code> = 1 ns re-checks break-away for a load above <code>F_static</code> at
t = 0 (a when-clause does not fire on a condition that is already true at the start, MLS 8.3.5). Friction power
<code>f*v_rel</code> (zero while stuck) leaves through the heat port. Limitation (as in the MSL): two
stuck friction elements in parallel or in a rigid loop make the holding forces indeterminate.
Rotational counterparts: <code>Rotational.Components.BearingFriction</code>, <code>Rotational.Components.Clutch</code>.</p></html>"));
end CoulombFriction;
