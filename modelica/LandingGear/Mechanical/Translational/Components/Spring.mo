within LandingGear.Mechanical.Translational.Components;
model Spring "Linear translational spring"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliant;
  parameter LandingGear.Units.TranslationalSpringConstant c(min=0) = 1e4 "spring constant";
  parameter LandingGear.Units.Length s_rel0 = 0 "unstretched spring length";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
equation
  f = c*(s_rel - s_rel0);
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0},{-45,30},{-15,-30},{15,30},{45,-30},{60,0},{100,0}}, color={0,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-50},{150,-80}}, textString="c=%c")}),
    Documentation(info="<html><p>Ideal linear spring: <code>f = c*(s_rel - s_rel0)</code>, with
<code>s_rel = flange_b.s - flange_a.s</code>; <code>f</code> acts on flange_b and is positive in tension.
Stored energy c*(s_rel - s_rel0)^2/2.</p></html>"));
end Spring;
