within LandingGear.Brakes;
model ThresholdDiscBrake "Multi-disc brake of seed 002 eq. 22: no torque below the return-spring pressure P0, the full pressure clamps from P0 on"
  extends LandingGear.Brakes.BaseClasses.PartialDiscBrake;
  parameter LandingGear.Units.Area APiston = 5.77e-3 "total piston area of the brake housing (> 0)";
  parameter LandingGear.Units.Pressure P0 = 5e5 "pressure taken by the return springs and the running clearance (>= 0)";
  LandingGear.Control.Interfaces.RealInput p(unit="Pa") "brake (piston) pressure"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  Boolean engaged "p >= P0: the pistons hold the disc stack";
initial equation
  assert(APiston > 0, getInstanceName() + ": APiston must be > 0, got " + String(APiston));
  assert(P0 >= 0, getInstanceName() + ": P0 must be >= 0, got " + String(P0));
equation
  // seed 002 eq. 22: M_b = mu_m N_m P_b (R + r)/2 for P_b >= P0, 0 below (a relation with events)
  engaged = p >= P0;
  fn = if engaged then APiston*p else 0;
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
      Line(points={{48,40},{60,40},{60,60},{80,60}}, color={0,0,0}),
      Text(extent={{-150,-110},{150,-140}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Multi-disc brake with the pressure law of seed 002 eq. 22 as written:</p>
<pre>  M_b = 0                                 if P_b &lt; P0
  M_b = mu_m*N_m*A_p*P_b*(R + r)/2         if P_b &ge; P0</pre>
<p>i.e. <code>fn = APiston*p</code> once the pressure has overcome the return springs and the running
clearance (<code>P0</code>), nothing below: the torque steps from zero to
<code>mu*nFaces*APiston*P0*rMean</code> at <code>P0</code>. Eq. 22 multiplies the pressure by the disc
data only; the piston area <code>A_p</code> makes the clamp force a force. The Coulomb torque and its
locked mode (or, with <code>w_eps &gt; 0</code>, its regularised sign), the temperature fade and the heat port are those of
<a href=\"modelica://LandingGear.Brakes.BaseClasses.PartialDiscBrake\">PartialDiscBrake</a>
(<code>rMean = (R + r)/2</code>, <code>nFaces = N_m</code>, <code>muDisc = mu_m</code>).</p>
<p><a href=\"modelica://LandingGear.Brakes.MultiDiscBrake\">MultiDiscBrake</a> subtracts
<code>P0</code> instead, so that its torque rises continuously (an anti-skid loop chatters on a step);
this variant reproduces the braking-law studies of seed 002 (<code>Examples.GearWalkBraking</code>).
Worked example (seed 002 data of <code>Examples.GearWalkData</code>): mu_m = 0.25, N_m = 6,
A_p = 5.77e-3 m2, R = 0.19 m, r = 0.12 m: 1.3415e-3 N.m/Pa, so 9.69 MPa give 13000 N.m and 0.49 MPa
nothing. <code>Tests.GearWalk.BrakeChain</code> checks these numbers.</p>
</html>"));
end ThresholdDiscBrake;
