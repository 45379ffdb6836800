within LandingGear.Tests;
package TyresVertical "Verification models of LandingGear.Tyres.Vertical (checked by tests/test_shock_absorbers.py)"
  extends LandingGear.Icons.Package;

  model LinearBottoming "Axle pushed down 0.15 m: linear force, then the rim stiffness after bottoming; lifted off: no pull"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.Tyres.Vertical.LoadDeflection tyre(radius=0.334, stiffness=8e5, bottomingDeflection=0.1,
      rimStiffness=2e7, nTyres=2)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    LandingGear.Tests.ShockAbsorbers.PrescribedMotion axle(s_start=0.334,
      times={0, 0.12, 0.1201, 0.3}, speeds={-1, -1, 1, 1})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, tyre.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(tyre.flange_b, axle.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.3, Interval=1e-3), Documentation(info="<html><p>Two tyres
(8e5 N/m each, bottoming at 0.1 m, rim 2e7 N/m): at 0.05 m deflection F = 2*8e5*0.05 = 80 kN; at
0.12 m F = 2*(8e5*0.1 + 2e7*0.02) = 960 kN; after lift-off F = 0 (no pull); tyreBottomed latched
(seed 004 &sect;3.3).</p></html>"));
  end LinearBottoming;

  model ESDU "ESDU law: force at 0.05 m and 0.005 m deflection (seed 002 eq. 2)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.Tyres.Vertical.LoadDeflection tyre(radius=0.334, useESDU=true, width=0.2, inflationPressure=9e5,
      ratedPressure=9e5, bottomingDeflection=0.12)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    LandingGear.Tests.ShockAbsorbers.PrescribedMotion axle(s_start=0.334 + 0.01, times={0, 1}, speeds={-0.1, -0.1})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, tyre.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(tyre.flange_b, axle.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.6, Interval=1e-3), Documentation(info="<html><p>W = 0.2 m,
D = 0.668 m, p0 = pr = 9 bar: <code>F = 2.4*(p0 + 0.08 pr)*sqrt(W D)*(delta - 0.03 W)</code> at
0.05 m deflection (t = 0.6 s) and the quadratic branch below 0.012 m.</p></html>"));
  end ESDU;

  model RestOnBottoming "Mass settling on a tyre whose static deflection is exactly the bottoming deflection"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass m = 8e5*0.1/9.80665 "mass whose weight the tyre carries at bottoming";
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.Tyres.Vertical.LoadDeflection tyre(radius=0.334, stiffness=8e5, bottomingDeflection=0.1,
      rimStiffness=2e7, damping=5e4)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    LandingGear.Airframe.Vertical.UnsprungMass body(mass=m, s_start=0.334, v_start=0)
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=90)));
  equation
    connect(ground.flange, tyre.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(tyre.flange_b, body.flange_a) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=5, Interval=1e-3), Documentation(info="<html><p>A mass of
<code>k*Delta RB/g</code> (8157 kg on 8e5 N/m, bottoming at 0.1 m, rim 2e7 N/m, damping 5e4 N s/m) is
set on the unloaded tyre at rest and settles where its weight equals the tyre force, at exactly the
bottoming deflection: the deflection rests on the bottoming threshold. Checked: static deflection
<code>m g/k = 0.1 m</code>, force <code>m g</code>, and the run ends (the bottoming flag does not
chatter).</p></html>"));
  end RestOnBottoming;

  annotation (Documentation(info="<html><p>Closed-form checks of the vertical tyre models.</p></html>"));
end TyresVertical;
