within LandingGear.Tests;
package BondGraph "Verification models of LandingGear.BondGraph against closed forms and against the domain libraries"
  extends LandingGear.Icons.TestsPackage;

  model SeriesRLC "Series RLC circuit as a bond graph: Se - 1-junction - R, I, C (E = 1, R = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se source(e0=1) annotation (Placement(transformation(origin={-60,0}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction mesh(n=4, s={1, -1, -1, -1}) annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.BondGraph.R resistor(R=0.5) annotation (Placement(transformation(origin={40,40}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.I inductor(I=1) annotation (Placement(transformation(origin={40,0}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.C capacitor(C=0.25) annotation (Placement(transformation(origin={40,-40}, extent={{-10,-10},{10,10}})));
    Real i = inductor.f "loop current (common flow of the 1-junction)";
    LandingGear.Units.Energy W_source(start=0, fixed=true) "energy delivered by the source";
    LandingGear.Units.Energy W_R(start=0, fixed=true) "energy dissipated in R";
  equation
    connect(source.port, mesh.ports[1]) annotation (Line(points={{-50,0},{-10,0}}));
    connect(mesh.ports[2], resistor.port) annotation (Line(points={{-10,0},{30,40}}));
    connect(mesh.ports[3], inductor.port) annotation (Line(points={{-10,0},{30,0}}));
    connect(mesh.ports[4], capacitor.port) annotation (Line(points={{-10,0},{30,-40}}));
    der(W_source) = -source.e*source.f;
    der(W_R) = resistor.P_loss;
    annotation (experiment(StopTime=10, Interval=0.005),
      Documentation(info="<html><p>Series RLC circuit as a bond graph: Se - 1-junction - R, I, C (E = 1, R = 0.5, L = I = 1, C = 0.25). Closed form from rest: current i = E/(L*wd)*exp(-a*t)*sin(wd*t), a = R/(2L) = 0.25 1/s, wd = sqrt(1/(L*C) - a^2) = 1.984 rad/s; charge q = C*E*(1 - exp(-a*t)*(cos(wd*t) + a/wd*sin(wd*t))).</p></html>"));
  end SeriesRLC;

  model MassSpringDamper "The series RLC of SeriesRLC drawn with LandingGear"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Constant forceValue(k=1) annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
    LandingGear.Mechanical.Translational.Sources.Force force annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=1, s(start=0, fixed=true), v(start=0, fixed=true)) annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Components.Spring spring(c=4) annotation (Placement(transformation(extent={{20,10},{40,30}})));
    LandingGear.Mechanical.Translational.Components.Damper damper(d=0.5) annotation (Placement(transformation(extent={{20,-30},{40,-10}})));
    LandingGear.Mechanical.Translational.Components.Fixed ground annotation (Placement(transformation(extent={{60,-10},{80,10}})));
    LandingGear.Units.Length x = -spring.s_rel "spring compression (analogue of the charge)";
  equation
    connect(forceValue.y, force.f) annotation (Line(points={{-69,0},{-62,0}}));
    connect(force.flange, mass.flange_a) annotation (Line(points={{-40,0},{-20,0}}));
    connect(mass.flange_b, spring.flange_a) annotation (Line(points={{0,0},{20,0},{20,20}}));
    connect(mass.flange_b, damper.flange_a) annotation (Line(points={{0,0},{20,0},{20,-20}}));
    connect(spring.flange_b, ground.flange) annotation (Line(points={{40,20},{70,20},{70,0}}));
    connect(damper.flange_b, ground.flange) annotation (Line(points={{40,-20},{70,-20},{70,0}}));
    annotation (experiment(StopTime=10, Interval=0.005),
      Documentation(info="<html><p>The series RLC of SeriesRLC drawn with LandingGear.Mechanical.Translational: force F = E = 1 N on a mass m = L = 1 kg, spring c = 1/C = 4 N/m and damper d = R = 0.5 N.s/m to ground, from rest. The velocity equals the loop current and the spring deflection the charge.</p></html>"));
  end MassSpringDamper;

  model MixedRLC "The same RLC drawn both ways at once: Se, R and C are bond-graph elements on a 1-junction, the inertance is a translational Mass (m = 1 kg) behind a TranslationalAdapter, and a second loop uses a rotational Inertia (J = 1 kg"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se source(e0=1) annotation (Placement(transformation(origin={-60,40}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction mesh(n=4, s={1, -1, -1, -1}) annotation (Placement(transformation(extent={{-30,30},{-10,50}})));
    LandingGear.BondGraph.R resistor(R=0.5) annotation (Placement(transformation(origin={20,70}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.C capacitor(C=0.25) annotation (Placement(transformation(origin={20,40}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.TranslationalAdapter toFlange annotation (Placement(transformation(extent={{10,0},{30,20}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=1, v(start=0, fixed=true)) annotation (Placement(transformation(extent={{50,0},{70,20}})));
    LandingGear.BondGraph.Se source2(e0=1) annotation (Placement(transformation(origin={-60,-40}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction mesh2(n=4, s={1, -1, -1, -1}) annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
    LandingGear.BondGraph.R resistor2(R=0.5) annotation (Placement(transformation(origin={20,-10}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.C capacitor2(C=0.25) annotation (Placement(transformation(origin={20,-40}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.RotationalAdapter toShaft annotation (Placement(transformation(extent={{10,-80},{30,-60}})));
    LandingGear.Mechanical.Rotational.Components.Inertia inertia(J=1, w(start=0, fixed=true)) annotation (Placement(transformation(extent={{50,-80},{70,-60}})));
  initial equation
    mass.s = 0;
    inertia.phi = 0;
  equation
    connect(source.port, mesh.ports[1]) annotation (Line(points={{-50,40},{-20,40}}));
    connect(mesh.ports[2], resistor.port) annotation (Line(points={{-20,40},{10,70}}));
    connect(mesh.ports[3], capacitor.port) annotation (Line(points={{-20,40},{10,40}}));
    connect(mesh.ports[4], toFlange.port) annotation (Line(points={{-20,40},{10,10}}));
    connect(toFlange.flange, mass.flange_a) annotation (Line(points={{30,10},{50,10}}));
    connect(source2.port, mesh2.ports[1]) annotation (Line(points={{-50,-40},{-20,-40}}));
    connect(mesh2.ports[2], resistor2.port) annotation (Line(points={{-20,-40},{10,-10}}));
    connect(mesh2.ports[3], capacitor2.port) annotation (Line(points={{-20,-40},{10,-40}}));
    connect(mesh2.ports[4], toShaft.port) annotation (Line(points={{-20,-40},{10,-70}}));
    connect(toShaft.flange, inertia.flange_a) annotation (Line(points={{30,-70},{50,-70}}));
    annotation (experiment(StopTime=10, Interval=0.005),
      Documentation(info="<html><p>The same RLC drawn both ways at once: Se, R and C are bond-graph elements on a 1-junction, the inertance is a translational Mass (m = 1 kg) behind a TranslationalAdapter, and a second loop uses a rotational Inertia (J = 1 kg.m2) behind a RotationalAdapter. Mass velocity and inertia speed must equal the closed-form current.</p></html>"));
  end MixedRLC;

  model AdapterEnergy "Energy balance across the translational adapter: an effort source e0 = 2 N drives, through a resistance R = 1 N"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se source(e0=2) annotation (Placement(transformation(origin={-60,0}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction node(n=3) annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
    LandingGear.BondGraph.R loss(R=1) annotation (Placement(transformation(origin={8,35}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.TranslationalAdapter adapter annotation (Placement(transformation(origin={15,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Mass mass(m=0.5, s(start=0, fixed=true), v(start=0, fixed=true)) annotation (Placement(transformation(origin={42,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Spring spring(c=8) annotation (Placement(transformation(origin={66,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed ground annotation (Placement(transformation(origin={90,0}, extent={{-8,-8},{8,8}})));
    LandingGear.Units.Energy W_source(start=0, fixed=true) "energy delivered by the source";
    LandingGear.Units.Energy W_loss(start=0, fixed=true) "energy dissipated in R";
    LandingGear.Units.Energy W_adapter(start=0, fixed=true) "energy through the adapter";
    LandingGear.Units.Energy W_mech "kinetic + spring energy of the mechanical side";
    LandingGear.Units.Power P_flange "power into the mechanical network at the flange, -flange.f*v";
  equation
    connect(source.port, node.ports[1]) annotation (Line(points={{-50,0},{-20,0}}));
    connect(node.ports[2], loss.port) annotation (Line(points={{-20,0},{-2,35}}));
    connect(node.ports[3], adapter.port) annotation (Line(points={{-20,0},{5,0}}));
    connect(adapter.flange, mass.flange_a) annotation (Line(points={{25,0},{32,0}}));
    connect(mass.flange_b, spring.flange_a) annotation (Line(points={{52,0},{56,0}}));
    connect(spring.flange_b, ground.flange) annotation (Line(points={{76,0},{90,0}}));
    der(W_source) = -source.e*source.f;
    der(W_loss) = loss.P_loss;
    der(W_adapter) = adapter.P;
    W_mech = 0.5*mass.m*mass.v^2 + 0.5*spring.c*spring.s_rel^2;
    P_flange = -adapter.flange.f*adapter.v;
    annotation (experiment(StopTime=10, Interval=0.005),
      Documentation(info="<html><p>Energy balance across the translational adapter: an effort source e0 = 2 N drives, through a resistance R = 1 N.s/m, a translational mass m = 0.5 kg on a spring c = 8 N/m. The energy leaving the bond graph through the adapter, integral of port.e*port.f, equals the kinetic plus spring energy of the mechanical side, and the source energy equals that plus the loss in R.</p></html>"));
  end AdapterEnergy;

  model HydraulicRC "Hydraulic RC charge drawn both ways: a supply Se = 100 bar through a resistance R = 1e11 Pa"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se supply(e0=1e7) annotation (Placement(transformation(origin={-60,40}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction line(n=3) annotation (Placement(transformation(origin={-20,40}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.R orifice(R=1e11) annotation (Placement(transformation(origin={10,65}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.C chamber(C=1e-3/1.5e9, q_start=1e5*1e-3/1.5e9) annotation (Placement(transformation(origin={20,40}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se supply2(e0=1e7) annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction line2(n=3) annotation (Placement(transformation(origin={-20,-30}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.R orifice2(R=1e11) annotation (Placement(transformation(origin={10,-5}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.HydraulicAdapter adapter annotation (Placement(transformation(origin={20,-30}, extent={{-10,-10},{10,10}})));
    LandingGear.Hydraulic.Components.Volume volume(V=1e-3, oil(beta=1.5e9), p_start=1e5) annotation (Placement(transformation(origin={60,-30}, extent={{-10,-10},{10,10}})));
    LandingGear.Units.Energy W_adapter(start=0, fixed=true) "energy through the adapter";
  equation
    connect(supply.port, line.ports[1]) annotation (Line(points={{-50,40},{-20,40}}));
    connect(line.ports[2], orifice.port) annotation (Line(points={{-20,40},{0,65}}));
    connect(line.ports[3], chamber.port) annotation (Line(points={{-20,40},{10,40}}));
    connect(supply2.port, line2.ports[1]) annotation (Line(points={{-50,-30},{-20,-30}}));
    connect(line2.ports[2], orifice2.port) annotation (Line(points={{-20,-30},{0,-5}}));
    connect(line2.ports[3], adapter.port) annotation (Line(points={{-20,-30},{10,-30}}));
    connect(adapter.port_h, volume.port) annotation (Line(points={{30,-30},{40,-30},{40,-50},{60,-50},{60,-40}}));
    der(W_adapter) = adapter.P;
    annotation (experiment(StopTime=0.3, Interval=0.0005),
      Documentation(info="<html><p>Hydraulic RC charge drawn both ways: a supply Se = 100 bar through a resistance R = 1e11 Pa.s/m3 fills (a) a bond-graph capacitance C = V/beta and (b) a LandingGear.Hydraulic.Components.Volume (V = 1 L, beta = 1.5e9 Pa) behind a HydraulicAdapter, both from 1 bar: p = p_s - (p_s - p0)*exp(-t/(R*C)), R*C = 0.0667 s. The energy through the adapter equals V/beta*(p^2 - p0^2)/2.</p></html>"));
  end HydraulicRC;

  model ThermalPseudoBond "Thermal adapter: (a) pseudo-bond, a flow source of 100 W of heat into a HeatCapacitor C = 50 J/K at 300 K: T = 300 + 2*t; (b) true bond, an entropy flow source 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Sf heat(f0=100) annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
    LandingGear.BondGraph.ThermalAdapter pseudo annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Thermal.Components.HeatCapacitor body(C=50, T_start=300) annotation (Placement(transformation(extent={{30,10},{50,30}})));
    LandingGear.BondGraph.Sf entropy(f0=0.5) annotation (Placement(transformation(extent={{-50,-30},{-30,-10}})));
    LandingGear.BondGraph.ThermalAdapter trueBond(entropyFlow=true) annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
    LandingGear.Thermal.Components.HeatCapacitor body2(C=100, T_start=300) annotation (Placement(transformation(extent={{30,-30},{50,-10}})));
    LandingGear.Units.Energy W_bond(start=0, fixed=true) "integral of e*f on the true bond";
  equation
    connect(heat.port, pseudo.port) annotation (Line(points={{-50,20},{-10,20}}));
    connect(pseudo.port_h, body.port) annotation (Line(points={{10,20},{40,20},{40,10}}));
    connect(entropy.port, trueBond.port) annotation (Line(points={{-50,-20},{-10,-20}}));
    connect(trueBond.port_h, body2.port) annotation (Line(points={{10,-20},{40,-20},{40,-30}}));
    der(W_bond) = trueBond.port.e*trueBond.port.f;
    annotation (experiment(StopTime=10, Interval=0.01),
      Documentation(info="<html><p>Thermal adapter: (a) pseudo-bond, a flow source of 100 W of heat into a HeatCapacitor C = 50 J/K at 300 K: T = 300 + 2*t; (b) true bond, an entropy flow source 0.5 W/K into C = 100 J/K at 300 K: C*dT/dt = T*0.5, T = 300*exp(0.005*t).</p></html>"));
  end ThermalPseudoBond;

  model TwoPortsAndJunctions "Static two-ports and junctions: Se 6 - TF(m = 2) - R 3 gives e2 = 3, f2 = 1, f1 = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se se1(e0=6) annotation (Placement(transformation(origin={-80,80}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.FlowSensor f1 annotation (Placement(transformation(extent={{-60,70},{-40,90}})));
    LandingGear.BondGraph.TF tf(m=2) annotation (Placement(transformation(extent={{-30,70},{-10,90}})));
    LandingGear.BondGraph.EffortSensor e2 annotation (Placement(transformation(origin={20,102}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.R r1(R=3) annotation (Placement(transformation(origin={20,80}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se se2(e0=6) annotation (Placement(transformation(origin={-80,50}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.GY gy(r=2) annotation (Placement(transformation(extent={{-30,40},{-10,60}})));
    LandingGear.BondGraph.R r2(R=3) annotation (Placement(transformation(origin={20,50}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Sf sf(f0=3) annotation (Placement(transformation(origin={-80,20}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.ZeroJunction node(n=3) annotation (Placement(transformation(extent={{-30,10},{-10,30}})));
    LandingGear.BondGraph.R ra(R=1) annotation (Placement(transformation(origin={20,30}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.R rb(R=2) annotation (Placement(transformation(origin={20,10}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Constant six(k=6) annotation (Placement(transformation(origin={-115,-20}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Constant two(k=2) annotation (Placement(transformation(origin={-115,-60}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Constant three(k=3) annotation (Placement(transformation(origin={-115,-100}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.MSe mse1 annotation (Placement(transformation(origin={-80,-20}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.MTF mtf annotation (Placement(transformation(origin={-20,-20}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.MR mr1 annotation (Placement(transformation(origin={20,-20}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.MSe mse2 annotation (Placement(transformation(origin={-80,-60}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.MGY mgy annotation (Placement(transformation(origin={-20,-60}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.MR mr2 annotation (Placement(transformation(origin={20,-60}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.MSf msf annotation (Placement(transformation(origin={-80,-100}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.R rc(R=2) annotation (Placement(transformation(origin={20,-100}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se seA(e0=2) annotation (Placement(transformation(origin={-80,-125}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Se seB(e0=1) annotation (Placement(transformation(origin={-80,-150}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction series(n=3, s={1, 1, -1}) annotation (Placement(transformation(origin={-20,-138}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.R rs(R=3) annotation (Placement(transformation(origin={20,-138}, extent={{-10,-10},{10,10}})));
  equation
    connect(se1.port, f1.port_a) annotation (Line(points={{-70,80},{-60,80}}));
    connect(f1.port_b, tf.port_a) annotation (Line(points={{-40,80},{-30,80}}));
    connect(tf.port_b, r1.port) annotation (Line(points={{-10,80},{10,80}}));
    connect(tf.port_b, e2.port) annotation (Line(points={{-10,80},{10,102}}));
    connect(se2.port, gy.port_a) annotation (Line(points={{-70,50},{-30,50}}));
    connect(gy.port_b, r2.port) annotation (Line(points={{-10,50},{10,50}}));
    connect(sf.port, node.ports[1]) annotation (Line(points={{-70,20},{-20,20}}));
    connect(node.ports[2], ra.port) annotation (Line(points={{-20,20},{10,30}}));
    connect(node.ports[3], rb.port) annotation (Line(points={{-20,20},{10,10}}));
    connect(six.y, mse1.u) annotation (Line(points={{-104,-20},{-95,-20},{-95,-4},{-80,-4},{-80,-10}}));
    connect(mse1.port, mtf.port_a) annotation (Line(points={{-70,-20},{-30,-20}}));
    connect(two.y, mtf.m) annotation (Line(points={{-104,-60},{-97,-60},{-97,-36},{-40,-36},{-40,-4},{-20,-4},{-20,-10}}));
    connect(mtf.port_b, mr1.port) annotation (Line(points={{-10,-20},{10,-20}}));
    connect(three.y, mr1.u) annotation (Line(points={{-104,-100},{-95,-100},{-95,-84},{0,-84},{0,-4},{20,-4},{20,-10}}));
    connect(six.y, mse2.u) annotation (Line(points={{-104,-20},{-95,-20},{-95,-44},{-80,-44},{-80,-50}}));
    connect(mse2.port, mgy.port_a) annotation (Line(points={{-70,-60},{-30,-60}}));
    connect(two.y, mgy.r) annotation (Line(points={{-104,-60},{-97,-60},{-97,-36},{-40,-36},{-40,-44},{-20,-44},{-20,-50}}));
    connect(mgy.port_b, mr2.port) annotation (Line(points={{-10,-60},{10,-60}}));
    connect(three.y, mr2.u) annotation (Line(points={{-104,-100},{-95,-100},{-95,-84},{0,-84},{0,-44},{20,-44},{20,-50}}));
    connect(three.y, msf.u) annotation (Line(points={{-104,-100},{-95,-100},{-95,-84},{-80,-84},{-80,-90}}));
    connect(msf.port, rc.port) annotation (Line(points={{-70,-100},{10,-100}}));
    connect(seA.port, series.ports[1]) annotation (Line(points={{-70,-125},{-20,-138}}));
    connect(seB.port, series.ports[2]) annotation (Line(points={{-70,-150},{-20,-138}}));
    connect(series.ports[3], rs.port) annotation (Line(points={{-20,-138},{10,-138}}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-130,-160},{130,120}})),
      Documentation(info="<html><p>Static two-ports and junctions: Se 6 - TF(m = 2) - R 3 gives e2 = 3, f2 = 1, f1 = 0.5; Se 6 - GY(r = 2) - R 3 gives f2 = 3, e2 = 9, f1 = 4.5; Sf 3 into a 0-junction with R 1 and R 2 gives e = 2, flows 2 and 1. The modulated MSe, MTF, MGY, MR and MSf with the same constants give the same numbers. Two effort sources 2 and 1 with bonds into a 1-junction (s = {1, 1, -1}) drive R 3: e_R = 3, f = 1.</p></html>"));
  end TwoPortsAndJunctions;

  model StrongBond "1-junction written for its strong bond: three RC charges (R = 1e11 Pa.s/m3, C = V/beta) from a 200 bar supply with the loss R at bond 1, 2 and 3, and a fourth line already at 200 bar"
    extends LandingGear.Icons.TestCase;
    LandingGear.BondGraph.Se supplyA(e0=2e7) annotation (Placement(transformation(origin={-60,60}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction jA(n=3, s={1, -1, -1}, strongBond=2) annotation (Placement(transformation(extent={{-30,50},{-10,70}})));
    LandingGear.BondGraph.R lossA(R=1e11) annotation (Placement(transformation(origin={2,82}, extent={{-7,-5},{7,5}})));
    LandingGear.BondGraph.C chamberA(C=1e-3/1.5e9, q_start=1e5*1e-3/1.5e9) annotation (Placement(transformation(origin={20,60}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se supplyB(e0=2e7) annotation (Placement(transformation(origin={-60,20}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction jB(n=3, s={-1, 1, -1}, strongBond=1) annotation (Placement(transformation(extent={{-30,10},{-10,30}})));
    LandingGear.BondGraph.R lossB(R=1e11) annotation (Placement(transformation(origin={2,42}, extent={{-7,-5},{7,5}})));
    LandingGear.BondGraph.C chamberB(C=1e-3/1.5e9, q_start=1e5*1e-3/1.5e9) annotation (Placement(transformation(origin={20,20}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se supplyC(e0=2e7) annotation (Placement(transformation(origin={-60,-20}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction jC(n=3, s={1, -1, -1}, strongBond=3) annotation (Placement(transformation(extent={{-30,-30},{-10,-10}})));
    LandingGear.BondGraph.R lossC(R=1e11) annotation (Placement(transformation(origin={2,2}, extent={{-7,-5},{7,5}})));
    LandingGear.BondGraph.C chamberC(C=1e-3/1.5e9, q_start=1e5*1e-3/1.5e9) annotation (Placement(transformation(origin={20,-20}, extent={{-10,-10},{10,10}})));
    LandingGear.BondGraph.Se supplyE(e0=2e7) annotation (Placement(transformation(origin={-60,-60}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.OneJunction jE(n=3, s={1, -1, -1}, strongBond=2) annotation (Placement(transformation(extent={{-30,-70},{-10,-50}})));
    LandingGear.BondGraph.R lossE(R=1e11) annotation (Placement(transformation(origin={2,-38}, extent={{-7,-5},{7,5}})));
    LandingGear.BondGraph.C chamberE(C=1e-3/1.5e9, q_start=2e7*1e-3/1.5e9) annotation (Placement(transformation(origin={20,-60}, extent={{-10,-10},{10,10}})));
  equation
    connect(supplyA.port, jA.ports[1]) annotation (Line(points={{-50,60},{-20,60}}));
    connect(jA.ports[2], lossA.port) annotation (Line(points={{-20,60},{-5,82}}));
    connect(jA.ports[3], chamberA.port) annotation (Line(points={{-20,60},{10,60}}));
    connect(supplyB.port, jB.ports[2]) annotation (Line(points={{-50,20},{-20,20}}));
    connect(jB.ports[1], lossB.port) annotation (Line(points={{-20,20},{-5,42}}));
    connect(jB.ports[3], chamberB.port) annotation (Line(points={{-20,20},{10,20}}));
    connect(supplyC.port, jC.ports[1]) annotation (Line(points={{-50,-20},{-20,-20}}));
    connect(jC.ports[3], lossC.port) annotation (Line(points={{-20,-20},{-5,2}}));
    connect(jC.ports[2], chamberC.port) annotation (Line(points={{-20,-20},{10,-20}}));
    connect(supplyE.port, jE.ports[1]) annotation (Line(points={{-50,-60},{-20,-60}}));
    connect(jE.ports[2], lossE.port) annotation (Line(points={{-20,-60},{-5,-38}}));
    connect(jE.ports[3], chamberE.port) annotation (Line(points={{-20,-60},{10,-60}}));
    annotation (Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-26,-62.2},{-26,-57.8}}, color={0,0,0}, thickness=0.75), Line(points={{-26,-22.2},{-26,-17.8}}, color={0,0,0}, thickness=0.75), Line(points={{-26,17.8},{-26,22.2}}, color={0,0,0}, thickness=0.75), Line(points={{-26,57.8},{-26,62.2}}, color={0,0,0}, thickness=0.75), Line(points={{-14,-57.8},{-14,-62.2}}, color={0,0,0}, thickness=0.75), Line(points={{-14,-17.8},{-14,-22.2}}, color={0,0,0}, thickness=0.75), Line(points={{-14,22.2},{-14,17.8}}, color={0,0,0}, thickness=0.75), Line(points={{-14,62.2},{-14,57.8}}, color={0,0,0}, thickness=0.75), Line(points={{-4.2,-40.73},{-7.83,-38.25}}, color={0,0,0}, thickness=0.75), Line(points={{-4.2,-0.73},{-7.83,1.75}}, color={0,0,0}, thickness=0.75), Line(points={{-4.2,39.27},{-7.83,41.75}}, color={0,0,0}, thickness=0.75), Line(points={{-4.2,79.27},{-7.83,81.75}}, color={0,0,0}, thickness=0.75)}),
      experiment(StopTime=0.3, Interval=0.0005, Tolerance=1e-8),
      Documentation(info="<html><p>OneJunction with <code>strongBond</code> = 2, 1 and 3 (the loss R
at the middle, first and last bond, with the bond orientations s that go with it): each chamber
charges from 1 bar as p = p_s - (p_s - p0)*exp(-t/(R*C)), R*C = 0.0667 s, whichever bond carries the
R. The fourth line starts at the supply pressure (200 bar): the pressure drop across its loss is
zero and the chamber stays at 200 bar. That case made the FMU's Newton iteration fail when the drop
was an iteration variable (the symmetric form, strongBond = 0).</p></html>"));
  end StrongBond;

  annotation (Documentation(info="<html><p>Verification models of LandingGear.BondGraph against closed forms and against the domain libraries</p></html>"));
end BondGraph;
