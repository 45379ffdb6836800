within LandingGear.Hydraulic.Components;
model ServoValve3Way "Three-way servo valve (P, T, A) with second-order spool dynamics"
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A_max = 2e-6 "orifice area of each land at full spool opening";
  parameter LandingGear.Units.Area A_leak(min=0) = 1e-10 "leakage area of each land";
  parameter LandingGear.Units.Frequency f_n = 80 "natural frequency of the spool";
  parameter LandingGear.Units.DampingRatio zeta = 0.7 "damping ratio of the spool";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number";
  LandingGear.Hydraulic.Interfaces.Port_a port_P "supply (pressure) port"
    annotation (Placement(transformation(extent={{-70,-110},{-50,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_T "return (tank) port"
    annotation (Placement(transformation(extent={{50,-110},{70,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_A "service (load) port"
    annotation (Placement(transformation(extent={{-10,90},{10,110}})));
  LandingGear.Control.Interfaces.RealInput u(unit="1") "normalised spool command -1..1 (+: P->A, -: A->T)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  Real x(unit="1", start=0) "normalised spool position";
  Real v_x(unit="1/s", start=0, nominal=2*3.14159265358979*f_n) "spool velocity (nominal w_n: a full stroke in 1/w_n)";
  LandingGear.Units.VolumeFlowRate q_PA "flow from P to A";
  LandingGear.Units.VolumeFlowRate q_AT "flow from A to T";
  LandingGear.Units.Area A_PA "open area P->A";
  LandingGear.Units.Area A_AT "open area A->T";
protected
  parameter LandingGear.Units.AngularFrequency w_n = 2*3.14159265358979*f_n "spool natural frequency";
initial equation
  assert(A_max > 0, getInstanceName() + ": A_max must be > 0, got " + String(A_max));
  assert(f_n > 0, getInstanceName() + ": f_n must be > 0, got " + String(f_n));
  x = noEvent(min(1, max(-1, u)));
  v_x = 0;
equation
  der(x) = v_x;
  der(v_x) = w_n*w_n*(noEvent(min(1, max(-1, u))) - x) - 2*zeta*w_n*v_x;
  A_PA = A_max*noEvent(min(1, max(0, x))) + A_leak;
  A_AT = A_max*noEvent(min(1, max(0, -x))) + A_leak;
  q_PA = LandingGear.Hydraulic.orificeFlow(port_P.p - port_A.p, A_PA, Cd, oil.rho, oil.nu, lambda_crit);
  q_AT = LandingGear.Hydraulic.orificeFlow(port_A.p - port_T.p, A_AT, Cd, oil.rho, oil.nu, lambda_crit);
  port_P.q = q_PA;
  port_T.q = -q_AT;
  port_A.q = q_AT - q_PA;
  lossPower = (port_P.p - port_A.p)*q_PA + (port_A.p - port_T.p)*q_AT;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-30,60},{-30,-60}}, color={0,0,0}), Line(points={{30,60},{30,-60}}, color={0,0,0}),
      Line(points={{-60,-60},{0,50}}, color={0,0,255}), Polygon(points={{0,50},{-12,34},{4,30},{0,50}}, lineColor={0,0,255}, fillColor={0,0,255}, fillPattern=FillPattern.Solid),
      Line(points={{60,-60},{60,40}}, color={0,0,255}), Line(points={{0,60},{0,90}}, color={0,0,255}),
      Line(points={{-60,-60},{-60,-90}}, color={0,0,255}), Line(points={{60,-60},{60,-90}}, color={0,0,255}),
      Text(extent={{-150,130},{150,100}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-90,-60},{-40,-90}}, textString="P"), Text(extent={{40,-60},{90,-90}}, textString="T"),
      Text(extent={{10,95},{50,65}}, textString="A")}),
    Documentation(info="<html><p>Pressure-control / flow servo valve with three ports, as the brake
servo valve of the anti-skid seed (Amesim model). The spool follows the command <code>u</code>
(clipped to &plusmn;1) as a second-order system:</p>
<pre>  der(der(x)) = w_n^2*(u - x) - 2*zeta*w_n*der(x),   w_n = 2*pi*f_n</pre>
<p>so a step gives the overshoot <code>exp(-zeta*pi/sqrt(1-zeta^2))</code> at
<code>t_p = pi/(w_n*sqrt(1-zeta^2))</code>. Positive <code>x</code> opens P&rarr;A, negative opens
A&rarr;T; each land is a turbulent orifice of area <code>A_max*|x| + A_leak</code>
(<code>orificeFlow</code>).</p>
<p>Scaling: the spool velocity <code>v_x</code> has the nominal w_n (a full stroke, the scale of
<code>x</code>, in 1/w_n), as in <code>BrakeHydraulics.ServoValve</code>: an importer that takes its
absolute tolerances from the nominals (atol = rtol*nominal) then holds position and velocity to the
same relative accuracy; with the unit nominal the velocity was held w_n = 503 times tighter (80 Hz).</p></html>"));
end ServoValve3Way;
