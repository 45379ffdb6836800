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
  LandingGear.Units.Position x(start=0) "piston travel from the retracted position";
  LandingGear.Units.Velocity v(start=0) "piston velocity";
  LandingGear.Units.Pressure p "chamber pressure";
  LandingGear.Units.Volume V "chamber volume";
  LandingGear.Units.Force F_p "hydraulic force on the piston";
  LandingGear.Units.Force F_spring "return-spring force";
  LandingGear.Units.Force F_stop "end-stop force on the piston";
  LandingGear.Units.Force F_contact "force of the piston on the load (>= 0)";
  LandingGear.Units.Length delta "piston-load penetration (> 0 in contact)";
  Boolean contact "= true when the piston touches the load";
initial equation
  assert(A_p > 0, getInstanceName() + ": A_p must be > 0, got " + String(A_p));
  assert(V_dead > 0, getInstanceName() + ": V_dead must be > 0, got " + String(V_dead));
  assert(m_piston > 0, getInstanceName() + ": m_piston must be > 0, got " + String(m_piston));
  if fixInitialPressure then
    p = p_start;
  end if;
  x = 0;
  v = 0;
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
  contact = delta > 0;
  F_contact = if contact then max(0, c_contact*delta + d_contact*(v - der(flange.s))) else 0;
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
  delta = x - gap - flange.s;   F_contact = max(0, c_contact*delta + d_contact*der(delta)) when delta &gt; 0</pre>
<p>The piston starts moving when <code>(p - p_ambient)*A_p &gt; F_preload</code>, reaches the load
after travelling <code>gap</code> (at <code>(p - p_ambient)*A_p = F_preload + k_spring*gap</code>),
and only then pushes the load flange (<code>flange.f = -F_contact</code>). Elastic stops at
x = 0 and x = stroke.</p></html>"));
end SingleActingActuator;
