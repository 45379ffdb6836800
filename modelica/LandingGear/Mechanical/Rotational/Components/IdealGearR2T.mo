within LandingGear.Mechanical.Rotational.Components;
model IdealGearR2T "Ideal rack and pinion / ball screw: rotation to translation"
  parameter Real ratio(unit="rad/m") = 1 "transmission ratio flangeR.phi/flangeT.s";
  LandingGear.Mechanical.Rotational.Interfaces.Flange_a flangeR "rotational flange"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flangeT "translational flange"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
initial equation
  assert(abs(ratio) > 0, getInstanceName() + ": ratio must be non-zero, got " + String(ratio));
equation
  flangeR.phi = ratio*flangeT.s;
  0 = ratio*flangeR.tau + flangeT.f;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-50,70},{30,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-80,-10},{80,-30}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
      Line(points={{-100,0},{-50,30}}, color={0,0,0}), Line(points={{80,-20},{100,-20},{100,0}}, color={0,127,0}),
      Text(extent={{-150,110},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal rotation-to-translation transmission (rack, screw):
<code>flangeR.phi = ratio*flangeT.s</code>, <code>flangeT.f = -ratio*flangeR.tau</code>. Lives in
<code>Rotational</code>; for a wheel with radius R see <code>IdealRollingWheel</code> (ratio = 1/R).</p></html>"));
end IdealGearR2T;
