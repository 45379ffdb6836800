within LandingGear.Hydraulic.Components;
model SingleActingActuator "Single-acting piston with chamber compressibility, return spring and contact gap"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A_p = 1e-3 "piston area";
  parameter LandingGear.Units.Volume V_dead = 1e-5 "chamber volume at zero travel";
  parameter LandingGear.Units.Length stroke = 0.02 "maximum piston travel";
  parameter LandingGear.Units.Force F_preload(min=0) = 500 "return-spring force at zero travel";
  parameter LandingGear.Units.TranslationalSpringConstant k_spring(min=0) = 1e4 "return-spring stiffness";
  parameter LandingGear.Units.Mass m_piston = 0.1 "piston mass";
  parameter LandingGear.Units.TranslationalDampingConstant d_piston(min=0) = 200 "viscous friction of the piston";
  parameter LandingGear.Units.Length gap(min=0) = 0.005 "travel before the piston touches the load";
  parameter LandingGear.Units.TranslationalSpringConstant c_contact = 1e7 "contact stiffness piston-load";
  parameter LandingGear.Units.TranslationalDampingConstant d_contact = 1e4 "contact damping piston-load";
  parameter LandingGear.Units.Length deltaRelease = 1e-6
    "lift-off of the piston from the load before the closed contact opens (hysteresis of the contact switch, > 0)";
  parameter LandingGear.Units.TranslationalSpringConstant c_stop = 1e8 "stiffness of the travel end stops";
  parameter LandingGear.Units.TranslationalDampingConstant d_stop = 1e4 "damping of the travel end stops";
  parameter LandingGear.Units.AbsolutePressure p_ambient = 101325 "pressure behind the piston";
  parameter LandingGear.Units.AbsolutePressure p_start = 101325 "initial chamber pressure";
  parameter Boolean fixInitialPressure = true "= false if the port pressure is imposed from outside (e.g. a pressure source connected directly)"
    annotation (Evaluate=true, choices(checkBox=true));
  LandingGear.Hydraulic.Interfaces.Port_a port "chamber port"
    annotation (Placement(transformation(extent={{-90,-110},{-70,-90}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flange "load flange (s = 0: load at rest, gap away from the retracted piston)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.Position x(start=0, nominal=stroke) "piston travel from the retracted position";
  LandingGear.Units.Velocity v(start=0) "piston velocity";
  LandingGear.Units.Pressure p "chamber pressure";
  LandingGear.Units.Volume V "chamber volume";
  LandingGear.Units.Force F_p "hydraulic force on the piston";
  LandingGear.Units.Force F_spring "return-spring force";
  LandingGear.Units.Force F_stop "end-stop force on the piston";
  LandingGear.Units.Force F_contact "force of the piston on the load (>= 0)";
  LandingGear.Units.Length delta "piston-load penetration (> 0 in contact)";
  LandingGear.Units.Force fHeld "contact force c_contact*delta + d_contact*der(delta) if the piston touches the load";
  Boolean contact "= true when the piston touches the load";
initial equation
  assert(A_p > 0, getInstanceName() + ": A_p must be > 0, got " + String(A_p));
  assert(V_dead > 0, getInstanceName() + ": V_dead must be > 0, got " + String(V_dead));
  assert(m_piston > 0, getInstanceName() + ": m_piston must be > 0, got " + String(m_piston));
  assert(c_contact > 0, getInstanceName() + ": c_contact must be > 0, got " + String(c_contact));
  assert(deltaRelease > 0, getInstanceName() + ": deltaRelease must be > 0, got " + String(deltaRelease));
  if fixInitialPressure then
    p = p_start;
  end if;
  x = 0;
  v = 0;
  pre(contact) = false;
equation
  v = der(x);
  V = V_dead + A_p*x;
  port.p = p;
  V/oil.beta*der(p) = port.q - A_p*v;
  F_p = (p - p_ambient)*A_p;
  F_spring = F_preload + k_spring*x;
  F_stop = if x < 0 then max(0, -c_stop*x - d_stop*v)
           elseif x > stroke then min(0, -c_stop*(x - stroke) - d_stop*v) else 0;
  delta = x - gap - flange.s;
  fHeld = c_contact*delta + d_contact*(v - der(flange.s));
  // contact switch with a release band (hysteresis): open, it closes when the piston reaches the load
  // and would push on it (delta > 0 and fHeld > 0); closed, it opens only when the piston has lifted off
  // the load by more than deltaRelease. One relation whose function changes with pre(contact), so it is
  // +deltaRelease or -deltaRelease (not 0) after each switch, and a piston at rest on the load with a
  // contact force near 0 (the pressure that just reaches the load) fires no events. The former
  // `contact = delta > 0` switched on every sign change of the integration error of delta there:
  // 2727 switches in 10 s under fmpy's CVODE (Tests.Switching.ActuatorContactAtRest).
  contact = (if pre(contact) then delta + deltaRelease else min(delta, fHeld/c_contact)) > 0;
  F_contact = if contact then max(0, fHeld) else 0;
  m_piston*der(v) = F_p - F_spring + F_stop - F_contact - d_piston*v;
  flange.f = -F_contact;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,50},{30,-50}}, lineColor={0,0,0}, fillColor={235,235,235}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-88,48},{-30,-48}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-30,48},{-15,-48}}, lineColor={0,0,0}, fillColor={120,120,120}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-15,8},{60,-8}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
      Line(points={{-15,30},{-5,40},{5,20},{15,40},{25,20}}, color={0,0,0}),
      Rectangle(extent={{75,40},{85,-40}}, lineColor={0,127,0}, fillColor={0,127,0}, fillPattern=FillPattern.Solid),
      Line(points={{-80,-50},{-80,-90}}, color={0,0,255}),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Single-acting hydraulic cylinder as in a brake piston housing
(seeds: anti-skid brake actuator, return spring, running clearance). The body is fixed; the piston
travels <code>x &ge; 0</code>:</p>
<pre>  (V_dead + A_p*x)/beta * der(p) = port.q - A_p*der(x)
  m_piston*der(v) = (p - p_ambient)*A_p - (F_preload + k_spring*x) + F_stop - F_contact - d_piston*v
  delta = x - gap - flange.s;   fHeld = c_contact*delta + d_contact*der(delta)
  F_contact = if contact then max(0, fHeld) else 0
  contact   = if pre(contact) then delta &gt; -deltaRelease                (closed: stays until the piston lifts off)
              else delta &gt; 0 and fHeld &gt; 0                              (open: closes on reaching the load)</pre>
<p>The piston starts moving when <code>(p - p_ambient)*A_p &gt; F_preload</code>, reaches the load
after travelling <code>gap</code> (at <code>(p - p_ambient)*A_p = F_preload + k_spring*gap</code>),
and only then pushes the load flange (<code>flange.f = -F_contact</code>). At rest in contact
<code>(p - p_ambient)*A_p = F_preload + k_spring*x + F_contact</code>, so
<code>F_contact = ((p - p_ambient)*A_p - F_preload - k_spring*gap)/(1 + k_spring/c_contact)</code>.
Elastic stops at x = 0 and x = stroke.</p>
<p><b>Contact switch (release band <code>deltaRelease</code>).</b> The contact closes when the
piston reaches the load and would push on it, and opens only when the piston has lifted off the
load by more than <code>deltaRelease</code> (default 1 &micro;m). It is written as one relation,
<code>(if pre(contact) then delta + deltaRelease else min(delta, fHeld/c_contact)) &gt; 0</code>,
whose function is &plusmn;deltaRelease (not 0) after each switch. Without the band (the law
<code>contact = delta &gt; 0</code>) a piston at rest on the load with a contact force near zero
(a pressure that just reaches the load) switched on every sign change of the integration error of
<code>delta</code>: 2727 switches in 10 s under fmpy's CVODE (ME) at 0.1 Pa above the touching
pressure, and 426 instead of 10 in five periods of a pressure oscillating about it
(<a href=\"modelica://LandingGear.Tests.Switching.ActuatorContactAtRest\">Tests.Switching.ActuatorContactAtRest</a>,
<a href=\"modelica://LandingGear.Tests.Switching.ActuatorContactDriven\">ActuatorContactDriven</a>).</p>
<p>Error of the band: none at rest and none while the piston presses the load (the force is the
same <code>max(0, fHeld)</code>), and none on leaving it (the force is 0 from <code>fHeld &lt; 0</code>
on in both laws). The only difference: a piston that has lifted off by less than
<code>deltaRelease</code> and comes back fast (<code>der(delta) &gt; c_contact*|delta|/d_contact</code>)
pushes before it touches, so the contact starts at most <code>deltaRelease</code> early, with a force
below the exact one, <code>d_contact*der(delta)</code> at the touch. The position of the piston,
<code>x</code>, has the nominal value <code>stroke</code>, so importers that scale their absolute
tolerance by the nominal values resolve it against the band.</p></html>"));
end SingleActingActuator;
