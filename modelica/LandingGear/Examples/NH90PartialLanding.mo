within LandingGear.Examples;
partial model NH90PartialLanding "NH90 level landing: planar fuselage (heave + pitch) on the nose gear (oleo, optional crash tube) and the trailing-arm main gear"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Mass helicopterMass = 8700 "total helicopter mass";
  parameter LandingGear.Units.Velocity sinkSpeed = 4.0 "sink speed at touchdown";
  parameter LandingGear.Units.DimensionlessRatio liftRatio = 2/3 "rotor lift / weight";
  parameter Boolean crashTubeFitted = false
    "= true: nose-gear crash tube on the inner cylinder (TTH); false: the nose oleo on the fuselage (NFH)"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter NH90Data data "seed 004 deck and open strut/tyre data" annotation (Placement(transformation(extent={{70,70},{90,90}})));
  final parameter LandingGear.Units.Acceleration g = 9.80665 "gravity (seed 004 deck)";
  final parameter LandingGear.Units.AbsolutePressure pAtm = 101325 "atmospheric pressure";
  final parameter LandingGear.Units.Length xNose = data.yCG - data.yNoseWheel "nose gear ahead of the CG";
  final parameter LandingGear.Units.Length xMain = data.yCG - data.yMainWheel "main gear ahead of the CG (< 0)";
  final parameter Real noseShare = -xMain/(xNose - xMain) "static share of the weight on the nose gear";
  final parameter LandingGear.Units.Mass mainUnsprungMass = data.wheelMassFactor*data.mainWheelMass
    + data.armMassFactor*data.trailingArmMass + data.pistonMassFactor*data.mainPistonMass
    + data.upperMainMassFactor*data.upperMainMass
    "main unsprung mass seen at the axles (same kinetic energy as the trailing-arm bodies of the deck)";
  final parameter LandingGear.Units.Mass fuselageMass = helicopterMass - data.noseUnsprungMass
    - (if crashTubeFitted then data.innerCylinderMass else 0) - mainUnsprungMass
    "sprung mass (without the crash tube, the inner cylinder is fixed to the fuselage and part of it)";
  final parameter LandingGear.Units.Inertia fuselagePitchInertia = data.pitchInertia
    + (if crashTubeFitted then 0 else data.innerCylinderMass*xNose^2)
    "pitch inertia of the sprung mass (the inner cylinder at the nose attachment when it is fixed to the fuselage)";
  // strut design (see NH90Data)
  final parameter LandingGear.Units.Force noseStaticForce = data.designMass*g*noseShare - data.noseUnsprungMass*g;
  final parameter LandingGear.Units.Force mainStaticForce = data.leverRatio*(data.designMass*g*(1 - noseShare)
    - mainUnsprungMass*g)/2 "per main oleo";
  final parameter LandingGear.Units.Area noseArea = noseStaticForce/(data.noseStaticPressure - pAtm);
  final parameter LandingGear.Units.Area mainArea = mainStaticForce/(data.staticPressure - pAtm);
  final parameter Real noseVolumeFactor = data.noseCompressionRatio/(data.noseCompressionRatio - 1) "nose V0/(A s_max)";
  final parameter Real volumeFactor = data.compressionRatio/(data.compressionRatio - 1) "main V0/(A s_max)";
  final parameter LandingGear.Units.Volume noseV0 = noseVolumeFactor*noseArea*data.noseStrokeMax;
  final parameter LandingGear.Units.Volume mainV0 = volumeFactor*mainArea*data.mainStrokeMax;
  final parameter LandingGear.Units.AbsolutePressure noseP0 = data.noseStaticPressure
    /(noseVolumeFactor/(noseVolumeFactor - data.staticStrokeFraction))^data.polytropicExponent "nose extended gas pressure";
  final parameter LandingGear.Units.AbsolutePressure p0 = data.staticPressure
    /(volumeFactor/(volumeFactor - data.staticStrokeFraction))^data.polytropicExponent "main extended gas pressure";
  final parameter LandingGear.Units.Area noseOrifice = noseArea*data.designSinkSpeed
    /(data.dischargeCoefficient*sqrt(2*data.noseDesignDampingPressure/data.oilDensity));
  // nose metering pin: constant-load law a(s) = a0*sqrt((F_L - Fg(0))/(F_L - Fg(s))) (see NH90Data)
  final parameter Integer nPin = data.noseMeteringPinPoints "points of the nose metering-pin table";
  final parameter LandingGear.Units.Length noseGasVolumeFactor = noseV0/noseArea "nose V0/A";
  final parameter LandingGear.Units.Length noseMeteringPinStrokes[nPin] = {data.noseStrokeMax*(1 - ((nPin - i)/(nPin - 1))^1.5)
    for i in 1:nPin} "nose metering-pin table: strokes (denser towards full stroke, where the law curves)";
  final parameter LandingGear.Units.Force noseMeteringPinGasForces[nPin] = {noseArea*(noseP0*(noseGasVolumeFactor
    /(noseGasVolumeFactor - noseMeteringPinStrokes[i]))^data.polytropicExponent - pAtm) for i in 1:nPin}
    "nose gas force A*(P2(s) - pAtm) at those strokes (incompressible oil)";
  final parameter LandingGear.Units.Area noseMeteringPinAreas[nPin] = {noseOrifice*sqrt(max(data.noseMeteringPinLoad
    - noseMeteringPinGasForces[1], 1)/max(data.noseMeteringPinLoad - noseMeteringPinGasForces[i], 1)) for i in 1:nPin}
    "nose metering-pin table: orifice areas (noseOrifice at full extension; max(.., 1 N) keeps the table finite
    until the assert on noseMeteringPinLoad has reported a load below the gas force)";
  final parameter LandingGear.Units.Area mainOrifice = mainArea*data.designSinkSpeed/data.leverRatio
    /(data.dischargeCoefficient*sqrt(2*data.designDampingPressure/data.oilDensity));
  final parameter LandingGear.Units.TranslationalSpringConstant noseTyreStiffness = 2.4*1.08*data.noseTyrePressure
    *sqrt(data.noseTyreWidth*2*data.noseTyreRadius);
  final parameter LandingGear.Units.TranslationalSpringConstant mainTyreStiffness = 2.4*1.08*data.mainTyrePressure
    *sqrt(data.mainTyreWidth*2*data.mainTyreRadius);
  // initial geometry (heights of the attachment points; level touchdown of all wheels)
  final parameter LandingGear.Units.Position z0 = 2.0 "height of the CG and of the gear attachment points at touchdown";
  final parameter LandingGear.Units.Length noseStrutLength = 0.5 "nose oleo flange distance at full extension";
  final parameter LandingGear.Units.Position zInner0 = data.noseTyreRadius + noseStrutLength
    + noseArea*(noseP0 - pAtm)/1e8 "inner cylinder height (strut on its extension stop)";
  final parameter LandingGear.Units.Length noseStrutLengthExtended = if crashTubeFitted then noseStrutLength
    else noseStrutLength + z0 - zInner0 "nose oleo flange distance at full extension (without the crash tube its
    upper flange is the fuselage attachment, z0 - zInner0 higher)";
  final parameter LandingGear.Units.Length mainStrutLength = (z0 - data.mainTyreRadius)/data.leverRatio
    - mainArea*(p0 - pAtm)/1e8 "main oleo length at full extension";

  LandingGear.Airframe.Vertical.PlanarFuselage fuselage(mass=fuselageMass, pitchInertia=fuselagePitchInertia,
    xNose=xNose, xMain=xMain, lift=liftRatio*helicopterMass*g, z_start=z0, sinkSpeedStart=sinkSpeed)
    annotation (Placement(transformation(extent={{-20,60},{20,100}})));
  LandingGear.ShockAbsorbers.CrashTube crashTube(lengthUndeformed=z0 - zInner0, stiffness=data.crashTubeStiffness,
    crushForce=data.crushForce, crushStrokeMax=data.crushStrokeMax) if crashTubeFitted
    "crash tube (TTH only)" annotation (Placement(transformation(origin={-60,50}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.UnsprungMass innerCylinder(mass=data.innerCylinderMass, s_start=zInner0,
    v_start=-sinkSpeed) if crashTubeFitted "inner cylinder between crash tube and oleo (TTH only)" annotation (Placement(transformation(origin={-60,20}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.ShockAbsorbers.OleoPneumaticStrut noseStrut(lengthExtended=noseStrutLengthExtended,
    strokeMax=data.noseStrokeMax, pistonArea=noseArea, gasPressureExtended=noseP0, gasVolumeExtended=noseV0,
    polytropicExponent=data.polytropicExponent, pAtm=pAtm, oilDensity=data.oilDensity,
    dischargeCoefficient=data.dischargeCoefficient, bulkModulus=data.bulkModulus, oilVolume=data.noseOilVolume,
    mainOrificeArea=noseOrifice, mainOrificeAreaExtension=data.extensionAreaRatio*noseOrifice,
    useMeteringPin=data.noseMeteringPin, meteringPinStrokes=noseMeteringPinStrokes, meteringPinAreas=noseMeteringPinAreas,
    useReliefValve=true, reliefValvePressures=data.reliefValvePressures, reliefValveAreas=data.reliefValveAreas,
    stopMass=if crashTubeFitted then data.innerCylinderMass*data.noseUnsprungMass/(data.innerCylinderMass
      + data.noseUnsprungMass) else data.noseUnsprungMass)
    annotation (Placement(transformation(origin={-60,-10}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.UnsprungMass noseWheel(mass=data.noseUnsprungMass, s_start=data.noseTyreRadius,
    v_start=-sinkSpeed) annotation (Placement(transformation(origin={-60,-40}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection noseTyre(nTyres=2, radius=data.noseTyreRadius, stiffness=noseTyreStiffness,
    bottomingDeflection=data.bottomingFraction*data.sectionAspectRatio*data.noseTyreWidth,
    rimStiffness=data.rimStiffness, width=data.noseTyreWidth, inflationPressure=data.noseTyrePressure,
    ratedPressure=data.noseTyrePressure)
    annotation (Placement(transformation(origin={-60,-70}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.Ground groundNose annotation (Placement(transformation(extent={{-70,-100},{-50,-80}})));
  LandingGear.ShockAbsorbers.OleoPneumaticStrut mainStrut(nParallel=2, lengthExtended=mainStrutLength,
    strokeMax=data.mainStrokeMax, pistonArea=mainArea, gasPressureExtended=p0, gasVolumeExtended=mainV0,
    polytropicExponent=data.polytropicExponent, pAtm=pAtm, oilDensity=data.oilDensity,
    dischargeCoefficient=data.dischargeCoefficient, bulkModulus=data.bulkModulus, oilVolume=data.mainOilVolume,
    mainOrificeArea=mainOrifice, mainOrificeAreaExtension=data.extensionAreaRatio*mainOrifice,
    useEmergencyValve=true, emergencyStrokeExtendsStop=true, emergencyValvePressures=data.emergencyValvePressures,
    emergencyValveAreas=data.emergencyValveAreas, stopMass=mainUnsprungMass*data.leverRatio^2/2)
    annotation (Placement(transformation(origin={80,20}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.TrailingArm trailingArm(leverRatio=data.leverRatio)
    annotation (Placement(transformation(extent={{30,10},{50,30}})));
  LandingGear.Airframe.Vertical.UnsprungMass mainWheel(mass=mainUnsprungMass, s_start=data.mainTyreRadius,
    v_start=-sinkSpeed) annotation (Placement(transformation(origin={40,-40}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection mainTyre(nTyres=2, radius=data.mainTyreRadius, stiffness=mainTyreStiffness,
    bottomingDeflection=data.bottomingFraction*data.sectionAspectRatio*data.mainTyreWidth,
    rimStiffness=data.rimStiffness, width=data.mainTyreWidth, inflationPressure=data.mainTyrePressure,
    ratedPressure=data.mainTyrePressure)
    annotation (Placement(transformation(origin={40,-70}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.Ground groundMain annotation (Placement(transformation(extent={{30,-100},{50,-80}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold noseForcePeak(yNominal=1e5) annotation (Placement(transformation(extent={{-30,-50},{-10,-30}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold mainForcePeak(yNominal=1e5) annotation (Placement(transformation(extent={{0,-50},{20,-30}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold mainPressurePeak(yNominal=1e7) annotation (Placement(transformation(extent={{0,-20},{20,0}})));

  output LandingGear.Units.Force noseGearForceMax "maximum vertical ground force on the nose gear (both tyres)";
  output LandingGear.Units.Force mainGearForceMax "maximum vertical ground force on the main gear (both gears)";
  output LandingGear.Units.Pressure mainChamberPressureMax "maximum main oleo lower-chamber pressure P1";
  output Boolean emergencyValveOpened "main-gear emergency valve (230 bar) has opened";
  output Boolean reliefValveOpened "nose-gear pressure-relief valve has opened";
  output LandingGear.Units.Length crashTubeCrush
    "crash tube crush: at the moment the fuselage is down to 8.5 m/s if it started faster, else the current crush";
  output Boolean tyreBottomed "a nose or main tyre has bottomed";
  output LandingGear.Units.Time timeTo8p5(start=0, fixed=true) "time at which the fuselage sink speed drops to 8.5 m/s (0: never above)";
  output Boolean noseTyreBottomed "a nose tyre has bottomed";
  output Boolean mainTyreBottomed "a main tyre has bottomed";
  LandingGear.Units.Velocity fuselageSinkSpeed "sink speed of the fuselage centre of gravity";
  LandingGear.Units.Force noseStrutForce "nose oleo force";
  LandingGear.Units.Force mainStrutForce "main oleo force (both struts)";
  LandingGear.Units.Length noseStroke "nose oleo stroke";
  LandingGear.Units.Length mainStroke "main oleo stroke";
  LandingGear.Units.Force noseTyreForce "nose tyre force (both tyres)";
  LandingGear.Units.Force mainTyreForce "main tyre force (both gears)";
  LandingGear.Units.Pressure mainChamberPressure "main oleo P1";
  LandingGear.Units.Pressure mainGasPressure "main oleo gas pressure P2";
  LandingGear.Units.Pressure noseChamberPressure "nose oleo P1";
  LandingGear.Units.Pressure noseGasPressure "nose oleo gas pressure P2";
  LandingGear.Units.Length crashTubeCrushTotal "current crash tube crush";
  LandingGear.Units.Length emergencyStroke "main oleo stroke given by the emergency valve";
  Boolean reached8p5(start=false, fixed=true) "fuselage has been decelerated to 8.5 m/s";
  discrete LandingGear.Units.Length crushAt8p5(start=0, fixed=true) "crash tube crush at 8.5 m/s";
protected
  LandingGear.Control.Interfaces.RealInput crushIn(unit="m") "crash-tube crush (internal: the tube's signal, or 0 without the tube)";
initial equation
  assert(data.noseMeteringPinLoad > noseMeteringPinGasForces[nPin], getInstanceName()
    + ": data.noseMeteringPinLoad must exceed the nose gas force at full stroke ("
    + String(noseMeteringPinGasForces[nPin]) + " N), got " + String(data.noseMeteringPinLoad));
  assert(nPin >= 2, getInstanceName() + ": data.noseMeteringPinPoints must be >= 2, got " + String(nPin));
equation
  connect(fuselage.flangeNose, crashTube.flange_b) annotation (Line(points={{-20,60},{-60,60}}, color={0,127,0}));
  connect(crashTube.flange_a, innerCylinder.flange_b) annotation (Line(points={{-60,40},{-60,30}}, color={0,127,0}));
  connect(innerCylinder.flange_a, noseStrut.flange_b) annotation (Line(points={{-60,10},{-60,0}}, color={0,127,0}));
  if not crashTubeFitted then
    connect(fuselage.flangeNose, noseStrut.flange_b) annotation (Line(points={{-20,60},{-40,60},{-40,0},{-60,0}}, color={0,127,0}));
    crushIn = 0;
  end if;
  connect(crashTube.crushOutput, crushIn);
  connect(noseStrut.flange_a, noseWheel.flange_b) annotation (Line(points={{-60,-20},{-60,-30}}, color={0,127,0}));
  connect(noseWheel.flange_a, noseTyre.flange_b) annotation (Line(points={{-60,-50},{-60,-60}}, color={0,127,0}));
  connect(noseTyre.flange_a, groundNose.flange) annotation (Line(points={{-60,-80},{-50,-80},{-50,-90}}, color={0,127,0}));
  connect(fuselage.flangeMain, mainStrut.flange_b) annotation (Line(points={{20,60},{80,60},{80,30}}, color={0,127,0}));
  connect(fuselage.flangeMain, trailingArm.flangeFuselage) annotation (Line(points={{20,60},{40,60},{40,30}}, color={0,127,0}));
  connect(trailingArm.flangeStrut, mainStrut.flange_a) annotation (Line(points={{50,20},{60,20},{60,0},{80,0},{80,10}}, color={0,127,0}));
  connect(trailingArm.flangeWheel, mainWheel.flange_b) annotation (Line(points={{40,10},{40,-30}}, color={0,127,0}));
  connect(mainWheel.flange_a, mainTyre.flange_b) annotation (Line(points={{40,-50},{40,-60}}, color={0,127,0}));
  connect(mainTyre.flange_a, groundMain.flange) annotation (Line(points={{40,-80},{50,-80},{50,-90}}, color={0,127,0}));
  fuselageSinkSpeed = fuselage.sinkSpeed;
  noseStrutForce = noseStrut.force;
  mainStrutForce = mainStrut.force;
  noseStroke = noseStrut.stroke;
  mainStroke = mainStrut.stroke;
  noseTyreForce = noseTyre.normalForce;
  mainTyreForce = mainTyre.normalForce;
  mainChamberPressure = mainStrut.chamberPressure;
  mainGasPressure = mainStrut.gasPressure;
  noseChamberPressure = noseStrut.chamberPressure;
  noseGasPressure = noseStrut.gasPressure;
  crashTubeCrushTotal = crushIn;
  emergencyStroke = mainStrut.emergencyStroke;
  noseForcePeak.u = noseTyre.normalForce;
  mainForcePeak.u = mainTyre.normalForce;
  mainPressurePeak.u = mainStrut.chamberPressure;
  noseGearForceMax = noseForcePeak.y;
  mainGearForceMax = mainForcePeak.y;
  mainChamberPressureMax = mainPressurePeak.y;
  emergencyValveOpened = mainStrut.emergencyValveOpened;
  reliefValveOpened = noseStrut.reliefValveOpened;
  noseTyreBottomed = noseTyre.tyreBottomed;
  mainTyreBottomed = mainTyre.tyreBottomed;
  tyreBottomed = noseTyreBottomed or mainTyreBottomed;
  when fuselage.sinkSpeed < 8.5 then
    reached8p5 = true;
    timeTo8p5 = time;
    crushAt8p5 = crushIn;
  end when;
  crashTubeCrush = if reached8p5 then crushAt8p5 else crushIn;
  annotation (Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
    Documentation(info="<html>
<p>Level landing of the NH90 on its tricycle gear, reduced from the 2-D DADS model of seed 004 &sect;3
to a planar model: the fuselage in heave and pitch (<code>PlanarFuselage</code>, small angles, lift at
the CG), the nose gear as a chain fuselage - crash tube - inner cylinder - oleo (relief valve PRESSCU, main orifice shaped by
a metering pin with the constant-load law <code>a(s) = a0*sqrt((F_L - Fg(0))/(F_L - Fg(s)))</code>, F_L the crash-tube
load, tabulated in <code>noseMeteringPinAreas</code>) - nose wheels - twin tyres, and both main gears lumped into one trailing-arm gear
(<code>TrailingArm</code>, lever 1.282) with two oleos (emergency valve EMERCU, which represents the
retract actuator as extra stroke, seed 004 fig. 3.2, so the strut stop moves with the emergency stroke) and two
tyres. The main unsprung mass at the axles has the kinetic energy of the deck's trailing-arm bodies, including
the fore-aft motion of the frictionless main wheels (200.7 kg for 115.2 kg of bodies; see <code>NH90Data</code>). All bodies start at the sink speed
with the wheels touching the ground and the struts on their extension stops. A per-gear vertical
model would miss the pitch coupling that loads the nose gear; the fore-aft compliance of the nose gear
(drag brace TSDA) and forward speed are not needed for the vertical level landings.</p>
<p>The crash tube and the inner cylinder are there only with <code>crashTubeFitted</code> (the TTH). Without
it (the NFH) the oleo hangs from the fuselage's nose attachment and the 1 kg inner cylinder is part of the
fuselage (its mass, and its moment about the CG in the pitch inertia): the NFH has no crash tube (seed 004
&sect;2.4), and the deck's TTH tube is rigid below its 130 kN (a friction element in stick, &sect;3.5), so an
elastic tube where none is fitted would only add the mode of the inner cylinder on the tube's 5e7 N/m (above
1 kHz), which sets the integrator's step in a hard landing and is no part of the gear.</p>
<p>Outputs: <code>noseGearForceMax</code>, <code>mainGearForceMax</code> (maximum vertical ground forces),
<code>mainChamberPressureMax</code> (main oleo P1), the latched <code>emergencyValveOpened</code>,
<code>reliefValveOpened</code> and <code>tyreBottomed</code> flags, <code>timeTo8p5</code> and
<code>crashTubeCrush</code>: the crush at the moment the fuselage has been decelerated to 8.5 m/s
(after which the fuselage structure takes over, seed 004 &sect;4.2), or the current crush if the
landing started below 8.5 m/s.</p>
<p>Data: <code>NH90Data</code> (seed 004 deck values and the open strut/tyre data with their design rules).</p>
</html>"));
end NH90PartialLanding;
