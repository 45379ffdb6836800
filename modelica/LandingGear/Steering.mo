within LandingGear;
package Steering "Nose-wheel steering (seed 000 §5.3, fig. 5.8): push-pull linear actuators on the steering collar and their control"
  extends LandingGear.Icons.Package;

  model PushPullActuators "Two linear actuators in push-pull on the steering collar, with angle stops (seed 000 fig. 5.8)"
    parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
    parameter LandingGear.Units.Area A = 2e-3 "piston area of each actuator (> 0)";
    parameter LandingGear.Units.Length r = 0.1 "arm of the actuators on the steering collar: piston travel r*theta (> 0)";
    parameter LandingGear.Units.Volume V0 = 3.5e-4 "chamber volume of each actuator with the wheel centred (> A*r*thetaStop)";
    parameter LandingGear.Units.TranslationalDampingConstant d = 1000 "viscous friction of each piston (>= 0)";
    parameter LandingGear.Units.Angle thetaStop = 1.308996939 "mechanical steering stops at +-thetaStop (75 deg), > 0";
    parameter LandingGear.Units.RotationalSpringConstant cStop = 1e6 "stiffness of the steering stops (> 0)";
    parameter LandingGear.Units.AbsolutePressure p_start = 101325 "chamber pressures at t = 0";
    LandingGear.Hydraulic.Interfaces.Port_a port_1 "chamber of actuator 1 (pressure turns the collar positive)"
      annotation (Placement(transformation(extent={{-110,50},{-90,70}})));
    LandingGear.Hydraulic.Interfaces.Port_a port_2 "chamber of actuator 2 (pressure turns the collar negative)"
      annotation (Placement(transformation(extent={{-110,-70},{-90,-50}})));
    LandingGear.Mechanical.Rotational.Interfaces.Flange_b flange "steering collar (nose-gear yaw axis)"
      annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    LandingGear.Control.Interfaces.RealOutput theta(unit="rad") "steering angle"
      annotation (Placement(transformation(origin={-40,-110}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Control.Interfaces.RealOutput rate(unit="rad/s") "steering rate"
      annotation (Placement(transformation(origin={40,-110}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Units.AbsolutePressure p1(start=p_start, fixed=true) "pressure in chamber 1";
    LandingGear.Units.AbsolutePressure p2(start=p_start, fixed=true) "pressure in chamber 2";
    LandingGear.Units.Volume V1 "volume of chamber 1";
    LandingGear.Units.Volume V2 "volume of chamber 2";
    LandingGear.Units.Torque tauHydraulic "torque of the two actuators on the collar r*A*(p1 - p2)";
    LandingGear.Units.Torque tauStop "torque of the steering stops on the collar";
  initial equation
    assert(A > 0, getInstanceName() + ": A must be > 0, got " + String(A));
    assert(r > 0, getInstanceName() + ": r must be > 0, got " + String(r));
    assert(thetaStop > 0, getInstanceName() + ": thetaStop must be > 0, got " + String(thetaStop));
    assert(V0 > A*r*thetaStop, getInstanceName() + ": V0 must be > A*r*thetaStop = " + String(A*r*thetaStop) + ", got " + String(V0));
    assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
    assert(cStop > 0, getInstanceName() + ": cStop must be > 0, got " + String(cStop));
  equation
    theta = flange.phi;
    rate = der(theta);
    // push-pull: actuator 1 extends by r*theta, actuator 2 retracts by as much
    V1 = V0 + A*r*theta;
    V2 = V0 - A*r*theta;
    V1/oil.beta*der(p1) = port_1.q - A*r*rate;
    V2/oil.beta*der(p2) = port_2.q + A*r*rate;
    port_1.p = p1;
    port_2.p = p2;
    tauHydraulic = r*A*(p1 - p2);
    tauStop = if theta > thetaStop then -cStop*(theta - thetaStop) elseif theta < -thetaStop then -cStop*(theta + thetaStop) else 0;
    flange.tau = -(tauHydraulic + tauStop - 2*d*r*r*rate);
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Ellipse(extent={{20,30},{80,-30}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{-80,74},{-20,46}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{-80,-46},{-20,-74}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
        Line(points={{-20,60},{50,60},{50,30}}, color={0,0,0}, thickness=0.5),
        Line(points={{-20,-60},{50,-60},{50,-30}}, color={0,0,0}, thickness=0.5),
        Line(points={{-90,60},{-80,60}}, color={0,0,255}), Line(points={{-90,-60},{-80,-60}}, color={0,0,255}),
        Line(points={{80,0},{90,0}}, color={0,0,0}),
        Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>The two linear actuators of the hydraulic steering circuit of seed 000 fig. 5.8, linked to the
steering collar in push-pull: when actuator 1 extends by <code>r*theta</code>, actuator 2 retracts by
as much (a rack or a collar of effective arm r; the seed names rack-pinion couplings, rotary and linear
actuators).</p>
<pre>  V1 = V0 + A*r*theta,   V2 = V0 - A*r*theta
  V1/beta*dp1/dt = q1 - A*r*dtheta/dt,   V2/beta*dp2/dt = q2 + A*r*dtheta/dt
  torque on the collar = r*A*(p1 - p2) - 2*d*r^2*dtheta/dt + steering stops</pre>
<p>The steering rate at a flow q into chamber 1 is therefore q/(A*r): with A = 2e-3 m2 and r = 0.1 m,
1 L/min turns the wheel by 0.0833 rad/s (4.8 deg/s). Stops at &plusmn;thetaStop (75&deg;) as stiff
springs. Invalid parameters (including a chamber volume that would empty before the stop) are
rejected at initialization.</p>
</html>"));
  end PushPullActuators;

  block SteeringControl "Steering command: angle limit, proportional position loop on the servo valves, bypass when steering is off"
    extends LandingGear.Control.Interfaces.Block;
    parameter LandingGear.Units.Angle thetaMax = 1.221730476 "steering angle limit of the command (70 deg), > 0";
    parameter Real K(unit="1/rad") = 11.459 "valve command per radian of angle error (full opening beyond 5 deg), > 0";
    parameter LandingGear.Units.Area bypassArea = 2e-6 "bypass orifice area when steering is off (> 0)";
    LandingGear.Control.Interfaces.RealInput thetaCmd(unit="rad") "steering command (tiller or pedals)"
      annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    LandingGear.Control.Interfaces.RealInput theta(unit="rad") "measured steering angle"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Control.Interfaces.BooleanInput on "steering engaged (false: valves closed, bypass open: castoring and centring)"
      annotation (Placement(transformation(origin={0,-120}, extent={{-20,-20},{20,20}}, rotation=90)));
    LandingGear.Control.Interfaces.RealOutput uPush(unit="1") "command of the servo valve of chamber 1, -1..1"
      annotation (Placement(transformation(extent={{100,50},{120,70}})));
    LandingGear.Control.Interfaces.RealOutput uPull(unit="1") "command of the servo valve of chamber 2 (= -uPush)"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Control.Interfaces.RealOutput bypass(unit="m2") "area of the bypass between the chambers"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    LandingGear.Units.Angle thetaLimited "command after the angle limit";
  initial equation
    assert(thetaMax > 0, getInstanceName() + ": thetaMax must be > 0, got " + String(thetaMax));
    assert(K > 0, getInstanceName() + ": K must be > 0, got " + String(K));
    assert(bypassArea > 0, getInstanceName() + ": bypassArea must be > 0, got " + String(bypassArea));
  equation
    thetaLimited = min(max(thetaCmd, -thetaMax), thetaMax);
    uPush = if on then min(max(K*(thetaLimited - theta), -1), 1) else 0;
    uPull = -uPush;
    bypass = if on then 0 else bypassArea;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-80,-60},{-40,-60},{40,60},{80,60}}, color={0,0,127}, thickness=0.5),
        Line(points={{-80,0},{80,0}}, color={192,192,192}), Line(points={{0,-80},{0,80}}, color={192,192,192}),
        Text(extent={{-90,-66},{90,-96}}, textString="NWS", textColor={0,0,0})}),
      Documentation(info="<html>
<p>Control of the steering circuit of seed 000 fig. 5.8. The command is limited to
&plusmn;<code>thetaMax</code>; a proportional position loop opens the servo valve of chamber 1 by
<code>K*(theta_cmd - theta)</code>, clipped at full opening, and the valve of chamber 2 by the
opposite amount (the two 3-way valves make one 4-way valve). Beyond an error of 1/K (5&deg;) the valves
are fully open, so the steering rate is the full-opening flow over A*r (the rate limit). With the
steering off the valves close and the bypass between the two chambers opens: the wheel castors and
the centring spring brings it back. Invalid parameters are rejected at initialization.</p>
</html>"));
  end SteeringControl;

  annotation (Documentation(info="<html>
<p>Nose-wheel steering of seed 000 &sect;5.3 (fig. 5.8, hydraulic steering circuit with linear
actuators on the steering strut):
<a href=\"modelica://LandingGear.Steering.PushPullActuators\">PushPullActuators</a> and
<a href=\"modelica://LandingGear.Steering.SteeringControl\">SteeringControl</a>; the example is
<a href=\"modelica://LandingGear.Examples.NoseGearSteering\">Examples.NoseGearSteering</a>.</p>
</html>"));
end Steering;
