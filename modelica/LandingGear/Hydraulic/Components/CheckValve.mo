within LandingGear.Hydraulic.Components;
model CheckValve "Check valve: opens from port_a to port_b above a cracking pressure"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A_max = 1e-5 "flow area when fully open";
  parameter LandingGear.Units.Area A_leak(min=0) = 1e-12 "leakage area when closed";
  parameter LandingGear.Units.PressureDifference dp_crack = 1e5 "cracking pressure drop";
  parameter LandingGear.Units.PressureDifference dp_open = 3e5 "pressure drop at full opening";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number";
  Real x(unit="1") "opening fraction 0..1";
initial equation
  assert(A_max > 0, getInstanceName() + ": A_max must be > 0, got " + String(A_max));
  assert(dp_open > dp_crack, getInstanceName() + ": dp_open must be > dp_crack, got " + String(dp_open));
equation
  x = noEvent(min(1, max(0, (dp - dp_crack)/(dp_open - dp_crack))));
  q = LandingGear.Hydraulic.orificeFlow(dp, A_max*x + A_leak, Cd, oil.rho, oil.nu, lambda_crit);
  lossPower = dp*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-40,0}}, color={0,0,255}), Line(points={{40,0},{100,0}}, color={0,0,255}),
      Ellipse(extent={{-30,30},{30,-30}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,40},{30,-40}}, color={0,0,0}, thickness=0.5),
      Line(points={{30,0},{60,30},{70,-30},{80,20}}, color={0,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Poppet check valve. The opening grows linearly with the pressure
drop between cracking and full opening, and the flow follows the orifice law:</p>
<pre>  x = clamp((dp - dp_crack)/(dp_open - dp_crack), 0, 1)
  q = orificeFlow(dp, A_max*x + A_leak)</pre>
<p>Closed (leakage only) for dp &le; dp_crack, also for reverse pressure.</p></html>"));
end CheckValve;
