within LandingGear.BrakeHydraulics;
model Line "Hydraulic brake line: laminar pressure loss and oil compressibility (seed 001 §4 R/C, seed 002 eq. 20)"
  LandingGear.Hydraulic.Interfaces.Port_a port_a(p(start=p_start, nominal=1e7)) "inlet" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_b(p(start=p_start, nominal=1e7)) "outlet" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  parameter LandingGear.Units.HydraulicResistance R = 2e10 "total laminar resistance of the line (> 0)";
  parameter LandingGear.Units.Volume V = 5e-5 "oil volume of the line (> 0)";
  parameter LandingGear.Units.BulkModulus beta = 1.2e9 "effective bulk modulus of oil and hose (> 0)";
  parameter LandingGear.Units.Pressure p_start = 101325 "initial line pressure";
  parameter Integer layout = 0 "where the volume sits: 0 middle (R/2-V-R/2), 1 at port_a (V-R), 2 at port_b (R-V)"
    annotation (Evaluate=true, choices(choice=0 "middle", choice=1 "at port_a", choice=2 "at port_b"));
  LandingGear.Units.Pressure pm(start=p_start, fixed=true) "pressure in the middle of the line";
  LandingGear.Units.VolumeFlowRate q "flow into port_a";
  LandingGear.Units.VolumeFlowRate q_b "flow out of port_b";
  Real Tu(unit="s") "time constant R*V/beta (seed 002 eq. 20 T_u, line to a fixed pressure)";
initial equation
  assert(layout >= 0 and layout <= 2, getInstanceName() + ": layout must be 0, 1 or 2, got " + String(layout));
  assert(R > 0, getInstanceName() + ": R must be > 0, got " + String(R));
  assert(V > 0, getInstanceName() + ": V must be > 0, got " + String(V));
  assert(beta > 0, getInstanceName() + ": beta must be > 0, got " + String(beta));
equation
  port_a.q = q;
  if layout == 1 then
    port_a.p = pm;
    q_b = (pm - port_b.p)/R;
  elseif layout == 2 then
    q = (port_a.p - pm)/R;
    port_b.p = pm;
  else
    q = 2*(port_a.p - pm)/R;
    q_b = 2*(pm - port_b.p)/R;
  end if;
  port_b.q = -q_b;
  V/beta*der(pm) = q - q_b;
  Tu = R*V/beta;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,20},{90,-20}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Line(points={{-60,0},{-40,10},{-20,-10},{0,10},{20,-10},{40,10},{60,0}}, color={0,0,255}),
      Text(extent={{-150,70},{150,30}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>A brake line (supply, return or actuator line of seed 001 &sect;4: resistances R2, R3, R8 and
capacitances C, C6, C7) as a symmetric pi of two laminar halves and one compressible volume:</p>
<pre>  q_a = 2*(p_a - p_m)/R,   q_b = 2*(p_m - p_b)/R
  V/beta*der(p_m) = q_a - q_b</pre>
<p>Between a pressure source and a closed end this is the first-order lag of seed 002 eq. 20,
G2 = Ku/(Tu*s + 1), with Ku = 1 and Tu = (R/2)*V/beta. With the default layout (0) the ports carry no
state, so lines and volumes can be connected directly. <code>layout = 1</code> puts the volume at
<code>port_a</code> (port_a.p is the state, the whole R towards port_b), <code>layout = 2</code> at
<code>port_b</code>: a valve port connected to such a state port has explicit flows, without the
nonlinear algebraic loop \"orifice flow = line flow\" (which the FMU runtime of the project cannot
always solve). Do not connect a state port to a pressure source or to another state port.</p>
</html>"));
end Line;
