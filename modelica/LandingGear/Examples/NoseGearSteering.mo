within LandingGear.Examples;
model NoseGearSteering "Seed 000 fig. 5.8: hydraulic nose-wheel steering, response to a steering command step, then steering off (centring through the bypass)"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Angle commandAngle = 0.3490658504 "steering command step (20 deg)";
  parameter LandingGear.Units.Time commandTime = 0.5 "time of the command step";
  parameter LandingGear.Units.Time steeringOffTime = 4 "time the steering is switched off (bypass open)";
  parameter LandingGear.Units.Pressure supplyPressure = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Area valveArea = 5e-7 "orifice area of each servo-valve land at full opening";
  parameter LandingGear.Units.Area pistonArea = 2e-3 "piston area of each steering actuator";
  parameter LandingGear.Units.Length arm = 0.1 "arm of the actuators on the steering collar";
  parameter LandingGear.Units.Angle thetaMax = 1.221730476 "steering angle limit (70 deg)";
  parameter LandingGear.Units.Inertia J = 5 "yaw inertia of the steering collar, lower strut, wheels";
  parameter LandingGear.Units.RotationalSpringConstant cCentring = 2000 "centring spring of the strut (centring cam)";
  parameter LandingGear.Units.TranslationalDampingConstant dSteering = 1e5 "damping of each actuator (piston friction and damping restrictors): 2*d*r^2 = 2000 N.m.s/rad, about 0.76 of critical on the oil column";
  output LandingGear.Units.Angle steeringAngleMax "largest steering angle";
  output LandingGear.Units.Time riseTime "time from 10 % to 90 % of the limited command";
  output LandingGear.Units.AngularVelocity steeringRateMax "largest steering rate while the steering is engaged";
  output LandingGear.Units.Angle steeringAngle "steering angle";
  output LandingGear.Units.AngularVelocity steeringRate "steering rate";
  LandingGear.Control.Sources.Step command(height=commandAngle, startTime=commandTime) "steering command (tiller)"
    annotation (Placement(transformation(extent={{-100,40},{-80,60}})));
  LandingGear.Control.Sources.BooleanStep steeringOn(startTime=steeringOffTime, startValue=true) "steering engaged until steeringOffTime"
    annotation (Placement(transformation(extent={{-100,0},{-80,20}})));
  LandingGear.Steering.SteeringControl control(thetaMax=thetaMax) "angle limit, position loop, bypass"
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
  LandingGear.Mechanical.Rotational.Components.Inertia collar(J=J) "steering collar, lower strut and wheels (yaw)"
    annotation (Placement(transformation(extent={{70,0},{90,20}})));
  LandingGear.Mechanical.Rotational.Components.Spring centring(c=cCentring) "centring spring"
    annotation (Placement(transformation(extent={{70,-40},{90,-20}})));
  LandingGear.Mechanical.Rotational.Components.Fixed strut "upper strut (airframe)"
    annotation (Placement(transformation(extent={{70,-70},{90,-50}})));
  LandingGear.Units.Angle angleTrack(start=0, fixed=true) "running maximum of the steering angle";
  LandingGear.Units.AngularVelocity rateTrack(start=0, fixed=true) "running maximum of the steering rate";
  discrete LandingGear.Units.Time t10(start=-1, fixed=true) "time the angle passes 10 % of the command";
  discrete LandingGear.Units.Time t90(start=-1, fixed=true) "time the angle passes 90 % of the command";
protected
  parameter LandingGear.Units.Angle target = min(commandAngle, thetaMax) "limited command";
  parameter LandingGear.Units.Time tTrack = 1e-3 "time constant of the running-maximum trackers";
equation
  der(angleTrack) = noEvent(if actuators.theta > angleTrack then (actuators.theta - angleTrack)/tTrack else 0);
  der(rateTrack) = noEvent(if steeringOn.y and abs(actuators.rate) > rateTrack then (abs(actuators.rate) - rateTrack)/tTrack else 0);
  when actuators.theta >= 0.1*target then
    t10 = time;
  end when;
  when actuators.theta >= 0.9*target then
    t90 = time;
  end when;
  steeringAngleMax = angleTrack;
  steeringRateMax = rateTrack;
  riseTime = if t90 > 0 then t90 - t10 else 0;
  steeringAngle = actuators.theta;
  steeringRate = actuators.rate;
  connect(command.y, control.thetaCmd) annotation (Line(points={{-79,50},{-70,50},{-70,36},{-62,36}}, color={0,0,127}));
  connect(steeringOn.y, control.on) annotation (Line(points={{-79,10},{-50,10},{-50,18}}, color={255,0,255}));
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
  connect(actuators.flange, collar.flange_a) annotation (Line(points={{60,10},{70,10}}, color={0,0,0}));
  connect(collar.flange_b, centring.flange_b) annotation (Line(points={{90,10},{96,10},{96,-30},{90,-30}}, color={0,0,0}));
  connect(centring.flange_a, strut.flange) annotation (Line(points={{70,-30},{64,-30},{64,-60},{80,-60}}, color={0,0,0}));
  connect(actuators.theta, control.theta) annotation (Line(points={{46,-1},{46,-30},{-66,-30},{-66,24},{-62,24}}, color={0,0,127}));
  annotation (experiment(StopTime=8, Interval=0.005, Tolerance=1e-6),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Text(extent={{-60,98},{60,88}}, textString="Seed 000 fig. 5.8: nose-wheel steering, push-pull actuators")}),
    Documentation(info="<html>
<p>The hydraulic nose-wheel steering circuit of seed 000 &sect;5.3 (fig. 5.8): two servo valves
(a 4-way valve: the valve of chamber 2 takes the opposite command), two linear actuators in push-pull
on the steering collar (<a href=\"modelica://LandingGear.Steering.PushPullActuators\">PushPullActuators</a>),
a bypass between the chambers and a centring spring. The control
(<a href=\"modelica://LandingGear.Steering.SteeringControl\">SteeringControl</a>) limits the
command to &plusmn;70&deg; and closes a proportional position loop that opens the valves fully beyond
5&deg; of error. At 0.5 s the tiller asks 20&deg;; at 4 s the steering is switched off: the valves
close, the bypass opens and the centring spring brings the wheel back (castoring).</p>
<p><b>Rate limit (closed form).</b> With the valves fully open the two lands in series share the
supply-to-return drop less the load pressure p_L = (p1 - p2), so each sees (p_S - p_T - p_L)/2 and
the flow is <code>q = Cd*A_v*sqrt((p_S - p_T - p_L)/rho)</code>; the rate is q/(A*r). Unloaded:
0.7*5e-7*sqrt(2.06e7/850) = 5.448e-5 m3/s (3.27 L/min) over 2e-3*0.1 m3/rad: 0.2724 rad/s =
15.6 deg/s. Here the load is the damping 2*d*r^2*w = 2000*w N.m (which keeps the oil column of the
actuators, 262 rad/s with J = 5 kg.m2, at about 0.76 of critical damping) and the centring spring
2000*theta N.m, so p_L = (2000*w + 2000*theta)/(A*r) and w solves the quadratic
<code>w^2 + k^2*2000/(A*r)*w - k^2*(p_S - p_T - 2000*theta/(A*r)) = 0</code> with
k = Cd*A_v/(A*r*sqrt(rho)): 0.2535 rad/s at 1.3&deg;, the plateau of the ramp (the model: 0.2522).
The 10-90 % rise time of the 20&deg; step is then about 1.25 s.</p>
<p>Outputs: <code>steeringAngleMax</code>, <code>riseTime</code>, <code>steeringRateMax</code> and
the histories <code>steeringAngle</code>, <code>steeringRate</code>. The nose-gear yaw axis here
is a rigid inertia; the tyre's yaw moment on the ground (and the shimmy model) are not coupled.</p>
</html>"));
end NoseGearSteering;
