within LandingGear.Tests;
package Translational "Verification models of LandingGear.Mechanical.Translational"
  extends LandingGear.Icons.TestsPackage;

  model MassSpring "Mass on a spring: period 2*pi*sqrt(m/c)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass m = 10 "mass";
    parameter LandingGear.Units.TranslationalSpringConstant c = 1e4 "spring constant";
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Translational.Components.Spring spring(c=c)
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=m, s(start=0.01, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(fixed.flange, spring.flange_a) annotation (Line(points={{-70,0},{-40,0}}, color={0,127,0}));
    connect(spring.flange_b, mass.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,127,0}));
    annotation (experiment(StopTime=1, Interval=0.0005),
      Documentation(info="<html><p>Released from s = 10 mm at rest: s(t) = 0.01*cos(2*pi*t/T),
T = 2*pi*sqrt(m/c) = 0.19869 s for m = 10 kg, c = 1e4 N/m.</p></html>"));
  end MassSpring;

  model DamperEnergy "Moving mass stopped by a damper: dissipated energy = initial kinetic energy"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 2 "initial speed";
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Translational.Components.Damper damper(d=50)
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=5, s(start=0, fixed=true), v(start=v0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Units.Energy E_diss(start=0, fixed=true) "energy dissipated by the damper";
  equation
    der(E_diss) = damper.lossPower;
    connect(fixed.flange, damper.flange_a) annotation (Line(points={{-70,0},{-40,0}}, color={0,127,0}));
    connect(damper.flange_b, mass.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,127,0}));
    annotation (experiment(StopTime=3, Interval=0.005),
      Documentation(info="<html><p>m = 5 kg at v0 = 2 m/s, d = 50 N.s/m (time constant 0.1 s):
after 3 s the damper has dissipated m*v0^2/2 = 10 J and the mass has travelled m*v0/d = 0.2 m.</p></html>"));
  end DamperEnergy;

  model Friction "Mass with stiction under a constant force"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Force F = 11 "applied force";
    LandingGear.Mechanical.Translational.Sources.ConstantForce force(f_constant=F)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.MassWithFriction body(m=2, F_coulomb=10, F_static=12, s(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(force.flange, body.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,127,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>m = 2 kg, F_coulomb = 10 N, F_static = 12 N. F = 11 N &lt;
F_static: the body stays stuck (v = 0, friction force -11 N). F = 20 N: it breaks away and
accelerates at (20 - 10)/2 = 5 m/s2.</p></html>"));
  end Friction;

  model FrictionStickSlip "Mass with stiction under an oscillating force: sticks, slips, reverses"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Sources.Force force
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.MassWithFriction body(m=1, F_coulomb=8, F_static=10, s(start=0, fixed=true), useHeatPort=false)
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Units.Energy E_fric(start=0, fixed=true) "energy dissipated by friction";
  equation
    force.f = 4 + 11*sin(2*time);
    der(E_fric) = body.lossPower;
    connect(force.flange, body.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,127,0}));
    annotation (experiment(StopTime=8, Interval=0.01),
      Documentation(info="<html><p>Force 4 + 11 sin(2t) N on 1 kg with F_coulomb = 8 N,
F_static = 10 N: the body breaks away when the force reaches 10 N, slides, sticks again when its
speed returns to zero, and repeats; the friction force never exceeds F_static while stuck.</p></html>"));
  end FrictionStickSlip;

  model FrictionHeating "Sliding mass stopped by Coulomb friction heats a body through the heat port"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Components.MassWithFriction body(m=2, F_coulomb=10, F_static=12,
      useHeatPort=true, s(start=0, fixed=true), v(start=3, fixed=true))
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Thermal.Components.HeatCapacitor pad(C=9, T_start=293.15)
      annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
  equation
    connect(body.heatPort, pad.port) annotation (Line(points={{0,-10},{0,-50}}, color={191,0,0}));
    annotation (experiment(StopTime=1, Interval=0.001),
      Documentation(info="<html><p>2 kg sliding at 3 m/s against 10 N of Coulomb friction stops after
m*v0/F = 0.6 s and m*v0^2/(2*F) = 0.9 m, and stays stuck. All its kinetic energy, 9 J, goes
through the heat port into a 9 J/K body: +1 K.</p></html>"));
  end FrictionHeating;

  model Gap "Mass resting on an elasto-gap contact under its weight"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Components.Fixed ground
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Translational.Components.ElastoGap gap(c=1e5, d=2e3, s_rel0=0.1)
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=10, s(start=0.15, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Mechanical.Translational.Sources.ConstantForce weight(f_constant=-98.1)
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
  equation
    connect(ground.flange, gap.flange_a) annotation (Line(points={{-70,0},{-40,0}}, color={0,127,0}));
    connect(gap.flange_b, mass.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,127,0}));
    connect(weight.flange, mass.flange_b) annotation (Line(points={{40,0},{20,0}}, color={0,127,0}));
    annotation (experiment(StopTime=3, Interval=0.002),
      Documentation(info="<html><p>A 10 kg mass falls 50 mm onto a contact (c = 1e5 N/m,
s_rel0 = 0.1 m). At rest the contact carries the weight: f = -98.1 N, compression 98.1/1e5 =
0.981 mm, so s = 0.1 - 0.000981 m. While the gap is open the force is zero.</p></html>"));
  end Gap;

  model Stops "Mass pushed against its upper elastic stop"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Sources.ConstantForce force(f_constant=1000)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.MassWithStops body(m=1, s_min=-0.1, s_max=0.1, c_stop=1e6, d_stop=2e3,
      s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(force.flange, body.flange_a) annotation (Line(points={{-40,0},{0,0}}, color={0,127,0}));
    annotation (experiment(StopTime=1, Interval=0.002),
      Documentation(info="<html><p>1000 N pushes the 1 kg body against the stop at s_max = 0.1 m
(c_stop = 1e6 N/m): it rests at s = 0.1 + 1000/1e6 = 0.101 m.</p></html>"));
  end Stops;

  model SpringDamperSensors "Damped oscillator with position, speed and acceleration sensors"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Translational.Components.SpringDamper springDamper(c=100, d=2)
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=1, s(start=0.1, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Mechanical.Translational.Sensors.PositionSensor positionSensor
      annotation (Placement(transformation(extent={{60,20},{40,40}})));
    LandingGear.Mechanical.Translational.Sensors.SpeedSensor speedSensor
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
    LandingGear.Mechanical.Translational.Sensors.AccelerationSensor accelerationSensor
      annotation (Placement(transformation(extent={{60,-40},{40,-20}})));
  equation
    connect(fixed.flange, springDamper.flange_a) annotation (Line(points={{-70,0},{-40,0}}, color={0,127,0}));
    connect(springDamper.flange_b, mass.flange_a) annotation (Line(points={{-20,0},{0,0}}, color={0,127,0}));
    connect(mass.flange_b, positionSensor.flange) annotation (Line(points={{20,0},{30,0},{30,30},{40,30}}, color={0,127,0}));
    connect(mass.flange_b, speedSensor.flange) annotation (Line(points={{20,0},{40,0}}, color={0,127,0}));
    connect(mass.flange_b, accelerationSensor.flange) annotation (Line(points={{20,0},{30,0},{30,-30},{40,-30}}, color={0,127,0}));
    annotation (experiment(StopTime=2, Interval=0.001),
      Documentation(info="<html><p>m = 1 kg, c = 100 N/m, d = 2 N.s/m, released from 0.1 m:
s(t) = 0.1*exp(-t)*(cos(wd*t) + sin(wd*t)/wd), wd = sqrt(99) rad/s.</p></html>"));
  end SpringDamperSensors;

  model PrescribedMotion "Position and speed sources with a force sensor"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Sources.Position position(f_crit=10)
      annotation (Placement(transformation(extent={{-80,20},{-60,40}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=2)
      annotation (Placement(transformation(extent={{-40,20},{-20,40}})));
    LandingGear.Mechanical.Translational.Sources.Speed speed(f_crit=50)
      annotation (Placement(transformation(extent={{-80,-40},{-60,-20}})));
    LandingGear.Mechanical.Translational.Sensors.ForceSensor forceSensor
      annotation (Placement(transformation(extent={{-40,-40},{-20,-20}})));
    LandingGear.Mechanical.Translational.Components.Damper damper(d=40)
      annotation (Placement(transformation(extent={{0,-40},{20,-20}})));
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{30,-40},{50,-20}})));
  equation
    position.s_ref = 0.2*time;
    speed.v_ref = 0.5;
    connect(position.flange, mass.flange_a) annotation (Line(points={{-60,30},{-40,30}}, color={0,127,0}));
    connect(speed.flange, forceSensor.flange_a) annotation (Line(points={{-60,-30},{-40,-30}}, color={0,127,0}));
    connect(forceSensor.flange_b, damper.flange_b) annotation (Line(points={{-20,-30},{-10,-30},{-10,-50},{24,-50},{24,-30},{20,-30}}, color={0,127,0}));
    connect(damper.flange_a, fixed.flange) annotation (Line(points={{0,-30},{-4,-30},{-4,-10},{40,-10},{40,-30}}, color={0,127,0}));
    annotation (experiment(StopTime=1, Interval=0.001),
      Documentation(info="<html><p>Position source following a ramp of 0.2 m/s through a critically
damped filter (w = 2*pi*10): steady lag 2*0.2/w = 6.366 mm, so s(1) = 0.2 - 0.006366 m.
Speed source at 0.5 m/s pushing a damper d = 40 N.s/m: the force sensor reads 40*0.5 = 20 N.</p></html>"));
  end PrescribedMotion;

  model BadMass "Mass with m <= 0: initialisation must fail naming the mass and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Components.Mass mass(m=-1, s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Expected error: <code>mass: m must be &gt; 0, got -1</code>.</p></html>"));
  end BadMass;

  model CoulombTwoMasses "Driven mass m1 coupled to a free mass m2 by massless Coulomb friction: stick or slip"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Force F = 30 "force driving m1";
    parameter LandingGear.Units.Position s2_start = 0 "initial position of m2";
    LandingGear.Mechanical.Translational.Sources.ConstantForce drive(f_constant=F)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Mechanical.Translational.Components.Mass m1(m=2, s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Translational.Components.CoulombFriction friction(F_coulomb=10, F_static=12, useHeatPort=true)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Mass m2(m=1, s(start=s2_start, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Thermal.Sensors.HeatFlowSensor heatFlow "heat leaving the friction element"
      annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
    LandingGear.Thermal.Sources.FixedTemperature ambient
      annotation (Placement(transformation(extent={{50,-50},{30,-30}})));
    LandingGear.Units.Energy W_drive(start=0, fixed=true) "work of the drive force";
    LandingGear.Units.Energy Q_heat(start=0, fixed=true) "heat that left through the friction heat port";
    LandingGear.Units.Energy E_kin "kinetic energy of both masses";
  equation
    der(W_drive) = F*m1.v;
    der(Q_heat) = heatFlow.Q_flow;
    E_kin = 0.5*m1.m*m1.v^2 + 0.5*m2.m*m2.v^2;
    connect(drive.flange, m1.flange_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,127,0}));
    connect(m1.flange_b, friction.flange_a) annotation (Line(points={{-30,0},{-10,0}}, color={0,127,0}));
    connect(friction.flange_b, m2.flange_a) annotation (Line(points={{10,0},{30,0}}, color={0,127,0}));
    connect(friction.heatPort, heatFlow.port_a) annotation (Line(points={{0,-10},{0,-20},{-20,-20},{-20,-40},{-10,-40}}, color={191,0,0}));
    connect(heatFlow.port_b, ambient.port) annotation (Line(points={{10,-40},{30,-40}}, color={191,0,0}));
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Documentation(info="<html><p>m1 = 2 kg, m2 = 1 kg, F_coulomb = 10 N, F_static = 12 N. Stuck,
both accelerate at F/(m1+m2) and the friction transmits F*m2/(m1+m2) = F/3, so it sticks for
F &le; 36 N (F = 30: 10 m/s2, 10 N transmitted). F = 60 N slips: m1 at (60 - 10)/2 = 25 m/s2, m2 at 10 m/s2; heat
10*(25 - 10)*t^2/2 and W_drive = E_kin + Q_heat.</p></html>"));
  end CoulombTwoMasses;

  model CoulombNormalForce "Mass on the ground with friction scaled by a normal-force input, pulled by a ramp force"
    extends LandingGear.Icons.TestCase;
    parameter Real rate(unit="N/s") = 10 "slope of the pulling force";
    LandingGear.Mechanical.Translational.Components.Fixed ground
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.CoulombFriction friction(useNormalForceInput=true, mu_coulomb=0.3, mu_static=0.4)
      annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
    LandingGear.Mechanical.Translational.Components.Mass body(m=2, s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{10,-10},{30,10}})));
    LandingGear.Mechanical.Translational.Sources.Force pull
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
    LandingGear.Control.Sources.Constant normalForce(k=100) "normal force [N]"
      annotation (Placement(transformation(extent={{-60,30},{-40,50}})));
  equation
    connect(normalForce.y, friction.fN) annotation (Line(points={{-39,40},{-20,40},{-20,12}}, color={0,0,127}));
    pull.f = rate*time;
    connect(ground.flange, friction.flange_a) annotation (Line(points={{-50,0},{-30,0}}, color={0,127,0}));
    connect(friction.flange_b, body.flange_a) annotation (Line(points={{-10,0},{10,0}}, color={0,127,0}));
    connect(pull.flange, body.flange_b) annotation (Line(points={{40,0},{30,0}}, color={0,127,0}));
    annotation (experiment(StopTime=6, Interval=0.01),
      Documentation(info="<html><p>Normal force 100 N, mu 0.3/0.4: F_coulomb = 30 N, F_static = 40 N.
The pull 10*t N breaks the body away at t = 4 s; then a = (10 t - 30)/2, so
v(t) = (5 t^2 - 30 t + 40)/2, v(6) = 20 m/s and s(6) = 0.5*[5 t^3/3 - 15 t^2 + 40 t] from 4 to 6 = 50/3 m.</p></html>"));
  end CoulombNormalForce;

  model BadCoulombFriction "CoulombFriction with F_static < F_coulomb: initialisation must fail naming it"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Translational.Components.Fixed ground
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.CoulombFriction friction(F_coulomb=10, F_static=5)
      annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
    LandingGear.Mechanical.Translational.Components.Mass body(m=1, s(start=0, fixed=true), v(start=0, fixed=true))
      annotation (Placement(transformation(extent={{10,-10},{30,10}})));
  equation
    connect(ground.flange, friction.flange_a) annotation (Line(points={{-50,0},{-30,0}}, color={0,127,0}));
    connect(friction.flange_b, body.flange_a) annotation (Line(points={{-10,0},{10,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Expected error: <code>friction: F_static must be &gt;= F_coulomb, got F_static=5</code>.</p></html>"));
  end BadCoulombFriction;

  annotation (Documentation(info="<html><p>Verification models of the translational components,
each checked by <code>tests/test_mechanical.py</code> or <code>tests/test_friction.py</code> against a closed-form result.</p></html>"));
end Translational;
