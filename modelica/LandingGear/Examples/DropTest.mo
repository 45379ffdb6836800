within LandingGear.Examples;
model DropTest "Two-body drop test of a main gear (seed 000 5.6-5.8): stroke, load factor, efficiency and the eq. 5.7 estimate"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Velocity sinkSpeed = 3.05 "sink speed at touchdown (10 ft/s)";
  parameter LandingGear.Units.Mass aircraftMass = 4000 "mass on the strut M (aircraft share less landing gear)";
  parameter LandingGear.Units.DimensionlessRatio liftRatio = 1 "lift at touchdown / weight";
  parameter DropTestData data "open parameters" annotation (Placement(transformation(extent={{60,60},{80,80}})));
  final parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
  final parameter LandingGear.Units.Length strutLength = 1.0 "strut flange distance at full extension (drawing value)";
  final parameter LandingGear.Units.Length preloadStroke = -(data.gasPressureExtended - 101325)*data.pistonArea/1e8
    "stroke at which the extension stop balances the gas preload";

  LandingGear.Airframe.Vertical.SprungMass airframe(mass=aircraftMass, liftRatio=liftRatio,
    liftFromTrajectory=data.liftFromTrajectory, pitchAngle=data.pitchAngle, forwardSpeed=data.forwardSpeed,
    sinkSpeedStart=sinkSpeed, s_start=data.tyreRadius + strutLength - preloadStroke)
    annotation (Placement(transformation(origin={0,70}, extent={{-10,-10},{10,10}}, rotation=-90)));
  LandingGear.ShockAbsorbers.OleoPneumaticStrut strut(lengthExtended=strutLength, strokeMax=data.strokeMax,
    pistonArea=data.pistonArea, gasPressureExtended=data.gasPressureExtended,
    gasVolumeExtended=data.gasVolumeExtended, polytropicExponent=data.polytropicExponent,
    mainOrificeArea=data.mainOrificeArea, mainOrificeAreaExtension=data.mainOrificeAreaExtension,
    oilVolume=data.oilVolume, dischargeCoefficient=data.dischargeCoefficient, oilDensity=data.oilDensity,
    stopMass=data.gearMass*aircraftMass/(data.gearMass + aircraftMass))
    annotation (Placement(transformation(origin={0,30}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.UnsprungMass gear(mass=data.gearMass, s_start=data.tyreRadius, v_start=-sinkSpeed)
    annotation (Placement(transformation(origin={0,-10}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection tyre(radius=data.tyreRadius, stiffness=data.tyreStiffness,
    bottomingDeflection=data.tyreBottomingDeflection, rimStiffness=data.rimStiffness)
    annotation (Placement(transformation(origin={0,-50}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.Ground ground annotation (Placement(transformation(extent={{-10,-90},{10,-70}})));
  LandingGear.ShockAbsorbers.StrutEfficiency eff annotation (Placement(transformation(extent={{40,20},{60,40}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold loadFactorPeak annotation (Placement(transformation(extent={{40,-20},{60,0}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold forcePeak annotation (Placement(transformation(extent={{40,-50},{60,-30}})));

  output LandingGear.Units.Length strokeMax "maximum strut stroke";
  output LandingGear.Units.LoadFactor loadFactorMax "landing load factor (R_max + M g)/(M g), seed 000 eq. 5.4";
  output Real efficiency(unit="1") "shock-absorber efficiency of the first compression, seed 000 eq. 5.2";
  output LandingGear.Units.Length strokeEstimate "stroke from seed 000 eq. 5.7 with the simulated n and eta";
  LandingGear.Units.LoadFactor loadFactor "instantaneous (R + L)/(M g)";
  LandingGear.Units.LoadFactor loadFactorTotalMax "maximum of (R + L)/(M g) with the actual lift";
  LandingGear.Units.Force strutForceMax "maximum strut force R_max";
  LandingGear.Units.Force strutForce "shock-absorber force";
  LandingGear.Units.Force tyreForce "tyre normal force";
  LandingGear.Units.Length stroke "shock-absorber stroke";
  LandingGear.Units.Length tyreDeflection "tyre deflection";
  LandingGear.Units.Velocity airframeSinkSpeed "sink speed of the sprung mass";
  LandingGear.Units.Energy strutWork(start=0, fixed=true) "integral of the strut force over the stroke";
  LandingGear.Units.Energy tyreWork(start=0, fixed=true) "integral of the tyre force over the deflection";
  LandingGear.Units.Energy liftWork(start=0, fixed=true) "work done by the lift";
  LandingGear.Units.Energy energyReleased "kinetic + potential energy lost since touchdown";
protected
  final parameter LandingGear.Units.Energy energyStart = 0.5*(aircraftMass + data.gearMass)*sinkSpeed^2
    + aircraftMass*g*(data.tyreRadius + strutLength - preloadStroke) + data.gearMass*g*data.tyreRadius
    "mechanical energy at touchdown";
equation
  connect(airframe.flange, strut.flange_b) annotation (Line(points={{0,60},{0,40}}, color={0,127,0}));
  connect(strut.flange_a, gear.flange_b) annotation (Line(points={{0,20},{0,0}}, color={0,127,0}));
  connect(gear.flange_a, tyre.flange_b) annotation (Line(points={{0,-20},{0,-40}}, color={0,127,0}));
  connect(tyre.flange_a, ground.flange) annotation (Line(points={{0,-60},{0,-70},{10,-70},{10,-80}}, color={0,127,0}));
  strutForce = strut.force;
  tyreForce = tyre.normalForce;
  stroke = strut.stroke;
  tyreDeflection = tyre.deflection;
  airframeSinkSpeed = airframe.sinkSpeed;
  eff.force = strut.force;
  eff.stroke = strut.stroke;
  eff.strokeRate = strut.strokeRate;
  loadFactor = (strut.force + airframe.lift)/(aircraftMass*g);
  loadFactorPeak.u = loadFactor;
  loadFactorTotalMax = loadFactorPeak.y;
  forcePeak.u = strut.force;
  strutForceMax = forcePeak.y;
  loadFactorMax = (strutForceMax + aircraftMass*g)/(aircraftMass*g);
  strokeMax = eff.strokeMax;
  efficiency = eff.efficiency;
  strokeEstimate = if efficiency*(loadFactorMax - 1) - 1/3 > 1e-3 then
    sinkSpeed^2/(2*g*(efficiency*(loadFactorMax - 1) - 1/3)) else 0;
  der(strutWork) = strut.force*strut.strokeRate;
  der(tyreWork) = tyre.normalForce*tyre.deflectionRate;
  der(liftWork) = airframe.lift*airframe.v;
  energyReleased = energyStart - (airframe.kineticEnergy + airframe.potentialEnergy + gear.kineticEnergy
    + gear.potentialEnergy);
  annotation (experiment(StopTime=0.6, Interval=5e-4, Tolerance=1e-6),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
    Documentation(info="<html>
<p>The two-degree-of-freedom landing model of seed 000 &sect;5.7 (eq. 5.8a-b, fig. 5.11): the aircraft
share <code>M</code> on an oleo-pneumatic strut (eq. 5.1: polytropic gas spring plus quadratic orifice
damping), the unsprung gear mass <code>m</code> on the tyre (&sect;5.8, here linear with bottoming),
lift from the trajectory (eq. 5.9-5.10) equal to <code>liftRatio</code> times the weight at touchdown.
The drop starts at first tyre contact with both masses at <code>sinkSpeed</code> and the strut on its
extension stop.</p>
<p>Outputs:</p>
<ul>
<li><code>strokeMax</code>: maximum strut stroke of the first compression;</li>
<li><code>loadFactorMax</code>: <code>n = (R_max + M g)/(M g)</code>, the form of eq. 5.4 that
eq. 5.5 and 5.7 use (<code>R_max = M g (n - 1)</code>, lift equal to the weight at the force peak);
<code>loadFactorTotalMax</code> is the maximum of <code>(R + L)/(M g)</code> with the actual lift;</li>
<li><code>efficiency</code>: <code>eta = integral R ds/(R_max s_max)</code> over the first compression (eq. 5.2);</li>
<li><code>strokeEstimate</code>: the preliminary estimate of eq. 5.7,
<code>s = v_z^2/(2 g (eta (n - 1) - 1/3))</code>, evaluated with the simulated <code>n</code> and
<code>eta</code>. It neglects the tyre (eq. 5.3): the energy the tyre takes is credited to
the strut, so the estimate is close to the total travel of the aircraft (strut stroke plus tyre
deflection) and above the strut stroke.</li>
</ul>
<p>The energy bookkeeping (<code>energyReleased + liftWork = strutWork + tyreWork</code>) is checked by
the test suite. Open parameters are in <code>DropTestData</code>.</p>
</html>"));
end DropTest;
