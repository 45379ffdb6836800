within LandingGear.Hydraulic.Components;
model Orifice "Fixed orifice: turbulent flow with smooth laminar transition"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.Area A = 1e-6 "flow area";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
  parameter Real lambda_crit(unit="1") = 1000 "critical flow number (laminar-turbulent transition)";
initial equation
  assert(A > 0, getInstanceName() + ": A must be > 0, got " + String(A));
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
equation
  q = LandingGear.Hydraulic.orificeFlow(dp, A, Cd, oil.rho, oil.nu, lambda_crit);
  lossPower = dp*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{100,0}}, color={0,0,255}),
      Polygon(points={{-40,60},{0,10},{40,60},{-40,60}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Polygon(points={{-40,-60},{0,-10},{40,-60},{-40,-60}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Sharp-edged orifice (seed: shock-absorber orifice law
F = &rho; A_h^3 v|v| / (2 C_d^2 A_o^2), i.e. q = C_d A_o sqrt(2 dp/&rho;)):</p>
<pre>  q = Cd*A*sqrt(2/rho) * dp / (dp^2 + dp_tr^2)^(1/4),   dp_tr = rho/2*(lambda_crit*nu/Dh)^2</pre>
<p>turbulent (<code>q = Cd*A*sqrt(2|dp|/rho)*sign(dp)</code>) for |dp| &gt;&gt; dp_tr and laminar
(<code>q = Cd*A*2*Dh*dp/(rho*lambda_crit*nu)</code>) for |dp| &lt;&lt; dp_tr; see
<code>orificeFlow</code>. Dissipated power <code>dp*q</code> goes to the optional heat port.
Initialisation fails if <code>A &le; 0</code>.</p></html>"));
end Orifice;
