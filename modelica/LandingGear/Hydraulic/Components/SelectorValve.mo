within LandingGear.Hydraulic.Components;
model SelectorValve "Gear selector valve: up / neutral / down, 4 ports (supply P, return T, services A and B), float neutral"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A_max = 1e-6 "area of each land fully open in the up or down position (> 0)";
  parameter LandingGear.Units.Area A_float = 1e-5 "area of A->T and of B->T in neutral (float: the free-fall path), >= 0";
  parameter LandingGear.Units.Area A_leak(min=0) = 1e-12 "leakage area of each land";
  parameter LandingGear.Units.Time T = 0.05 "time constant of the spool (> 0)";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient (> 0)";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number";
  LandingGear.Hydraulic.Interfaces.Port_a port_P "supply (pressure) port"
    annotation (Placement(transformation(extent={{-70,-110},{-50,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_T "return (tank) port"
    annotation (Placement(transformation(extent={{50,-110},{70,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_A "service port A (up line: cap side of the gear actuator)"
    annotation (Placement(transformation(extent={{-70,90},{-50,110}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_B "service port B (down line: rod side of the gear actuator)"
    annotation (Placement(transformation(extent={{50,90},{70,110}})));
  LandingGear.Control.Interfaces.RealInput u(unit="1") "selector command: 1 up (P->A, B->T), 0 neutral (A, B -> T), -1 down (P->B, A->T)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  Real x(unit="1") "spool position -1..1";
  LandingGear.Units.Area A_PA "open area P->A";
  LandingGear.Units.Area A_PB "open area P->B";
  LandingGear.Units.Area A_AT "open area A->T";
  LandingGear.Units.Area A_BT "open area B->T";
  LandingGear.Units.VolumeFlowRate q_PA "flow P->A";
  LandingGear.Units.VolumeFlowRate q_PB "flow P->B";
  LandingGear.Units.VolumeFlowRate q_AT "flow A->T";
  LandingGear.Units.VolumeFlowRate q_BT "flow B->T";
  LandingGear.Units.Power lossPower "power throttled in the four lands";
initial equation
  assert(A_max > 0, getInstanceName() + ": A_max must be > 0, got " + String(A_max));
  assert(A_float >= 0, getInstanceName() + ": A_float must be >= 0, got " + String(A_float));
  assert(T > 0, getInstanceName() + ": T must be > 0, got " + String(T));
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
  x = 0;
equation
  der(x) = (noEvent(min(1, max(-1, u))) - x)/T;
  A_PA = A_max*noEvent(max(x, 0)) + A_leak;
  A_PB = A_max*noEvent(max(-x, 0)) + A_leak;
  A_AT = A_max*noEvent(max(-x, 0)) + A_float*(1 - noEvent(abs(x))) + A_leak;
  A_BT = A_max*noEvent(max(x, 0)) + A_float*(1 - noEvent(abs(x))) + A_leak;
  q_PA = LandingGear.Hydraulic.orificeFlow(port_P.p - port_A.p, A_PA, Cd, oil.rho, oil.nu, lambda_crit);
  q_PB = LandingGear.Hydraulic.orificeFlow(port_P.p - port_B.p, A_PB, Cd, oil.rho, oil.nu, lambda_crit);
  q_AT = LandingGear.Hydraulic.orificeFlow(port_A.p - port_T.p, A_AT, Cd, oil.rho, oil.nu, lambda_crit);
  q_BT = LandingGear.Hydraulic.orificeFlow(port_B.p - port_T.p, A_BT, Cd, oil.rho, oil.nu, lambda_crit);
  port_P.q = q_PA + q_PB;
  port_T.q = -(q_AT + q_BT);
  port_A.q = q_AT - q_PA;
  port_B.q = q_BT - q_PB;
  lossPower = (port_P.p - port_A.p)*q_PA + (port_P.p - port_B.p)*q_PB + (port_A.p - port_T.p)*q_AT + (port_B.p - port_T.p)*q_BT;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,50},{-30,-50}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-30,50},{30,-50}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{30,50},{90,-50}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-80,-50},{-80,50}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{-40,50},{-40,-50}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{-20,50},{0,-50},{20,50}}, color={0,0,255}),
      Line(points={{40,-50},{80,50}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{80,-50},{40,50}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{-60,-90},{-60,-50}}, color={0,0,255}), Line(points={{60,-90},{60,-50}}, color={0,0,255}),
      Line(points={{-60,90},{-60,50}}, color={0,0,255}), Line(points={{60,90},{60,50}}, color={0,0,255}),
      Text(extent={{-90,-56},{-50,-86}}, textString="P"), Text(extent={{50,-56},{90,-86}}, textString="T"),
      Text(extent={{-50,86},{-10,56}}, textString="A"), Text(extent={{10,86},{50,56}}, textString="B"),
      Text(extent={{-150,140},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>The selector valve of a gear extension/retraction circuit (seed 000
&sect;5.3): three positions set by the command <code>u</code>, the spool following it with a first-order
lag <code>T*dx/dt = u - x</code> (u clipped to &plusmn;1):</p>
<ul><li><b>up</b> (x = 1): P&rarr;A (cap side of the actuator: the gear retracts), B&rarr;T;</li>
<li><b>neutral</b> (x = 0): P blocked, A&rarr;T and B&rarr;T through <code>A_float</code> (float: the
lines are depressurised, the locks hold the gear, and a gear released with no supply can fall under
gravity and drag, the oil it displaces throttled by A_float);</li>
<li><b>down</b> (x = -1): P&rarr;B, A&rarr;T.</li></ul>
<pre>  A_PA = A_max*max(x,0),   A_PB = A_max*max(-x,0)
  A_AT = A_max*max(-x,0) + A_float*(1 - |x|),   A_BT = A_max*max(x,0) + A_float*(1 - |x|)
  q = orificeFlow(dp, A + A_leak)   (turbulent: q = Cd*A*sqrt(2*dp/rho))</pre>
<p>Worked example: up, P at 20.7 MPa, A at 10 MPa, A_max = 1e-6 m2: q_PA = 0.7*1e-6*sqrt(2*10.7e6/850)
= 1.1107e-4 m3/s (6.66 L/min). Invalid areas, time constant or discharge coefficient are rejected at
initialization.</p></html>"));
end SelectorValve;
