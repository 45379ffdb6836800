within LandingGear.Hydraulic.Components;
model LaminarResistance "Linear (laminar) hydraulic resistance"
  extends LandingGear.Hydraulic.Interfaces.PartialTwoPort;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.HydraulicResistance R = 1e10 "resistance dp/q";
initial equation
  assert(R > 0, getInstanceName() + ": R must be > 0, got " + String(R));
equation
  dp = R*q;
  lossPower = dp*q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0}}, color={0,0,255}), Line(points={{60,0},{100,0}}, color={0,0,255}),
      Rectangle(extent={{-60,25},{60,-25}}, lineColor={0,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-50,-15},{50,15}}, color={0,0,255}),
      Text(extent={{-150,80},{150,40}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Laminar resistance <code>dp = R*q</code> (the R element of a
hydraulic bond graph). For a round pipe, Hagen-Poiseuille gives
<code>R = 128*rho*nu*L/(pi*D^4)</code>.</p></html>"));
end LaminarResistance;
