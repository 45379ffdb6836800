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
    LandingGear.Brakes.MultiDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3, APiston=7e-3, P0=0, fade=-1e-3, T_ref=288.15, w_eps=0.05)
      "brake under test (regularised law: rumoca's simulator does not project the exact law's relative acceleration at an event when a Speed source drives the wheel)"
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
about 1.2 s and stays locked afterwards (exact law: w = 0, no creep). Checks: E_brake = sink.E_stored + sink.E_lost = 0.5*J*(100^2 - w^2),
and the temperature rise 25 kJ/(5*460) = 10.9 K minus the small losses.</p></html>"));
  end BrakeEnergyBalance;

  model BrakeLockBreakaway "Flywheel braked to lock under a driving torque, held, then broken away by a rising torque (exact Coulomb law)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Inertia J = 2 "flywheel inertia";
    parameter LandingGear.Units.AngularVelocity w0 = 30 "initial speed";
    parameter LandingGear.Units.Force fClamp = 1000 "clamping force: tauMax = 0.3*4*0.1*1000 = 120 N.m";
    parameter LandingGear.Units.Torque tau0 = 50 "driving torque on the flywheel, in its direction of turning";
    parameter Real tauRate(unit="N.m/s") = 100 "rise of the driving torque from tRise on";
    parameter LandingGear.Units.Time tRise = 1.5 "the driving torque starts to rise";
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=J, phi(start=0, fixed=true), w(start=w0, fixed=true))
      "flywheel"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Brakes.ForceDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3) "brake under test (w_eps = 0: exact law)"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Mechanical.Rotational.Sources.Torque drive "driving torque"
      annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
    LandingGear.Thermal.Sources.FixedTemperature disc(T=288.15) "disc held at T_ref"
      annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
    LandingGear.Units.Energy E_heat(start=0, fixed=true) "heat that left the brake through the heat port";
    LandingGear.Units.Energy W_drive(start=0, fixed=true) "work of the driving torque";
    Integer nModeChanges(start=0, fixed=true) "number of locked/sliding changes of the brake";
  equation
    brake.fClamp = fClamp;
    drive.tau = tau0 + tauRate*max(0, time - tRise);
    der(E_heat) = brake.lossPower;
    der(W_drive) = drive.tau*wheel.w;
    when change(brake.locked) then
      nModeChanges = pre(nModeChanges) + 1;
    end when;
    connect(drive.flange, wheel.flange_a) annotation (Line(points={{-70,0},{-60,0}}, color={0,0,0}));
    connect(wheel.flange_b, brake.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(disc.port, brake.heatPort) annotation (Line(points={{-10,-40},{0,-40},{0,-10}}, color={191,0,0}));
    annotation (experiment(StopTime=3, Interval=0.01), Documentation(info="<html><p>tauMax =
muDisc*nFaces*fClamp*rMean = 0.3*4*1000*0.1 = 120 N.m. Sliding, the flywheel decelerates at
(120 - 50)/2 = 35 rad/s2 and locks at t = J*w0/(tauMax - tau0) = 2*30/70 = 0.857 s (with tau0 = 0:
J*w0/tauMax = 0.5 s). Locked, the brake holds the driving torque (50 N.m, then 50 + 100*(t - 1.5)) as
long as it is at most tauMax; it breaks away when the driving torque reaches 120 N.m, at
t = 1.5 + 70/100 = 2.2 s, and then J*der(w) = 100*(t - 2.2): w(3) = 25*0.8^2 = 16 rad/s. Two mode
changes (lock, break-away). Heat = kinetic energy lost + drive work.</p></html>"));
  end BrakeLockBreakaway;

  model BrakeHeldAtRest "Clamped brake at rest under an oscillating torque below tauMax: held with no event"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Torque tauAmp = 100 "amplitude of the applied torque (tauMax = 120 N.m)";
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=2, phi(start=0, fixed=true), w(start=0, fixed=true))
      "flywheel at rest"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Brakes.ForceDiscBrake brake(nFaces=4, rMean=0.1, muDisc=0.3) "brake under test (exact law)"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed axle "stator side"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Mechanical.Rotational.Sources.Torque drive "applied torque"
      annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
    LandingGear.Thermal.Sources.FixedTemperature disc(T=288.15) "disc held at T_ref"
      annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
    Integer nModeChanges(start=0, fixed=true) "number of locked/sliding changes of the brake";
  equation
    brake.fClamp = 1000;
    drive.tau = tauAmp*sin(20*time);
    when change(brake.locked) then
      nModeChanges = pre(nModeChanges) + 1;
    end when;
    connect(drive.flange, wheel.flange_a) annotation (Line(points={{-70,0},{-60,0}}, color={0,0,0}));
    connect(wheel.flange_b, brake.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,0}));
    connect(brake.flange_b, axle.flange) annotation (Line(points={{10,0},{50,0}}, color={0,0,0}));
    connect(disc.port, brake.heatPort) annotation (Line(points={{-10,-40},{0,-40},{0,-10}}, color={191,0,0}));
    annotation (experiment(StopTime=2, Interval=0.005), Documentation(info="<html><p>A clamped
brake (tauMax = 120 N.m) holds a flywheel at rest under 100*sin(20 t) N.m: the wheel does not turn, the
brake torque is the applied torque at every instant, and the brake never leaves the locked mode (no
event while held: 6 periods of the load, none of them crosses the break-away limit). With
tauAmp = 150 the brake breaks away at sin(20 t) = 0.8, t = 0.0464 s.</p></html>"));
  end BrakeHeldAtRest;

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
