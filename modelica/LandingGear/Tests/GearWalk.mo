within LandingGear.Tests;
package GearWalk "Verification models of the gear-leg compliance and the seed 002 plant"
  extends LandingGear.Icons.Package;

  model LegFreeVibration "Axle released from a 10 mm deflection on a fixed airframe"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.TranslationalDampingConstant c = 0 "leg damping";
    LandingGear.Airframe.GearLeg.ForeAftCompliance leg(k=1.04e6, mAxle=200, c=c, x0=0.01)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  equation
    connect(fixed.flange, leg.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.5, Interval=0.0005),
      Documentation(info="<html><p>Hand result: f = sqrt(1.04e6/200)/(2 pi) = 11.477 Hz; with
c = 0 the amplitude stays 10 mm.</p></html>"));
  end LegFreeVibration;

  model BrakeChain "Pressure command step through the transfer-function brake line and the seed 002 eq. 22 disc brake"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pStep = 9.6899e6 "commanded pressure";
    parameter LandingGear.Units.AngularVelocity wWheel = 100 "constant wheel speed";
    LandingGear.Control.Sources.Step command(height=pStep, startTime=0.1)
      annotation (Placement(transformation(extent={{-90,20},{-70,40}})));
    LandingGear.BrakeHydraulics.TransferFunctionBrakeLine actuator
      annotation (Placement(transformation(extent={{-50,20},{-30,40}})));
    LandingGear.Brakes.ThresholdDiscBrake brake(nFaces=6, rMean=(0.19 + 0.12)/2, muDisc=0.25, APiston=5.77e-3,
      P0=5e5, w_eps=0.5)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=180, origin={0,0})));
    LandingGear.Mechanical.Rotational.Sources.Speed wheel(f_crit=1000)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=180, origin={50,0})));
    LandingGear.Control.Sources.Constant wheelSpeed(k=wWheel)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=180, origin={80,0})));
    LandingGear.Mechanical.Rotational.Components.Fixed stator
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Thermal.Sources.FixedTemperature ambient(T=288.15)
      annotation (Placement(transformation(extent={{-50,-50},{-30,-30}})));
  equation
    connect(command.y, actuator.u) annotation (Line(points={{-69,30},{-52,30}}, color={0,0,127}));
    connect(actuator.y, brake.p) annotation (Line(points={{-29,30},{-20,30},{-20,-20},{0,-20},{0,-12}}, color={0,0,127}));
    connect(wheelSpeed.y, wheel.w_ref) annotation (Line(points={{69,0},{62,0}}, color={0,0,127}));
    connect(wheel.flange, brake.flange_a) annotation (Line(points={{40,0},{10,0}}, color={0,0,0}));
    connect(brake.flange_b, stator.flange) annotation (Line(points={{-10,0},{-40,0}}, color={0,0,0}));
    connect(ambient.port, brake.heatPort) annotation (Line(points={{-30,-40},{12,-40},{12,14},{0,14},{0,10}}, color={191,0,0}));
    annotation (experiment(StopTime=0.6, Interval=0.001),
      Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
      Documentation(info="<html><p>Hand result: torque = 0.25*6*5.77e-3*(0.19+0.12)/2*p = 1.3415e-3 p,
so 13000 N.m at 9.69 MPa once the valve and the line have settled, times the regularised sign
100/sqrt(100^2 + 0.5^2) = 0.9999875 on the wheel; no torque below P0 = 0.5 MPa. The pressure follows
the step response of G1(s) G2(s) (40 Hz, damping 0.7, 20 ms).</p></html>"));
  end BrakeChain;

  model FrictionCurves "Seed 002 eq. 5a-c (Tyres.Friction.magicFormulaFriction, constants of Tyres.FrictionCurve) at fixed slips"
    extends LandingGear.Icons.TestCase;
    parameter Real slip1(unit="1") = 0.05 "first slip";
    parameter Real slip2(unit="1") = 0.15 "second slip";
    LandingGear.Tyres.FrictionCurve dry(law=LandingGear.Tyres.Friction.FrictionLaw.magicFormula,
      runway=LandingGear.Tyres.Friction.RunwayCondition.dry)
      annotation (Placement(transformation(extent={{-10,50},{10,70}})));
    LandingGear.Tyres.FrictionCurve wet(law=LandingGear.Tyres.Friction.FrictionLaw.magicFormula,
      runway=LandingGear.Tyres.Friction.RunwayCondition.wet)
      annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Tyres.FrictionCurve icy(law=LandingGear.Tyres.Friction.FrictionLaw.magicFormula,
      runway=LandingGear.Tyres.Friction.RunwayCondition.ice)
      annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
    Real muDry1 "dry, slip1";
    Real muWet1 "wet, slip1";
    Real muIcy1 "icy, slip1";
    Real muDry2 "dry, slip2 (magicFormulaFriction)";
    Real muIcyNeg "icy, -slip2 (odd function; magicFormulaFriction)";
    Real x(start=0, fixed=true) "dummy state";
  equation
    der(x) = 1;
    dry.u = slip1;
    wet.u = slip1;
    icy.u = slip1;
    muDry1 = dry.y;
    muWet1 = wet.y;
    muIcy1 = icy.y;
    muDry2 = LandingGear.Tyres.Friction.magicFormulaFriction(slip2, dry.B, dry.C, dry.D, dry.E);
    muIcyNeg = LandingGear.Tyres.Friction.magicFormulaFriction(-slip2, icy.B, icy.C, icy.D, icy.E);
    annotation (experiment(StopTime=0.1, Interval=0.05),
      Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
      Documentation(info="<html><p>Hand result: dry at slip 0.05: 0.8 sin(1.5344 atan(0.70163)) = 0.6455.</p></html>"));
  end FrictionCurves;

  model RollingRadius "Seed 002 eq. 2 deflection of the gear-walk tyre (Tyres.Vertical.esduDeflection) and its inverse"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Force F = 0.9*5500*9.80665 "static wheel load of Examples.GearWalkData";
    parameter LandingGear.Units.Force FSmall = 5000 "a load in the small-deflection (parabolic) range";
    Real delta(unit="m") "deflection at F";
    Real deltaSmall(unit="m") "deflection at FSmall";
    Real FBack(unit="N") "esduForce at delta (= F)";
    Real FSmallBack(unit="N") "esduForce at deltaSmall (= FSmall)";
    Real x(start=0, fixed=true) "dummy state";
  equation
    der(x) = 1;
    delta = LandingGear.Tyres.Vertical.esduDeflection(F, 0.31, 0.86, 1.0e6, 1.0e6);
    deltaSmall = LandingGear.Tyres.Vertical.esduDeflection(FSmall, 0.31, 0.86, 1.0e6, 1.0e6);
    FBack = LandingGear.Tyres.Vertical.esduForce(delta, 0.31, 0.86, 1.0e6, 1.0e6);
    FSmallBack = LandingGear.Tyres.Vertical.esduForce(deltaSmall, 0.31, 0.86, 1.0e6, 1.0e6);
    annotation (experiment(StopTime=0.1, Interval=0.05),
      Documentation(info="<html><p>Hand result: delta = 48543/(2.4*1.08e6*sqrt(0.31*0.86)) + 0.03*0.31
= 0.036271 + 0.0093 = 0.045571 m, so the rolling radius of GearWalkBraking is 0.43 - 0.045571 = 0.384429 m;
5000 N: fhat = 0.028924 &lt; 0.072, delta = 0.31*sqrt(0.028924/20) = 0.011789 m.</p></html>"));
  end RollingRadius;

  model BadLeg "Negative stiffness rejected at initialization"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.GearLeg.ForeAftCompliance leg(k=-1)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed fixed
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  equation
    connect(fixed.flange, leg.flange_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Must fail: k = -1.</p></html>"));
  end BadLeg;

  model TouchdownImpactLoad "Aircraft share without drag and lift: the half-sine touchdown impact on the wheel load"
    extends LandingGear.Icons.TestCase;
    parameter Real impactLoadFactor(unit="1") = 2.1 "peak load / static load";
    LandingGear.Airframe.GearLeg.AircraftShare aircraft(m=5500, mainGearShare=0.9, CD=0, CL=0, v_start=77,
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

  annotation (Documentation(info="<html><p>Checks of <code>Airframe.GearLeg</code> and of the library parts that
<code>Examples.GearWalkBraking</code> is built from (tests/test_gearwalk.py).</p></html>"));
end GearWalk;
