within LandingGear.Airframe;
package Longitudinal "Longitudinal (runway) motion of the aircraft"
  extends LandingGear.Icons.Package;

model Aircraft "Aircraft as a point mass on the runway: lift, drag, spoiler lift dump, main-gear normal force (seed 000 eq. 5.9, seed 001 eq. 3-5)"
  parameter LandingGear.Units.Mass M = 13500 "aircraft mass (> 0)";
  parameter LandingGear.Units.Velocity v_start = 61.7 "ground speed at t = 0 (touchdown)";
  parameter LandingGear.Units.Area S = 45 "wing reference area (> 0)";
  parameter Real CL(unit="1") = 1.0 "lift coefficient in the landing configuration, on ground";
  parameter Real CD(unit="1") = 0.1 "drag coefficient in the landing configuration, spoilers deployed (>= 0)";
  parameter LandingGear.Units.Density rho = 1.225 "air density (> 0)";
  parameter LandingGear.Units.DimensionlessRatio mainGearShare = 0.85 "share of the weight on the main gear (seed 001 eq. 3)";
  parameter LandingGear.Units.DimensionlessRatio liftRemaining = 0.2 "share of the lift left by the spoilers (seed 001: spoilers dump 80 %)";
  parameter Real frictionFactor(unit="1") = 0.015 "constant friction force factor F_F = frictionFactor*M*g (seed 001 eq. 5: 0.1*0.15)";
  parameter Integer nWheels = 4 "number of main wheels sharing the normal force (>= 1)";
  parameter LandingGear.Units.Velocity vStop = 15/3.6 "stop condition: speed below which the landing run is over";
  parameter LandingGear.Units.Velocity v_eps = 0.1 "regularisation speed of the constant friction force (> 0)";
  parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
  LandingGear.Mechanical.Translational.Interfaces.Flange_a flange "main-gear axles (all wheel axles connect here)"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Control.Interfaces.RealOutput normalForce(unit="N") "normal force per main wheel (seed 001 eq. 3)"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  LandingGear.Control.Interfaces.RealOutput speed(unit="m/s") "ground speed"
    annotation (Placement(transformation(extent={{100,10},{120,30}})));
  LandingGear.Control.Interfaces.RealOutput distance(unit="m") "distance run since touchdown"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}})));
  LandingGear.Control.Interfaces.BooleanOutput stopped "true once the speed is below vStop"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  LandingGear.Units.Position s(start=0, fixed=true) "position along the runway";
  LandingGear.Units.Velocity v(start=v_start, fixed=true) "ground speed";
  LandingGear.Units.Acceleration a "acceleration (negative when decelerating)";
  LandingGear.Units.Force L "lift 0.5*rho*CL*S*v^2 (seed 000 eq. 5.9)";
  LandingGear.Units.Force D "drag 0.5*rho*CD*S*v^2 (seed 001 eq. 4)";
  LandingGear.Units.Force FF "constant friction force (seed 001 eq. 5)";
  LandingGear.Units.Force Fgear "force of the main-gear wheels on the aircraft (forward positive)";
initial equation
  assert(M > 0, getInstanceName() + ": M must be > 0, got " + String(M));
  assert(S > 0, getInstanceName() + ": S must be > 0, got " + String(S));
  assert(CD >= 0, getInstanceName() + ": CD must be >= 0, got " + String(CD));
  assert(rho > 0, getInstanceName() + ": rho must be > 0, got " + String(rho));
  assert(nWheels >= 1, getInstanceName() + ": nWheels must be >= 1, got " + String(nWheels));
  assert(mainGearShare > 0 and mainGearShare <= 1, getInstanceName() + ": mainGearShare must be in (0, 1], got " + String(mainGearShare));
  assert(v_eps > 0, getInstanceName() + ": v_eps must be > 0, got " + String(v_eps));
equation
  flange.s = s;
  v = der(s);
  a = der(v);
  L = 0.5*rho*CL*S*v^2;
  D = 0.5*rho*CD*S*v^2;
  FF = frictionFactor*M*g*v/sqrt(v*v + v_eps*v_eps);
  Fgear = flange.f;
  M*a = Fgear - D - FF;
  normalForce = noEvent(max(0, (g*mainGearShare*M - liftRemaining*L)/nWheels));
  speed = v;
  distance = s;
  stopped = v < vStop;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Polygon(points={{-90,0},{-60,14},{70,14},{90,30},{96,30},{90,0},{-90,0}}, lineColor={0,0,0},
      fillColor={230,230,230}, fillPattern=FillPattern.Solid),
      Polygon(points={{-10,8},{30,8},{10,-30},{0,-30},{-10,8}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-10,-40},{10,-60}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Line(points={{-100,-62},{100,-62}}, color={0,0,0}),
      Line(points={{-40,40},{-80,40}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-100,-70},{100,-96}}, textString="M=%M", textColor={0,0,0})}),
    Documentation(info="<html>
<p>Longitudinal point-mass model of the aircraft during the landing run, as in seed 001 &sect;2
(Amesim \"plane's mass\" subgroup):</p>
<pre>  M*der(v) = F_gear - D - F_F
  L   = 0.5*rho*CL*S*v^2                                   (seed 000 eq. 5.9)
  D   = 0.5*rho*CD*S*v^2                                   (seed 001 eq. 4)
  F_F = 0.1*0.15*M*g                                       (seed 001 eq. 5, frictionFactor = 0.015)
  N   = (g*0.85*M - 0.2*L)/4   per main wheel              (seed 001 eq. 3)</pre>
<p>85&nbsp;% of the weight rests on the main gear, the spoilers dump 80&nbsp;% of the lift and the
normal force is shared equally by the four main wheels (<code>mainGearShare</code>,
<code>liftRemaining</code>, <code>nWheels</code>). As in seed 001 the nose gear, pitch and load
transfer during braking are not modelled. The wheel axles connect to <code>flange</code>; the ground
forces of the wheels arrive as <code>flange.f</code>. F_F is regularised at
|v| &lt; v_eps so that the model stays defined at rest. <code>stopped</code> becomes true at the
stop condition of seed 001 (15&nbsp;km/h).</p>
</html>"));
end Aircraft;

  annotation (Documentation(info="<html><p>Point-mass longitudinal aircraft models for landing-run and braking studies (seed 001 eq. 3-5, seed 000 eq. 5.9).</p></html>"));
end Longitudinal;
