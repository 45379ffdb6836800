within LandingGear.Hydraulic.Components;
model VariableOrifice "Orifice whose area is an input signal"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number (laminar-turbulent transition)";
  parameter LandingGear.Units.Area A_leak(min=0) = 0 "leakage area added to the input area";
  LandingGear.Control.Interfaces.RealInput A(unit="m2") "flow area [m2] (negative values count as 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
initial equation
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
equation
  q = LandingGear.Hydraulic.orificeFlow(dp, noEvent(max(A, 0)) + A_leak, Cd, oil.rho, oil.nu, lambda_crit);
  lossPower = dp*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{100,0}}, color={0,0,255}),
      Polygon(points={{-40,60},{0,10},{40,60},{-40,60}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Polygon(points={{-40,-60},{0,-10},{40,-60},{-40,-60}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{-60,-70},{60,70}}, color={0,0,0}, thickness=0.5),
      Polygon(points={{60,70},{40,62},{52,50},{60,70}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,-70},{150,-110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Orifice with the area given by the input <code>A</code> (plus
<code>A_leak</code>), same flow law as <code>Orifice</code>
(<code>q = Cd*A*sqrt(2/rho)*dp/(dp^2 + dp_tr^2)^(1/4)</code>); the transition pressure
<code>dp_tr</code> follows the current area through its hydraulic diameter. Used for metering pins,
valves and servo-valve lands.</p></html>"));
end VariableOrifice;
