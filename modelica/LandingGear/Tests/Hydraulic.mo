within LandingGear.Tests;
package Hydraulic "Verification models of LandingGear.Hydraulic"
  extends LandingGear.Icons.TestsPackage;

  model OrificeFlow "Orifice between two pressure sources"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.PressureDifference dp = 1e7 "imposed pressure drop";
    LandingGear.Hydraulic.PressureSource high(p=1e5 + dp)
      annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
    LandingGear.Hydraulic.Orifice orifice(A=1e-6, Cd=0.7, lambda_crit=1000)
      annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
    LandingGear.Hydraulic.FlowSensor flowSensor
      annotation (Placement(transformation(extent={{20,-10},{40,10}})));
    LandingGear.Hydraulic.Tank tank(p=1e5)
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

  model VolumePressureRise "Flow injected into a closed volume"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.FlowSource pump(q=1e-6)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Volume volume(V=1e-3, p_start=1e5)
      annotation (Placement(transformation(extent={{0,10},{20,30}})));
    LandingGear.Hydraulic.PressureSensor pressure
      annotation (Placement(transformation(extent={{40,-10},{60,10}})));
  equation
    connect(pump.port, volume.port) annotation (Line(points={{-40,0},{10,0},{10,10}}, color={0,0,255}));
    connect(volume.port, pressure.port) annotation (Line(points={{10,10},{10,0},{50,0},{50,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=1, Interval=0.01),
      Documentation(info="<html><p>1 cm3/s into V = 1 L for 1 s: dV = 1e-6 m3, so
dp = beta*dV/V = 1.5e9*1e-6/1e-3 = 15 bar (pressure 1 bar to 16 bar).</p></html>"));
  end VolumePressureRise;

  model BadVolume "Volume with V < 0: initialisation must fail naming the volume and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.Volume volume(V=-1e-3)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Expected error: <code>volume: V must be &gt; 0, got -0.001</code>.</p></html>"));
  end BadVolume;

  model BadOrifice "Orifice with zero area: initialisation must fail naming the orifice and the value"
    extends LandingGear.Icons.TestCase;
    LandingGear.Hydraulic.PressureSource high(p=2e6)
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Hydraulic.Orifice orifice(A=0)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Hydraulic.Tank tank
      annotation (Placement(transformation(extent={{40,-30},{60,-10}})));
  equation
    connect(high.port, orifice.port_a) annotation (Line(points={{-40,0},{-10,0}}, color={0,0,255}));
    connect(orifice.port_b, tank.port) annotation (Line(points={{10,0},{50,0},{50,-10}}, color={0,0,255}));
    annotation (experiment(StopTime=0.01, Interval=0.001),
      Documentation(info="<html><p>Expected error: <code>orifice: A must be &gt; 0, got 0</code>.</p></html>"));
  end BadOrifice;

  annotation (Documentation(info="<html><p>Verification models of the hydraulic components,
each checked by <code>tests/test_hydraulic.py</code> against a hand-worked number.</p></html>"));
end Hydraulic;
