within LandingGear.Tests;
package Tyres "Verification models of LandingGear.Tyres (friction laws, wheel contact) and Airframe.Longitudinal"
  extends LandingGear.Icons.TestsPackage;

  model FrictionLaws "Burckhardt and magic-formula friction at a given slip, peak slip"
    extends LandingGear.Icons.TestCase;
    import LandingGear.Tyres.Friction;
    parameter Real slipTest(unit="1") = 0.14 "slip at which the laws are evaluated";
    parameter Friction.RunwayCondition runway = Friction.RunwayCondition.dry "runway";
    Real muBurckhardt "Burckhardt mu(slipTest) with the runway constants";
    Real muBurckhardtNegative "Burckhardt mu(-slipTest) (odd extension)";
    Real muMagic "magic formula mu(slipTest) with the runway constants";
    Real slipPeak "Burckhardt peak slip with the runway constants";
    Real muPeak "Burckhardt mu at its peak slip";
    Real c1 "Burckhardt c1 of the runway";
    Real c2 "Burckhardt c2 of the runway";
    Real c3 "Burckhardt c3 of the runway";
    Real muLockBurckhardt "Burckhardt mu at lock (slip 1)";
    Real B "magic formula B of the runway";
    Real C "magic formula C of the runway";
    Real D "magic formula D of the runway";
    Real E "magic formula E of the runway";
    Real slipPeakMagic "magic-formula peak slip tan(pi/(2*C))/B (1 for C <= 1: no peak)";
    Real muPeakMagic "magic formula mu at slipPeakMagic";
    Real muLockMagic "magic formula mu at lock (slip 1)";
  equation
    (c1, c2, c3) = Friction.burckhardtConstants(runway);
    muBurckhardt = Friction.frictionCoefficient(slipTest, Friction.FrictionLaw.burckhardt, runway);
    muBurckhardtNegative = Friction.frictionCoefficient(-slipTest, Friction.FrictionLaw.burckhardt, runway);
    muMagic = Friction.frictionCoefficient(slipTest, Friction.FrictionLaw.magicFormula, runway);
    slipPeak = Friction.burckhardtPeakSlip(c1, c2, c3);
    muPeak = Friction.burckhardtFriction(slipPeak, c1, c2, c3);
    muLockBurckhardt = Friction.frictionCoefficient(1, Friction.FrictionLaw.burckhardt, runway);
    (B, C, D, E) = Friction.magicFormulaConstants(runway);
    slipPeakMagic = if C > 1 then tan(0.5*3.14159265358979/C)/B else 1;
    muPeakMagic = Friction.magicFormulaFriction(slipPeakMagic, B, C, D, E);
    muLockMagic = Friction.frictionCoefficient(1, Friction.FrictionLaw.magicFormula, runway);
    annotation (experiment(StopTime=0.01, Interval=0.01), Documentation(info="<html><p>Dry, slip 0.14:
Burckhardt mu = 1.2801*(1 - exp(-23.99*0.14)) - 0.52*0.14 = 1.1628, peak at ln(1.2801*23.99/0.52)/23.99
= 0.1700; magic formula (seed 002 eq. 5a) 0.8*sin(1.5344*atan(14.0326*0.14)) = 0.7945.</p>
<p>Peak and lock of both laws: on snow the magic-formula curve of
<a href=\"modelica://LandingGear.Tyres.Friction.magicFormulaConstants\">magicFormulaConstants</a>
(B = 26.44, C = 1.558, D = 0.19, fitted to the Burckhardt snow curve) peaks at slipPeakMagic
= tan(pi/(2*1.558))/26.44 = 0.05998 with muPeakMagic = 0.1900 (Burckhardt: 0.05999, 0.1900) and gives
muLockMagic = 0.19*sin(1.558*atan(26.44)) = 0.12995 at lock (Burckhardt: 0.1946 - 0.0646 = 0.1300;
the icy runway, eq. 5c: 0.0300).</p></html>"));
  end FrictionLaws;

  model SlipDefinition "Slip ratio of a wheel at a prescribed axle speed, also at low speed"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 0.5 "axle speed";
    parameter LandingGear.Units.AngularVelocity w0 = 1 "initial wheel speed";
    LandingGear.Tyres.WheelContact wheel(R=0.3, J=1.2, w_start=w0, v_eps=1) "wheel"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Sources.Speed axle "prescribed axle speed"
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
  equation
    axle.v_ref = v0;
    wheel.N = 1e4;
    connect(axle.flange, wheel.axle) annotation (Line(points={{40,0},{20,0},{20,6},{10,6}}, color={0,127,0}));
    annotation (experiment(StopTime=0.01, Interval=0.001), Documentation(info="<html><p>At t = 0:
slip = (v0 - w0*R)/max(|v0|, v_eps). v0 = 0.5 m/s, w0 = 1 rad/s, R = 0.3 m, v_eps = 1 m/s: slip = 0.2
(without the regularisation it would be 0.4); at v0 = 60 m/s and w0 = 150 rad/s: 0.25.</p></html>"));
  end SlipDefinition;

  model RollingResistance "Free-rolling wheel at constant speed: axle drag mu_R*N"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 30 "axle speed";
    parameter LandingGear.Units.Force N = 2e4 "normal force";
    LandingGear.Tyres.WheelContact wheel(R=0.3, J=1.2, muRoll=0.02, w_start=v0/0.3) "free wheel"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Sources.Speed axle "prescribed axle speed"
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
  equation
    axle.v_ref = v0;
    wheel.N = N;
    connect(axle.flange, wheel.axle) annotation (Line(points={{40,0},{20,0},{20,6},{10,6}}, color={0,127,0}));
    annotation (experiment(StopTime=0.5, Interval=0.01), Documentation(info="<html><p>Steady free
rolling: Fx*R = N*x_c with x_c = mu_R*R (seed 000 eq. 5.14), so the axle drag is T_R = mu_R*N
(eq. 5.13) = 0.02*2e4 = 400 N, at a slip of about 400/(30.5*2e4) = 6.6e-4 on the dry Burckhardt curve.</p></html>"));
  end RollingResistance;

  model SpinUp "Wheel touching down at rest is spun up by ground friction"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity v0 = 60 "axle speed";
    LandingGear.Tyres.WheelContact wheel(R=0.3, J=1.2, w_start=0) "wheel at rest"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Sources.Speed axle "prescribed axle speed"
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
  equation
    axle.v_ref = v0;
    wheel.N = 2e4;
    connect(axle.flange, wheel.axle) annotation (Line(points={{40,0},{20,0},{20,6},{10,6}}, color={0,127,0}));
    annotation (experiment(StopTime=0.3, Interval=0.001), Documentation(info="<html><p>At t = 0 the
slip is 1 and J*dw/dt = mu(1)*N*R = 0.7601*2e4*0.3 = 4560.6 N.m, a_w = 3800.5 rad/s2 (dry
Burckhardt: mu(1) = 1.2801*(1 - exp(-23.99)) - 0.52). After about 0.1 s the wheel rolls freely.</p></html>"));
  end SpinUp;

  model BadRadius "WheelContact with a negative radius must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.WheelContact wheel(R=-0.3) "invalid wheel"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Sources.Speed axle "prescribed axle speed"
      annotation (Placement(transformation(extent={{60,-10},{40,10}})));
  equation
    axle.v_ref = 10;
    wheel.N = 1e4;
    connect(axle.flange, wheel.axle) annotation (Line(points={{40,0},{20,0},{20,6},{10,6}}, color={0,127,0}));
    annotation (experiment(StopTime=0.01, Interval=0.001), Documentation(info="<html><p>Must fail at
initialization with \"R must be &gt; 0\".</p></html>"));
  end BadRadius;

  model CoastDown "Aircraft rolling out without brakes: drag, constant friction and normal force"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Longitudinal.Aircraft aircraft(M=13500, v_start=61.7, S=45, CL=1.0, CD=0.1)
      "aircraft, no wheels connected"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=1, Interval=0.01), Documentation(info="<html><p>At t = 0,
v = 61.7 m/s: D = 0.5*1.225*0.1*45*61.7^2 = 10492.7 N, F_F = 0.015*13500*9.81 = 1986.5 N, so
a = -(D + F_F)/M = -0.92439 m/s2 (seed 001 eq. 4-5); L = 0.5*1.225*1.0*45*61.7^2 = 104927 N and the normal
force per wheel (eq. 3) N = (9.81*0.85*13500 - 0.2*L)/4 = 22896.1 N.</p></html>"));
  end CoastDown;

  model CoastDownWheels "Aircraft on four free-rolling wheels: rolling resistance adds mu_R*N per wheel"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Longitudinal.Aircraft aircraft(M=13500, v_start=61.7, S=45, CL=1.0, CD=0.1)
      "aircraft"
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Tyres.WheelContact wheel1(R=0.3, J=1.2, w_start=61.7/0.3) "wheel 1"
      annotation (Placement(transformation(extent={{-40,30},{-20,50}})));
    LandingGear.Tyres.WheelContact wheel2(R=0.3, J=1.2, w_start=61.7/0.3) "wheel 2"
      annotation (Placement(transformation(extent={{-40,0},{-20,20}})));
    LandingGear.Tyres.WheelContact wheel3(R=0.3, J=1.2, w_start=61.7/0.3) "wheel 3"
      annotation (Placement(transformation(extent={{-40,-30},{-20,-10}})));
    LandingGear.Tyres.WheelContact wheel4(R=0.3, J=1.2, w_start=61.7/0.3) "wheel 4"
      annotation (Placement(transformation(extent={{-40,-60},{-20,-40}})));
  equation
    connect(wheel1.axle, aircraft.flange) annotation (Line(points={{-20,46},{0,46},{0,0},{40,0}}, color={0,127,0}));
    connect(wheel2.axle, aircraft.flange) annotation (Line(points={{-20,16},{0,16},{0,0},{40,0}}, color={0,127,0}));
    connect(wheel3.axle, aircraft.flange) annotation (Line(points={{-20,-14},{0,-14},{0,0},{40,0}}, color={0,127,0}));
    connect(wheel4.axle, aircraft.flange) annotation (Line(points={{-20,-44},{0,-44},{0,0},{40,0}}, color={0,127,0}));
    connect(aircraft.normalForce, wheel1.N) annotation (Line(points={{61,6},{80,6},{80,80},{-30,80},{-30,28}}, color={0,0,127}));
    connect(aircraft.normalForce, wheel2.N) annotation (Line(points={{61,6},{80,6},{80,80},{-50,80},{-50,-4},{-30,-4},{-30,-2}}, color={0,0,127}));
    connect(aircraft.normalForce, wheel3.N) annotation (Line(points={{61,6},{80,6},{80,80},{-50,80},{-50,-34},{-30,-34},{-30,-32}}, color={0,0,127}));
    connect(aircraft.normalForce, wheel4.N) annotation (Line(points={{61,6},{80,6},{80,80},{-50,80},{-50,-64},{-30,-64},{-30,-62}}, color={0,0,127}));
    annotation (experiment(StopTime=2, Interval=0.01), Documentation(info="<html><p>After the
wheels settle (a few ms), the deceleration is (D + F_F + 4*mu_R*N)/M + 4*J*a_w/(R^2*M):
at 61.7 m/s 0.92439 + 4*0.02*22896.1/13500 = 1.0601 m/s2 plus the small wheel-inertia term
4*1.2/(0.3^2*13500) = 0.40 % of it.</p></html>"));
  end CoastDownWheels;

  model FrictionCurveConsistency "Block FrictionCurve against the functions of Tyres.Friction"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway";
    parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "law";
    LandingGear.Tyres.FrictionCurve curve(law=law, runway=runway) "block under test"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    Real slip "slip ramp -1 .. 1";
    Real muFunction "frictionCoefficient(slip, law, runway)";
    Real difference "curve.y - muFunction";
  equation
    slip = -1 + 2*time;
    curve.u = slip;
    muFunction = LandingGear.Tyres.Friction.frictionCoefficient(slip, law, runway);
    difference = curve.y - muFunction;
    annotation (experiment(StopTime=1, Interval=0.01), Documentation(info="<html><p>The block
selects its constants by parameter bindings (for the FMU export), the functions by if-branches; the
difference must be zero over the slip range -1..1 for every law and runway.</p></html>"));
  end FrictionCurveConsistency;

  model FrictionPeak "Slip of the friction peak (slipPeak) and of the stable limit (slipStable) of FrictionCurve against the curve itself"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.wet "runway";
    parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "law";
    LandingGear.Tyres.FrictionCurve curve(law=law, runway=runway) "block under test"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    Real slip "slip ramp 0 .. 0.3";
    Real slipPeak "slip of the friction peak, ln(c1*c2/c3)/c2 or tan(pi/(2*C))/B (1: no peak)";
    Real slipStable "the brake channels' slipStable (slopeFraction 0.01) of this curve";
  equation
    slip = 0.3*time;
    curve.u = slip;
    slipPeak = if law == LandingGear.Tyres.Friction.FrictionLaw.burckhardt then
      (if curve.c3 > 0 then log(curve.c1*curve.c2/curve.c3)/curve.c2 else 1)
      else (if curve.C > 1 then tan(0.5*3.14159265358979/curve.C)/curve.B else 1);
    slipStable = LandingGear.Tyres.Friction.stableSlip(law, curve.c1, curve.c2, curve.c3, curve.B, curve.C, 0.01);
    annotation (experiment(StopTime=1, Interval=0.001), Documentation(info="<html><p>Closed forms of the
peak slip <code>slipPeak</code>: Burckhardt ln(c1*c2/c3)/c2 (dry 0.1700, wet 0.1308, snow 0.0600; ice, c3 = 0,
none: 1); magic formula tan(pi/(2*C))/B (dry 0.1170, wet 0.1200, snow 0.0600, ice 0.1300). The curve
y(slip) over the ramp is highest at the sample next to slipPeak (steps of 3e-4). <code>slipStable</code>,
where the slope has fallen to 1 % of its value at zero slip: Burckhardt ln(c1*c2/(c3 + 0.01*(c1*c2 -
c3)))/c2 (dry 0.1509, wet 0.1130, snow 0.0457, ice 0.0150), magic formula the one-step approximation
of the root (within 0.4 %, below it).</p></html>"));
  end FrictionPeak;

  annotation (Documentation(info="<html><p>Verification models of the tyre friction laws, the wheel
contact and the longitudinal aircraft; checked by <code>tests/test_tyres.py</code>.</p></html>"));
end Tyres;
