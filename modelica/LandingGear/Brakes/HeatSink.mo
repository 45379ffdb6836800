within LandingGear.Brakes;
model HeatSink "Brake heat sink: disc-stack heat capacity with convection and radiation to ambient (seed 000 eq. 5.15-5.17)"
  parameter LandingGear.Units.Mass m = 20 "heat-sink mass (> 0)";
  parameter LandingGear.Units.SpecificHeatCapacity cv = 460 "specific heat of the disc material (> 0)";
  parameter LandingGear.Units.CoefficientOfHeatTransfer H = 50 "overall convection coefficient (>= 0)";
  parameter LandingGear.Units.Area ADisc = 0.3 "disc area for convection and radiation (> 0)";
  parameter LandingGear.Units.Emissivity eps = 0.6 "average surface emissivity (0..1)";
  parameter LandingGear.Units.Temperature T_amb = 288.15 "ambient temperature";
  parameter LandingGear.Units.Temperature T_start = 288.15 "disc temperature at t = 0";
  constant Real sigma(unit="W/(m2.K4)") = 5.670374419e-8 "Stefan-Boltzmann constant";
  LandingGear.Thermal.Interfaces.HeatPort_a port "heat from the brake friction faces"
    annotation (Placement(transformation(extent={{-10,90},{10,110}})));
  LandingGear.Control.Interfaces.RealOutput T(unit="K", start=T_start, fixed=true) "disc temperature"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  LandingGear.Units.HeatCapacity C "heat capacity m*cv";
  LandingGear.Units.HeatFlowRate Q_conv "convection to ambient, H*A*(T - T_amb) (eq. 5.17d)";
  LandingGear.Units.HeatFlowRate Q_rad "radiation to ambient, eps*sigma*A*(T^4 - T_amb^4) (eq. 5.17b)";
  LandingGear.Units.Energy E_in(start=0, fixed=true, nominal=100*m*cv) "heat received through the port (nominal: a 100 K rise)";
  LandingGear.Units.Energy E_lost(start=0, fixed=true) "heat lost to ambient (convection + radiation)";
  LandingGear.Units.Energy E_stored "heat stored, C*(T - T_start)";
initial equation
  assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
  assert(cv > 0, getInstanceName() + ": cv must be > 0, got " + String(cv));
  assert(H >= 0, getInstanceName() + ": H must be >= 0, got " + String(H));
  assert(ADisc > 0, getInstanceName() + ": ADisc must be > 0, got " + String(ADisc));
  assert(eps >= 0 and eps <= 1, getInstanceName() + ": eps must be in [0, 1], got " + String(eps));
equation
  C = m*cv;
  T = port.T;
  Q_conv = H*ADisc*(T - T_amb);
  Q_rad = eps*sigma*ADisc*(T^4 - T_amb^4);
  C*der(T) = port.Q_flow - Q_conv - Q_rad;
  der(E_in) = port.Q_flow;
  der(E_lost) = Q_conv + Q_rad;
  E_stored = C*(T - T_start);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-70,70},{70,-70}}, lineColor={191,0,0}, fillColor={255,170,120}, fillPattern=FillPattern.Solid),
      Line(points={{-40,-80},{-30,-90},{-40,-100}}, color={191,0,0}),
      Line(points={{0,-80},{10,-90},{0,-100}}, color={191,0,0}),
      Line(points={{40,-80},{50,-90},{40,-100}}, color={191,0,0}),
      Text(extent={{-60,30},{60,-30}}, textString="m cv", textColor={0,0,0}),
      Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Lumped heat sink of a brake (the stack of rotor and stator discs), seed 000 &sect;5.11:</p>
<pre>  T_M*v = P_hs + P_diss                       (eq. 5.15: the brake power enters the port)
  P_hs  = m*cv*der(T)                          (eq. 5.16)
  P_diss = P_rad + P_conv                      (eq. 5.17a, conduction to the axle neglected)
  P_rad  = eps*sigma*A_disc*(T^4 - T_amb^4)    (eq. 5.17b)
  P_conv = H*A_disc*(T - T_amb)                (eq. 5.17d)</pre>
<p>The energy bookkeeping <code>E_in = E_stored + E_lost</code> holds exactly (the test
<code>Tests.Brakes.BrakeEnergyBalance</code> checks it against the integral of the brake power).
Seed 001 &sect;4 draws the same element as the disc capacitance C and the convection resistance R.</p>
</html>"));
end HeatSink;
