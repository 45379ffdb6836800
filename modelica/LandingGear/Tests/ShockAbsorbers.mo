within LandingGear.Tests;
package ShockAbsorbers "Verification models of LandingGear.ShockAbsorbers (checked by tests/test_shock_absorbers.py)"
  extends LandingGear.Icons.Package;

  model PrescribedMotion "Test driver: flange moved with a speed interpolated in a time table"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
    parameter LandingGear.Units.Time times[:] = {0, 1} "time points of the speed table";
    parameter LandingGear.Units.Velocity speeds[size(times, 1)] = {0, 0} "speeds at those times";
    parameter LandingGear.Units.Position s_start = 0 "initial position";
    LandingGear.Units.Position s(start=s_start, fixed=true) "flange position";
    LandingGear.Units.Velocity v "flange speed";
  equation
    v = LandingGear.ShockAbsorbers.Utilities.interpolate(times, speeds, time);
    der(s) = v;
    flange.s = s;
    annotation (Icon(graphics={Rectangle(extent={{-80,30},{80,-30}}, lineColor={0,127,0}, fillColor={215,215,215},
        fillPattern=FillPattern.Solid), Text(extent={{-70,25},{70,-25}}, textString="v(t)"),
        Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
      experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>Moves its flange with the speed <code>speeds(time)</code>
(linear interpolation); position is a state starting at <code>s_start</code>.</p></html>"));
  end PrescribedMotion;

  model GasSpring "Slow compression to 0.2 m: gas force vs the polytropic law (seed 002 eq. 10)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=2e-3, polytropicExponent=1.3, mainOrificeArea=1e-4, strokeMax=0.3)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 2, 2.001, 3}, speeds={-0.1, -0.1, 0, 0})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=2.5, Interval=0.01), Documentation(info="<html><p>The strut is
closed at 0.1 m/s to 0.2 m and held. Checked: <code>gasForce = A*(P0*(V0/(V0 - A*s))^n - pAtm)</code>
(seed 002 eq. 10) with the small stroke taken by the oil compressibility removed.</p></html>"));
  end GasSpring;

  model ExtensionStop "Strut pulled 1 mm beyond full extension, then pushed to 0.1 m: end-stop force k_l*s, zero between the stops"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=2e-3, polytropicExponent=1.3, mainOrificeArea=1e-4, strokeMax=0.3)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 0.1, 0.101, 0.2, 0.201, 1.2, 1.201, 2}, speeds={0.01, 0.01, 0, 0, -0.101, -0.101, 0, 0})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=1.5, Interval=0.005), Documentation(info="<html><p>The strut is
pulled at 10 mm/s for 0.1 s beyond its full extension (stroke about -1 mm) and held, then closed at
0.101 m/s to a stroke of about 0.1 m and held. Checked: <code>stopForce = k_l*stroke</code> (seed 002
eq. 12) on the extension stop and zero between the stops, where the strut force is the gas force.</p></html>"));
  end ExtensionStop;

  model StopDamping "Mass hanging on the extension stop, released 50 % beyond its static deflection: damped stop mode"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass mass = 100 "hanging mass";
    parameter LandingGear.Units.TranslationalSpringConstant k = 1e7 "stop stiffness k_l";
    parameter Real zeta(unit="1") = 0.2 "stop damping ratio";
    parameter Real release(unit="1") = 1.5 "initial penetration / static deflection";
    parameter LandingGear.Units.Velocity v_start = 0 "initial speed of the mass (up positive)";
    final parameter LandingGear.Units.Length staticDeflection = mass*9.80665/k "m*g/k_l";
    LandingGear.Airframe.Vertical.Ground ceiling(height=1) annotation (Placement(transformation(extent={{-10,70},{10,90}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(lengthExtended=0.5, pistonArea=1e-6,
      gasPressureExtended=101325, gasVolumeExtended=2e-3, mainOrificeArea=1e-4, strokeMax=0.3, stopStiffness=k,
      stopDampingRatio=zeta, stopMass=mass) "gas at atmospheric pressure and a tiny piston: only the stop acts"
      annotation (Placement(transformation(origin={0,30}, extent={{-10,-10},{10,10}}, rotation=90)));
    LandingGear.Airframe.Vertical.UnsprungMass body(mass=mass, s_start=0.5 - release*staticDeflection,
      v_start=v_start)
      annotation (Placement(transformation(origin={0,-20}, extent={{-10,-10},{10,10}}, rotation=90)));
  equation
    connect(body.flange_b, strut.flange_a) annotation (Line(points={{0,-10},{0,20}}, color={0,127,0}));
    connect(strut.flange_b, ceiling.flange) annotation (Line(points={{0,40},{0,60},{10,60},{10,80}}, color={0,127,0}));
    annotation (experiment(StopTime=0.2, Interval=1e-4, Tolerance=1e-8), Documentation(info="<html><p>A 100 kg mass
hangs from a strut fixed to the ceiling (gas at atmospheric pressure, piston area 1 mm<sup>2</sup>: the gas
and oil forces are negligible) and pulls it onto its extension stop, <code>k_l = 1e7 N/m</code>,
<code>zeta_l = 0.2</code>. Released at rest 1.5 times its static deflection beyond full extension, the
penetration is the damped oscillator <code>m*der(d, 2) + d_l*der(d) + k_l*d = m*g</code>: static
deflection <code>m*g/k_l = 98.07 &micro;m</code>, damped period
<code>2*pi/(sqrt(k_l/m)*sqrt(1 - zeta_l^2)) = 20.31 ms</code>, logarithmic decrement of the
successive peaks <code>2*pi*zeta_l/sqrt(1 - zeta_l^2) = 1.2825</code> (the penetration stays above
the 10 &micro;m of <code>stopDampingPenetration</code>, where the law is linear). With
<code>v_start</code> upwards the mass hits the stop from free flight: the stop force is zero at
contact and never pulls.</p>
<p>Tolerance 1e-8: the oscillation (49 &micro;m about the static deflection) is 1e-4 of the stroke, the
scale of the strut's state nominals, so at the tolerance 1e-6 the integrators' absolute error on the
stroke is of the order of 1 % of the signal (fmpy's CVODE and rumoca's simulator 1.3 times the limit
of <code>landinggear conform</code> apart on <code>body.v</code> at 14.6 ms); at 1e-8 they agree within
0.012 of it.</p></html>"));
  end StopDamping;

  model EndStopForceValues "Utilities.endStopForce at hand-worked points: 2500 N, 0 N (opening), 6000 N (full damping), 0 N (no contact)"
    extends LandingGear.Icons.TestCase;
    parameter Real k(unit="N/m") = 1e8 "stop stiffness k_l";
    parameter Real d(unit="N.s/m") = 4e4 "stop damping d_l (zeta_l = 0.2 on 100 kg)";
    parameter Real deltaD(unit="m") = 1e-5 "damping penetration delta_d";
    Real fClosing(unit="N") = LandingGear.ShockAbsorbers.Utilities.endStopForce(5e-6, 0.1, k, d, deltaD)
      "half-weighted damping: 1e8*5e-6 + 4e4*0.5*0.1 = 2500 N";
    Real fOpening(unit="N") = LandingGear.ShockAbsorbers.Utilities.endStopForce(5e-6, -1, k, d, deltaD)
      "500 - 20000 < 0: the stop does not pull, 0 N";
    Real fDeep(unit="N") = LandingGear.ShockAbsorbers.Utilities.endStopForce(2e-5, 0.1, k, d, deltaD)
      "full damping beyond delta_d: 2000 + 4000 = 6000 N";
    Real fContact(unit="N") = LandingGear.ShockAbsorbers.Utilities.endStopForce(0, 2, k, d, deltaD)
      "zero at contact whatever the speed: 0 N";
    annotation (experiment(StopTime=0.01, Interval=0.005), Documentation(info="<html><p>The damped end-stop
law of OleoPneumaticStrut, <code>F = max(k_l*delta + d_l*min(delta/delta_d, 1)*der(delta), 0)</code>,
evaluated at four points worked by hand (in the comments of the variables).</p></html>"));
  end EndStopForceValues;

  model OrificeDamping "Constant closing and opening speed: damping force vs rho*A^3*v^2/(2*Cd^2*Ao^2)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, polytropicExponent=1.3, mainOrificeArea=2e-4, mainOrificeAreaExtension=1e-4,
      strokeMax=0.5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 0.05, 0.051, 0.2}, speeds={-2, -2, 1, 1})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.1, Interval=1e-4), Documentation(info="<html><p>Closing at
2 m/s for 50 ms (compression orifice 2 cm<sup>2</sup>), then opening at 1 m/s (extension orifice
1 cm<sup>2</sup>). Checked: <code>dampingForce = rho*A^3*v|v|/(2*Cd^2*Ao^2)</code> (seed 002 eq. 11)
in both directions.</p></html>"));
  end OrificeDamping;

  model OrificeLaw "Strut orifice law at three steady flows: laminar, transition and extension (Hydraulic.orificeFlow with dpTransition = dpLaminar)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, polytropicExponent=1.3, mainOrificeArea=2e-4, mainOrificeAreaExtension=1e-4,
      strokeMax=0.5, dpLaminar=1e5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 0.3, 0.301, 0.4, 0.401, 0.5}, speeds={-0.01, -0.01, -0.4, -0.4, 0.2, 0.2})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.5, Interval=1e-3), Documentation(info="<html><p>The strut is
closed at 0.01 m/s, then at 0.4 m/s, then opened at 0.2 m/s; at each steady speed the oil flow through
the main orifice is <code>Q = A*v</code> (A = 5e-3 m<sup>2</sup>). The orifice law of the strut,
<code>Q = Cd*Ao*sqrt(2/rho)*dp/(dp^2 + dpLaminar^2)^(1/4)</code>
(<a href=\"modelica://LandingGear.Hydraulic.orificeFlow\">Hydraulic.orificeFlow</a> with
<code>dpTransition = dpLaminar</code>), solved for the pressure drop with <code>K = Cd*Ao*sqrt(2/rho)</code>:
<code>dp^2 = (Q^4 + sqrt(Q^8 + 4*K^4*Q^4*dpLaminar^2))/(2*K^4)</code>. Hand values:</p>
<ul><li>0.01 m/s, Ao = 2 cm<sup>2</sup>: Q = 5e-5 m<sup>3</sup>/s, dp = 2328.6 Pa (laminar region;
the turbulent law alone would give 54.2 Pa);</li>
<li>0.4 m/s: Q = 2e-3 m<sup>3</sup>/s, dp = 114958 Pa (transition; turbulent alone 86735 Pa);</li>
<li>-0.2 m/s, extension area 1 cm<sup>2</sup>: Q = -1e-3 m<sup>3</sup>/s, dp = -114958 Pa (the sign
follows the flow).</li></ul></html>"));
  end OrificeLaw;

  model MeteringPin "Constant closing speed with a metering pin: orifice area and damping force follow the stroke"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, polytropicExponent=1.3, useMeteringPin=true, meteringPinStrokes={0, 0.1},
      meteringPinAreas={2e-4, 1e-4}, strokeMax=0.5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 1}, speeds={-2, -2})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.06, Interval=1e-4), Documentation(info="<html><p>Closing at
2 m/s with a metering pin that reduces the orifice from 2 to 1 cm<sup>2</sup> over the first 0.1 m.
Checked: at 0.05 m the area is 1.5 cm<sup>2</sup> and the damping force
<code>rho*A^3*v^2/(2*Cd^2*Ao^2)</code> = 19.3 kN; beyond 0.1 m it is 43.4 kN.</p></html>"));
  end MeteringPin;

  model RecoilChamber "Extension at 1 m/s with a recoil/snubber chamber and seal friction: both added to the main orifice"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, polytropicExponent=1.3, mainOrificeArea=2e-4, recoilArea=2e-3,
      recoilOrificeAreaCompression=1e-3, recoilOrificeAreaExtension=4e-5, frictionForce=500,
      lengthExtended=0.3, strokeMax=0.5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(s_start=0.1, times={0, 0.02, 0.021, 1}, speeds={-1, -1, 1, 1})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.08, Interval=1e-4), Documentation(info="<html><p>Strut closed
at 1 m/s for 20 ms, then opened at 1 m/s, with a recoil (snubber) chamber of 20 cm<sup>2</sup>
(seed 003, seed 002 eq. 11 second term): closing through 10 cm<sup>2</sup> gives 6.9 N, extending
through 0.4 cm<sup>2</sup> gives 4.34 kN on top of the main orifice; the bearing friction adds
500 N against the motion.</p></html>"));
  end RecoilChamber;

  model StaticEquilibrium "Mass resting on the strut: equilibrium stroke vs the inverted gas law"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=2e-3, polytropicExponent=1.3, mainOrificeArea=5e-6, dpLaminar=1e6, strokeMax=0.3,
      lengthExtended=0.3)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    LandingGear.Airframe.Vertical.SprungMass body(mass=5000, liftRatio=0, sinkSpeedStart=0, s_start=0.3
      - (30e5 - 101325)*5e-3/1e8)
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, body.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=6, Interval=0.01), Documentation(info="<html><p>A 5000 kg mass
released on the extended strut settles (heavily damped orifice). Checked: equilibrium stroke
<code>s = V0/A*(1 - (P0/P)^(1/n)) + V1*(P - P0)/(beta*A)</code> with
<code>P = M*g/A + pAtm</code>.</p></html>"));
  end StaticEquilibrium;

  model ReliefValve "Fast closing with the PRESSCU relief valve: valve opens, damping force limited"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=3e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, mainOrificeArea=1e-4, useReliefValve=true, strokeMax=0.5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 1}, speeds={-5, -5})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.04, Interval=1e-4), Documentation(info="<html><p>Closing at 5 m/s:
without the valve the orifice pressure drop would be 195 bar; the relief valve (seed 004 PRESSCU)
opens and the drop settles where <code>rho/2*(A*v/(Cd*(Ao + A_relief(dp))))^2 = dp</code>.</p></html>"));
  end ReliefValve;

  model EmergencyValve "Fast closing with the EMERCU emergency valve: stroke without gas compression"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(pistonArea=5e-3, gasPressureExtended=30e5,
      gasVolumeExtended=20e-3, mainOrificeArea=1e-4, useEmergencyValve=true, strokeMax=0.5)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 1}, speeds={-4, -4})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.04, Interval=1e-4), Documentation(info="<html><p>Closing at 4 m/s:
without the valve P1 would reach about 38 MPa; the emergency valve (seed 004 EMERCU, 230 bar)
opens, and the flow splits so that <code>A*v = Q_main(P1 - P2) + Q_em(P1)</code>.</p></html>"));
  end EmergencyValve;

  model CrashTubeCrush "Crash tube pushed 50 mm, then released to 20 mm: plateau force and permanent crush"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.CrashTube tube(stiffness=5e7, crushForce=130e3)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive(times={0, 0.05, 0.0501, 0.08, 0.0801, 1}, speeds={-1, -1, 1, 1, 0, 0})
      annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, tube.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(tube.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.1, Interval=1e-4), Documentation(info="<html><p>Shortened at
1 m/s by 50 mm, then lengthened by 30 mm. Checked: force on the plateau = 130 kN; crush = 50 mm -
130 kN/k; after unloading the crush stays and the force is zero (tube no longer touching in
tension would need a gap; here the tube is pulled: F = k*(x - c)).</p></html>"));
  end CrashTubeCrush;

  model EfficiencyRectangle "Ideal rigid-plastic absorber: constant force over the stroke, efficiency 1"
    extends LandingGear.Icons.TestCase;
    LandingGear.ShockAbsorbers.StrutEfficiency eff annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    Real s(start=0, fixed=true) "stroke";
    Real v "stroke rate";
    Real F "force";
    Real etaTriangle "efficiency of a linear spring F = k*s";
    LandingGear.ShockAbsorbers.StrutEfficiency effLinear annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
  equation
    v = if time < 0.5 then 1 else -1;
    der(s) = v;
    F = 1000;
    eff.force = F;
    eff.stroke = s;
    eff.strokeRate = v;
    effLinear.force = 1e4*s;
    effLinear.stroke = s;
    effLinear.strokeRate = v;
    etaTriangle = effLinear.efficiency;
    annotation (experiment(StopTime=0.8, Interval=1e-3), Documentation(info="<html><p>Constant force
1 kN over a 0.5 m stroke: eta = 1 (seed 000 eq. 5.2, the ideal stiff-plastic absorber); a linear
spring over the same stroke: eta = 0.5.</p></html>"));
  end EfficiencyRectangle;

  model BadGasVolume "Invalid parameter: gas volume <= 0 must fail at initialisation"
    extends LandingGear.Icons.TestCase;
    LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
    LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(gasVolumeExtended=-1e-3)
      annotation (Placement(transformation(origin={0,0}, extent={{-10,-10},{10,10}}, rotation=90)));
    PrescribedMotion drive annotation (Placement(transformation(origin={0,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
  equation
    connect(ground.flange, strut.flange_a) annotation (Line(points={{-40,-50},{0,-50},{0,-10}}, color={0,127,0}));
    connect(strut.flange_b, drive.flange) annotation (Line(points={{0,10},{0,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.01, Interval=1e-3), Documentation(info="<html><p>Must stop with
'gasVolumeExtended must be &gt; 0'.</p></html>"));
  end BadGasVolume;

  annotation (Documentation(info="<html><p>Closed-form checks of the oleo-pneumatic strut (gas spring,
orifice law, equilibrium, valves), the crash tube and the efficiency block.</p></html>"));
end ShockAbsorbers;
