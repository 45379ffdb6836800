within LandingGear.Brakes;
model MultiDiscBrake "Multi-disc brake driven by the brake pressure (seed 000 eq. 5.19, seed 002 eq. 22)"
  extends LandingGear.Brakes.BaseClasses.PartialDiscBrake;
  parameter LandingGear.Units.Area APiston = 7.5e-3 "total piston area of the brake housing (> 0)";
  parameter LandingGear.Units.Pressure P0 = 0 "pressure taken by the return springs and the running clearance (>= 0)";
  LandingGear.Control.Interfaces.RealInput p(unit="Pa") "brake (piston) pressure"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
initial equation
  assert(APiston > 0, getInstanceName() + ": APiston must be > 0, got " + String(APiston));
  assert(P0 >= 0, getInstanceName() + ": P0 must be >= 0, got " + String(P0));
equation
  fn = APiston*noEvent(max(p - P0, 0));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,10},{-40,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{40,10},{90,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-40,70},{-28,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-24,60},{-12,-60}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-8,70},{4,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{8,60},{20,-60}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{24,70},{36,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Line(points={{0,100},{0,70}}, color={0,0,127}),
      Line(points={{0,-70},{0,-90}}, color={191,0,0}),
      Text(extent={{-150,-110},{150,-140}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Multi-disc brake whose clamping force comes from the brake pressure <code>p</code>:</p>
<pre>  fn  = APiston*max(p - P0, 0)
  tau = mu(T)*nFaces*fn*rMean*dir (sliding; locked: the holding torque up to that value)</pre>
<p>which is seed 000 eq. 5.19 (C = p*A*mu_disc*R_B, with A the lining area loaded by the pistons) and
seed 002 eq. 22 (M_b = mu_m*N_m*P_b*(R + r)/2 for P_b &ge; P0, zero below P0), with the difference
that the return-spring threshold P0 is subtracted, so the torque rises continuously from zero at
P0 instead of jumping (a jump would make the anti-skid loop chatter). The friction
coefficient depends on the disc temperature of the heat port (see
<a href=\"modelica://LandingGear.Brakes.BaseClasses.PartialDiscBrake\">PartialDiscBrake</a>); connect the port to a
<a href=\"modelica://LandingGear.Brakes.HeatSink\">HeatSink</a>.</p>
</html>"));
end MultiDiscBrake;
