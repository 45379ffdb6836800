within LandingGear.Tests;
package Rotational "Verification models of LandingGear.Mechanical.Rotational"
  extends LandingGear.Icons.TestsPackage;

  model SpinDown "Inertia decelerated by a constant torque"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.ConstantTorque brake(tau_constant=-4)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Inertia wheel(J=2, phi(start=0, fixed=true), w(start=10, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Mechanical.Rotational.SpeedSensor speed
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
    LandingGear.Mechanical.Rotational.AngleSensor angle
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
    LandingGear.Mechanical.Rotational.Speed motor(f_crit=100)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.TorqueSensor torqueIn
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.IdealGear gear(ratio=4)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Rotational.PowerSensor powerOut
      annotation (Placement(transformation(extent={{10,-10},{30,10}})));
    LandingGear.Mechanical.Rotational.Inertia load(J=0.5, phi(start=0, fixed=true))
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Mechanical.Rotational.ConstantTorque loadTorque(tau_constant=-8)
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
    LandingGear.Mechanical.Rotational.ConstantTorque drive(tau_constant=tau)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.InertiaWithFriction body(J=0.5, tau_coulomb=3, tau_static=6, phi(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(drive.flange, body.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>J = 0.5 kg.m2, tau_coulomb = 3 N.m, tau_static = 6 N.m:
tau = 5 N.m keeps it stuck; tau = 7 N.m accelerates it at (7 - 3)/0.5 = 8 rad/s2.</p></html>"));
  end Friction;

  model RollingWheel "Wheel rolling without slip pushes a mass"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.ConstantTorque drive(tau_constant=30)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Rotational.Inertia wheel(J=0.1, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Rotational.IdealRollingWheel roll(R=0.5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Mass body(m=9.6)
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

  model BadInertia "Inertia with J <= 0: initialisation must fail naming the inertia and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Inertia inertia(J=-0.5, phi(start=0, fixed=true), w(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Expected error: <code>inertia: J must be &gt; 0, got -0.5</code>.</p></html>"));
  end BadInertia;

  annotation (Documentation(info="<html><p>Verification models of the rotational components,
each checked by <code>tests/test_mechanical.py</code> against a closed-form result.</p></html>"));
end Rotational;
