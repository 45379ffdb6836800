within LandingGear.Tests;
package BrakeHydraulics "Verification models of LandingGear.BrakeHydraulics and Controllers.AntiSkid"
  extends LandingGear.Icons.TestsPackage;

  model ActuatorGap "Brake actuator at a constant pressure: clamping force after the 1 mm gap"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pTest = 1e7 "pressure applied";
    LandingGear.Hydraulic.Sources.PressureSource source(p=pTest) "pressure"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.BrakeHydraulics.Actuator actuator(A=7e-3, F0=2000, kSpring=2e5, gap=1e-3, kContact=5e7)
      "actuator"
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.BrakeHydraulics.Line line(R=1e9, V=1e-5, p_start=source.p) "short line"
      annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
  equation
    connect(source.port, line.port_a) annotation (Line(points={{-40,0},{-30,0}}, color={0,0,255}));
    connect(line.port_b, actuator.port) annotation (Line(points={{-10,0},{0,0}}, color={0,0,255}));
    annotation (experiment(StopTime=0.5, Interval=0.01), Documentation(info="<html><p>Static
equilibrium (pAmb = 101325 Pa): above the contact pressure P0 = pAmb + (F0 + kSpring*gap)/A =
101325 + 2200/7e-3 = 415611 Pa the clamping force is
fClamp = ((p - pAmb)*A - F0 - kSpring*gap)/(1 + kSpring/kContact): at p = 1e7 Pa, 67090.7/1.004 = 66823.4 N.
Below P0 (p = 3e5 Pa) fClamp = 0 and x = ((p - pAmb)*A - F0)/kSpring = -3.05e-3 clipped by the end
stop, i.e. x &asymp; 0.</p></html>"));
  end ActuatorGap;

  model ValveDivider "Centred 3-way servo valve: control pressure half-way between supply and return"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=2.07e7) "supply"
      annotation (Placement(transformation(extent={{-80,-50},{-60,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=101325) "return"
      annotation (Placement(transformation(extent={{40,-70},{60,-50}})));
    LandingGear.BrakeHydraulics.ServoValve valve "valve"
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.BrakeHydraulics.Line line(V=5e-5, R=1e10) "closed line"
      annotation (Placement(transformation(extent={{-20,30},{0,50}})));
  equation
    valve.u = 0;
    connect(supply.port, valve.port_P) annotation (Line(points={{-60,-40},{-16,-40},{-16,-10}}, color={0,0,255}));
    connect(tank.port, valve.port_T) annotation (Line(points={{50,-50},{50,-20},{-4,-20},{-4,-10}}, color={0,0,255}));
    connect(valve.port_A, line.port_a) annotation (Line(points={{-10,10},{-10,24},{-30,24},{-30,40},{-20,40}}, color={0,0,255}));
    annotation (experiment(StopTime=10, Interval=0.01), Documentation(info="<html><p>With u = 0 both
lands leak through the same opening xLeak, so in steady state the control pressure is
(pS + pT)/2 = 10400662.5 Pa.</p></html>"));
  end ValveDivider;

  model SpoolStep "Servo-valve spool response to a step command (seed 002 eq. 19)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=2.07e7) "supply"
      annotation (Placement(transformation(extent={{-80,-50},{-60,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=101325) "return"
      annotation (Placement(transformation(extent={{40,-70},{60,-50}})));
    LandingGear.BrakeHydraulics.ServoValve valve(w_n=100, zeta=0.5) "valve"
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sources.Tank load(p=1e7) "load at 100 bar"
      annotation (Placement(transformation(extent={{-20,30},{0,50}})));
  equation
    valve.u = 0.5;
    connect(supply.port, valve.port_P) annotation (Line(points={{-60,-40},{-16,-40},{-16,-10}}, color={0,0,255}));
    connect(tank.port, valve.port_T) annotation (Line(points={{50,-50},{50,-20},{-4,-20},{-4,-10}}, color={0,0,255}));
    connect(valve.port_A, load.port) annotation (Line(points={{-10,10},{-10,50}}, color={0,0,255}));
    annotation (experiment(StopTime=0.2, Interval=0.0005), Documentation(info="<html><p>Second-order
step response, wn = 100 rad/s, zeta = 0.5: peak 0.5*(1 + exp(-pi*zeta/sqrt(1 - zeta^2))) = 0.5815 at
t = pi/(wn*sqrt(1 - zeta^2)) = 0.03628 s, final 0.5. Flow to the 100 bar load:
qNom/sqrt(dpNom)*(0.5 + 0.005)*sqrt(2.07e7 - 1e7) minus the leak to return.</p></html>"));
  end SpoolStep;

  model LineLag "Brake line filled from a pressure source: first-order lag (seed 002 eq. 20)"
    extends LandingGear.Icons.TestCase;
    parameter Integer layout = 0 "BrakeHydraulics.Line layout: 0 middle, 2 volume at the closed end";
    LandingGear.Hydraulic.Sources.PressureSource supply(p=1e7) "pressure step at t = 0"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.BrakeHydraulics.Line line(R=2e10, V=5e-5, beta=1e9, p_start=0, layout=layout) "closed line"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    connect(supply.port, line.port_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=1e-5), Documentation(info="<html><p>Closed end:
the volume fills through R/2, time constant (R/2)*V/beta = 1e10*5e-14 = 5e-4 s, so
p_m(5e-4) = 1e7*(1 - exp(-1)) = 6.3212e6 Pa. With layout = 2 (volume at the closed port_b) the
whole R is in front of the volume: time constant 1e-3 s.</p></html>"));
  end LineLag;

  model SlipControllerDelay "Anti-skid controller: vented before the pilot delay, proportional after"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.AntiSkid.SlipController controller(slipSetpoint=0.14, pilotDelay=1, kp=10)
      "controller"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    controller.slip = 0.1;
    annotation (experiment(StopTime=2, Interval=0.01), Documentation(info="<html><p>Slip 0.1 held:
y = -1 for t &lt; 1 s; after 1 s y = kp*(0.14 - 0.1) = 0.4.</p></html>"));
  end SlipControllerDelay;

  model SlipControllerLimit "Anti-skid controller with a set point above slipMax: the loop holds slipMax"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.AntiSkid.SlipController controller(slipSetpoint=0.2, slipMax=0.15, pilotDelay=0, kp=10)
      "controller, set point 0.2 limited to 0.15"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    controller.slip = 0.1;
    annotation (experiment(StopTime=1, Interval=0.01), Documentation(info="<html><p>Slip 0.1 held, set
point 0.2 above slipMax = 0.15: y = kp*(min(0.2, 0.15) - 0.1) = 0.5 (without the limit 1, the valve's
full opening).</p></html>"));
  end SlipControllerLimit;

  model SlipPeakWet "Bond-graph brake channel on the wet runway at constant speed, slip set point beyond the friction peak: the slip settles below the peak"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.SlipRatio slipSetpoint = 0.149 "set point, above the wet runway's peak slip 0.1308";
    parameter LandingGear.Units.Velocity v = 40 "aircraft speed, held";
    parameter LandingGear.Units.Force N = 25000 "normal force on the tyre";
    final parameter LandingGear.Units.SlipRatio slipStableExpected = log(0.857*33.822/(0.347 + 0.01*(0.857*33.822 - 0.347)))/33.822
      "closed form: slip of 1 % of the initial slope of the wet Burckhardt curve, ln(c1*c2/(c3 + 0.01*(c1*c2 - c3)))/c2 = 0.113047";
    LandingGear.BrakeHydraulics.BondGraphBrakeChannel ch(runway=LandingGear.Tyres.Friction.RunwayCondition.wet,
      slipSetpoint=slipSetpoint, pilotDelay=0.2, dPiston=2e5)
      "one wheel of AntiSkidLandingBondGraph (seed 001 parameters)"
      annotation (Placement(transformation(origin={0,0}, extent={{-20,-20},{20,20}})));
    LandingGear.BondGraph.Se supply(e0=2.07e7) "3000 psi supply"
      annotation (Placement(transformation(origin={-60,10}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Se ret(e0=ch.pReturn) "return"
      annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Sf ground(f0=v) "axle speed held at v"
      annotation (Placement(transformation(origin={60,0}, extent={{-10,-10},{10,10}})));
    discrete Integer nReversal(start=0, fixed=true) "reversals of the valve command (sign changes of controller.y) after the control starts";
    LandingGear.Units.FrictionCoefficient mu "tyre friction coefficient";
    Boolean opening "valve command towards the supply (controller.y > 0)";
  equation
    ch.N = N;
    ch.v = v;
    mu = ch.tyreContact.curve.y;
    opening = ch.controller.y > 0;
    when ch.active and change(opening) then
      nReversal = pre(nReversal) + 1;
    end when;
    connect(supply.port, ch.supply) annotation (Line(points={{-50,10},{-20,10}}, color={255,170,0}));
    connect(ret.port, ch.ret) annotation (Line(points={{-50,-30},{-30,-30},{-30,-10},{-20,-10}}, color={255,170,0}));
    connect(ground.port, ch.axle) annotation (Line(points={{50,0},{20,0}}, color={255,170,0}));
    annotation (experiment(StopTime=4, Interval=0.002), Documentation(info="<html>
<p>One channel of <a href=\"modelica://LandingGear.Examples.AntiSkidLandingBondGraph\">AntiSkidLandingBondGraph</a>
on the wet runway at a held speed of 40 m/s and normal force 25 kN, the control starting at 0.2 s,
with the set point 0.149 of the robustness sweep's slow run: above the peak of the wet curve,
s* = ln(c1*c2/c3)/c2 = ln(0.857*33.822/0.347)/33.822 = 0.130839 (mu* = 0.80134). The controller holds
min(0.149, slipStable) with slipStable = ln(c1*c2/(c3 + 0.01*(c1*c2 - c3)))/c2 = 0.113047, where the
slope d(mu)/d(slip) = c1*c2*exp(-c2*s) - c3 = 0.286 is 1 % of its value at zero slip and mu = 0.79905
(0.29 % below the peak): the loop is damped and the slip settles there (the proportional loop leaves
the slip error y/kp with the small valve command that holds the pressure). Without the limit the set
point lies where d(mu)/d(slip) &lt; 0 and the loop goes into a limit cycle of slip 0.054-0.289, the
valve command reversing 9-10 times a second (nReversal).</p></html>"));
  end SlipPeakWet;

  model BadGap "Brake actuator with a negative gap must be rejected"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource source(p=1e6) "pressure"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.BrakeHydraulics.Actuator actuator(gap=-1e-3) "invalid actuator"
      annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.BrakeHydraulics.Line line(R=1e9, V=1e-5, p_start=source.p) "short line"
      annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
  equation
    connect(source.port, line.port_a) annotation (Line(points={{-40,0},{-30,0}}, color={0,0,255}));
    connect(line.port_b, actuator.port) annotation (Line(points={{-10,0},{0,0}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.001), Documentation(info="<html><p>Must fail at
initialization with \"gap must be &gt;= 0\".</p></html>"));
  end BadGap;

  annotation (Documentation(info="<html><p>Verification models of the brake hydraulics and of the
anti-skid controller; checked by <code>tests/test_brakes.py</code> and
<code>tests/test_antiskid.py</code>.</p></html>"));
end BrakeHydraulics;
