within LandingGear.Tests;
package Thermal "Verification models of LandingGear.Thermal against closed-form results"
  extends LandingGear.Icons.TestsPackage;

  model CapacitorEnergy "A constant heat flow Q = 1000 W enters a heat capacitor C = 500 J/K for 2 s: E = 2000 J, so T rises by E/C = 4 K (300 K to 304 K)"
    extends LandingGear.Icons.TestCase;
    LandingGear.Thermal.Sources.FixedHeatFlow heater(Q_flow=1000) annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Thermal.Sensors.HeatFlowSensor meter annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Thermal.Components.HeatCapacitor cap(C=500, T_start=300) annotation (Placement(transformation(extent={{10,-10},{30,10}})));
    LandingGear.Thermal.Sensors.TemperatureSensor thermometer annotation (Placement(transformation(extent={{40,-10},{60,10}})));
    LandingGear.Units.Energy E_in(start=0, fixed=true) "heat that entered the capacitor";
  equation
    connect(heater.port, meter.port_a) annotation (Line(points={{-30,0},{-20,0}}));
    connect(meter.port_b, cap.port) annotation (Line(points={{0,0},{20,0},{20,-10}}));
    connect(cap.port, thermometer.port) annotation (Line(points={{20,-10},{40,-10},{40,0}}));
    der(E_in) = meter.Q_flow;
    annotation (experiment(StopTime=2, Interval=0.01),
      Documentation(info="<html><p>A constant heat flow Q = 1000 W enters a heat capacitor C = 500 J/K for 2 s: E = 2000 J, so T rises by E/C = 4 K (300 K to 304 K).</p></html>"));
  end CapacitorEnergy;

  model ConductorSteadyState "Conduction G = 5 W/K between fixed temperatures 400 K and 300 K: Q_flow = G*(T_a - T_b) = 500 W"
    extends LandingGear.Icons.TestCase;
    LandingGear.Thermal.Sources.FixedTemperature hot(T=400) annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Thermal.Components.ThermalConductor wall(G=5) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Thermal.Sources.FixedTemperature cold(T=300) annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  equation
    connect(hot.port, wall.port_a) annotation (Line(points={{-30,0},{-10,0}}));
    connect(wall.port_b, cold.port) annotation (Line(points={{10,0},{50,0}}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>Conduction G = 5 W/K between fixed temperatures 400 K and 300 K: Q_flow = G*(T_a - T_b) = 500 W.</p></html>"));
  end ConductorSteadyState;

  model ConductorTransient "Two heat capacitors C1 = 100 J/K (400 K) and C2 = 300 J/K (300 K) joined by G = 2 W/K: the common final temperature is (C1*T1 + C2*T2)/(C1 + C2) = 325 K, reached with the time constant C1*C2/(G*(C1 + C2)) = 37"
    extends LandingGear.Icons.TestCase;
    LandingGear.Thermal.Components.HeatCapacitor c1(C=100, T_start=400) annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Thermal.Components.ThermalConductor wall(G=2) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Thermal.Components.HeatCapacitor c2(C=300, T_start=300) annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  equation
    connect(c1.port, wall.port_a) annotation (Line(points={{-40,-10},{-10,-10},{-10,0}}));
    connect(wall.port_b, c2.port) annotation (Line(points={{10,0},{40,0},{40,-10}}));
    annotation (experiment(StopTime=300, Interval=0.5),
      Documentation(info="<html><p>Two heat capacitors C1 = 100 J/K (400 K) and C2 = 300 J/K (300 K) joined by G = 2 W/K: the common final temperature is (C1*T1 + C2*T2)/(C1 + C2) = 325 K, reached with the time constant C1*C2/(G*(C1 + C2)) = 37.5 s.</p></html>"));
  end ConductorTransient;

  model ConvectionCooling "A heat capacitor C = 1000 J/K at 400 K cools by convection h*A = 10 W/(m2"
    extends LandingGear.Icons.TestCase;
    LandingGear.Thermal.Components.HeatCapacitor body(C=1000, T_start=400) annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
    LandingGear.Thermal.Components.Convection conv(h=10, A=2) annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Thermal.Sources.FixedTemperature air(T=300) annotation (Placement(transformation(extent={{30,-10},{50,10}})));
    LandingGear.Thermal.Components.HeatCapacitor body2(C=1000, T_start=400) annotation (Placement(transformation(extent={{-50,-30},{-30,-10}})));
    LandingGear.Thermal.Components.Convection conv2(useGcInput=true) annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
    LandingGear.Control.Sources.Constant hA(k=20) annotation (Placement(transformation(extent={{-10,-60},{10,-40}})));
    LandingGear.Thermal.Components.HeatCapacitor body3(C=1000, T_start=400) annotation (Placement(transformation(extent={{-50,-90},{-30,-70}})));
    LandingGear.Thermal.Components.Convection conv3(Gc=20) annotation (Placement(transformation(extent={{-10,-90},{10,-70}})));
  equation
    connect(body.port, conv.port_a) annotation (Line(points={{-40,10},{-10,10},{-10,20}}));
    connect(conv.port_b, air.port) annotation (Line(points={{10,20},{50,20},{50,0}}));
    connect(body2.port, conv2.port_a) annotation (Line(points={{-40,-30},{-10,-30},{-10,-20}}));
    connect(conv2.port_b, air.port) annotation (Line(points={{10,-20},{50,-20},{50,0}}));
    connect(hA.y, conv2.Gc_in) annotation (Line(points={{11,-50},{0,-50},{0,-8}}));
    connect(body3.port, conv3.port_a) annotation (Line(points={{-40,-90},{-10,-90},{-10,-80}}));
    connect(conv3.port_b, air.port) annotation (Line(points={{10,-80},{50,-80},{50,0}}));
    annotation (experiment(StopTime=100, Interval=0.1),
      Documentation(info="<html><p>A heat capacitor C = 1000 J/K at 400 K cools by convection h*A = 10 W/(m2.K) * 2 m2 to air at 300 K: T = 300 + 100*exp(-t/tau), tau = C/(h*A) = 50 s. A second, identical body uses the conductance input Gc_in = 20 W/K, a third the parameter Gc = 20 W/K.</p></html>"));
  end ConvectionCooling;

  model Radiation "Grey-body radiation eps = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Thermal.Sources.FixedTemperature disc(T=800) annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Thermal.Components.BodyRadiation rad(eps=0.8, A=0.5) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Thermal.Sources.FixedTemperature ambient(T=300) annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  equation
    connect(disc.port, rad.port_a) annotation (Line(points={{-30,0},{-10,0}}));
    connect(rad.port_b, ambient.port) annotation (Line(points={{10,0},{50,0}}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>Grey-body radiation eps = 0.8, A = 0.5 m2 from a surface at 800 K to surroundings at 300 K: Q_flow = eps*sigma*A*(800^4 - 300^4) = 9106.6 W.</p></html>"));
  end Radiation;

  model PrescribedSources "A heat capacitor C = 200 J/K fed by a prescribed heat flow ramp Q = 100*t W (from 0 to 2 s): T rises by 100*t^2/(2*C), 1 K at t = 2 s"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Ramp qRamp(height=200, duration=2) annotation (Placement(transformation(extent={{-80,10},{-60,30}})));
    LandingGear.Thermal.Sources.PrescribedHeatFlow heater annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
    LandingGear.Thermal.Components.HeatCapacitor cap(C=200, T_start=300) annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Control.Sources.Ramp tRamp(height=10, duration=2, offset=300) annotation (Placement(transformation(extent={{-80,-30},{-60,-10}})));
    LandingGear.Thermal.Sources.PrescribedTemperature wallT annotation (Placement(transformation(extent={{-50,-30},{-30,-10}})));
    LandingGear.Thermal.Components.ThermalConductor contact(G=1e3) annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
    LandingGear.Thermal.Components.HeatCapacitor follower(C=1, T_start=300) annotation (Placement(transformation(extent={{30,-30},{50,-10}})));
  equation
    connect(qRamp.y, heater.Q_flow) annotation (Line(points={{-59,20},{-52,20}}));
    connect(heater.port, cap.port) annotation (Line(points={{-30,20},{0,20},{0,10}}));
    connect(tRamp.y, wallT.T) annotation (Line(points={{-59,-20},{-52,-20}}));
    connect(wallT.port, contact.port_a) annotation (Line(points={{-30,-20},{-10,-20}}));
    connect(contact.port_b, follower.port) annotation (Line(points={{10,-20},{40,-20},{40,-30}}));
    annotation (experiment(StopTime=2, Interval=0.01),
      Documentation(info="<html><p>A heat capacitor C = 200 J/K fed by a prescribed heat flow ramp Q = 100*t W (from 0 to 2 s): T rises by 100*t^2/(2*C), 1 K at t = 2 s. A second capacitor tied to a prescribed temperature through G = 1e3 W/K follows it.</p></html>"));
  end PrescribedSources;

  annotation (Documentation(info="<html><p>Verification models of LandingGear.Thermal against closed-form results</p></html>"));
end Thermal;
