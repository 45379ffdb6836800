within LandingGear.Mechanical.Rotational.Components;
model Spring "Linear torsional spring"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliant;
  parameter LandingGear.Units.RotationalSpringConstant c(min=0) = 1e4 "spring constant";
  parameter LandingGear.Units.Angle phi_rel0 = 0 "unstretched spring angle";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
equation
  tau = c*(phi_rel - phi_rel0);
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0},{-45,30},{-15,-30},{15,30},{45,-30},{60,0},{100,0}}, color={0,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-50},{150,-80}}, textString="c=%c")}),
    Documentation(info="<html><p>Torsional spring <code>tau = c*(phi_rel - phi_rel0)</code>,
<code>phi_rel = flange_b.phi - flange_a.phi</code>.</p></html>"));
end Spring;
