within LandingGear.Tests;
package Seed000 "Verification models of the seed 000 systems: sideslip, wet runway, braking efficiency (checked by tests/test_seed000.py)"
  extends LandingGear.Icons.TestsPackage;

  model SideslipLaw "Side force at a slip angle (seed 000 eq. 5.24, fig. 5.19)"
    extends LandingGear.Icons.TestCase;
    parameter Real alphaDeg(unit="deg") = 2 "slip angle in degrees";
    parameter LandingGear.Units.Force N = 1e4 "normal force";
    LandingGear.Tyres.Sideslip.SideForce side(mu=0.8) "side force law"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    side.alpha = alphaDeg*0.017453292519943295;
    side.N = N;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>mu = 0.8,
linear to 5 deg with nu(5 deg) = 0.4: slope 4.5837/rad, nu(2 deg) = 0.16, T_S = 1600 N at N = 10 kN;
nu(10 deg) = 0.8*(1 - 0.5/e) = 0.65285; nu(30 deg) = 0.8*(1 - 0.5*exp(-5)) = 0.79730; odd in alpha.</p></html>"));
  end SideslipLaw;

  model SideslipBad "SideForce with a negative friction factor must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.Sideslip.SideForce side(mu=-0.5) "invalid side force law"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    side.alpha = 0.01;
    side.N = 1e4;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"mu must be &gt; 0, got -0.5\".</p></html>"));
  end SideslipBad;

  model ResultantSum "Vector sum of eq. 5.25 in wheel axes"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.Sideslip.Resultant sum "resultant"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    sum.TM = 3000;
    sum.TR = 400;
    sum.TS = 4000;
    sum.TF = 1000;
    sum.alpha = 3*0.017453292519943295;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Tx = 3400 +
1000*cos(3 deg) = 4398.63 N, Ty = 4000 + 1000*sin(3 deg) = 4052.34 N, |T| = 5980.75 N.</p></html>"));
  end ResultantSum;

  model WetRunwayDrag "Fluid drag and grip of a wet runway at a given speed (seed 000 5.14)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 50 "tyre ground speed";
    parameter LandingGear.Units.Length h = 0.0127 "water depth";
    LandingGear.Tyres.WetRunway wet(waterDepth=h, tyreWidth=0.3, tyrePressure=1e6) "wet runway"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Units.Velocity vAquaplaning "the aquaplaning speed of the component";
  equation
    wet.v = v0;
    vAquaplaning = wet.vAquaplaning;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>b = 0.3 m,
h = 12.7 mm, 50 m/s, Cd = 0.75: T_F = 0.5*1000*0.75*0.3*0.0127*50^2 = 3571.875 N. p = 10 bar =
145.04 psi: V_P = 9*sqrt(145.04) kn = 108.39 kn = 55.760 m/s. At v = V_P/2: frictionRatio =
0.05 + 0.95*0.75^2 = 0.584375; above V_P: 0.05. With h = 0 (dry): no drag, ratio 1.</p></html>"));
  end WetRunwayDrag;

  model WetRunwayBad "WetRunway with a negative water depth must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.WetRunway wet(waterDepth=-0.01) "invalid wet runway"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    wet.v = 10;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"waterDepth must be &gt;= 0, got -0.01\".</p></html>"));
  end WetRunwayBad;

  model BrakingEfficiencyWindow "Braking efficiency of eq. 5.28 for a ramp of braking force in a window"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.BrakingEfficiency efficiency "eq. 5.28"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    efficiency.TM = 1000*time;
    efficiency.TMmax = 2000;
    efficiency.braking = time >= 0.5;
    annotation (experiment(StopTime=1.5, Interval=0.01), Documentation(info="<html><p>From 0.5 s to
1.5 s: integral(1000*t) = 500*(1.5^2 - 0.5^2) = 1000 N.s, integral(2000) = 2000 N.s: eta = 0.5; at
1.0 s: 375/1000 = 0.375; mean force at 1.5 s 1000 N.</p></html>"));
  end BrakingEfficiencyWindow;

  model PilotBrakingCycle "Pilot braking law: reaction delay, ramp, skid felt, release, reapplication"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.PilotBraking pilot "pilot law"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    pilot.slip = if time >= 1.8 and time < 2.0 then 0.6 else 0;
    annotation (experiment(StopTime=2.5, Interval=0.001), Documentation(info="<html><p>Pedals from
1 s at 1e7 Pa/s: p(1.5) = 5e6 Pa; skid felt at 1.8 s, release at 2.1 s from 1.1e7 Pa to 5.5e6 Pa at
1e8 Pa/s, reached at 2.155 s; then reapplied: p(2.5) = 5.5e6 + 1e7*0.345 = 8.95e6 Pa; one release.</p></html>"));
  end PilotBrakingCycle;

  model PilotBrakingBad "PilotBraking with skidSlip = 1.5 must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.PilotBraking pilot(skidSlip=1.5) "invalid pilot law"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    pilot.slip = 0;
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"skidSlip must be in (0, 1), got 1.5\".</p></html>"));
  end PilotBrakingBad;

  model SteeringBadVolume "PushPullActuators whose chamber would empty before the stop must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Steering.PushPullActuators actuators(V0=1e-4) "invalid actuators: A*r*thetaStop = 2.618e-4 m3"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Components.Fixed strut "fixed collar"
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  equation
    connect(actuators.flange, strut.flange) annotation (Line(points={{10,0},{40,0}}, color={0,0,0}));
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"V0 must be &gt; A*r*thetaStop\".</p></html>"));
  end SteeringBadVolume;

  model LegGeometry "Leg held at an angle: actuator length and lever arm, holding torque against gravity and drag"
    extends LandingGear.Icons.TestCase;
    parameter Real phiDeg(unit="deg") = 45 "leg angle in degrees";
    parameter LandingGear.Units.Velocity V = 70 "airspeed";
    LandingGear.Retraction.Leg leg(phi_start=phiDeg*0.017453292519943295) "leg with the default geometry, starting at the held angle"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Position holder "holds the leg at phiDeg"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  equation
    holder.phi_ref = phiDeg*0.017453292519943295;
    leg.airspeed = V;
    connect(holder.flange, leg.pivot) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>A = (-0.6, -0.1) m,
b = 0.3 m: L = 0.63246, 0.81984, 0.90554 m and h = 0.28460, 0.18112, 0.03313 m at 0, 45, 90 deg. At 45 deg,
70 m/s: gravity -150*9.81*1*sin(45) = -1040.5 N.m, drag -0.5*1.225*70^2*0.4*1.2*0.5 = -720.3 N.m: the
holder carries 1760.8 N.m.</p></html>"));
  end LegGeometry;

  model LegFreeFall "Leg released from the up position with no drag swings down and is captured by the downlock"
    extends LandingGear.Icons.TestCase;
    LandingGear.Retraction.Leg leg(J=150, CdA=0, phi_start=1.5707963267948966) "leg retracted, point mass at lcg"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Retraction.Latch downlock(phiLock=0) "downlock"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    discrete LandingGear.Units.Time tLocked(start=-1, fixed=true) "time of the capture";
    discrete LandingGear.Units.AngularVelocity wLocked(start=0, fixed=true) "leg speed at the capture";
  equation
    leg.airspeed = 0;
    downlock.release = false;
    when downlock.locked then
      tLocked = time;
      wLocked = leg.w;
    end when;
    connect(downlock.flange, leg.pivot) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=1.5, Interval=1e-3), Documentation(info="<html><p>A pendulum of
J = m*lcg^2 released at 90 deg: the time to 2 deg is sqrt(lcg/g)*(K(k) - F(phi_c, k)) with
k = sin(45 deg), sin(phi_c) = sin(1 deg)/k: 0.31928*(1.85407 - 0.02469) = 0.58408 s, at
w = -sqrt(2*g*cos(2 deg)/lcg) = -4.4274 rad/s; then the latch holds the leg at 0.</p></html>"));
  end LegFreeFall;

  model LatchBad "Latch with a negative capture tolerance must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Retraction.Leg leg "leg"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Retraction.Latch downlock(tolerance=-0.01) "invalid downlock"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  equation
    leg.airspeed = 0;
    downlock.release = false;
    connect(downlock.flange, leg.pivot) annotation (Line(points={{-40,0},{0,0}}, color={0,0,0}));
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"tolerance must be &gt; 0, got -0.01\".</p></html>"));
  end LatchBad;


  model ActuatorForceAndCompliance "Double-acting actuator held at 0.1 m travel: force from the chamber pressures, pressure rise from a flow into the blocked cap chamber"
    extends LandingGear.Icons.TestCase;
    parameter Boolean pressurised = true "= true: both chambers on pressure sources; false: flow source into the cap, rod on a pressure source";
    LandingGear.Hydraulic.Components.DoubleActingActuator actuator(L0=0.5, stroke=0.3, p_a_start=101325,
      fixInitialPressure_a=not pressurised, fixInitialPressure_b=false) "actuator, 50 mm bore, 30 mm rod"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed body(s0=0) "cylinder anchor"
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed rodEnd(s0=0.6) "rod end held at 0.1 m travel"
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Hydraulic.Sources.PressureSource capSource(p=2.07e7) if pressurised "cap chamber at 20.7 MPa"
      annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.Hydraulic.Sources.FlowSource capFlow(q=1e-6) if not pressurised "1 cm3/s into the cap chamber"
      annotation (Placement(transformation(extent={{-60,-90},{-40,-70}})));
    LandingGear.Hydraulic.Sources.PressureSource rodSource(p=3e5) "rod chamber at 0.3 MPa"
      annotation (Placement(transformation(extent={{40,-60},{20,-40}})));
  equation
    connect(body.flange, actuator.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    connect(actuator.flange_b, rodEnd.flange) annotation (Line(points={{10,0},{40,0}}, color={0,127,0}));
    connect(capSource.port, actuator.port_a) annotation (Line(points={{-40,-50},{-6,-50},{-6,-10}}, color={0,0,255}));
    connect(capFlow.port, actuator.port_a) annotation (Line(points={{-40,-80},{-6,-80},{-6,-10}}, color={0,0,255}));
    connect(rodSource.port, actuator.port_b) annotation (Line(points={{20,-50},{6,-50},{6,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.1, Interval=0.01), Documentation(info="<html><p>x = 0.6 - 0 - 0.5 =
0.1 m. Pressurised: F = 20.7e6*1.9635e-3 - 0.3e6*1.2566e-3 - 101325*(1.9635e-3 - 1.2566e-3) = 40195.8 N
on the rod end. With 1e-6 m3/s into the blocked cap chamber of V_a = 5e-5 + 1.9635e-3*0.1 = 2.4635e-4 m3
the pressure rises at beta*q/V_a = 1.5e9*1e-6/2.4635e-4 = 6.0889e6 Pa/s. V_b = 5e-5 + 1.2566e-3*0.2 =
3.0132e-4 m3.</p></html>"));
  end ActuatorForceAndCompliance;

  model ActuatorBad "DoubleActingActuator with a negative piston area must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Components.DoubleActingActuator actuator(A_a=-1e-3, fixInitialPressure_a=false, fixInitialPressure_b=false) "invalid actuator"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed body "anchor"
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed rodEnd(s0=0.6) "rod end"
      annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Hydraulic.Sources.Tank tankA "cap side"
      annotation (Placement(transformation(extent={{-30,-60},{-10,-40}})));
    LandingGear.Hydraulic.Sources.Tank tankB "rod side"
      annotation (Placement(transformation(extent={{10,-60},{30,-40}})));
  equation
    connect(body.flange, actuator.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    connect(actuator.flange_b, rodEnd.flange) annotation (Line(points={{10,0},{40,0}}, color={0,127,0}));
    connect(tankA.port, actuator.port_a) annotation (Line(points={{-20,-40},{-20,-20},{-6,-20},{-6,-10}}, color={0,0,255}));
    connect(tankB.port, actuator.port_b) annotation (Line(points={{20,-40},{20,-20},{6,-20},{6,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"A_a must be &gt; 0, got -0.001\".</p></html>"));
  end ActuatorBad;

  model SelectorValveFlows "Selector valve between fixed pressures: flows of the up, neutral and down positions"
    extends LandingGear.Icons.TestCase;
    parameter Real command(unit="1") = 1 "selector command: 1 up, 0 neutral, -1 down";
    LandingGear.Hydraulic.Components.SelectorValve valve(A_max=1e-6, A_float=1e-5) "selector valve"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Hydraulic.Sources.PressureSource supply(p=2.07e7) "P at 20.7 MPa"
      annotation (Placement(transformation(extent={{-60,-50},{-40,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=3e5) "T at 0.3 MPa"
      annotation (Placement(transformation(extent={{30,-70},{50,-50}})));
    LandingGear.Hydraulic.Sources.PressureSource lineA(p=1e7) "A at 10 MPa"
      annotation (Placement(transformation(extent={{-60,30},{-40,50}})));
    LandingGear.Hydraulic.Sources.PressureSource lineB(p=1e6) "B at 1 MPa"
      annotation (Placement(transformation(extent={{60,30},{40,50}})));
  equation
    valve.u = command;
    connect(supply.port, valve.port_P) annotation (Line(points={{-40,-40},{-6,-40},{-6,-10}}, color={0,0,255}));
    connect(valve.port_T, tank.port) annotation (Line(points={{6,-10},{6,-40},{40,-40},{40,-50}}, color={0,0,255}));
    connect(lineA.port, valve.port_A) annotation (Line(points={{-40,40},{-6,40},{-6,10}}, color={0,0,255}));
    connect(lineB.port, valve.port_B) annotation (Line(points={{40,40},{6,40},{6,10}}, color={0,0,255}));
    annotation (experiment(StopTime=1, Interval=0.01), Documentation(info="<html><p>Cd = 0.7, rho = 850:
up: q_PA = 0.7*1e-6*sqrt(2*10.7e6/850) = 1.1107e-4 m3/s, q_BT = 0.7*1e-6*sqrt(2*0.7e6/850) = 2.841e-5 m3/s;
neutral: q_AT = 0.7*1e-5*sqrt(2*9.7e6/850) = 1.0575e-3 m3/s, q_BT = 0.7*1e-5*sqrt(2*0.7e6/850) = 2.841e-4 m3/s;
down: q_PB = 0.7*1e-6*sqrt(2*19.7e6/850) = 1.5071e-4 m3/s, q_AT = 0.7*1e-6*sqrt(2*9.7e6/850) = 1.0575e-4 m3/s
(the laminar transition of orificeFlow changes these by less than 0.3 %; the test uses its formula).</p></html>"));
  end SelectorValveFlows;

  model SelectorValveBad "SelectorValve with a zero spool time constant must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Components.SelectorValve valve(T=0) "invalid selector valve"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Hydraulic.Sources.PressureSource supply "P"
      annotation (Placement(transformation(extent={{-60,-50},{-40,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank "T"
      annotation (Placement(transformation(extent={{30,-70},{50,-50}})));
    LandingGear.Hydraulic.Sources.Tank tankA "A"
      annotation (Placement(transformation(extent={{-50,20},{-30,40}})));
    LandingGear.Hydraulic.Sources.Tank tankB "B"
      annotation (Placement(transformation(extent={{30,20},{50,40}})));
  equation
    valve.u = 0;
    connect(supply.port, valve.port_P) annotation (Line(points={{-40,-40},{-6,-40},{-6,-10}}, color={0,0,255}));
    connect(valve.port_T, tank.port) annotation (Line(points={{6,-10},{6,-40},{40,-40},{40,-50}}, color={0,0,255}));
    connect(tankA.port, valve.port_A) annotation (Line(points={{-40,40},{-40,50},{-6,50},{-6,10}}, color={0,0,255}));
    connect(tankB.port, valve.port_B) annotation (Line(points={{40,40},{40,50},{6,50},{6,10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Must fail at
initialization with \"T must be &gt; 0, got 0\".</p></html>"));
  end SelectorValveBad;

  annotation (Documentation(info="<html><p>Closed-form checks of the seed 000 systems (lecture
notes &sect;5.13-5.16); checked by <code>tests/test_seed000.py</code>.</p></html>"));
end Seed000;
