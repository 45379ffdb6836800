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
    LandingGear.Mechanical.Rotational.Fixed strut "fixed collar"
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
    LandingGear.Mechanical.Rotational.Position holder "holds the leg at phiDeg"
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

  annotation (Documentation(info="<html><p>Closed-form checks of the seed 000 systems (lecture
notes &sect;5.13-5.16); checked by <code>tests/test_seed000.py</code>.</p></html>"));
end Seed000;
