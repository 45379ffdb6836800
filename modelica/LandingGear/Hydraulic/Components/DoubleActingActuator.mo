within LandingGear.Hydraulic.Components;
model DoubleActingActuator "Double-acting cylinder: cap and rod chambers with oil compliance, piston and annulus areas, viscous friction, end stops"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A_a = 1.9635e-3 "piston area on the cap side (50 mm bore), > 0";
  parameter LandingGear.Units.Area A_b = 1.2566e-3 "annulus area on the rod side (50 mm bore, 30 mm rod), > 0";
  parameter LandingGear.Units.Length stroke = 0.3 "piston stroke (> 0)";
  parameter LandingGear.Units.Length L0 = 0.5 "distance between the flanges with the piston fully in (x = 0), > 0";
  parameter LandingGear.Units.Volume V_a0 = 5e-5 "dead volume of the cap chamber and its line at x = 0 (> 0)";
  parameter LandingGear.Units.Volume V_b0 = 5e-5 "dead volume of the rod chamber and its line at x = stroke (> 0)";
  parameter LandingGear.Units.TranslationalDampingConstant d = 2000 "viscous friction of piston and rod seals (>= 0)";
  parameter LandingGear.Units.TranslationalSpringConstant c_stop = 1e8 "stiffness of the end stops (> 0)";
  parameter LandingGear.Units.TranslationalDampingConstant d_stop = 1e5 "damping of the end stops (>= 0)";
  parameter LandingGear.Units.AbsolutePressure p_ambient = 101325 "pressure outside, on the rod section A_a - A_b";
  parameter LandingGear.Units.AbsolutePressure p_a_start = 101325 "cap chamber pressure at t = 0";
  parameter LandingGear.Units.AbsolutePressure p_b_start = 101325 "rod chamber pressure at t = 0";
  parameter Boolean fixInitialPressure_a = true "= false if the cap pressure is imposed from outside (a pressure source on port_a)"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter Boolean fixInitialPressure_b = true "= false if the rod pressure is imposed from outside (a pressure source on port_b)"
    annotation (Evaluate=true, choices(checkBox=true));
  LandingGear.Hydraulic.Interfaces.Port_a port_a "cap chamber (pressure extends the rod)"
    annotation (Placement(transformation(extent={{-70,-110},{-50,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_a port_b "rod chamber (pressure retracts the rod)"
    annotation (Placement(transformation(extent={{50,-110},{70,-90}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_a flange_a "cylinder body (to the anchor)"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flange_b "rod end (to the load)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.Position x "piston travel from fully in";
  LandingGear.Units.Velocity v "piston velocity (> 0: extending)";
  LandingGear.Units.AbsolutePressure p_a(start=p_a_start) "cap chamber pressure";
  LandingGear.Units.AbsolutePressure p_b(start=p_b_start) "rod chamber pressure";
  LandingGear.Units.Volume V_a "cap chamber volume";
  LandingGear.Units.Volume V_b "rod chamber volume";
  LandingGear.Units.Force F "force of the actuator on the load along +s (> 0: pushing the rod out)";
  LandingGear.Units.Force F_stop "end-stop force on the piston";
  LandingGear.Units.Force F_p "hydraulic force on the piston p_a*A_a - p_b*A_b - p_ambient*(A_a - A_b)";
  LandingGear.Units.Power hydraulicPower "hydraulic power into the two ports p_a*q_a + p_b*q_b";
  LandingGear.Units.Power frictionPower "power dissipated in the seals d*v^2";
initial equation
  assert(A_a > 0, getInstanceName() + ": A_a must be > 0, got " + String(A_a));
  assert(A_b > 0, getInstanceName() + ": A_b must be > 0, got " + String(A_b));
  assert(stroke > 0, getInstanceName() + ": stroke must be > 0, got " + String(stroke));
  assert(L0 > 0, getInstanceName() + ": L0 must be > 0, got " + String(L0));
  assert(V_a0 > 0, getInstanceName() + ": V_a0 must be > 0, got " + String(V_a0));
  assert(V_b0 > 0, getInstanceName() + ": V_b0 must be > 0, got " + String(V_b0));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
  assert(c_stop > 0, getInstanceName() + ": c_stop must be > 0, got " + String(c_stop));
  assert(d_stop >= 0, getInstanceName() + ": d_stop must be >= 0, got " + String(d_stop));
  if fixInitialPressure_a then
    p_a = p_a_start;
  end if;
  if fixInitialPressure_b then
    p_b = p_b_start;
  end if;
equation
  x = flange_b.s - flange_a.s - L0;
  v = der(x);
  V_a = V_a0 + A_a*x;
  V_b = V_b0 + A_b*(stroke - x);
  // continuity with compliance: V/beta*dp/dt = q_in - dV/dt
  V_a/oil.beta*der(p_a) = port_a.q - A_a*v;
  V_b/oil.beta*der(p_b) = port_b.q + A_b*v;
  port_a.p = p_a;
  port_b.p = p_b;
  F_stop = if x < 0 then max(0, -c_stop*x - d_stop*v) elseif x > stroke then min(0, -c_stop*(x - stroke) - d_stop*v) else 0;
  F_p = p_a*A_a - p_b*A_b - p_ambient*(A_a - A_b);
  F = F_p - d*v + F_stop;
  flange_b.f = -F;
  flange_a.f = F;
  hydraulicPower = p_a*port_a.q + p_b*port_b.q;
  frictionPower = d*v*v;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,40},{30,-40}}, lineColor={0,0,0}, fillColor={235,235,235}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-88,38},{-20,-38}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-10,38},{28,-38}}, lineColor={0,0,255}, fillColor={200,228,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-20,38},{-10,-38}}, lineColor={0,0,0}, fillColor={120,120,120}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-10,8},{90,-8}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
      Line(points={{-60,-40},{-60,-90}}, color={0,0,255}),
      Line(points={{60,-90},{60,-60},{20,-60},{20,-40}}, color={0,0,255}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Double-acting hydraulic cylinder (the gear actuator of seed 000
&sect;5.3): a cap chamber behind the piston (area <code>A_a</code>) and a rod chamber (annulus
<code>A_b</code>), each a compressible oil volume that grows and shrinks with the piston travel
<code>x = flange_b.s - flange_a.s - L0</code> (0 fully in, <code>stroke</code> fully out):</p>
<pre>  V_a = V_a0 + A_a*x,   V_b = V_b0 + A_b*(stroke - x)
  V_a/beta*dp_a/dt = q_a - A_a*dx/dt,   V_b/beta*dp_b/dt = q_b + A_b*dx/dt
  F = p_a*A_a - p_b*A_b - p_ambient*(A_a - A_b) - d*dx/dt + F_stop</pre>
<p>F is the force on the load at the rod end (<code>flange_b.f = -F</code>, reaction on the
body). Pressures are absolute; the rod section A_a - A_b sees the ambient pressure. Elastic end
stops at x = 0 and x = stroke. Worked example (defaults, 50 mm bore, 30 mm rod): p_a = 20.7 MPa,
p_b = 0.3 MPa gives F = 20.7e6*1.9635e-3 - 0.3e6*1.2566e-3 - 101325*7.069e-4 = 40195.8 N at rest.
<code>hydraulicPower</code> (into the ports) and <code>frictionPower</code> are for energy
balances: hydraulic work = F*dx work + friction + the change of the compression energy.
Invalid areas, stroke, volumes or friction are rejected at initialization.</p></html>"));
end DoubleActingActuator;
