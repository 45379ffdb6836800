within LandingGear.Tests;
package Brakes "Verification models of LandingGear.Brakes"
  extends LandingGear.Icons.TestsPackage;

  model BrakeTorque "Multi-disc brake torque at a given pressure (seed 000 eq. 5.19, seed 002 eq. 22)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pTest = 1e7 "brake pressure";
    LandingGear.Brakes.MultiDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3, APiston=7e-3, P0=5e5, w_eps=0.05)
      "brake under test"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed wheel "wheel turning at 20 rad/s"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Thermal.Sources.FixedTemperature disc(T=288.15) "disc held at T_ref"
      annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
  equation
    wheel.w_ref = 20;
    brake.p = pTest;
    connect(wheel.flange, brake.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(disc.port, brake.heatPort) annotation (Line(points={{-10,-40},{0,-40},{0,-10}}, color={191,0,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01), Documentation(info="<html><p>p = 1e7 Pa:
tau = mu*nFaces*APiston*(p - P0)*rMean = 0.3*4*7e-3*(1e7 - 5e5)*0.1 = 7980 N.m (times
20/sqrt(20^2 + 0.05^2) = 0.9999969). Below P0 (p = 4e5 Pa) the torque is zero.</p></html>"));
  end BrakeTorque;

  model BrakeFade "Disc friction coefficient at a hot disc (linear fade)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Brakes.MultiDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3, APiston=7e-3, P0=0, fade=-1e-3, T_ref=288.15)
      "brake under test"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed wheel "wheel turning at 20 rad/s"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Thermal.Sources.FixedTemperature disc(T=588.15) "disc at 588.15 K"
      annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
  equation
    wheel.w_ref = 20;
    brake.p = 1e7;
    connect(wheel.flange, brake.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(disc.port, brake.heatPort) annotation (Line(points={{-10,-40},{0,-40},{0,-10}}, color={191,0,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01), Documentation(info="<html><p>300 K above
T_ref with fade -1e-3/K: mu = 0.3*(1 - 0.3) = 0.21.</p></html>"));
  end BrakeFade;

  model BrakeEnergyBalance "Braked flywheel: brake work = heat stored + heat lost = kinetic energy lost"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=5, phi(start=0, fixed=true), w(start=100, fixed=true))
      "wheel inertia"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Brakes.MultiDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3, APiston=7e-3, P0=5e5, fade=-5e-4)
      "brake"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Brakes.HeatSink sink(m=5, cv=460, H=200, ADisc=0.3, eps=0.8) "heat sink"
      annotation (Placement(transformation(extent={{-10,-60},{10,-40}})));
    LandingGear.Units.Energy E_brake(start=0, fixed=true) "integral of the brake power tau*w_rel";
  equation
    brake.p = 1e6;
    der(E_brake) = brake.lossPower;
    connect(wheel.flange_b, brake.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(brake.heatPort, sink.port) annotation (Line(points={{0,-10},{0,-40}}, color={191,0,0}));
    annotation (experiment(StopTime=4, Interval=0.01), Documentation(info="<html><p>A 5 kg.m2
flywheel at 100 rad/s (25 kJ) is braked by a 5e5 Pa effective pressure (about 420 N.m), stops in
about 1.2 s and creeps afterwards. Checks: E_brake = sink.E_stored + sink.E_lost = 0.5*J*(100^2 - w^2),
and the temperature rise 25 kJ/(5*460) = 10.9 K minus the small losses.</p></html>"));
  end BrakeEnergyBalance;

  model BadFaces "MultiDiscBrake with nFaces = 0 must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Brakes.MultiDiscBrake brake(nFaces=0) "invalid brake"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed hub "rotor side"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Thermal.Sources.FixedTemperature disc "disc temperature"
      annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
  equation
    brake.p = 1e6;
    connect(hub.flange, brake.flange_a) annotation (Line(points={{-50,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(disc.port, brake.heatPort) annotation (Line(points={{-10,-40},{0,-40},{0,-10}}, color={191,0,0}));
    annotation (experiment(StopTime=0.01, Interval=0.001), Documentation(info="<html><p>Must fail
at initialization with \"nFaces must be &gt;= 1\".</p></html>"));
  end BadFaces;

  annotation (Documentation(info="<html><p>Verification models of the disc brakes and the heat sink;
checked by <code>tests/test_brakes.py</code>.</p></html>"));
end Brakes;
