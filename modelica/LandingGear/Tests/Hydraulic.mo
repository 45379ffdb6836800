within LandingGear.Tests;
package Hydraulic "Verification models of LandingGear.Hydraulic"
  extends LandingGear.Icons.TestsPackage;

  model OrificeFlow "Orifice between two pressure sources"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.PressureDifference dp = 1e7 "imposed pressure drop";
    LandingGear.Hydraulic.Sources.PressureSource high(p=1e5 + dp)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Orifice orifice(A=1e-6, Cd=0.7, lambda_crit=1000)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sensors.FlowSensor flowSensor
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{60,-30},{80,-10}})));
  equation
    connect(high.port, orifice.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(orifice.port_b, flowSensor.port_a) annotation (Line(points={{0,0},{20,0}}, color={0,0,255}));
    connect(flowSensor.port_b, tank.port) annotation (Line(points={{40,0},{70,0},{70,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Turbulent: dp = 100 bar, A = 1 mm2, Cd = 0.7, rho = 850:
q = Cd*A*sqrt(2*dp/rho) = 1.0738e-4 m3/s (6.44 L/min). Laminar: dp = 1000 Pa (well below
dp_tr = rho/2*(lambda_crit*nu/Dh)^2 = 0.655 bar): q = Cd*A*2*Dh*dp/(rho*lambda_crit*nu) = 1.3273e-7 m3/s.</p></html>"));
  end OrificeFlow;

  model RatedOrificeFlow "Hydraulic.orificeFlow with a fixed transition pressure: a valve land rated by its flow"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.VolumeFlowRate qNom = 10/60000 "rated flow of the open land";
    parameter LandingGear.Units.PressureDifference dpNom = 7e6 "pressure drop of the rating";
    parameter LandingGear.Units.PressureDifference dpTurb = 1e5 "transition pressure drop";
    parameter LandingGear.Units.PressureDifference dp = 7e6 "pressure drop";
    parameter Real opening(unit="1") = 1 "land opening";
    parameter LandingGear.Hydraulic.OilProperties oil "oil";
    parameter Real Cd(unit="1") = 0.7 "discharge coefficient";
    final parameter LandingGear.Units.Area AFull = qNom/(Cd*sqrt(2*dpNom/oil.rho)) "land area of the rating";
    Real q(unit="m3/s") "orifice flow at dp";
    Real qLaminar(unit="m3/s") "orifice flow at dp/1000";
    Real qFlowNumber(unit="m3/s") "orifice flow at dp with the flow-number transition (dpTransition = 0)";
    Real x(start=0, fixed=true) "dummy state";
  equation
    der(x) = 1;
    q = LandingGear.Hydraulic.orificeFlow(dp, AFull*opening, Cd, oil.rho, oil.nu, 1000, dpTurb);
    qLaminar = LandingGear.Hydraulic.orificeFlow(dp/1000, AFull*opening, Cd, oil.rho, oil.nu, 1000, dpTurb);
    qFlowNumber = LandingGear.Hydraulic.orificeFlow(dp/1000, AFull*opening, Cd, oil.rho, oil.nu, 1000);
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Hand result: the land area of a 10 l/min at 70 bar land is
AFull = qNom/(Cd*sqrt(2*dpNom/rho)) = 1.6667e-4/(0.7*sqrt(2*7e6/850)) = 1.8552e-6 m2; the flow at
dp = dpNom is qNom*(1 + (dpTurb/dpNom)^2)^(-1/4) = 0.999949*qNom = 1.66658e-4 m3/s, independent of Cd
and rho; at 7000 Pa (laminar) qNom/sqrt(dpNom)*7000/(7000^2 + 1e10)^(1/4) = 1.3927e-6 m3/s. Without
dpTransition the transition is that of the flow number 1000 (Dh = 1.5369 mm, nu = 1.4e-5 m2/s:
dp_tr = 850/2*(1000*1.4e-5/1.5369e-3)^2 = 35265 Pa).</p></html>"));
  end RatedOrificeFlow;

  model VolumePressureRise "Flow injected into a closed volume"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.FlowSource pump(q=1e-6)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Components.Volume volume(V=1e-3, p_start=1e5)
      annotation (Placement(transformation(extent={{0,10},{20,30}})));
    LandingGear.Hydraulic.Sensors.PressureSensor pressure
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
  equation
    connect(pump.port, volume.port) annotation (Line(points={{-40,0},{10,0},{10,10}}, color={0,0,255}));
    connect(volume.port, pressure.port) annotation (Line(points={{10,10},{10,0},{50,0},{50,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>1 cm3/s into V = 1 L for 1 s: dV = 1e-6 m3, so
dp = beta*dV/V = 1.5e9*1e-6/1e-3 = 15 bar (pressure 1 bar to 16 bar).</p></html>"));
  end VolumePressureRise;

  model ResistancesInParallel "Laminar resistance, fixed and variable orifice between two pressures"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=2.1e6)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.LaminarResistance laminar(R=1e10)
      annotation (Placement(transformation(extent={{-20,30},{0,50}})));
    LandingGear.Hydraulic.Components.Orifice orifice(A=1e-6)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Components.VariableOrifice variableOrifice
      annotation (Placement(transformation(extent={{-20,-50},{0,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{40,-70},{60,-50}})));
  equation
    variableOrifice.A = 1e-6;
    connect(supply.port, laminar.port_a) annotation (Line(points={{-60,0},{-40,0},{-40,40},{-20,40}}, color={0,0,255}));
    connect(supply.port, orifice.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(supply.port, variableOrifice.port_a) annotation (Line(points={{-60,0},{-40,0},{-40,-40},{-20,-40}}, color={0,0,255}));
    connect(laminar.port_b, tank.port) annotation (Line(points={{0,40},{50,40},{50,-50}}, color={0,0,255}));
    connect(orifice.port_b, tank.port) annotation (Line(points={{0,0},{50,0},{50,-50}}, color={0,0,255}));
    connect(variableOrifice.port_b, tank.port) annotation (Line(points={{0,-40},{50,-40},{50,-50}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>dp = 20 bar. Laminar R = 1e10 Pa.s/m3: q = 2e-4 m3/s. The fixed
and the variable orifice (input area 1 mm2) pass the same flow 0.7e-6*sqrt(2*2e6/850) = 4.802e-5 m3/s
(0.1 % less through the laminar correction).</p></html>"));
  end ResistancesInParallel;

  model AiryVolume "Volume with entrained air: pressure-dependent effective bulk modulus"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.FlowSource pump(q=1e-6)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Components.Volume volume(V=1e-3, x_air=0.01, n_air=1, p_start=101325)
      annotation (Placement(transformation(extent={{0,10},{20,30}})));
  equation
    connect(pump.port, volume.port) annotation (Line(points={{-40,0},{10,0},{10,10}}, color={0,0,255}));
    annotation (experiment(StopTime=20, Interval=0.01),
      Documentation(info="<html><p>1 % air at 1 atm, isothermal. At p = 10 bar: X = 0.01/0.99*101325/1e6 =
1.0235e-3 and beta_eff = (1 + X)/(1/beta + X/p) = 5.923e8 Pa (2.5 times softer than the oil).
At 1 atm beta_eff = 1.0e7 Pa. The air volume is V*x_air = 10 cm3; compressing it isothermally
to 10 bar frees 10*(1 - 0.101325) = 8.99 cm3, and the oil itself takes 0.99e-3*8.99e5/1.5e9 = 0.59 cm3,
so about 9.58 cm3 of oil (9.58 s) must be pumped to reach 10 bar (0.6 s without air).</p></html>"));
  end AiryVolume;

  model LineRinging "Line with inertance closed at its end: R-I-C step response"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=1.01e7)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Line line(L=5, D=0.002, useInertance=true, p_start=1e5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sensors.PressureSensor pressure
      annotation (Placement(transformation(extent={{50,0},{70,20}})));
  equation
    connect(supply.port, line.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(line.port_b, pressure.port) annotation (Line(points={{0,0},{60,0}}, color={0,0,255}));
    annotation (experiment(StopTime=0.15, Interval=0.00002),
      Documentation(info="<html><p>Same line as LineFilling with the inertance I = rho*L/A = 1.3528e9 kg/m4,
closed at port_b, so only the port_a half of the T-line carries flow:
(I/2)*C*p'' + (R/2)*C*p' + p = p_s, w_n = 1/sqrt(I*C/2) = 375.7 rad/s, zeta = R/4*sqrt(2*C/I) = 0.1490:
overshoot exp(-zeta*pi/sqrt(1-zeta^2)) = 62.3 % at t_p = pi/(w_n*sqrt(1-zeta^2)) = 8.456 ms.</p></html>"));
  end LineRinging;

  model OrificeHeating "Orifice losses heat a capacitor through the heat port"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource high(p=1.01e7)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Orifice orifice(A=1e-6, useHeatPort=true)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{40,-30},{60,-10}})));
    LandingGear.Thermal.Components.HeatCapacitor body(C=1000, T_start=293.15)
      annotation (Placement(transformation(extent={{-20,-60},{0,-40}})));
  equation
    connect(high.port, orifice.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(orifice.port_b, tank.port) annotation (Line(points={{0,0},{50,0},{50,-10}}, color={0,0,255}));
    connect(orifice.heatPort, body.port) annotation (Line(points={{-10,-10},{-10,-60}}, color={191,0,0}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>100 bar across 1 mm2 passes 1.0738e-4 m3/s and dissipates
dp*q = 1073.7 W; in 1 s a 1000 J/K body warms by 1.0737 K.</p></html>"));
  end OrificeHeating;

  model BadVolume "Volume with V < 0: initialisation must fail naming the volume and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Components.Volume volume(V=-1e-3)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Expected error: <code>volume: V must be &gt; 0, got -0.001</code>.</p></html>"));
  end BadVolume;

  model BadOrifice "Orifice with zero area: initialisation must fail naming the orifice and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource high(p=2e6)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Components.Orifice orifice(A=0)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Hydraulic.Sources.Tank tank
      annotation (Placement(transformation(extent={{40,-30},{60,-10}})));
  equation
    connect(high.port, orifice.port_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,255}));
    connect(orifice.port_b, tank.port) annotation (Line(points={{10,0},{50,0},{50,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Expected error: <code>orifice: A must be &gt; 0, got 0</code>.</p></html>"));
  end BadOrifice;

  model AccumulatorCharge "Gas accumulator charged with a known oil volume"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.FlowSource pump(q=5e-4)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Components.GasAccumulator accumulator(p_precharge=5e6, V_gas0=1e-3, n=1.4)
      annotation (Placement(transformation(extent={{0,10},{20,30}})));
  equation
    connect(pump.port, accumulator.port) annotation (Line(points={{-40,0},{10,0},{10,10}}, color={0,0,255}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>Precharge 50 bar, V_gas0 = 1 L, n = 1.4, starting empty at the
precharge pressure; 0.5 L of oil in 1 s halves the gas volume: p = 50 bar*2^1.4 = 131.95 bar.</p></html>"));
  end AccumulatorCharge;

  model LineFilling "Line closed at its end filled from a pressure step: time constant R*C/2"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=1.01e7)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Line line(L=5, D=0.002, useInertance=false, p_start=1e5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sensors.PressureSensor pressure
      annotation (Placement(transformation(extent={{30,0},{50,20}})));
  equation
    connect(supply.port, line.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(line.port_b, pressure.port) annotation (Line(points={{0,0},{40,0}}, color={0,0,255}));
    annotation (experiment(StopTime=0.02, Interval=0.0001),
      Documentation(info="<html><p>L = 5 m, D = 2 mm: R = 128*rho*nu*L/(pi*D^4) = 1.5152e11 Pa.s/m3,
C = pi*D^2/4*L/beta = 1.0472e-14 m3/Pa. Closed end: only the inlet half R/2 fills C, tau = R*C/2 = 0.7933 ms,
p(t) = 1e5 + 1e7*(1 - exp(-t/tau)).</p></html>"));
  end LineFilling;

  model LineIntoVolume "Line with inertance feeding a volume: oil conservation"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=1.01e7)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Line line(L=2, D=0.002, useInertance=true, p_start=1e5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Components.Volume chamber(V=1e-5, p_start=1e5)
      annotation (Placement(transformation(extent={{20,10},{40,30}})));
    LandingGear.Units.Volume V_in(start=0, fixed=true) "oil volume that entered the line";
  equation
    der(V_in) = line.q_a;
    connect(supply.port, line.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(line.port_b, chamber.port) annotation (Line(points={{0,0},{30,0},{30,10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.3, Interval=0.0001),
      Documentation(info="<html><p>A line (L = 2 m, D = 2 mm, with inertance) fills a 10 cm3 chamber
from 1 to 101 bar. At rest both are at the supply pressure and the oil that entered equals the
compression of the line oil and the chamber oil: (A*L + V)*dp/beta = (6.2832e-6 + 1e-5)*1e7/1.5e9 = 1.0855e-7 m3.</p></html>"));
  end LineIntoVolume;

  model ReliefHysteresis "Relief valve under a rising then falling pressure"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(useInput=true)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.ReliefValve relief(p_crack=1e7, p_full=1.5e7, dp_hys=2e6, A_max=1e-6, T_valve=1e-4)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{30,-30},{50,-10}})));
    LandingGear.Control.Sources.TimeTable pressure(table={{0, 1e5}, {1, 2.01e7}, {2, 1e5}}) "supply pressure [Pa]"
      annotation (Placement(transformation(extent={{-100,30},{-80,50}})));
  equation
    connect(pressure.y, supply.p_in) annotation (Line(points={{-79,40},{-82,40},{-82,0}}, color={0,0,127}));
    connect(supply.port, relief.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(relief.port_b, tank.port) annotation (Line(points={{0,0},{40,0},{40,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=2, Interval=0.001),
      Documentation(info="<html><p>dp rises at 200 bar/s to 200 bar and falls back. Rising, the valve
cracks at 100 bar (t = 0.5 s) and is fully open at 150 bar (t = 0.75 s); falling, it stays fully
open down to 150 - 20 = 130 bar (t = 1.35 s) and reseats at 100 - 20 = 80 bar (t = 1.6 s).</p></html>"));
  end ReliefHysteresis;

  model CheckValveFlow "Check valve forward and reverse"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(useInput=true)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.CheckValve check(A_max=1e-6, dp_crack=1e5, dp_open=3e5)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{30,-30},{50,-10}})));
    LandingGear.Control.Sources.Step pressure(offset=1e5 - 1e6, height=2e6, startTime=1) "supply pressure [Pa]"
      annotation (Placement(transformation(extent={{-100,30},{-80,50}})));
  equation
    connect(pressure.y, supply.p_in) annotation (Line(points={{-79,40},{-82,40},{-82,0}}, color={0,0,127}));
    connect(supply.port, check.port_a) annotation (Line(points={{-60,0},{-20,0}}, color={0,0,255}));
    connect(check.port_b, tank.port) annotation (Line(points={{0,0},{40,0},{40,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=2, Interval=0.01),
      Documentation(info="<html><p>Reverse 10 bar: closed, only leakage. Forward 10 bar (above
dp_open = 3 bar): fully open, q = Cd*A_max*sqrt(2*1e6/rho) = 3.3955e-5 m3/s.</p></html>"));
  end CheckValveFlow;

  model ServoValveStep "Servo-valve spool step response and steady flow P->A"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=2.07e7)
      annotation (Placement(transformation(extent={{-80,-50},{-60,-30}})));
    LandingGear.Hydraulic.Components.ServoValve3Way valve(A_max=2e-6, A_leak=0, f_n=50, zeta=0.3)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.Sources.PressureSource load(p=1.07e7)
      annotation (Placement(transformation(extent={{40,30},{20,50}})));
    LandingGear.Hydraulic.Sources.Tank tank(p=1e5)
      annotation (Placement(transformation(extent={{20,-60},{40,-40}})));
  equation
    valve.u = if time < 0.01 then 0 else 0.5;
    connect(supply.port, valve.port_P) annotation (Line(points={{-60,-40},{-16,-40},{-16,-10}}, color={0,0,255}));
    connect(valve.port_T, tank.port) annotation (Line(points={{-4,-10},{-4,-30},{30,-30},{30,-40}}, color={0,0,255}));
    connect(valve.port_A, load.port) annotation (Line(points={{-10,10},{-10,40},{20,40}}, color={0,0,255}));
    annotation (experiment(StopTime=0.2, Interval=0.0001),
      Documentation(info="<html><p>Step of the command to 0.5 at t = 0.01 s, f_n = 50 Hz, zeta = 0.3:
overshoot exp(-zeta*pi/sqrt(1-zeta^2)) = 37.23 % (peak x = 0.6862) at t_p = pi/(w_n*sqrt(1-zeta^2)) =
10.48 ms after the step. Then P->A at 100 bar through 0.5*A_max: q = 0.7*1e-6*sqrt(2*1e7/850) = 1.0738e-4 m3/s.</p></html>"));
  end ServoValveStep;

  model ServoActuator "Servo valve driving a single-acting actuator against a wall: apply and release"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Sources.PressureSource supply(p=101325 + 3e6)
      annotation (Placement(transformation(extent={{-90,-50},{-70,-30}})));
    LandingGear.Hydraulic.Sources.Tank tank
      annotation (Placement(transformation(extent={{-10,-70},{10,-50}})));
    LandingGear.Hydraulic.Components.ServoValve3Way valve(A_max=2e-6, f_n=80, zeta=0.7)
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Hydraulic.Components.Line line(L=1, D=0.004, useInertance=true)
      annotation (Placement(transformation(extent={{-30,30},{-10,50}})));
    LandingGear.Hydraulic.Components.SingleActingActuator actuator(A_p=1e-3, F_preload=500, k_spring=1e4, gap=0.005)
      annotation (Placement(transformation(extent={{10,30},{30,50}})));
    LandingGear.Mechanical.Translational.Sensors.ForceSensor forceSensor
      annotation (Placement(transformation(extent={{40,30},{60,50}})));
    LandingGear.Mechanical.Translational.Components.Fixed wall
      annotation (Placement(transformation(extent={{70,30},{90,50}})));
  equation
    valve.u = if time < 0.2 then 1 else -1;
    connect(supply.port, valve.port_P) annotation (Line(points={{-70,-40},{-46,-40},{-46,-10}}, color={0,0,255}));
    connect(valve.port_T, tank.port) annotation (Line(points={{-34,-10},{-34,-40},{0,-40},{0,-50}}, color={0,0,255}));
    connect(valve.port_A, line.port_a) annotation (Line(points={{-40,10},{-40,40},{-30,40}}, color={0,0,255}));
    connect(line.port_b, actuator.port) annotation (Line(points={{-10,40},{0,40},{0,24},{12,24},{12,30}}, color={0,0,255}));
    connect(actuator.flange, forceSensor.flange_a) annotation (Line(points={{30,40},{40,40}}, color={0,127,0}));
    connect(forceSensor.flange_b, wall.flange) annotation (Line(points={{60,40},{80,40}}, color={0,127,0}));
    annotation (experiment(StopTime=0.4, Interval=0.001),
      Documentation(info="<html><p>Command +1 (P to A) for 0.2 s: the chamber reaches the supply
pressure (30 bar above ambient) and the piston presses the wall with
(3e6*1e-3 - 500 - 1e4*0.005)/(1 + 1e4/1e7) = 2447.55 N. Command -1 (A to T): the chamber vents to
the tank, the return spring pulls the piston back to x = 0 and the force vanishes.</p>
<p>Return to the stop: the piston hits its x = 0 stop at 0.320 s at 43 mm/s; the oil column of the
line (3.5 m/s) runs on and the pressure rings at the line's modes (452 Hz and 140 Hz,
<code>zeta</code> 0.022 and 0.067, see <code>Components.Line</code>). Three times the chamber rises to
the pressure at which the piston force beats the preload, <code>(p - p_ambient)*A_p = 500 N</code>, and
the piston lifts off (at 0.3243, 0.3352 and 0.3440 s, with 517, 509 and 503 N) and falls back, so the
relation <code>x &lt; 0</code> changes 9 times in a run (twice at the start, where the preload seats
the piston 5 &micro;m into its stop before the pressure lifts it); from 0.345 s it rests. These
switches are the motion of the model, not chattering. The same swing takes the chamber to -1.9 MPa
absolute for 19 ms after the impact: the components have no cavitation (a real chamber would hold
near vapour pressure and the column would separate), so the rebounds are those of a liquid that
takes tension.</p></html>"));
  end ServoActuator;

  model ActuatorStatic "Single-acting actuator: preload, gap, and force on a fixed load"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.PressureDifference dp = 1e6 "chamber pressure above ambient";
    LandingGear.Hydraulic.Sources.PressureSource supply(p=101325 + dp)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Components.Orifice restrictor(A=1e-5)
      annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Hydraulic.Components.SingleActingActuator actuator(A_p=1e-3, F_preload=500, k_spring=1e4, gap=0.005,
      c_contact=1e7, m_piston=0.1, d_piston=200)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Mechanical.Translational.Sensors.ForceSensor forceSensor
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
    LandingGear.Mechanical.Translational.Components.Fixed wall
      annotation (Placement(transformation(extent={{50,-10},{70,10}})));
  equation
    connect(supply.port, restrictor.port_a) annotation (Line(points={{-60,0},{-50,0}}, color={0,0,255}));
    connect(restrictor.port_b, actuator.port) annotation (Line(points={{-30,0},{-26,0},{-26,-20},{-18,-20},{-18,-10}}, color={0,0,255}));
    connect(actuator.flange, forceSensor.flange_a) annotation (Line(points={{0,0},{20,0}}, color={0,127,0}));
    connect(forceSensor.flange_b, wall.flange) annotation (Line(points={{40,0},{60,0}}, color={0,127,0}));
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Documentation(info="<html><p>A_p = 10 cm2, preload 500 N, spring 1e4 N/m, gap 5 mm. The piston
moves when dp*A_p &gt; 500 N (dp &gt; 5 bar) and reaches the load at dp = (500 + 1e4*0.005)/A_p =
5.5 bar. dp = 5.25 bar: x = (525 - 500)/1e4 = 2.5 mm, no load force. dp = 10 bar: the load gets
F = (1000 - 500 - 50)/(1 + 1e4/1e7) = 449.55 N.</p></html>"));
  end ActuatorStatic;

  annotation (Documentation(info="<html><p>Verification models of the hydraulic components,
each checked by <code>tests/test_hydraulic.py</code> against a hand-worked number.</p></html>"));
end Hydraulic;
