within LandingGear.Examples.CoSim;
block Tyre "Vertical tyre with stiffness and damping; input axle velocity, output tyre force"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.TranslationalSpringConstant tyreStiffness = 1e6 "vertical tyre stiffness (> 0)";
  parameter LandingGear.Units.TranslationalDampingConstant tyreDamping = 2e3 "vertical tyre damping (>= 0)";
  LandingGear.Control.Interfaces.RealInput vAxle(unit="m/s") "axle vertical velocity, upward positive"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput fTyre(unit="N") "vertical ground force on the axle, upward positive"
    annotation (Placement(transformation(extent={{100,30},{120,50}})));
  LandingGear.Control.Interfaces.RealOutput deflection(unit="m") "tyre deflection"
    annotation (Placement(transformation(extent={{100,-50},{120,-30}})));
  LandingGear.Units.Position delta(start=0, fixed=true) "tyre deflection (state), positive when compressed";
initial equation
  assert(tyreStiffness > 0, getInstanceName() + ": tyreStiffness must be > 0, got " + String(tyreStiffness));
  assert(tyreDamping >= 0, getInstanceName() + ": tyreDamping must be >= 0, got " + String(tyreDamping));
equation
  der(delta) = -vAxle;
  fTyre = noEvent(max(0, tyreStiffness*delta - tyreDamping*vAxle));
  deflection = delta;
  annotation (experiment(StopTime=0.15, Interval=0.001),
    Icon(graphics={
      Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-25,25},{25,-25}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Line(points={{-90,-70},{90,-70}}, color={0,0,0}),
      Text(extent={{-100,-75},{100,-100}}, textString="tyre", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The tyre of the two-body drop test (seed 000 &sect;5.6-5.8; linear tyre as in seed 004), cut at the
axle so that it builds to an FMU with the axle velocity as input and the tyre force as output:</p>
<pre>  der(delta) = -vAxle
  fTyre = max(0, tyreStiffness*delta - tyreDamping*vAxle)</pre>
<p>The tyre only pushes (no adhesion): when the axle lifts off, the force is zero. The max() is
continuous in its arguments, so it is wrapped in noEvent. The tyre force depends directly on the
input (damping): direct feedthrough, so the master evaluates the tyre after the strut in
Gauss-Seidel order.</p>
</html>"));
end Tyre;
