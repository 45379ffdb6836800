within LandingGear.Brakes;
model ForceDiscBrake "Multi-disc brake driven by the clamping force of a brake actuator (seed 001 §2, §4)"
  extends LandingGear.Brakes.BaseClasses.PartialDiscBrake;
  LandingGear.Control.Interfaces.RealInput fClamp(unit="N") "clamping force of the piston on the disc stack"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
equation
  fn = noEvent(max(fClamp, 0));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,10},{-40,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{40,10},{90,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-40,70},{-28,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-24,60},{-12,-60}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-8,70},{4,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{8,60},{20,-60}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{24,70},{36,-70}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Polygon(points={{-10,100},{10,100},{0,76},{-10,100}}, lineColor={0,0,0}, fillColor={0,127,0}, fillPattern=FillPattern.Solid),
      Line(points={{0,-70},{0,-90}}, color={191,0,0}),
      Text(extent={{-150,-110},{150,-140}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Multi-disc brake whose clamping force is the contact force <code>fClamp</code> of a brake
actuator (<a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a>, which
already contains the return spring and the 1&nbsp;mm running clearance of seed 001 &sect;4):</p>
<pre>  fn  = max(fClamp, 0)
  tau = mu(T)*nFaces*fn*rMean*dir (sliding; locked: the holding torque up to that value)</pre>
<p>This is the chain of seed 001 &sect;2: \"the effective contact force is multiplied by a gain that
represents the number of rotor-stator contact surfaces and then it is converted into a torque\"
with a temperature-dependent friction coefficient.</p>
</html>"));
end ForceDiscBrake;
