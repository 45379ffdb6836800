within LandingGear.Mechanical.Translational.Components;
model MassWithFriction "Sliding mass with Coulomb friction and stiction against ground (stuck/sliding hybrid model)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialRigid;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.Mass m(min=0) = 1 "mass of the body";
  parameter LandingGear.Units.Force F_coulomb(min=0) = 10 "sliding (Coulomb) friction force";
  parameter LandingGear.Units.Force F_static(min=0) = 12 "break-away (static) friction force, >= F_coulomb";
  parameter LandingGear.Units.TranslationalDampingConstant d(min=0) = 0 "viscous friction while sliding";
  LandingGear.Units.Velocity v(start=0) "absolute velocity";
  LandingGear.Units.Acceleration a "absolute acceleration";
  LandingGear.Units.Force f_ext "sum of the flange forces on the body";
  LandingGear.Units.Force f_fric "friction force on the body";
  LandingGear.Units.Force sa "mode curve parameter: friction force when stuck, m*a when sliding";
  Boolean stuck(start=true) "= true while the body sticks";
  Integer dir(start=0) "sliding direction: +1 forward, -1 backward, 0 stuck";
protected
  // the mode conditions as Boolean variables used by the when-condition AND its body: at an event
  // located exactly on the break-away limit the body must see the condition that fired it (a
  // comparison written again in the body is evaluated on the boundary and keeps the old mode)
  Boolean breakForward "stuck and the holding force above +F_static";
  Boolean breakBackward "stuck and the holding force below -F_static";
  Boolean sticks "sliding, and v reverses while decelerating";
  parameter LandingGear.Units.Time t_check = 1e-9 "time of the start-up break-away check";
initial equation
  pre(stuck) = abs(v) <= 0;
  pre(dir) = if v > 0 then 1 elseif v < 0 then -1 else 0;
  assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
  assert(F_static >= F_coulomb, getInstanceName() + ": F_static must be >= F_coulomb, got F_static=" + String(F_static));
equation
  v = der(s);
  a = der(v);
  f_ext = flange_a.f + flange_b.f;
  m*a = f_ext + f_fric;
  a = if stuck then 0 else sa/m;
  f_fric = if stuck then sa else -F_coulomb*dir - d*v;
  // the time event just after the start re-checks break-away for a body that starts at rest
  // under a force above the static limit (no edge would be seen otherwise)
  breakForward = pre(stuck) and sa > F_static;
  breakBackward = pre(stuck) and sa < -F_static;
  sticks = not pre(stuck) and pre(dir)*v < 0 and pre(dir)*a < 0;
  when {breakForward, breakBackward, sticks, time >= t_check} then
    stuck = if pre(stuck) then not (breakForward or breakBackward) else sticks;
    dir = if pre(stuck) then (if breakForward then -1 elseif breakBackward then 1 else 0)
          elseif sticks then 0 else pre(dir);
  end when;
  lossPower = -f_fric*v;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-50,0}}, color={0,127,0}),
      Line(points={{50,0},{100,0}}, color={0,127,0}),
      Rectangle(extent={{-50,40},{50,-30}}, lineColor={0,0,0}, fillColor={160,215,160}, fillPattern=FillPattern.Sphere),
      Line(points={{-90,-30},{90,-30}}, color={0,0,0}),
      Line(points={{-80,-30},{-95,-50}}, color={0,0,0}), Line(points={{-40,-30},{-55,-50}}, color={0,0,0}),
      Line(points={{0,-30},{-15,-50}}, color={0,0,0}), Line(points={{40,-30},{25,-50}}, color={0,0,0}),
      Line(points={{80,-30},{65,-50}}, color={0,0,0}),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Mass sliding on the ground with dry friction (seed: gear-walk and
brake friction, stick-slip). A hybrid stuck/sliding model without chattering and without a
regularised friction curve:</p>
<ul>
<li><b>Stuck</b> (<code>stuck = true</code>): <code>a = 0</code>; the friction force is whatever holds
the body, <code>f_fric = -f_ext</code>.</li>
<li>Break-away when <code>|f_fric| &gt; F_static</code>; the body slides in the direction of
<code>f_ext</code> with <code>m*a = f_ext - F_coulomb*dir - d*v</code>.</li>
<li>Sliding ends when <code>v</code> crosses zero while decelerating; the body sticks, and starts
sliding again at once (same event) if the force exceeds <code>F_static</code>.</li>
</ul>
<p>The two modes share one curve parameter <code>sa</code> (force when stuck, m&middot;a when sliding)
so the equation structure does not change between modes (the formulation of the MSL friction
elements, simplified to two explicit modes). Initially the body sticks if it starts at rest with |f_ext| &le; F_static; otherwise it slides from the start. Friction power
<code>-f_fric*v</code> goes to the heat port.</p></html>"));
end MassWithFriction;
