within LandingGear.Mechanical.Rotational.Components;
model Damper "Linear torsional damper (dissipated power to the optional heat port)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 1 "damping constant";
initial equation
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  tau = d*w_rel;
  lossPower = tau*w_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0}}, color={0,0,0}),
      Line(points={{-60,-30},{-60,30}}, color={0,0,0}),
      Line(points={{-60,30},{60,30}}, color={0,0,0}),
      Line(points={{-60,-30},{60,-30}}, color={0,0,0}),
      Rectangle(extent={{-60,30},{30,-30}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,0},{100,0}}, color={0,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-50},{150,-80}}, textString="d=%d")}),
    Documentation(info="<html><p>Torsional viscous damper <code>tau = d*w_rel</code>; power
<code>d*w_rel^2</code> goes to the optional heat port.</p></html>"));
end Damper;
