within LandingGear.Hydraulic.Components;
model Line "Lumped hydraulic line: laminar resistance, inertance and compressibility"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Length L = 1 "line length";
  parameter LandingGear.Units.Length D = 0.006 "inner diameter";
  parameter Boolean useInertance = true "= true to include the fluid inertance rho*L/A"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.AbsolutePressure p_start = 101325 "initial pressure";
  parameter LandingGear.Units.VolumeFlowRate q_start = 0 "initial flow (with inertance)";
  parameter Boolean fixInitialPressure = true "= false if the line pressure is imposed from outside"
    annotation (Evaluate=true, choices(checkBox=true));
  final parameter LandingGear.Units.Area A = 3.14159265358979*D^2/4 "flow section";
  final parameter LandingGear.Units.Volume V = A*L "oil volume of the line";
  final parameter LandingGear.Units.HydraulicResistance R = 128*oil.rho*oil.nu*L/(3.14159265358979*D^4)
    "Hagen-Poiseuille resistance";
  final parameter LandingGear.Units.HydraulicInertance I = oil.rho*L/A "fluid inertance";
  LandingGear.Hydraulic.Interfaces.Port_a port_a "inlet"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_b "outlet"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.VolumeFlowRate q_a(nominal=if D > 0 then 3.14159265358979*D^2/4 else 1)
    "flow from port_a into the lumped volume (nominal: the flow at 1 m/s mean velocity)";
  LandingGear.Units.VolumeFlowRate q_b(nominal=if D > 0 then 3.14159265358979*D^2/4 else 1)
    "flow from the lumped volume out of port_b (nominal: the flow at 1 m/s mean velocity)";
  LandingGear.Units.Pressure p "pressure of the lumped volume (middle of the line)";
initial equation
  assert(L > 0, getInstanceName() + ": L must be > 0, got " + String(L));
  assert(D > 0, getInstanceName() + ": D must be > 0, got " + String(D));
  if fixInitialPressure then
    p = p_start;
  end if;
  if useInertance then
    q_a = q_start;
  end if;
  if useInertance then
    q_b = q_start;
  end if;
equation
  port_a.q = q_a;
  port_b.q = -q_b;
  if useInertance then
    I/2*der(q_a) = port_a.p - p - R/2*q_a;
  else
    port_a.p - p = R/2*q_a;
  end if;
  if useInertance then
    I/2*der(q_b) = p - port_b.p - R/2*q_b;
  else
    p - port_b.p = R/2*q_b;
  end if;
  V/oil.beta*der(p) = q_a - q_b;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,15},{90,-15}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.HorizontalCylinder),
      Text(extent={{-150,70},{150,30}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-30},{150,-60}}, textString="L=%L")}),
    Documentation(info="<html><p>One lumped segment of a hydraulic line (seed: brake line between
servo-valve and brake), drawn as a T: half the resistance and inertance on each side of the
lumped compressibility, so either port may face a pressure source, a valve or a volume:</p>
<pre>  I/2*der(q_a) = port_a.p - p - R/2*q_a        (R/2*q_a = port_a.p - p without inertance)
  I/2*der(q_b) = p - port_b.p - R/2*q_b
  C*der(p) = q_a - q_b
  R = 128*rho*nu*L/(pi*D^4),  I = rho*L/A,  C = A*L/beta</pre>
<p>Fed by a pressure step and closed at port_b (no inertance) the line fills with the time
constant <code>tau = R*C/2</code>; with inertance it rings at <code>w_n = 1/sqrt(I*C/2)</code>
with damping <code>zeta = R/4*sqrt(2*C/I)</code>. A dead end or a flow source at a port with
inertance, or two lines in series, constrain an inertance flow: the tool reduces the index
(rumoca does); start such a line with <code>q_start = 0</code> or the imposed flow.</p>
<p>Scaling: the inertance flows <code>q_a</code>, <code>q_b</code> have the nominal <code>A*1 m/s</code>
(the flow at a mean oil velocity of 1 m/s: 1.26e-5 m3/s for D = 4 mm). An importer that takes its
absolute tolerances from the nominals (atol = rtol*nominal, as fmpy's CVODE does) then holds the
flows to the accuracy the line pressure needs (C*der(p) = q_a - q_b with C = 8.4e-15 m3/Pa for
1 m of 4 mm line): with the unit nominal (atol 1e-6 m3/s at rtol 1e-6, against flows of 6e-5 m3/s)
fmpy's CVODE at rtol 1e-6 put the line pressure of <code>Tests.Hydraulic.ServoActuator</code>
0.5 MPa and 1 ms off the converged solution while the valve vents.</p>
<p>Damping of the line modes. The only loss of the line is the steady (Hagen-Poiseuille) laminar
resistance <code>R</code>, split over the two inertances, so its modes are lightly damped: 1 m of
4 mm line closed at port_b rings at 299 Hz with <code>zeta = 0.0075</code>; in
<code>Tests.Hydraulic.ServoActuator</code> at rest (valve land open to the tank, piston on its stop) the
line with the valve land's laminar conductance and the actuator chamber has modes at 452 Hz,
<code>zeta = 0.022</code>, and 140 Hz, <code>zeta = 0.067</code> (the FMU's eigenvalues equal those of
the network assembled by hand from R, I, C: <code>tests/test_line_modes.py</code>). No term is missing
from the lumped model; the damping is what its laminar resistance gives. It is low: after each valve
switch or piston impact the mode rings for about <code>ln(1/rtol)/(zeta*w_n)</code> (0.2 s at
rtol 1e-6), and an integrator must resolve it (ServoActuator: 13.6k CS steps in the 0.4 s of its
experiment, 30 in the following 9.6 s at rest). An importer that limits the steps per output interval
needs room for that: fmpy's CVODE (500 steps per output interval, not settable through
<code>simulate_fmu</code>) needs an output interval of about 2 ms or less here (10 ms stops with
\"mxstep steps taken\" at 5 ms); with CVODE of its own, set <code>CVodeSetMaxNumSteps</code> to some
thousands per 10 ms. The real line loses more: at 452 Hz the Womersley number
<code>D/2*sqrt(w/nu)</code> is 28, where the oscillating wall shear of a pipe flow is several times the
steady laminar one (frequency-dependent friction); that is not modelled (a lumped line with a
frequency-dependent resistance would be a separate component).</p></html>"));
end Line;
