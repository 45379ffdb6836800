within LandingGear.Tests;
package Rotational "Verification models of LandingGear.Mechanical.Rotational"
  extends LandingGear.Icons.TestsPackage;

  model SpinDown "Inertia decelerated by a constant torque"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque brake(tau_constant=-4)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=2, phi(start=0, fixed=true), w(start=10, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Mechanical.Rotational.Sensors.SpeedSensor speed
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
    LandingGear.Mechanical.Rotational.Sensors.AngleSensor angle
      annotation (Placement(transformation(extent={{60,-40},{40,-20}})));
  equation
    connect(brake.flange, wheel.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    connect(wheel.flange_b, speed.flange) annotation (Line(points={{20,0},{40,0}}, color={0,0,0}));
    connect(wheel.flange_b, angle.flange) annotation (Line(points={{20,0},{30,0},{30,-30},{40,-30}}, color={0,0,0}));
    annotation (experiment(StopTime=2, Interval=0.01),
      Documentation(info="<html><p>J = 2 kg.m2 at 10 rad/s under -4 N.m: w(t) = 10 - 2t, so
w(2) = 6 rad/s and phi(2) = 10*2 - 2^2 = 16 rad.</p></html>"));
  end SpinDown;

  model Gear "Ideal gear between a prescribed speed and a load torque"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.Speed motor(f_crit=100)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Sensors.TorqueSensor torqueIn
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.Components.IdealGear gear(ratio=4)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Rotational.Sensors.PowerSensor powerOut
      annotation (Placement(transformation(extent={{10,-10},{30,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia load(J=0.5, phi(start=0, fixed=true))
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque loadTorque(tau_constant=-8)
      annotation (Placement(transformation(extent={{90,-10},{70,10}})));
  equation
    motor.w_ref = 100;
    connect(motor.flange, torqueIn.flange_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,0}));
    connect(torqueIn.flange_b, gear.flange_a) annotation (Line(points={{-30,0},{-20,0}}, color={0,0,0}));
    connect(gear.flange_b, powerOut.flange_a) annotation (Line(points={{0,0},{10,0}}, color={0,0,0}));
    connect(powerOut.flange_b, load.flange_a) annotation (Line(points={{30,0},{40,0}}, color={0,0,0}));
    connect(load.flange_b, loadTorque.flange) annotation (Line(points={{60,0},{70,0}}, color={0,0,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>Motor at 100 rad/s, gear ratio 4: the load turns at 25 rad/s;
the load torque of 8 N.m needs 8/4 = 2 N.m at the motor; output power 8*25 = 200 W = input power.</p></html>"));
  end Gear;

  model Friction "Inertia with bearing stiction under a constant torque"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Torque tau = 5 "applied torque";
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque drive(tau_constant=tau)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.InertiaWithFriction body(J=0.5, tau_coulomb=3, tau_static=6, phi(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(drive.flange, body.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>J = 0.5 kg.m2, tau_coulomb = 3 N.m, tau_static = 6 N.m:
tau = 5 N.m keeps it stuck; tau = 7 N.m accelerates it at (7 - 3)/0.5 = 8 rad/s2.</p></html>"));
  end Friction;

  model RollingWheel "Wheel rolling without slip pushes a mass"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque drive(tau_constant=30)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=0.1, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.Components.IdealRollingWheel roll(R=0.5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Components.Mass body(m=9.6)
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  equation
    connect(drive.flange, wheel.flange_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,0}));
    connect(wheel.flange_b, roll.flangeR) annotation (Line(points={{-30,0},{-20,0}}, color={0,0,0}));
    connect(roll.flangeT, body.flange_a) annotation (Line(points={{0,0},{20,0}}, color={0,127,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>30 N.m on a wheel (J = 0.1, R = 0.5 m) that drives 9.6 kg: the
equivalent inertia is J + m*R^2 = 2.5 kg.m2, so the wheel accelerates at 12 rad/s2 and the mass at
6 m/s2; after 1 s v = 6 m/s.</p></html>"));
  end RollingWheel;

  model TorsionOscillators "Spring-damper element and spring + damper in parallel give the same motion"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.SpringDamper springDamper(c=4, d=0.02)
      annotation (Placement(transformation(extent={{-40,20},{-20,40}})));
    LandingGear.Mechanical.Rotational.Components.Inertia inertia1(J=0.01, phi(start=0.1, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,20},{20,40}})));
    LandingGear.Mechanical.Rotational.Components.Spring spring(c=4)
      annotation (Placement(transformation(extent={{-40,-20},{-20,0}})));
    LandingGear.Mechanical.Rotational.Components.Damper damper(d=0.02)
      annotation (Placement(transformation(extent={{-40,-50},{-20,-30}})));
    LandingGear.Mechanical.Rotational.Components.Inertia inertia2(J=0.01, phi(start=0.1, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-30},{20,-10}})));
  equation
    connect(fixed.flange, springDamper.flange_a) annotation (Line(points={{-70,0},{-50,0},{-50,30},{-40,30}}, color={0,0,0}));
    connect(springDamper.flange_b, inertia1.flange_a) annotation (Line(points={{-20,30},{0,30}}, color={0,0,0}));
    connect(fixed.flange, spring.flange_a) annotation (Line(points={{-70,0},{-50,0},{-50,-10},{-40,-10}}, color={0,0,0}));
    connect(fixed.flange, damper.flange_a) annotation (Line(points={{-70,0},{-50,0},{-50,-40},{-40,-40}}, color={0,0,0}));
    connect(spring.flange_b, inertia2.flange_a) annotation (Line(points={{-20,-10},{-10,-10},{-10,-20},{0,-20}}, color={0,0,0}));
    connect(damper.flange_b, inertia2.flange_a) annotation (Line(points={{-20,-40},{-10,-40},{-10,-20},{0,-20}}, color={0,0,0}));
    annotation (experiment(StopTime=2, Interval=0.001),
      Documentation(info="<html><p>J = 0.01 kg.m2, c = 4 N.m/rad, d = 0.02 N.m.s/rad: w_n = 20 rad/s,
zeta = d/(2*sqrt(c*J)) = 0.05, damped period 2*pi/(w_n*sqrt(1 - zeta^2)) = 0.31455 s, amplitude decay
exp(-zeta*w_n*t) = exp(-t). Both oscillators move identically.</p></html>"));
  end TorsionOscillators;

  model RackDrive "Torque through a rack (IdealGearR2T) accelerates a mass; prescribed angle"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque motor(tau_constant=0.1)
      annotation (Placement(transformation(extent={{-80,20},{-60,40}})));
    LandingGear.Mechanical.Rotational.Components.IdealGearR2T rack(ratio=100)
      annotation (Placement(transformation(extent={{-40,20},{-20,40}})));
    LandingGear.Mechanical.Translational.Components.Mass slider(m=2, s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,20},{20,40}})));
    LandingGear.Mechanical.Rotational.Sources.Position position(f_crit=10)
      annotation (Placement(transformation(extent={{-80,-30},{-60,-10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia inertia(J=1)
      annotation (Placement(transformation(extent={{-40,-30},{-20,-10}})));
  equation
    position.phi_ref = 2*time;
    connect(motor.flange, rack.flangeR) annotation (Line(points={{-60,30},{-40,30}}, color={0,0,0}));
    connect(rack.flangeT, slider.flange_a) annotation (Line(points={{-20,30},{0,30}}, color={0,127,0}));
    connect(position.flange, inertia.flange_a) annotation (Line(points={{-60,-20},{-40,-20}}, color={0,0,0}));
    annotation (experiment(StopTime=1, Interval=0.001),
      Documentation(info="<html><p>0.1 N.m through ratio 100 rad/m gives 10 N on 2 kg: a = 5 m/s2,
v(1) = 5 m/s, s(1) = 2.5 m, pinion angle 100*s = 250 rad. The angle source follows 2 rad/s with the
lag 2*2/(2*pi*10) = 0.06366 rad.</p></html>"));
  end RackDrive;

  model FrictionRigid "Inertia rigidly coupled to a friction inertia, oscillating torque: stick-slip"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.Torque drive
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia rotor(J=0.4, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Rotational.Components.InertiaWithFriction bearing(J=0.1, tau_coulomb=3, tau_static=6)
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    drive.tau = 0.5 + 7*sin(2*time);
    connect(drive.flange, rotor.flange_a) annotation (Line(points={{-60,0},{-40,0}}, color={0,0,0}));
    connect(rotor.flange_b, bearing.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=6, Interval=0.005),
      Documentation(info="<html><p>Total inertia 0.5 kg.m2. The drive torque 0.5 + 7 sin(2t) exceeds the
break-away torque 6 N.m in both directions, so the shaft slips forward and backward and sticks in
between; while stuck the friction torque equals the drive torque and stays within 6 N.m; sliding
it is 3 N.m.</p></html>"));
  end FrictionRigid;

  model BadInertia "Inertia with J <= 0: initialisation must fail naming the inertia and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Inertia inertia(J=-0.5, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Expected error: <code>inertia: J must be &gt; 0, got -0.5</code>.</p></html>"));
  end BadInertia;

  model ClutchTwoInertias "Driven inertia J1 coupled to a free inertia J2 by a clutch: stick or slip"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Torque T = 20 "torque driving J1";
    parameter LandingGear.Units.Force fN = 100 "clutch normal force";
    parameter LandingGear.Units.AngularVelocity w2_start = 0 "initial speed of J2";
    parameter LandingGear.Units.Angle phi2_start = 0 "initial angle of J2";
    LandingGear.Mechanical.Rotational.Sources.ConstantTorque drive(tau_constant=T)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia J1(J=0.4, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.Components.Clutch clutch(mu_coulomb=0.3, mu_static=0.4, r_eff=0.1, nSurfaces=2,
      useHeatPort=true)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia J2(J=0.1, phi(start=phi2_start, fixed=true), w(start=w2_start, fixed=true))
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Thermal.Sensors.HeatFlowSensor heatFlow "heat leaving the clutch"
      annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
    LandingGear.Thermal.Sources.FixedTemperature ambient
      annotation (Placement(transformation(extent={{50,-50},{30,-30}})));
    LandingGear.Units.Energy W_drive(start=0, fixed=true) "work of the drive torque";
    LandingGear.Units.Energy Q_heat(start=0, fixed=true) "heat that left through the clutch heat port";
    LandingGear.Units.Energy E_kin "kinetic energy of both inertias";
  equation
    clutch.fn = fN;
    der(W_drive) = T*J1.w;
    der(Q_heat) = heatFlow.Q_flow;
    E_kin = 0.5*J1.J*J1.w^2 + 0.5*J2.J*J2.w^2;
    connect(drive.flange, J1.flange_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,0}));
    connect(J1.flange_b, clutch.flange_a) annotation (Line(points={{-30,0},{-10,0}}, color={0,0,0}));
    connect(clutch.flange_b, J2.flange_a) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    connect(clutch.heatPort, heatFlow.port_a) annotation (Line(points={{0,-10},{0,-20},{-20,-20},{-20,-40},{-10,-40}}, color={191,0,0}));
    connect(heatFlow.port_b, ambient.port) annotation (Line(points={{10,-40},{30,-40}}, color={191,0,0}));
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Documentation(info="<html><p>J1 = 0.4, J2 = 0.1 kg.m2; clutch limits tau_coulomb = 0.3*0.1*2*fN =
6 N.m and tau_static = 8 N.m at fN = 100 N. Stuck, both accelerate at T/(J1+J2) and the clutch
transmits T*J2/(J1+J2) = 0.2*T, so it sticks for T &le; 40 N.m (T = 20: 40 rad/s2). Above (T = 60):
J1 at (T - 6)/J1 = 135 rad/s2, J2 at 6/J2 = 60 rad/s2; heat 6*(135 - 60)*t^2/2 and
W_drive = E_kin + Q_heat. Engagement (T = 0, w2_start = 10 rad/s): the clutch slides from the start,
the relative speed falls at 6*(1/J1 + 1/J2) = 75 rad/s2, so it locks at t = 10/75 s at the common
speed J2*w2_start/(J1+J2) = 2 rad/s; the heat is the kinetic energy lost, 5 - 1 = 4 J. An initial
angle offset phi2_start changes nothing.</p></html>"));
  end ClutchTwoInertias;

  model ClutchMuTable "ClutchTwoInertias slipping with a sliding friction coefficient falling with speed (mu table)"
    extends LandingGear.Tests.Rotational.ClutchTwoInertias(T=60,
      clutch(useMuTable=true, w_table={0, 100}, mu_table={0.3, 0.2}));
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Documentation(info="<html><p>mu = 0.3 - 0.001*|w_rel|, so tau_coulomb = 6 - 0.02*u with
u = w1 - w2. Then du/dt = T/J1 - tau_coulomb*(1/J1 + 1/J2) = 75 + 0.25*u and
u(t) = 300*(exp(0.25 t) - 1): u(0.5) = 39.944 rad/s (37.5 with a constant mu).</p></html>"));
  end ClutchMuTable;

  model BearingStickSlip "Inertia on a bearing with friction pulled through a spring at constant speed: stick-slip"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.AngularVelocity w0 = 1 "drive speed";
    LandingGear.Mechanical.Rotational.Sources.Speed drive(f_crit=200)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.Spring spring(c=100)
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia body(J=0.1, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.BearingFriction bearing(tau_coulomb=3, tau_static=5, useHeatPort=true)
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed ground
      annotation (Placement(transformation(origin={16,-40}, extent={{-10,-10},{10,10}})));
    LandingGear.Thermal.Sensors.HeatFlowSensor heatFlow "heat leaving the bearing"
      annotation (Placement(transformation(extent={{50,-80},{70,-60}})));
    LandingGear.Thermal.Sources.FixedTemperature ambient
      annotation (Placement(transformation(extent={{100,-80},{80,-60}})));
    LandingGear.Units.Energy W_drive(start=0, fixed=true) "work of the drive on the spring";
    LandingGear.Units.Energy Q_heat(start=0, fixed=true) "heat that left through the bearing heat port";
    LandingGear.Units.Energy E_stored "kinetic energy of the body and elastic energy of the spring";
    Integer nModeChanges(start=0, fixed=true) "number of stuck/sliding changes of the bearing";
  equation
    drive.w_ref = w0;
    der(W_drive) = -drive.flange.tau*drive.w;
    der(Q_heat) = heatFlow.Q_flow;
    E_stored = 0.5*body.J*body.w^2 + 0.5*spring.c*spring.phi_rel^2;
    when change(bearing.stuck) then
      nModeChanges = pre(nModeChanges) + 1;
    end when;
    connect(drive.flange, spring.flange_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,0}));
    connect(spring.flange_b, body.flange_a) annotation (Line(points={{-30,0},{-10,0}}, color={0,0,0}));
    connect(body.flange_b, bearing.flange_a) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    connect(bearing.support, ground.flange) annotation (Line(points={{34,-10},{34,-24},{16,-24},{16,-40}}, color={0,0,0}));
    connect(bearing.heatPort, heatFlow.port_a) annotation (Line(points={{40,-10},{40,-70},{50,-70}}, color={191,0,0}));
    connect(heatFlow.port_b, ambient.port) annotation (Line(points={{70,-70},{80,-70}}, color={191,0,0}));
    annotation (experiment(StopTime=2, Interval=0.0005),
      Documentation(info="<html><p>Drive at w0 = 1 rad/s, spring c = 100 N.m/rad, body J = 0.1 kg.m2,
bearing tau_coulomb = 3, tau_static = 5 N.m. Stuck phase: the spring torque rises from
2*tau_coulomb - tau_static = 1 N.m to 5 N.m, lasting 2*(tau_static - tau_coulomb)/(c*w0) = 0.04 s;
slip phase: half-free oscillation at omega = sqrt(c/J) about tau_coulomb/c lasting
(2*pi - 2*theta)/omega = 0.163 s with theta = atan((tau_static - tau_coulomb)*omega/(c*w0)).
Two mode changes per cycle; W_drive = E_stored + Q_heat.</p></html>"));
  end BearingStickSlip;

  model BearingReversal "Oscillating torque on an inertia in a friction bearing: stick, slip both ways; same as InertiaWithFriction"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Sources.Torque drive
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia rotor(J=0.5, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Rotational.Components.BearingFriction bearing(tau_coulomb=3, tau_static=6)
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed ground
      annotation (Placement(transformation(extent={{-20,-50},{0,-30}})));
    LandingGear.Mechanical.Rotational.Sources.Torque drive2
      annotation (Placement(transformation(extent={{-80,-90},{-60,-70}})));
    LandingGear.Mechanical.Rotational.Components.InertiaWithFriction reference(J=0.5, tau_coulomb=3, tau_static=6, phi(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-40,-90},{-20,-70}})));
    Integer nModeChanges(start=0, fixed=true) "number of stuck/sliding changes of the bearing";
  equation
    drive.tau = 0.5 + 7*sin(2*time);
    drive2.tau = 0.5 + 7*sin(2*time);
    when change(bearing.stuck) then
      nModeChanges = pre(nModeChanges) + 1;
    end when;
    connect(drive.flange, rotor.flange_a) annotation (Line(points={{-60,0},{-40,0}}, color={0,0,0}));
    connect(rotor.flange_b, bearing.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,0,0}));
    connect(bearing.support, ground.flange) annotation (Line(points={{4,-10},{4,-40},{-10,-40}}, color={0,0,0}));
    connect(drive2.flange, reference.flange_a) annotation (Line(points={{-60,-80},{-40,-80}}, color={0,0,0}));
    annotation (experiment(StopTime=6, Interval=0.005),
      Documentation(info="<html><p>J = 0.5 kg.m2 (rotor) in a massless bearing, tau_coulomb = 3 N.m,
tau_static = 6 N.m, drive 0.5 + 7 sin(2t) N.m: the torque exceeds 6 N.m in both directions, so the
shaft slips forward and backward and sticks in between; while stuck the bearing holds the drive
torque (|tau| &le; 6 N.m), sliding it is 3 N.m. The body with friction
<code>InertiaWithFriction</code> under the same torque must move the same way.</p></html>"));
  end BearingReversal;

  model BadClutch "Clutch with mu_static < mu_coulomb: initialisation must fail naming it"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Clutch clutch(mu_coulomb=0.5, mu_static=0.4)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Inertia J1(J=1, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed ground
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  equation
    clutch.fn = 10;
    connect(J1.flange_b, clutch.flange_a) annotation (Line(points={{-30,0},{-10,0}}, color={0,0,0}));
    connect(clutch.flange_b, ground.flange) annotation (Line(points={{10,0},{40,0}}, color={0,0,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Expected error: <code>clutch: mu_static must be &gt;= mu_coulomb</code>.</p></html>"));
  end BadClutch;

  annotation (Documentation(info="<html><p>Verification models of the rotational components,
each checked by <code>tests/test_mechanical.py</code> or <code>tests/test_friction.py</code> against a closed-form result.</p></html>"));
end Rotational;
