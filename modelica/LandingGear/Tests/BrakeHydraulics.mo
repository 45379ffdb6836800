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
