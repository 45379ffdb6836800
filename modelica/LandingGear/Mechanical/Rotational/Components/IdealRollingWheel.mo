within LandingGear.Mechanical.Rotational.Components;
model IdealRollingWheel "Wheel rolling without slip: rotation to translation with radius R"
  parameter LandingGear.Units.Length R = 0.3 "wheel radius";
  LandingGear.Mechanical.Rotational.Interfaces.Flange_a flangeR "wheel axle (rotational)"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flangeT "contact point (translational)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
initial equation
  assert(R > 0, getInstanceName() + ": R must be > 0, got " + String(R));
equation
  flangeR.phi*R = flangeT.s;
  0 = R*flangeT.f + flangeR.tau;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-20,20},{20,-20}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{-100,0},{-20,0}}, color={0,0,0}), Line(points={{-80,-60},{100,-60},{100,0}}, color={0,127,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal rolling: <code>s = R*phi</code>,
<code>tau = -R*f</code> (power conserving). Tyre slip is modelled in <code>LandingGear.Tyres</code>.</p></html>"));
end IdealRollingWheel;
