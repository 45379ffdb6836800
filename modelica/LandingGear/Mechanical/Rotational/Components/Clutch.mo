within LandingGear.Mechanical.Rotational.Components;
model Clutch "Friction clutch/brake between two flanges, normal force input, Coulomb friction with stiction"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialTwoFlanges;
  extends LandingGear.Mechanical.Rotational.BaseClasses.PartialFriction;
  parameter LandingGear.Units.FrictionCoefficient mu_coulomb(min=0) = 0.3 "sliding friction coefficient";
  parameter LandingGear.Units.FrictionCoefficient mu_static(min=0) = 0.4 "static (break-away) friction coefficient, >= sliding coefficient";
  parameter Boolean useMuTable = false "= true: sliding friction coefficient from mu_table(|w_rel|) instead of mu_coulomb"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.AngularVelocity w_table[:] = {0, 100}
    "relative speeds |w_rel| of the mu table, increasing (useMuTable = true)"
    annotation (Dialog(enable=useMuTable));
  parameter LandingGear.Units.FrictionCoefficient mu_table[size(w_table, 1)] = {0.3, 0.25}
    "sliding friction coefficients at w_table (useMuTable = true)"
    annotation (Dialog(enable=useMuTable));
  parameter LandingGear.Units.Length r_eff(min=0) = 0.1 "effective friction radius";
  parameter Integer nSurfaces(min=1) = 2 "number of friction surfaces";
  LandingGear.Control.Interfaces.RealInput fn(unit="N") "normal force pressing the surfaces (negative values count as 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  LandingGear.Units.Force fn_used "normal force in use, max(fn, 0)";
  LandingGear.Units.FrictionCoefficient mu_used "sliding friction coefficient in use";
initial equation
  assert(mu_coulomb >= 0, getInstanceName() + ": mu_coulomb must be >= 0, got " + String(mu_coulomb));
  assert(useMuTable or mu_static >= mu_coulomb, getInstanceName() + ": mu_static must be >= mu_coulomb, got mu_static=" + String(mu_static));
  assert(not useMuTable or mu_static >= LandingGear.Control.Internal.interpolate(transpose({w_table, mu_table}), 0),
    getInstanceName() + ": mu_static must be >= mu_table at zero speed, got mu_static=" + String(mu_static));
  assert(r_eff > 0, getInstanceName() + ": r_eff must be > 0, got " + String(r_eff));
  assert(nSurfaces >= 1, getInstanceName() + ": nSurfaces must be >= 1, got " + String(nSurfaces));
equation
  phi_rel = flange_b.phi - flange_a.phi;
  flange_b.tau = tau;
  flange_a.tau = -tau;
  fn_used = max(fn, 0);
  mu_used = if useMuTable then LandingGear.Control.Internal.interpolate(transpose({w_table, mu_table}), abs(w_rel)) else mu_coulomb;
  tau_coulomb_used = mu_used*r_eff*nSurfaces*fn_used;
  tau_static_used = mu_static*r_eff*nSurfaces*fn_used;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,10},{-30,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{30,10},{100,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-30,60},{-10,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{10,60},{30,-60}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-10,60},{10,-60}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Line(points={{0,100},{0,60}}, color={0,0,127}),
      Text(extent={{-150,-65},{150,-95}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Dry-friction clutch (or, with one flange fixed, a friction brake)
between <code>flange_a</code> and <code>flange_b</code>, pressed by the normal force <code>fn</code>
[N] (seed: brake torque = &mu; &middot; F<sub>N</sub> &middot; r<sub>eff</sub> &middot; n of the disc
brake). Friction limits:</p>
<ul><li>sliding: <code>tau_coulomb = mu*r_eff*nSurfaces*max(fn,0)</code> with <code>mu = mu_coulomb</code>,
or with <code>useMuTable = true</code> <code>mu</code> interpolated linearly in <code>mu_table</code> over
<code>w_table</code> at <code>|w_rel|</code> (e.g. a fade of the lining with sliding speed)</li>
<li>break-away: <code>tau_static = mu_static*r_eff*nSurfaces*max(fn,0)</code></li></ul>
<p>While sliding the transmitted torque is <code>tau = tau_coulomb*sign(w_rel) + d*w_rel</code>
(acting on <code>flange_b</code>, opposite on <code>flange_a</code>), with
<code>w_rel = der(flange_b.phi - flange_a.phi)</code>; stuck, the two flanges turn together held by
the stuck mode of <code>PartialFriction</code> (relative acceleration zero). The friction
power <code>tau*w_rel</code> leaves through the heat port. For a hydraulic brake or clutch the normal
force is the piston pressure times the piston area (a <code>Control.Components.Gain</code> in front of
<code>fn</code>).</p></html>"));
end Clutch;
