within LandingGear.Mechanical.Translational.Components;
model SpringDamper "Linear spring and damper in parallel"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.TranslationalSpringConstant c(min=0) = 1e4 "spring constant";
  parameter LandingGear.Units.TranslationalDampingConstant d(min=0) = 100 "damping constant";
  parameter LandingGear.Units.Length s_rel0 = 0 "unstretched spring length";
  LandingGear.Units.Force f_c "spring force";
  LandingGear.Units.Force f_d "damper force";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  f_c = c*(s_rel - s_rel0);
  f_d = d*v_rel;
  f = f_c + f_d;
  lossPower = f_d*v_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-80,0},{-80,40},{-60,40},{-45,60},{-15,20},{15,60},{45,20},{60,40},{80,40},{80,0},{100,0}}, color={0,0,0}),
      Line(points={{-80,0},{-80,-40},{-40,-40}}, color={0,0,0}),
      Rectangle(extent={{-40,-25},{30,-55}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,-40},{80,-40},{80,0}}, color={0,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Spring and damper in parallel:
<code>f = c*(s_rel - s_rel0) + d*v_rel</code>. Damper power <code>d*v_rel^2</code> goes to the
optional heat port.</p></html>"));
end SpringDamper;
