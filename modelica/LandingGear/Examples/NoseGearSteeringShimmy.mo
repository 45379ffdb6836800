within LandingGear.Examples;
model NoseGearSteeringShimmy "Seed 000 fig. 5.8 on the shimmy nose gear (seed 003, 004): the steering circuit drives the yaw axis of the castoring NH90-class nose gear and damps its shimmy"
  extends LandingGear.Icons.Example;
  parameter Boolean steeringOn = true "= true: steering engaged (position loop holds the command); false: switched off, bypass open";
  parameter LandingGear.Units.Angle commandAngle = 0 "steering command (straight run)";
  parameter LandingGear.Units.Velocity forwardSpeed = 26.4 "forward speed V (seed 004 table 4.1: TTH normal landing)";
  parameter LandingGear.Units.Angle yawDisturbance = 1e-3 "initial yaw angle";
  parameter LandingGear.Units.Pressure supplyPressure = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Area valveArea = 5e-7 "orifice area of each servo-valve land at full opening";
  parameter LandingGear.Units.Area pistonArea = 2e-3 "piston area of each steering actuator";
  parameter LandingGear.Units.Length arm = 0.1 "arm of the actuators on the steering collar";
  parameter LandingGear.Units.TranslationalDampingConstant dSteering = 1e4
    "viscous friction of each steering piston: 2*d*r^2 = 200 N.m.s/rad on the yaw axis";
  parameter LandingGear.Units.Area bypassArea = 2e-6 "bypass orifice area when the steering is off";
  parameter LandingGear.Units.Force noseLoad = 0.2863*8700*9.80665 "static load on the nose tyres (as NoseGearShimmy)";
  parameter LandingGear.Units.Mass noseUnsprungMass = 38.4 "WHEELNOSE 27.0 + SLIDING MEMBER 11.4 (seed 004 deck)";
  parameter LandingGear.Units.Length tyreRadius = 0.258 "TIRE NOSE RADIUS (seed 004 deck)";
  parameter LandingGear.Units.TranslationalSpringConstant tyreStiffness = 5.4e5 "per tyre (NH90Data: ESDU slope)";
  final parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
  final parameter LandingGear.Units.RotationalDampingConstant sealDamping = 2*dSteering*arm^2 "damping of the two steering pistons on the yaw axis, 2*d*r^2";
  output Real growthRate(unit="1/s") "growth rate of the yaw amplitude (< 0: shimmy damped)";
  output LandingGear.Units.Frequency frequency "shimmy frequency (0: aperiodic)";
  output Boolean stable "the yaw motion decays";
  output LandingGear.Units.Angle yawAngle "yaw angle of the wheel";
  output LandingGear.Units.Torque steeringTorque "torque of the steering actuators on the yaw axis";
  LandingGear.Control.Sources.Constant command(k=commandAngle) "steering command (tiller)"
    annotation (Placement(transformation(extent={{-100,40},{-80,60}})));
  LandingGear.Control.Sources.BooleanConstant engaged(k=steeringOn) "steering engaged"
    annotation (Placement(transformation(extent={{-100,0},{-80,20}})));
  LandingGear.Steering.SteeringControl control(bypassArea=bypassArea) "angle limit, position loop, bypass"
    annotation (Placement(transformation(extent={{-60,20},{-40,40}})));
  LandingGear.Hydraulic.Sources.PressureSource supply(p=supplyPressure) "hydraulic supply"
    annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
  LandingGear.Hydraulic.Sources.Tank tank "return"
    annotation (Placement(transformation(extent={{10,-80},{30,-60}})));
  LandingGear.Hydraulic.Components.ServoValve3Way valvePush(A_max=valveArea) "servo valve of actuator 1"
    annotation (Placement(transformation(extent={{-20,40},{0,60}})));
  LandingGear.Hydraulic.Components.ServoValve3Way valvePull(A_max=valveArea) "servo valve of actuator 2"
    annotation (Placement(transformation(extent={{-20,-20},{0,0}})));
  LandingGear.Hydraulic.Components.VariableOrifice bypass "bypass between the chambers (open when steering is off)"
    annotation (Placement(transformation(origin={24,10}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Steering.PushPullActuators actuators(A=pistonArea, r=arm, d=dSteering, p_start=(supplyPressure + tank.p)/2)
    "two actuators in push-pull on the steering collar"
    annotation (Placement(transformation(extent={{40,0},{60,20}})));
  LandingGear.Airframe.NoseGear.Castoring nose(psi_start=yawDisturbance) "the nose gear of NoseGearShimmy (NH90 TTH numbers)"
    annotation (Placement(transformation(extent={{70,20},{90,40}})));
  LandingGear.Mechanical.Rotational.Components.Fixed strut "upper strut (airframe)"
    annotation (Placement(transformation(extent={{70,60},{90,80}})));
  LandingGear.Mechanical.Translational.Sources.ConstantForce load(f_constant=-noseLoad) "airframe load on the nose gear"
    annotation (Placement(transformation(origin={-90,-25}, extent={{-10,-10},{10,10}}, rotation=-90)));
  LandingGear.Airframe.Vertical.UnsprungMass wheels(mass=noseUnsprungMass,
    s_start=tyreRadius - (noseLoad + noseUnsprungMass*g)/(2*tyreStiffness), v_start=0) "wheels and sliding member"
    annotation (Placement(transformation(origin={-90,-50}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection tyres(nTyres=2, radius=tyreRadius, stiffness=tyreStiffness,
    damping=3000, bottomingDeflection=0.115, rimStiffness=5e6) "twin nose tyres, vertical"
    annotation (Placement(transformation(origin={-90,-75}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.Ground ground "runway"
    annotation (Placement(transformation(extent={{-75,-100},{-55,-80}})));
  LandingGear.Airframe.NoseGear.OscillationMonitor monitor(tStart=0.03) "growth rate and frequency of the yaw motion"
    annotation (Placement(transformation(extent={{-40,-100},{-20,-80}})));
equation
  nose.forwardSpeed = forwardSpeed;
  nose.normalLoad = tyres.normalForce;
  monitor.u = nose.psi;
  monitor.du = nose.psiDot;
  growthRate = monitor.growthRate;
  frequency = monitor.frequency;
  stable = monitor.stable;
  yawAngle = nose.psi;
  steeringTorque = -actuators.flange.tau;
  connect(command.y, control.thetaCmd) annotation (Line(points={{-79,50},{-70,50},{-70,36},{-62,36}}, color={0,0,127}));
  connect(engaged.y, control.on) annotation (Line(points={{-79,10},{-50,10},{-50,18}}, color={255,0,255}));
  connect(control.uPush, valvePush.u) annotation (Line(points={{-39,36},{-36,36},{-36,50},{-22,50}}, color={0,0,127}));
  connect(control.uPull, valvePull.u) annotation (Line(points={{-39,30},{-34,30},{-34,-10},{-22,-10}}, color={0,0,127}));
  connect(control.bypass, bypass.A) annotation (Line(points={{-39,24},{8,24},{8,10},{12,10}}, color={0,0,127}));
  connect(supply.port, valvePush.port_P) annotation (Line(points={{-40,-50},{-30,-50},{-30,36},{-16,36},{-16,40}}, color={0,0,255}));
  connect(supply.port, valvePull.port_P) annotation (Line(points={{-40,-50},{-16,-50},{-16,-20}}, color={0,0,255}));
  connect(valvePush.port_T, tank.port) annotation (Line(points={{-4,40},{-4,34},{4,34},{4,-54},{20,-54},{20,-60}}, color={0,0,255}));
  connect(valvePull.port_T, tank.port) annotation (Line(points={{-4,-20},{-4,-54},{20,-54},{20,-60}}, color={0,0,255}));
  connect(valvePush.port_A, actuators.port_1) annotation (Line(points={{-10,60},{-10,66},{36,66},{36,16},{40,16}}, color={0,0,255}));
  connect(valvePull.port_A, actuators.port_2) annotation (Line(points={{-10,0},{-10,-4},{36,-4},{36,4},{40,4}}, color={0,0,255}));
  connect(bypass.port_b, actuators.port_1) annotation (Line(points={{24,20},{24,26},{38,26},{38,16},{40,16}}, color={0,0,255}));
  connect(bypass.port_a, actuators.port_2) annotation (Line(points={{24,0},{24,-8},{38,-8},{38,4},{40,4}}, color={0,0,255}));
  connect(actuators.theta, control.theta) annotation (Line(points={{46,-1},{46,-30},{-66,-30},{-66,24},{-62,24}}, color={0,0,127}));
  connect(actuators.flange, nose.flange_steering) annotation (Line(points={{60,10},{96,10},{96,36},{90,36}}, color={0,0,0}));
  connect(strut.flange, nose.flange_strut) annotation (Line(points={{80,70},{80,40}}, color={0,0,0}));
  connect(load.flange, wheels.flange_b) annotation (Line(points={{-90,-35},{-90,-40}}, color={0,127,0}));
  connect(wheels.flange_a, tyres.flange_b) annotation (Line(points={{-90,-60},{-90,-65}}, color={0,127,0}));
  connect(tyres.flange_a, ground.flange) annotation (Line(points={{-90,-85},{-90,-95},{-50,-95},{-50,-90},{-55,-90}}, color={0,127,0}));
  annotation (experiment(StopTime=0.3, Interval=2e-4, Tolerance=1e-8),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Text(extent={{-60,98},{60,88}}, textString="Seed 000 fig. 5.8 steering on the shimmy nose gear")}),
    Documentation(info="<html>
<p>One nose-gear assembly for steering and shimmy: the hydraulic steering circuit of seed 000 fig. 5.8
(as in <a href=\"modelica://LandingGear.Examples.NoseGearSteering\">NoseGearSteering</a>: steering control,
two servo valves, two actuators in push-pull, bypass) drives the yaw axis of the castoring nose gear of
<a href=\"modelica://LandingGear.Examples.NoseGearShimmy\">NoseGearShimmy</a> (seed 003 trailing-wheel
model with the NH90 TTH numbers, its vertical tyre load) through the gear's steering collar
<code>flange_steering</code>. Seed 004 (&sect;2.4): the NFH's nose gear has steering, and its shimmy is
damped by the steering system, while the TTH's free-swivelling gear needs a shimmy damper.</p>
<p>The run starts from the yaw disturbance of NoseGearShimmy (1e-3 rad) at 26.4 m/s. Without steering the
gear shimmies at 15 Hz with a growth rate of about +32 1/s (NoseGearShimmy). With the steering engaged
(<code>steeringOn = true</code>) the position loop and the actuators hold the wheel: the yaw motion decays
without oscillating. Switched off (<code>steeringOn = false</code>: valves closed, bypass open) the
actuators still load the yaw axis with the friction of their pistons, 2*d*r^2 = 200 N.m.s/rad here
(<code>sealDamping</code>), and with the flow through the bypass: above the critical damper coefficient of
84 N.m.s/rad of the castoring gear, so the shimmy is damped too; with the bypass wide open the yaw
axis sees the piston friction alone, and the growth rate is the real part of the dominant eigenvalue of
seed 003's matrix with c = 2*d*r^2 (<code>tests/test_steering_shimmy.py</code>).</p>
<p>Outputs: <code>growthRate</code>, <code>frequency</code> (0 when aperiodic), <code>stable</code>,
<code>yawAngle</code>, <code>steeringTorque</code>.</p>
</html>"));
end NoseGearSteeringShimmy;
