within LandingGear.Mechanical.Rotational.Components;
model IdealGear "Ideal gear without inertia, friction or backlash"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialTwoFlanges;
  parameter Real ratio(unit="1") = 1 "transmission ratio flange_a.phi/flange_b.phi";
initial equation
  assert(abs(ratio) > 0, getInstanceName() + ": ratio must be non-zero, got " + String(ratio));
equation
  flange_a.phi = ratio*flange_b.phi;
  0 = ratio*flange_a.tau + flange_b.tau;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-40,60},{-20,-20}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{20,80},{40,-60}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Line(points={{-100,0},{-40,0}}, color={0,0,0}), Line(points={{40,-20},{100,-20},{100,0}}, color={0,0,0}),
      Text(extent={{-150,120},{150,90}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-70},{150,-100}}, textString="ratio=%ratio")}),
    Documentation(info="<html><p>Ideal gear: <code>flange_a.phi = ratio*flange_b.phi</code>,
<code>flange_b.tau = -ratio*flange_a.tau</code> (power conserving: torque multiplied by
<code>ratio</code>, speed divided by it).</p></html>"));
end IdealGear;
