within LandingGear.Mechanical.Rotational.Components;
model SpringDamper "Linear torsional spring and damper in parallel"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalSpringConstant c(min=0) = 1e4 "spring constant";
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 1 "damping constant";
  parameter LandingGear.Units.Angle phi_rel0 = 0 "unstretched spring angle";
  LandingGear.Units.Torque tau_c "spring torque";
  LandingGear.Units.Torque tau_d "damper torque";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  tau_c = c*(phi_rel - phi_rel0);
  tau_d = d*w_rel;
  tau = tau_c + tau_d;
  lossPower = tau_d*w_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-80,0},{-80,40},{-60,40},{-45,60},{-15,20},{15,60},{45,20},{60,40},{80,40},{80,0},{100,0}}, color={0,0,0}),
      Line(points={{-80,0},{-80,-40},{-40,-40}}, color={0,0,0}),
      Rectangle(extent={{-40,-25},{30,-55}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,-40},{80,-40},{80,0}}, color={0,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Torsional spring and damper in parallel:
<code>tau = c*(phi_rel - phi_rel0) + d*w_rel</code>.</p></html>"));
end SpringDamper;
