within LandingGear.Examples.CoSim;
model AntiSkidMonolithic "Monolithic reference of the anti-skid split: SlipController and BrakedWheel connected in one model"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "anti-skid slip set point (seed 001: 0.14)";
  parameter Real kp(unit="1") = 10 "proportional gain of the slip controller";
  LandingGear.Controllers.AntiSkid.SlipController controller(slipSetpoint=slipSetpoint, kp=kp) "anti-skid slip controller"
    annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  LandingGear.Examples.CoSim.BrakedWheel wheel "aircraft share on one braked wheel"
    annotation (Placement(transformation(extent={{40,-10},{60,10}})));
  output LandingGear.Units.SlipRatio slip "slip ratio";
  output LandingGear.Units.Velocity aircraftSpeed "aircraft ground speed";
  output LandingGear.Units.Velocity wheelSpeed "circumferential wheel speed";
  output LandingGear.Units.Pressure pressure "brake pressure";
  output Real command "servo-valve command";
equation
  connect(controller.y, wheel.u) annotation (Line(points={{-39,0},{36,0}}, color={0,0,127}));
  connect(wheel.slip, controller.slip) annotation (Line(points={{61,6},{80,6},{80,-30},{-80,-30},{-80,0},{-64,0}}, color={0,0,127}));
  slip = wheel.slip;
  aircraftSpeed = wheel.aircraftSpeed;
  wheelSpeed = wheel.wheelSpeed;
  pressure = wheel.pressure;
  command = controller.y;
  annotation (experiment(StopTime=3, Interval=0.001),
    Documentation(info="<html>
<p>The anti-skid loop of seed 001 in one model: <code>Controllers.AntiSkid.SlipController</code> (starts
1 s after touchdown, the pilot's reaction time) commanding the servo valve of
<code>BrakedWheel</code>. The same two blocks are the two FMUs of the co-simulation system
<code>python/landinggear/data/cosim/antiskid.toml</code>; this model is the reference that
<code>landinggear cosim</code> compares the co-simulation with. Outputs carry the names of the
parts' outputs.</p>
</html>"));
end AntiSkidMonolithic;
