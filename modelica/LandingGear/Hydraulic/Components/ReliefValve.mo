within LandingGear.Hydraulic.Components;
model ReliefValve "Pressure relief valve with cracking pressure, full-open pressure and hysteresis"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.PressureDifference p_crack = 2.2e7 "cracking pressure drop (rising)";
  parameter LandingGear.Units.PressureDifference p_full = 2.4e7 "pressure drop at full opening (rising)";
  parameter LandingGear.Units.PressureDifference dp_hys(min=0) = 1e6 "hysteresis: closing curve lies dp_hys below the opening curve";
  parameter LandingGear.Units.Area A_max = 1e-5 "flow area when fully open";
  parameter LandingGear.Units.Area A_leak(min=0) = 1e-12 "leakage area when closed";
  parameter LandingGear.Units.Time T_valve = 1e-3 "time constant of the poppet";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number";
  Real x(unit="1") "opening fraction 0..1";
  Real x_open(unit="1") "opening on the rising (opening) curve";
  Real x_close(unit="1") "opening on the falling (closing) curve";
initial equation
  assert(p_full > p_crack, getInstanceName() + ": p_full must be > p_crack, got " + String(p_full));
  assert(A_max > 0, getInstanceName() + ": A_max must be > 0, got " + String(A_max));
  assert(T_valve > 0, getInstanceName() + ": T_valve must be > 0, got " + String(T_valve));
  x = x_open;
equation
  x_open = noEvent(min(1, max(0, (dp - p_crack)/(p_full - p_crack))));
  x_close = noEvent(min(1, max(0, (dp - p_crack + dp_hys)/(p_full - p_crack))));
  T_valve*der(x) = noEvent(min(max(x, x_open), x_close)) - x;
  q = LandingGear.Hydraulic.orificeFlow(dp, A_max*x + A_leak, Cd, oil.rho, oil.nu, lambda_crit);
  lossPower = dp*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-40,60},{40,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-100,0},{-40,0}}, color={0,0,255}), Line(points={{40,0},{100,0}}, color={0,0,255}),
      Line(points={{-20,-40},{20,40}}, color={0,0,0}), Polygon(points={{20,40},{6,28},{22,22},{20,40}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Line(points={{40,30},{60,50},{70,20},{80,50},{90,20}}, color={0,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Direct-acting relief valve (port_a: protected line, port_b: return).
Static opening characteristic with hysteresis (a play operator between two curves):</p>
<pre>  x_open  = clamp((dp - p_crack)/(p_full - p_crack), 0, 1)          rising pressure
  x_close = clamp((dp - p_crack + dp_hys)/(p_full - p_crack), 0, 1)   falling pressure
  T_valve*der(x) = clamp(x, x_open, x_close) - x</pre>
<p>The valve cracks at <code>p_crack</code> when the pressure rises, is fully open at
<code>p_full</code>, and reseats at <code>p_crack - dp_hys</code> when the pressure falls; in
between the poppet stays where it is. Flow through the opening: <code>orificeFlow(dp, A_max*x +
A_leak)</code>.</p></html>"));
end ReliefValve;
