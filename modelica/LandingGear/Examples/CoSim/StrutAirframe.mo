within LandingGear.Examples.CoSim;
block StrutAirframe "Airframe (sprung mass), linear strut and axle (unsprung mass); input tyre force, output axle velocity"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Mass airframeMass = 1000 "sprung mass on this gear leg (> 0)";
  parameter LandingGear.Units.Mass axleMass = 100 "unsprung mass: axle, wheel, lower strut (> 0)";
  parameter LandingGear.Units.TranslationalSpringConstant strutStiffness = 2e5 "linearised strut stiffness (> 0)";
  parameter LandingGear.Units.TranslationalDampingConstant strutDamping = 1e4 "linearised strut damping (>= 0)";
  parameter LandingGear.Units.Velocity sinkSpeed = 3 "sink speed at touchdown (both masses)";
  parameter LandingGear.Units.DimensionlessRatio liftRatio = 1 "wing lift as a fraction of the airframe weight";
  parameter LandingGear.Units.Acceleration g = 9.81 "gravitational acceleration";
  LandingGear.Control.Interfaces.RealInput fTyre(unit="N") "vertical tyre force on the axle, upward positive"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput vAxle(unit="m/s") "axle vertical velocity, upward positive"
    annotation (Placement(transformation(extent={{100,30},{120,50}})));
  LandingGear.Control.Interfaces.RealOutput stroke(unit="m") "strut compression"
    annotation (Placement(transformation(extent={{100,-50},{120,-30}})));
  LandingGear.Units.Velocity vAirframe(start=-sinkSpeed, fixed=true) "airframe vertical velocity, upward positive";
  LandingGear.Units.Velocity vUnsprung(start=-sinkSpeed, fixed=true) "axle vertical velocity (state)";
  LandingGear.Units.Position s(start=0, fixed=true, nominal=0.1) "strut compression (state; nominal: the drop's 0.14 m stroke scale)";
  LandingGear.Units.Force fStrut "strut force, pushing the airframe up and the axle down";
initial equation
  assert(airframeMass > 0, getInstanceName() + ": airframeMass must be > 0, got " + String(airframeMass));
  assert(axleMass > 0, getInstanceName() + ": axleMass must be > 0, got " + String(axleMass));
  assert(strutStiffness > 0, getInstanceName() + ": strutStiffness must be > 0, got " + String(strutStiffness));
equation
  der(s) = vUnsprung - vAirframe;
  fStrut = strutStiffness*s + strutDamping*der(s);
  airframeMass*der(vAirframe) = -airframeMass*g + liftRatio*airframeMass*g + fStrut;
  axleMass*der(vUnsprung) = -axleMass*g - fStrut + fTyre;
  vAxle = vUnsprung;
  stroke = s;
  annotation (experiment(StopTime=0.15, Interval=0.001),
    Icon(graphics={
      Rectangle(extent={{-60,90},{60,50}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Line(points={{0,50},{0,30},{-20,20},{20,0},{-20,-20},{0,-30},{0,-50}}, color={0,0,0}),
      Rectangle(extent={{-30,-50},{30,-80}}, lineColor={0,0,0}, fillColor={120,120,120}, fillPattern=FillPattern.Solid),
      Text(extent={{-100,-80},{100,-100}}, textString="strut+airframe", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The upper part of the two-body drop test (seed 000 &sect;5.6-5.8), cut at the tyre so that it builds
to an FMU with the tyre force as input and the axle velocity as output (no direct feedthrough):</p>
<pre>  der(s) = vUnsprung - vAirframe
  fStrut = strutStiffness*s + strutDamping*der(s)
  airframeMass*der(vAirframe) = -(1 - liftRatio)*airframeMass*g + fStrut
  axleMass*der(vUnsprung)     = -axleMass*g - fStrut + fTyre</pre>
<p>At t = 0 both masses move down at <code>sinkSpeed</code>, the strut is extended (s = 0) and the
tyre just touches the ground. The strut is linear (a linearised oleo) so that the co-simulation error
study is not dominated by the strut's own nonlinearity; the full oleo-pneumatic strut is in
<code>ShockAbsorbers</code>.</p>
</html>"));
end StrutAirframe;
