within LandingGear.BrakeHydraulics;
model AntiSkidBrakeChannel "One braked main wheel with its anti-skid loop: controller, servo valve, line, actuator, disc brake, heat sink, tyre (seed 001 Fig. 1-2)"
  import LandingGear.Tyres.Friction;
  // tyre and wheel
  parameter Friction.FrictionLaw law = Friction.FrictionLaw.burckhardt "tyre-runway friction law" annotation (Dialog(group="Tyre"));
  parameter Friction.RunwayCondition runway = Friction.RunwayCondition.dry "runway condition" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Length R = 0.3 "rolling radius" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Inertia J = 1.5 "wheel, tyre and rotor inertia" annotation (Dialog(group="Tyre"));
  parameter Real muRoll(unit="1") = 0.02 "rolling friction factor" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Length waterDepth = 0 "depth of standing water on the runway (0: none; seed 000 5.14), >= 0" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Length tyreWidth = 0.3 "tyre width at the water surface (zone-1 drag)" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Pressure tyrePressure = 1e6 "tyre inflation pressure (aquaplaning speed 9*sqrt(p[psi]) kn)" annotation (Dialog(group="Tyre"));
  // controller
  parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "slip set point" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time pilotDelay = 1 "control starts this long after touchdown" annotation (Dialog(group="Anti-skid"));
  parameter Real kp(unit="1") = 10 "controller gain" annotation (Dialog(group="Anti-skid"));
  parameter Real slopeFraction(unit="1") = 0.01
    "the set point is limited to slipStable, where the slope d(mu)/d(slip) of the tyre curve has fallen to this fraction of its value at zero slip (0 < . < 1)"
    annotation (Dialog(group="Anti-skid"));
  final parameter LandingGear.Units.SlipRatio slipStable = LandingGear.Tyres.Friction.stableSlip(law,
    wheel.curve.c1, wheel.curve.c2, wheel.curve.c3, wheel.curve.B, wheel.curve.C, slopeFraction)
    "largest slip the anti-skid holds: the stable side of the tyre curve's friction peak (see the documentation)";
  parameter Boolean withI = false "integral action" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time Ti = 1 "integral time" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time Td = 0 "derivative time" annotation (Dialog(group="Anti-skid"));
  // servo valve and line
  parameter LandingGear.Units.AngularFrequency w_n = 2*3.14159265358979*50 "spool natural frequency" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.DampingRatio zeta = 0.7 "spool damping ratio" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.VolumeFlowRate qNom = 10/60000 "rated flow per land at dpNom" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.PressureDifference dpNom = 7e6 "rated pressure drop" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.HydraulicResistance RLine = 2e10 "actuator line resistance" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.Volume VLine = 5e-5 "actuator line volume" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.BulkModulus beta = 1.2e9 "effective bulk modulus" annotation (Dialog(group="Servo valve"));
  // actuator
  parameter LandingGear.Units.Area APiston = 7.5e-3 "total piston area" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Volume V0 = 2e-5 "chamber dead volume" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Mass mPiston = 1 "moving mass" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalDampingConstant dPiston = 2e4 "piston damping" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalSpringConstant kSpring = 2e5 "return-spring rate" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Force F0 = 2000 "return-spring preload" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Length gap = 1e-3 "running clearance" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalSpringConstant kContact = 5e7 "disc-stack stiffness" annotation (Dialog(group="Actuator"));
  // brake and heat sink
  parameter Integer nFaces = 4 "friction faces" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Length rMean = 0.1 "mean friction radius" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.FrictionCoefficient muDisc = 0.3 "disc friction coefficient at T_ref" annotation (Dialog(group="Brake"));
  parameter Real fade(unit="1/K") = 0 "relative friction fade per kelvin" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Mass mSink = 20 "heat-sink mass" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.SpecificHeatCapacity cv = 460 "heat-sink specific heat" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.CoefficientOfHeatTransfer H = 50 "convection coefficient" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Area ADisc = 0.3 "disc surface area" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Emissivity eps = 0.6 "emissivity" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Temperature T_amb = 288.15 "ambient and initial disc temperature" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.AngularVelocity w_eps = 0.05
    "brake friction law: > 0 regularised Coulomb law of this width (the anti-skid keeps the wheel from locking), 0 the exact law with a locked mode"
    annotation (Evaluate=true, Dialog(group="Brake"));

  LandingGear.Hydraulic.Interfaces.Port_a port_P "supply of the hydraulic system"
    annotation (Placement(transformation(extent={{-110,-70},{-90,-50}})));
  LandingGear.Hydraulic.Interfaces.Port_a port_T "return of the hydraulic system"
    annotation (Placement(transformation(extent={{-110,-100},{-90,-80}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b axle "wheel axle (to the aircraft)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Control.Interfaces.RealInput N(unit="N") "normal force on the tyre"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.RealOutput slip "slip ratio of the wheel"
    annotation (Placement(transformation(extent={{100,70},{120,90}})));
  LandingGear.Control.Interfaces.RealOutput wheelSpeed(unit="m/s") "wheel circumferential speed"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  LandingGear.Control.Interfaces.RealOutput pressure(unit="Pa") "brake (line) pressure at the actuator"
    annotation (Placement(transformation(extent={{100,30},{120,50}})));
  LandingGear.Control.Interfaces.RealOutput discTemperature(unit="K") "disc temperature"
    annotation (Placement(transformation(extent={{100,-50},{120,-30}})));
  LandingGear.Control.Interfaces.BooleanOutput active "anti-skid control active"
    annotation (Placement(transformation(extent={{100,-90},{120,-70}})));

  LandingGear.Controllers.AntiSkid.SlipController controller(slipSetpoint=slipSetpoint,
    slipMax=slipStable, pilotDelay=pilotDelay, kp=kp, withI=withI, Ti=Ti, Td=Td) "anti-skid controller"
    annotation (Placement(transformation(extent={{-80,60},{-60,80}})));
  LandingGear.BrakeHydraulics.ServoValve valve(w_n=w_n, zeta=zeta, qNom=qNom, dpNom=dpNom) "3-way servo valve"
    annotation (Placement(transformation(origin={-50,-30}, extent={{-10,-10},{10,10}})));
  LandingGear.BrakeHydraulics.Line line(R=RLine, V=VLine, beta=beta, layout=1) "actuator line (volume at the valve)"
    annotation (Placement(transformation(extent={{-40,20},{-20,40}})));
  LandingGear.BrakeHydraulics.Actuator actuator(A=APiston, V0=V0, beta=beta, m=mPiston, d=dPiston,
    kSpring=kSpring, F0=F0, gap=gap, kContact=kContact) "brake pistons"
    annotation (Placement(transformation(extent={{-10,20},{10,40}})));
  LandingGear.Brakes.ForceDiscBrake brake(nFaces=nFaces, rMean=rMean, muDisc=muDisc, fade=fade, T_ref=T_amb, w_eps=w_eps) "disc brake"
    annotation (Placement(transformation(origin={40,0}, extent={{10,-10},{-10,10}})));
  LandingGear.Brakes.HeatSink heatSink(m=mSink, cv=cv, H=H, ADisc=ADisc, eps=eps, T_amb=T_amb, T_start=T_amb) "disc stack heat sink"
    annotation (Placement(transformation(origin={40,-40}, extent={{-10,-10},{10,10}})));
  LandingGear.Mechanical.Rotational.Components.Fixed stator "stator discs keyed to the axle"
    annotation (Placement(transformation(origin={10,0}, extent={{-10,-10},{10,10}})));
  LandingGear.Tyres.WheelContact wheel(law=law, runway=runway, R=R, J=J, muRoll=muRoll, useWetRunway=true) "tyre on the runway"
    annotation (Placement(transformation(origin={72,0}, extent={{-10,-10},{10,10}})));
  LandingGear.Tyres.WetRunway wet(waterDepth=waterDepth, tyreWidth=tyreWidth, tyrePressure=tyrePressure)
    "standing water: zone-1 drag and grip loss up to aquaplaning (none with waterDepth = 0)"
    annotation (Placement(transformation(extent={{-38,-98},{-18,-78}})));
  LandingGear.Control.Components.Gain dragSign(k=-1) "the fluid drag acts backwards on the axle"
    annotation (Placement(transformation(extent={{-6,-78},{14,-58}})));
  LandingGear.Mechanical.Translational.Sources.Force fluidDrag "zone-1 fluid drag on the landing gear (seed 000 5.14), on the axle only"
    annotation (Placement(transformation(extent={{20,-78},{40,-58}})));
  LandingGear.Control.Sources.Constant noDragMoment(k=0) "no moment of the fluid drag on the wheel: a pressure drag on the tyre passes through the axle"
    annotation (Placement(transformation(extent={{56,-36},{66,-26}})));
initial equation
  assert(slopeFraction > 0 and slopeFraction < 1, getInstanceName() + ": slopeFraction must be in (0, 1), got " + String(slopeFraction));
equation
  wet.v = wheel.v;
  connect(wet.frictionRatio, wheel.frictionRatio) annotation (Line(points={{-17,-88},{-10,-88},{-10,-84},{52,-84},{52,-3},{60,-3}}, color={0,0,127}));
  connect(wet.TF, dragSign.u) annotation (Line(points={{-17,-82},{-12,-82},{-12,-68},{-8,-68}}, color={0,0,127}));
  connect(dragSign.y, fluidDrag.f) annotation (Line(points={{15,-68},{18,-68}}, color={0,0,127}));
  connect(fluidDrag.flange, axle) annotation (Line(points={{40,-68},{96,-68},{96,0},{100,0}}, color={0,127,0}));
  connect(noDragMoment.y, wheel.fluidDrag) annotation (Line(points={{66.5,-31},{68,-31},{68,-8},{60,-8}}, color={0,0,127}));
  connect(port_P, valve.port_P) annotation (Line(points={{-100,-60},{-56,-60},{-56,-40}}, color={0,0,255}));
  connect(port_T, valve.port_T) annotation (Line(points={{-100,-90},{-44,-90},{-44,-40}}, color={0,0,255}));
  connect(valve.port_A, line.port_a) annotation (Line(points={{-50,-20},{-50,30},{-40,30}}, color={0,0,255}));
  connect(line.port_b, actuator.port) annotation (Line(points={{-20,30},{-10,30}}, color={0,0,255}));
  connect(controller.y, valve.u) annotation (Line(points={{-59,70},{-56,70},{-56,50},{-70,50},{-70,-30},{-62,-30}}, color={0,0,127}));
  connect(wheel.slip, controller.slip) annotation (Line(points={{83,-6},{88,-6},{88,90},{-90,90},{-90,70},{-82,70}}, color={0,0,127}));
  connect(actuator.fClamp, brake.fClamp) annotation (Line(points={{11,30},{40,30},{40,12}}, color={0,0,127}));
  connect(wheel.flange, brake.flange_a) annotation (Line(points={{72,0},{50,0}}, color={0,0,0}));
  connect(brake.flange_b, stator.flange) annotation (Line(points={{30,0},{10,0}}, color={0,0,0}));
  connect(brake.heatPort, heatSink.port) annotation (Line(points={{40,-10},{40,-30}}, color={191,0,0}));
  connect(wheel.axle, axle) annotation (Line(points={{82,6},{100,6},{100,0}}, color={0,127,0}));
  connect(N, wheel.N) annotation (Line(points={{-120,60},{-86,60},{-86,-56},{72,-56},{72,-12}}, color={0,0,127}));
  connect(wheel.slip, slip) annotation (Line(points={{83,-6},{88,-6},{88,80},{110,80}}, color={0,0,127}));
  connect(wheel.wheelSpeed, wheelSpeed) annotation (Line(points={{83,-2},{85,-2},{85,60},{110,60}}, color={0,0,127}));
  connect(actuator.pressure, pressure) annotation (Line(points={{11,24},{78,24},{78,40},{110,40}}, color={0,0,127}));
  connect(heatSink.T, discTemperature) annotation (Line(points={{51,-40},{110,-40}}, color={0,0,127}));
  connect(controller.active, active) annotation (Line(points={{-59,64},{-16,64},{-16,-80},{110,-80}}, color={255,0,255}));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{10,50},{90,-30}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{34,26},{66,-6}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-80,30},{-30,-10}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-30,10},{34,10}}, color={0,0,255}),
      Line(points={{-90,-60},{-60,-60},{-60,-10}}, color={0,0,255}),
      Line(points={{-90,-90},{-50,-90},{-50,-10}}, color={0,0,255}),
      Text(extent={{-80,80},{0,40}}, textString="ABS", textColor={0,0,127}),
      Text(extent={{-150,140},{150,105}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>The \"wheel and braking system\" subgroup of seed 001 &sect;2 (repeated once per main wheel):</p>
<ul>
<li><a href=\"modelica://LandingGear.Controllers.AntiSkid.SlipController\">SlipController</a>: slip
set-point control starting <code>pilotDelay</code> (1&nbsp;s) after touchdown; the set point is limited to
<code>slipStable</code>, the stable side of the friction peak of the tyre's curve (see SlipController
for why, and below);</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.ServoValve\">ServoValve</a> between the
supply and return of its hydraulic system, and the actuator
<a href=\"modelica://LandingGear.BrakeHydraulics.Line\">Line</a>;</li>
<li><a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a> with return
spring and 1&nbsp;mm gap, whose contact force clamps the
<a href=\"modelica://LandingGear.Brakes.ForceDiscBrake\">ForceDiscBrake</a> (temperature-dependent
friction, heat into the <a href=\"modelica://LandingGear.Brakes.HeatSink\">HeatSink</a>);</li>
<li><a href=\"modelica://LandingGear.Tyres.WheelContact\">WheelContact</a>: wheel inertia and
tyre-runway friction versus slip, axle connected to the aircraft;</li>
<li><a href=\"modelica://LandingGear.Tyres.WetRunway\">WetRunway</a>: standing water of depth
<code>waterDepth</code> (seed 000 &sect;5.14): the zone-1 fluid drag on the tyre and the friction ratio
that falls with speed towards the aquaplaning speed. The ratio multiplies the wheel's friction; the
drag acts on the axle (the tangential force of eq. 5.25) but not on the wheel's rotation: it is the
pressure of the displaced water on the tyre front, whose line of action passes through the axle (the
T_F term of eq. 5.26 taken with a zero arm). With it in the wheel's moment the tyre, whose grip falls
to 5 % above the aquaplaning speed, would be spun up beyond its rolling speed by the drag (slip -1.9
after 1 s on 12.7 mm of water). With <code>waterDepth = 0</code> (the default) the drag is zero and the
ratio one, exactly.</li>
</ul>
<p><b>Set-point limit.</b> <code>slipStable</code> is the largest slip the anti-skid holds: the slip where
the slope of the tyre curve (<a href=\"modelica://LandingGear.Tyres.FrictionCurve\">FrictionCurve</a>)
has fallen to <code>slopeFraction</code> f (1 %) of its slope at zero slip, so that the ground still gives
the wheel a restoring rate N*R^2*mu'/(J*V). Burckhardt, from c1*c2*exp(-c2*s) - c3 = f*(c1*c2 - c3):</p>
<pre>  slipStable = ln(c1*c2/(c3 + f*(c1*c2 - c3)))/c2</pre>
<p>dry 0.1509 (mu 1.1674, 0.23 % below the peak 1.1700 at 0.1700), wet 0.1130 (0.7991, 0.29 %), snow
0.0457 (0.1890, 0.54 %), ice 0.0150 (0.0495, within f of the saturation c1: the ice curve has no
peak). Magic formula (E = 0), from cos(C*atan(x))/(1 + x^2) = f with x = B*s, near the peak
cos(C*atan(x)) &asymp; pi/2 - C*atan(x):</p>
<pre>  slipStable = tan((pi/2 - f*(1 + x*^2))/C)/B,   x* = tan(pi/(2*C))</pre>
<p>(dry 0.1109, wet 0.1177, snow 0.0571, ice 0.1277; within 0.4 % below the exact root of the slope
condition). <a href=\"modelica://LandingGear.BrakeHydraulics.BondGraphBrakeChannel\">BondGraphBrakeChannel</a>
has the same limit; <code>Tests.Tyres.FrictionPeak</code> checks both closed forms against the curve.</p>
</html>"));
end AntiSkidBrakeChannel;
