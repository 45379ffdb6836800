within LandingGear.Hydraulic;
model Line "Lumped hydraulic line: laminar resistance, inertance and compressibility"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Length L = 1 "line length";
  parameter LandingGear.Units.Length D = 0.006 "inner diameter";
  parameter Boolean useInertance = true "= true to include the fluid inertance rho*L/A"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.AbsolutePressure p_start = 101325 "initial pressure";
  parameter LandingGear.Units.VolumeFlowRate q_start = 0 "initial flow (with inertance)";
  final parameter LandingGear.Units.Area A = 3.14159265358979*D^2/4 "flow section";
  final parameter LandingGear.Units.Volume V = A*L "oil volume of the line";
  final parameter LandingGear.Units.HydraulicResistance R = 128*oil.rho*oil.nu*L/(3.14159265358979*D^4)
    "Hagen-Poiseuille resistance";
  final parameter LandingGear.Units.HydraulicInertance I = oil.rho*L/A "fluid inertance";
  LandingGear.Interfaces.Hydraulic.PortA port_a "inlet"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Interfaces.Hydraulic.PortB port_b "outlet (side of the lumped volume)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.VolumeFlowRate q "flow through the resistance, port_a to the volume";
  LandingGear.Units.Pressure p "pressure of the lumped volume (= port_b.p)";
initial equation
  assert(L > 0, getInstanceName() + ": L must be > 0, got " + String(L));
  assert(D > 0, getInstanceName() + ": D must be > 0, got " + String(D));
  p = p_start;
  if useInertance then
    q = q_start;
  end if;
equation
  port_a.q = q;
  if useInertance then
    I*der(q) = port_a.p - p - R*q;
  else
    port_a.p - p = R*q;
  end if;
  V/oil.beta*der(p) = q + port_b.q;
  port_b.p = p;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,15},{90,-15}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.HorizontalCylinder),
      Text(extent={{-150,70},{150,30}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-30},{150,-60}}, textString="L=%L")}),
    Documentation(info="<html><p>One lumped segment of a hydraulic line (seed: brake line between
servo-valve and brake; an R-I-C bond-graph element chain):</p>
<pre>  I*der(q) = port_a.p - p - R*q        (or R*q = port_a.p - p without inertance)
  C*der(p) = q + port_b.q,   port_b.p = p
  R = 128*rho*nu*L/(pi*D^4),  I = rho*L/A,  C = A*L/beta</pre>
<p>Without inertance, a line fed by a pressure step and closed at port_b fills with the time
constant <code>tau = R*C</code>. For long lines chain several segments.</p></html>"));
end Line;
