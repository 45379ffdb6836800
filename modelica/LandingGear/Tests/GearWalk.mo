within LandingGear.Tests;
package GearWalk "Verification models of the gear-leg compliance and the seed 002 plant"
  extends LandingGear.Icons.Package;

  model LegFreeVibration "Axle released from a 10 mm deflection on a fixed airframe"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.TranslationalDampingConstant c = 0 "leg damping";
    LandingGear.Airframe.GearLeg.GearLegForeAft leg(k=1.04e6, mAxle=200, c=c, x0=0.01)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Fixed fixed
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  equation
    connect(fixed.flange, leg.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.5, Interval=0.0005),
      Documentation(info="<html><p>Hand result: f = sqrt(1.04e6/200)/(2 pi) = 11.477 Hz; with
c = 0 the amplitude stays 10 mm.</p></html>"));
  end LegFreeVibration;

  model BrakeChain "Pressure command step through servo valve, line and disc brake"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pStep = 9.6899e6 "commanded pressure";
    LandingGear.Airframe.GearLeg.BrakeActuator actuator
      annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
    LandingGear.Airframe.GearLeg.DiscBrakeTorque brake
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  equation
    actuator.u = if time > 0.1 then pStep else 0;
    connect(actuator.y, brake.u) annotation (Line(points={{-19,0},{18,0}}, color={0,0,127}));
    annotation (experiment(StopTime=0.6, Interval=0.001),
      Documentation(info="<html><p>Hand result: torque = 0.25*6*5.77e-3*(0.19+0.12)/2*p = 1.3415e-3 p,
so 13000 N.m at 9.69 MPa once the valve and the line have settled.</p></html>"));
  end BrakeChain;

  model FrictionCurves "Seed 002 eq. 5a-c (as used by HalfAxleWheel) evaluated at fixed slips"
    extends LandingGear.Icons.TestCase;
    parameter Real slip1(unit="1") = 0.05 "first slip";
    parameter Real slip2(unit="1") = 0.15 "second slip";
    Real muDry1 "dry, slip1";
    Real muWet1 "wet, slip1";
    Real muIcy1 "icy, slip1";
    Real muDry2 "dry, slip2";
    Real muIcyNeg "icy, -slip2 (odd function)";
    Real x(start=0, fixed=true) "dummy state";
  equation
    der(x) = 1;
    muDry1 = LandingGear.Airframe.GearLeg.frictionSeed002(slip1,
      1); // Integer(RunwayCondition.dry)
    muWet1 = LandingGear.Airframe.GearLeg.frictionSeed002(slip1,
      2); // Integer(RunwayCondition.wet)
    muIcy1 = LandingGear.Airframe.GearLeg.frictionSeed002(slip1,
      5); // Integer(RunwayCondition.icy)
    muDry2 = LandingGear.Airframe.GearLeg.frictionSeed002(slip2,
      1); // Integer(RunwayCondition.dry)
    muIcyNeg = LandingGear.Airframe.GearLeg.frictionSeed002(-slip2,
      5); // Integer(RunwayCondition.icy)
    annotation (experiment(StopTime=0.1, Interval=0.05),
      Documentation(info="<html><p>Hand result: dry at slip 0.05: 0.8 sin(1.5344 atan(0.70163)) = 0.6455.</p></html>"));
  end FrictionCurves;

  model BadLeg "Negative stiffness rejected at initialization"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.GearLeg.GearLegForeAft leg(k=-1)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Fixed fixed
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  equation
    connect(fixed.flange, leg.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Must fail: k = -1.</p></html>"));
  end BadLeg;

  model TouchdownImpactLoad "Aircraft share without drag and lift: the half-sine touchdown impact on the wheel load"
    extends LandingGear.Icons.TestCase;
    parameter Real impactLoadFactor(unit="1") = 2.1 "peak load / static load";
    LandingGear.Airframe.GearLeg.AircraftShare aircraft(m=5500, mainGearShare=0.9, CD=0, CL=0, vStart=77,
      impactLoadFactor=impactLoadFactor, impactDuration=0.2)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.4, Interval=0.001),
      Documentation(info="<html><p>Hand result: static wheel load 0.9*5500*9.80665 = 48543 N; at
t = 0.1 s (the middle of the 0.2 s pulse) 2.1 times that, 101941 N; at t = 0.05 s
(1 + 1.1 sin(pi/4)) = 1.7778 times; from 0.2 s on the static load; the speed stays 77 m/s (no force).</p></html>"));
  end TouchdownImpactLoad;

  model BadImpact "Impact load factor below 1 rejected at initialization"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.GearLeg.AircraftShare aircraft(impactLoadFactor=0.5)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Must fail: impactLoadFactor = 0.5.</p></html>"));
  end BadImpact;

  annotation (Documentation(info="<html><p>Checks of <code>Airframe.GearLeg</code> (tests/test_gearwalk.py).</p></html>"));
end GearWalk;
