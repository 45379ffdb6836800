within LandingGear.Tests;
package Shimmy "Verification models of the lateral tyre, the torsion parts and the castoring nose gear (checked by tests/test_shimmy.py)"
  extends LandingGear.Icons.Package;

  model LateralStepResponse "Wheel held at a fixed yaw angle: slip angle relaxes with time constant sigma/V to psi, Fy = C_f tan(psi)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Angle psi0 = 0.01 "fixed yaw angle";
    parameter LandingGear.Units.Velocity V = 20 "forward speed";
    LandingGear.Mechanical.Rotational.Components.Fixed axis(phi0=psi0) annotation (Placement(transformation(extent={{-10,40},{10,60}})));
    LandingGear.Tyres.Lateral.StraightTangentTyre tyre(trail=0.08, halfContactLength=0.09, relaxationLength=0.25,
      corneringStiffness=1.5e5, aligningStiffness=4.5e3)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    connect(axis.flange, tyre.flange) annotation (Line(points={{0,50},{0,10}}, color={0,0,0}));
    tyre.forwardSpeed = V;
    tyre.normalLoad = 2e4;
    annotation (experiment(StopTime=0.2, Interval=1e-4, Tolerance=1e-9), Documentation(info="<html><p>psi = 0.01
rad, V = 20 m/s, sigma = 0.25 m: <code>der(v1) = V sin psi - V cos psi v1/sigma</code>, so
<code>alpha' = tan(psi) (1 - exp(-t V cos(psi)/sigma))</code>, time constant 12.5 ms; at t = sigma/V
alpha' = 0.0100003 (1 - exp(-0.99995)) = 0.0063214; steady Fy = 1.5e5 tan(0.01) = 1500.05 N, Mz = 45.0 N m,
torque on the wheel -(0.08 + 0.03) Fy = -165.0 N m.</p></html>"));
  end LateralStepResponse;

  model LateralMagicFormula "Magic-formula side force: peak mu Fz, slope C_F at the origin, steady force of a wheel held at a large yaw"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Angle psi0 = 0.08 "fixed yaw angle";
    parameter LandingGear.Units.Force Fz = 2.4e4 "normal load";
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.wet "runway";
    LandingGear.Mechanical.Rotational.Components.Fixed axis(phi0=psi0) annotation (Placement(transformation(extent={{-10,40},{10,60}})));
    LandingGear.Tyres.Lateral.StraightTangentTyre tyre(useMagicFormula=true, runway=runway, trail=0.08,
      relaxationLength=0.25, c1=1.69e5, c2=4e4, C=1.3, E=0)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    Real CF(unit="N/rad") "cornering stiffness law at Fz";
    Real CFmax(unit="N/rad") "cornering stiffness law at Fz = c2";
    Real mu(unit="1") "peak friction of the runway";
    LandingGear.Units.Angle alphaPeak "slip angle of the peak, tan(pi/(2 C))/B";
    LandingGear.Units.Force FyPeak "side force at alphaPeak";
    Real slope(unit="N/rad") "side force at 1e-6 rad divided by 1e-6 rad";
    LandingGear.Units.Force FyBeyond "side force at 3 alphaPeak (past the peak)";
    LandingGear.Units.Force FyNoLoad "side force without load";
  equation
    connect(axis.flange, tyre.flange) annotation (Line(points={{0,50},{0,10}}, color={0,0,0}));
    tyre.forwardSpeed = 20;
    tyre.normalLoad = Fz;
    CF = LandingGear.Tyres.Lateral.corneringStiffness(Fz, 1.69e5, 4e4);
    CFmax = LandingGear.Tyres.Lateral.corneringStiffness(4e4, 1.69e5, 4e4);
    mu = LandingGear.Tyres.Lateral.peakFriction(runway);
    alphaPeak = tan(3.14159265358979/(2*1.3))*1.3*mu*Fz/CF;
    FyPeak = LandingGear.Tyres.Lateral.magicFormulaSideForce(alphaPeak, Fz, mu, CF, 1.3, 0);
    slope = LandingGear.Tyres.Lateral.magicFormulaSideForce(1e-6, Fz, mu, CF, 1.3, -0.5)/1e-6;
    FyBeyond = LandingGear.Tyres.Lateral.magicFormulaSideForce(3*alphaPeak, Fz, mu, CF, 1.3, 0);
    FyNoLoad = LandingGear.Tyres.Lateral.magicFormulaSideForce(alphaPeak, 0, mu, CF, 1.3, 0);
    annotation (experiment(StopTime=0.2, Interval=1e-3, Tolerance=1e-9), Documentation(info="<html><p>Wet
runway (mu = 0.4), Fz = 24 kN, c1 = 1.69e5 N/rad, c2 = 40 kN, C = 1.3: C_F = 1.69e5 sin(2 atan(0.6)) =
1.4912e5 N/rad; D = 9600 N; B = C_F/(C D) = 11.9486; peak D at alpha = tan(pi/2.6)/B = 2.6368/B = 0.22068 rad; slope at the
origin C_F (also with E = -0.5); past the peak Fy = D sin(1.3 atan(3 tan(pi/2.6))) = 9148.9 N. The wheel held
at 0.08 rad settles at alpha' = tan(0.08) = 0.080171, Fy = D sin(1.3 atan(0.95793)) = 8042.1 N.</p></html>"));
  end LateralMagicFormula;

  model DamperBlowOff "Shimmy damper driven at a rising speed: d w below the blow-off, tau_b + r d (w - w_b) above"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.ShimmyDamper damper(d=1000, useBlowOff=true, tau_blowOff=200,
      blowOffSlopeRatio=0.1) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed drive(f_crit=100) annotation (Placement(transformation(extent={{50,-10},{30,10}})));
  equation
    connect(strut.flange, damper.flange_a) annotation (Line(points={{-50,0},{-10,0}}, color={0,0,0}));
    connect(damper.flange_b, drive.flange) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    drive.w_ref = time;
    annotation (experiment(StopTime=1, Interval=1e-3), Documentation(info="<html><p>d = 1000 N m s/rad,
blow-off 200 N m (at 0.2 rad/s), slope ratio 0.1: at w = 0.1 rad/s tau = 100 N m; at 0.5 rad/s
tau = 200 + 0.1*1000*(0.5 - 0.2) = 230 N m.</p></html>"));
  end DamperBlowOff;

  model TorsionPlay "Strut torsion with free play twisted at a constant rate: damping only inside the play, spring beyond"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.TorsionFreePlay torsion(c=1e4, d=10, freePlay=0.02)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed drive(f_crit=100) annotation (Placement(transformation(extent={{50,-10},{30,10}})));
  equation
    connect(strut.flange, torsion.flange_a) annotation (Line(points={{-50,0},{-10,0}}, color={0,0,0}));
    connect(torsion.flange_b, drive.flange) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    drive.w_ref = 0.1;
    annotation (experiment(StopTime=0.5, Interval=1e-3), Documentation(info="<html><p>c = 1e4 N m/rad,
d = 10 N m s/rad, free play 0.02 rad (+-0.01), twisted at 0.1 rad/s from 0: at 0.005 rad the torque is
d w = 1 N m; at 0.03 rad it is 1e4 (0.03 - 0.01) + 1 = 201 N m.</p></html>"));
  end TorsionPlay;

  model BadRelaxationLength "A lateral tyre with zero relaxation length must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed axis annotation (Placement(transformation(extent={{-10,40},{10,60}})));
    LandingGear.Tyres.Lateral.StraightTangentTyre tyre(relaxationLength=0) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    connect(axis.flange, tyre.flange) annotation (Line(points={{0,50},{0,10}}, color={0,0,0}));
    tyre.forwardSpeed = 20;
    tyre.normalLoad = 2e4;
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must fail at
initialization with \"relaxationLength must be &gt; 0\".</p></html>"));
  end BadRelaxationLength;

  model BadDamper "A shimmy damper with a negative coefficient must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.ShimmyDamper damper(d=-5) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed drive annotation (Placement(transformation(extent={{50,-10},{30,10}})));
  equation
    connect(strut.flange, damper.flange_a) annotation (Line(points={{-50,0},{-10,0}}, color={0,0,0}));
    connect(damper.flange_b, drive.flange) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    drive.w_ref = 1;
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must fail at
initialization with \"d must be &gt;= 0\".</p></html>"));
  end BadDamper;

  model BadFreePlay "A torsion spring with a negative free play must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Rotational.Components.TorsionFreePlay torsion(freePlay=-0.01) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Rotational.Sources.Speed drive annotation (Placement(transformation(extent={{50,-10},{30,10}})));
  equation
    connect(strut.flange, torsion.flange_a) annotation (Line(points={{-50,0},{-10,0}}, color={0,0,0}));
    connect(torsion.flange_b, drive.flange) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
    drive.w_ref = 1;
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must fail at
initialization with \"freePlay must be &gt;= 0\".</p></html>"));
  end BadFreePlay;

  model BadYawInertia "A castoring nose gear with zero yaw inertia must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Mechanical.Rotational.Components.Fixed strut annotation (Placement(transformation(extent={{-10,40},{10,60}})));
    LandingGear.Airframe.NoseGear.Castoring nose(yawInertia=0) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    connect(strut.flange, nose.flange_strut) annotation (Line(points={{0,50},{0,10}}, color={0,0,0}));
    nose.forwardSpeed = 20;
    nose.normalLoad = 2e4;
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must fail at
initialization with \"yawInertia must be &gt; 0\".</p></html>"));
  end BadYawInertia;

  model RunwayProfiles "1-cosine bump, step and table profiles rolled at 2 m/s"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.RunwayProfile.ProfileSource bump(shape=LandingGear.Tyres.RunwayProfile.Shape.oneMinusCosine,
      speed=2, bumpStart=1, bumpLength=2, bumpHeight=0.04)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Tyres.RunwayProfile.ProfileSource step(shape=LandingGear.Tyres.RunwayProfile.Shape.step,
      speed=2, bumpStart=1, bumpLength=0.1, bumpHeight=0.02)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Tyres.RunwayProfile.ProfileSource table(shape=LandingGear.Tyres.RunwayProfile.Shape.table,
      speed=2, tableX={0, 2, 4, 6}, tableY={0, 0.01, -0.01, 0})
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    annotation (experiment(StopTime=3, Interval=1e-3, Tolerance=1e-10), Documentation(info="<html><p>Free
flanges (no load). Bump: h = 0.04 m over L = 2 m from x = 1 m at 2 m/s: h/2 (1 - cos(2 pi (x - 1)/2)) is
0.04 at t = 1 s, 0.02 at 0.75 s. Step of 0.02 m rising over 0.1 m at x = 1: 0.01 at t = 0.525 s. Table
(0, 0), (2, 0.01), (4, -0.01), (6, 0): 0 at x = 3, -0.005 at x = 5, rate 2*(-0.01) m/s on the middle
segment.</p></html>"));
  end RunwayProfiles;

  model BadBumpLength "A runway profile with a zero bump length must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Tyres.RunwayProfile.ProfileSource bump(bumpLength=0)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must fail at
initialization with \"bumpLength must be &gt; 0\".</p></html>"));
  end BadBumpLength;

  annotation (Documentation(info="<html><p>Closed-form checks of <code>Tyres.Lateral</code>,
<code>Mechanical.Rotational.Components.ShimmyDamper</code>, <code>TorsionFreePlay</code> and
<code>Airframe.NoseGear</code> and <code>Tyres.RunwayProfile</code>.</p></html>"));
end Shimmy;
