within LandingGear.Mechanical.Rotational.Components;
model BearingFriction "Massless bearing friction between a shaft (flange_a, flange_b) and its support, with stiction"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialTwoFlanges;
  extends LandingGear.Mechanical.Rotational.BaseClasses.PartialFriction;
  parameter LandingGear.Units.Torque tau_coulomb(min=0) = 5 "sliding (Coulomb) friction torque";
  parameter LandingGear.Units.Torque tau_static(min=0) = 6 "break-away (static) friction torque, >= tau_coulomb";
  LandingGear.Mechanical.Rotational.Interfaces.Flange_a support "housing of the bearing"
    annotation (Placement(transformation(extent={{-70,-110},{-50,-90}})));
  LandingGear.Units.Angle phi "angle of the shaft";
initial equation
  assert(tau_coulomb >= 0, getInstanceName() + ": tau_coulomb must be >= 0, got " + String(tau_coulomb));
  assert(tau_static >= tau_coulomb, getInstanceName() + ": tau_static must be >= tau_coulomb, got tau_static=" + String(tau_static));
equation
  flange_a.phi = phi;
  flange_b.phi = phi;
  phi_rel = phi - support.phi;
  flange_a.tau + flange_b.tau = tau;
  support.tau = -tau;
  tau_coulomb_used = tau_coulomb;
  tau_static_used = tau_static;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,10},{100,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-40,40},{40,14}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-40,-14},{40,-40}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Line(points={{-60,-90},{-60,-60},{-40,-40}}, color={0,0,0}),
      Line(points={{-80,-90},{-40,-90}}, color={0,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Massless bearing friction: the shaft (<code>flange_a</code> and
<code>flange_b</code> turn together at angle <code>phi</code>) rubs on the housing <code>support</code>
(connect it to <code>Fixed</code> for a ground bearing). The friction torque on the shaft is
<code>-tau</code> with, while sliding, <code>tau = tau_coulomb*sign(w_rel) + d*w_rel</code>,
<code>w_rel = der(phi - support.phi)</code>; it holds the shaft up to <code>tau_static</code> while
stuck (stuck mode of <code>PartialFriction</code>: relative acceleration zero). Body with
inertia and friction in one: <code>InertiaWithFriction</code>. Friction power <code>tau*w_rel</code>
leaves through the heat port.</p></html>"));
end BearingFriction;
