within LandingGear.Mechanical.Translational;
model CoulombFriction "Massless Coulomb friction with stiction between two flanges (stiction spring while stuck)"
  extends LandingGear.Interfaces.Translational.PartialTwoFlanges;
  extends LandingGear.Interfaces.Thermal.PartialConditionalHeatPort;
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
  parameter LandingGear.Units.TranslationalSpringConstant c_stick(min=0) = 1e6
    "stiffness of the stiction spring while stuck (max. elastic deflection F_static/c_stick)";
  parameter LandingGear.Units.TranslationalDampingConstant d_stick(min=0) = 1000
    "damping of the stiction spring while stuck (about 2*sqrt(c_stick*m_eff) for critical damping)";
  LandingGear.Interfaces.Signals.RealInput fN(unit="N") if useNormalForceInput
    "normal force pressing the surfaces (negative values count as 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  LandingGear.Units.Length s_rel "relative position flange_b.s - flange_a.s";
  LandingGear.Units.Velocity v_rel "relative speed der(s_rel)";
  LandingGear.Units.Force f "friction force transmitted, acting on flange_b (opposite on flange_a)";
  LandingGear.Units.Force F_coulomb_used "sliding friction force in use";
  LandingGear.Units.Force F_static_used "break-away friction force in use";
  LandingGear.Units.Force f_spring "elastic part of the stiction force";
  LandingGear.Units.Force f_stick "stiction force (spring and damper), the friction force while stuck";
  Boolean stuck(start=true) "= true while the surfaces stick";
  Integer dir(start=0) "sliding direction: +1 forward (v_rel > 0), -1 backward, 0 stuck";
  discrete LandingGear.Units.Length s_0(start=0) "anchor of the stiction spring, from s_rel_start (set when sticking)";
protected
  parameter LandingGear.Units.Length s_rel_start(fixed=false) "relative position at the start (origin of s_0)";
  LandingGear.Interfaces.Signals.RealInput fN_internal(unit="N") "fN, or 1 without the input";
initial equation
  // stuck at the start if the surfaces start at the same speed, else sliding; spring unloaded
  pre(stuck) = not (v_rel > 0 or v_rel < 0);
  pre(dir) = if v_rel > 0 then 1 elseif v_rel < 0 then -1 else 0;
  pre(s_0) = 0;
  s_rel_start = s_rel;
  assert(useNormalForceInput or F_static >= F_coulomb, getInstanceName() + ": F_static must be >= F_coulomb, got F_static=" + String(F_static));
  assert(useNormalForceInput or F_coulomb >= 0, getInstanceName() + ": F_coulomb must be >= 0, got " + String(F_coulomb));
  assert(not useNormalForceInput or mu_static >= mu_coulomb, getInstanceName() + ": mu_static must be >= mu_coulomb, got mu_static=" + String(mu_static));
  assert(c_stick > 0, getInstanceName() + ": c_stick must be > 0, got " + String(c_stick));
  assert(d_stick >= 0, getInstanceName() + ": d_stick must be >= 0, got " + String(d_stick));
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
  f_spring = c_stick*(s_rel - s_rel_start - s_0);
  f_stick = f_spring + d_stick*v_rel;
  f = if stuck then f_stick else F_coulomb_used*dir + d*v_rel;
  // break-away needs the relative speed in the direction of the force (no switch back in the
  // same instant); sticking needs a reversal of the relative speed
  when {pre(stuck) and f_stick > F_static_used and v_rel > 0,
        pre(stuck) and f_stick < -F_static_used and v_rel < 0,
        not pre(stuck) and pre(dir)*v_rel < 0} then
    stuck = not pre(stuck);
    dir = if pre(stuck) then (if f_stick > 0 then 1 else -1) else 0;
    s_0 = if pre(stuck) then pre(s_0) else s_rel - s_rel_start - pre(dir)*F_coulomb_used/c_stick;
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
<li><b>Sliding</b> (<code>dir = sign(v_rel)</code>): <code>f = F_coulomb*dir + d*v_rel</code>.</li>
<li><b>Sticking</b> begins when <code>v_rel</code> reverses; the surfaces are held by a stiff
spring-damper anchored at the sticking point, <code>f = c_stick*(s_rel - s_rel_start - s_0) + d_stick*v_rel</code>,
the anchor chosen so that the force is continuous (<code>F_coulomb*dir</code>).</li>
<li><b>Break-away</b> when <code>|f| &gt; F_static</code> with <code>v_rel</code> in the direction of
<code>f</code>; sliding starts in that direction.</li>
</ul>
<p>At the start the surfaces stick (stiction spring unloaded) if their relative speed is zero,
else they slide. With <code>useNormalForceInput = true</code>: <code>F_coulomb = mu_coulomb*max(fN,0)</code>,
<code>F_static = mu_static*max(fN,0)</code>.</p>
<p>Why a stiction spring: the ideal formulation (relative acceleration zero while stuck, force an
unknown) changes the index of the system at each mode change and rumoca 0.10.2 does not converge its
event iteration on it. Error bound: while stuck the relative position differs from the ideal lock by
at most <code>F_static/c_stick</code> (default 1e6 N/m: 12 &micro;m at 12 N), and under a force rising
at <code>df/dt</code> the surfaces creep at <code>(df/dt)/c_stick</code>. The stuck oscillation has the
frequency <code>sqrt(c_stick/m_eff)</code>, damped by <code>d_stick</code>. Hysteresis (the band between
<code>F_static</code> and <code>F_coulomb</code>, and the speed-direction conditions) prevents
chattering. The power <code>f*v_rel</code> (including the small power of the stiction spring, whose
stored energy is at most <code>F_static^2/(2*c_stick)</code>) leaves through the heat port. Rotational
counterparts: <code>Rotational.BearingFriction</code>, <code>Rotational.Clutch</code>.</p></html>"));
end CoulombFriction;
