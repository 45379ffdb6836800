within LandingGear.Examples.CoSim;
model DropTestMonolithic "Monolithic reference of the split drop test: StrutAirframe and Tyre connected in one model"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Velocity sinkSpeed = 3 "sink speed at touchdown";
  parameter LandingGear.Units.DimensionlessRatio liftRatio = 1 "wing lift as a fraction of the airframe weight";
  LandingGear.Examples.CoSim.StrutAirframe airframe(sinkSpeed=sinkSpeed, liftRatio=liftRatio) "airframe, strut and axle"
    annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  LandingGear.Examples.CoSim.Tyre tyre "tyre"
    annotation (Placement(transformation(extent={{40,-10},{60,10}})));
  output LandingGear.Units.Velocity vAxle "axle vertical velocity, upward positive";
  output LandingGear.Units.Position stroke "strut compression";
  output LandingGear.Units.Force fTyre "tyre force";
  output LandingGear.Units.Position deflection "tyre deflection";
equation
  connect(airframe.vAxle, tyre.vAxle) annotation (Line(points={{-39,4},{0,4},{0,0},{36,0}}, color={0,0,127}));
  connect(tyre.fTyre, airframe.fTyre) annotation (Line(points={{61,4},{80,4},{80,-30},{-80,-30},{-80,0},{-64,0}}, color={0,0,127}));
  vAxle = airframe.vAxle;
  stroke = airframe.stroke;
  fTyre = tyre.fTyre;
  deflection = tyre.deflection;
  annotation (experiment(StopTime=0.5, Interval=0.001),
    Documentation(info="<html>
<p>The drop test of <code>StrutAirframe</code> and <code>Tyre</code> in one model (same equations as the
co-simulated pair): the reference that <code>landinggear cosim</code> compares the co-simulation with.
Outputs <code>vAxle</code>, <code>stroke</code>, <code>fTyre</code> and <code>deflection</code> carry the
same names as the outputs of the two part FMUs.</p>
</html>"));
end DropTestMonolithic;
