within LandingGear.Examples;
model AntiSkidLandingBondGraph "Seed 001 §4: the anti-skid landing drawn as a bond graph (same system and outputs as AntiSkidLanding)"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Mass aircraftMass = 13500 "landing mass (seed 001: 13,500 kg)";
  parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "anti-skid slip set point";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition (dry, wet, snow, ice)";
  parameter Integer failedSystem = 0 "failed hydraulic system: 0 none, 1 (inner wheels) or 2 (outer wheels)";
  parameter LandingGear.Units.Pressure supplyPressure = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Velocity touchdownSpeed = 61.7 "ground speed at touchdown";
  parameter LandingGear.Units.Velocity stopSpeed = 15/3.6 "stop condition (seed 001: 15 km/h)";
  parameter Boolean terminateAtStop = true "true: the run ends by terminate() below stopSpeed; false: no terminate(), the output stopped turns true instead (for importers that treat terminate() as an error)";
  output Boolean stopped "the aircraft is below stopSpeed: the run is over (the summary outputs hold their values)";
  parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "tyre-runway friction law";
  parameter AntiSkidData data "open parameters (the same record as AntiSkidLanding)"
    annotation (Placement(transformation(origin={88,88}, extent={{-8,-8},{8,8}})));
  parameter LandingGear.Units.Acceleration g = 9.81 "gravity";

  output LandingGear.Units.Time stopTime "time from touchdown to 15 km/h";
  output LandingGear.Units.Distance stopDistance "distance from touchdown to 15 km/h";
  output LandingGear.Units.Velocity finalSpeed "aircraft speed at the end of the run";
  output LandingGear.Units.Pressure linePressureMax "highest brake line pressure of the four brakes";
  output LandingGear.Units.Temperature discTemperatureMax "highest disc temperature of the four brakes";
  output LandingGear.Units.SlipRatio slipMean "mean slip of the four wheels while controlled";
  output LandingGear.Units.Velocity aircraftSpeed "aircraft ground speed";
  output LandingGear.Units.Velocity wheelSpeed "circumferential speed of the left inner wheel";
  output LandingGear.Units.SlipRatio slip "slip ratio of the left inner wheel";
  output LandingGear.Units.Pressure linePressure "brake line pressure of the left inner wheel";
  output LandingGear.Units.Temperature discTemperature "disc temperature of the left inner wheel";

  LandingGear.BondGraph.Se supply1(e0=if failedSystem == 1 then data.pReturn else supplyPressure) "Se - supply, hydraulic system 1"
    annotation (Placement(transformation(origin={-90,76}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.OneJunction jSupply1(n=3, s={1, -1, -1}, strongBond=2) "supply line flow, system 1"
    annotation (Placement(transformation(origin={-72,76}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.R supplyLoss1(R=data.RSupply) "supply line loss R2, system 1"
    annotation (Placement(transformation(origin={-58,88}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.ZeroJunction nodeS1(n=4) "supply pressure node, system 1"
    annotation (Placement(transformation(origin={-45,76}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.C supplyVolume1(C=data.VSupply/data.beta, q_start=data.VSupply/data.beta*supply1.e0, q_nominal=data.VSupply/data.beta*1e7) "supply line compressibility C, system 1"
    annotation (Placement(transformation(origin={-30,88}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.ZeroJunction nodeT1(n=4) "return pressure node, system 1"
    annotation (Placement(transformation(origin={-30,24}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.C returnVolume1(C=data.VSupply/data.beta, q_start=data.VSupply/data.beta*data.pReturn, q_nominal=data.VSupply/data.beta*1e7) "return line compressibility, system 1"
    annotation (Placement(transformation(origin={-45,10}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.OneJunction jReturn1(n=3, s={1, -1, -1}, strongBond=2) "return line flow, system 1"
    annotation (Placement(transformation(origin={-62,24}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.R returnLoss1(R=data.RSupply) "return line loss R3, system 1"
    annotation (Placement(transformation(origin={-75,10}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.Se return1(e0=data.pReturn) "Se - return, system 1"
    annotation (Placement(transformation(origin={-90,24}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.Se supply2(e0=if failedSystem == 2 then data.pReturn else supplyPressure) "Se - supply, hydraulic system 2"
    annotation (Placement(transformation(origin={-90,-18}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.OneJunction jSupply2(n=3, s={1, -1, -1}, strongBond=2) "supply line flow, system 2"
    annotation (Placement(transformation(origin={-72,-18}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.R supplyLoss2(R=data.RSupply) "supply line loss R2, system 2"
    annotation (Placement(transformation(origin={-58,-6}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.ZeroJunction nodeS2(n=4) "supply pressure node, system 2"
    annotation (Placement(transformation(origin={-45,-18}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.C supplyVolume2(C=data.VSupply/data.beta, q_start=data.VSupply/data.beta*supply2.e0, q_nominal=data.VSupply/data.beta*1e7) "supply line compressibility C, system 2"
    annotation (Placement(transformation(origin={-30,-6}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.ZeroJunction nodeT2(n=4) "return pressure node, system 2"
    annotation (Placement(transformation(origin={-30,-70}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.C returnVolume2(C=data.VSupply/data.beta, q_start=data.VSupply/data.beta*data.pReturn, q_nominal=data.VSupply/data.beta*1e7) "return line compressibility, system 2"
    annotation (Placement(transformation(origin={-45,-84}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.OneJunction jReturn2(n=3, s={1, -1, -1}, strongBond=2) "return line flow, system 2"
    annotation (Placement(transformation(origin={-62,-70}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.R returnLoss2(R=data.RSupply) "return line loss R3, system 2"
    annotation (Placement(transformation(origin={-75,-84}, extent={{6,-6},{-6,6}})));
  LandingGear.BondGraph.Se return2(e0=data.pReturn) "Se - return, system 2"
    annotation (Placement(transformation(origin={-90,-70}, extent={{6,-6},{-6,6}})));
  LandingGear.BrakeHydraulics.BondGraphBrakeChannel innerLeft(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll, slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta, qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, pReturn=data.pReturn, APiston=data.APiston, V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap, kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade, mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb) "left inner wheel (system 1)"
    annotation (Placement(transformation(origin={0,70}, extent={{-12,-12},{12,12}})));
  LandingGear.BrakeHydraulics.BondGraphBrakeChannel innerRight(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll, slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta, qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, pReturn=data.pReturn, APiston=data.APiston, V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap, kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade, mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb) "right inner wheel (system 1)"
    annotation (Placement(transformation(origin={0,30}, extent={{-12,-12},{12,12}})));
  LandingGear.BrakeHydraulics.BondGraphBrakeChannel outerLeft(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll, slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta, qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, pReturn=data.pReturn, APiston=data.APiston, V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap, kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade, mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb) "left outer wheel (system 2)"
    annotation (Placement(transformation(origin={0,-24}, extent={{-12,-12},{12,12}})));
  LandingGear.BrakeHydraulics.BondGraphBrakeChannel outerRight(law=law, runway=runway, R=data.R, J=data.J, muRoll=data.muRoll, slipSetpoint=slipSetpoint, kp=data.kp, withI=data.withI, Ti=data.Ti, Td=data.Td, w_n=data.wn, zeta=data.zeta, qNom=data.qNom, dpNom=data.dpNom, RLine=data.RLine, VLine=data.VLine, beta=data.beta, pReturn=data.pReturn, APiston=data.APiston, V0=data.V0, mPiston=data.mPiston, dPiston=data.dPiston, kSpring=data.kSpring, F0=data.F0, gap=data.gap, kContact=data.kContact, nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade, mSink=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps, T_amb=data.T_amb) "right outer wheel (system 2)"
    annotation (Placement(transformation(origin={0,-64}, extent={{-12,-12},{12,12}})));
  LandingGear.BondGraph.OneJunction jAircraft(n=7, s=fill(-1, 7), strongBond=1) "aircraft speed (1-junction)"
    annotation (Placement(transformation(origin={45,3}, extent={{-5,-5},{5,5}})));
  LandingGear.BondGraph.I aircraftInertia(I=aircraftMass, p_start=aircraftMass*touchdownSpeed) "aircraft inertia I5"
    annotation (Placement(transformation(origin={75,25}, extent={{-8,-8},{8,8}})));
  LandingGear.BondGraph.MR drag "aerodynamic drag R7 (eq. 4)"
    annotation (Placement(transformation(origin={75,3}, extent={{-8,-8},{8,8}})));
  LandingGear.BondGraph.MR runwayFriction "constant friction force (eq. 5)"
    annotation (Placement(transformation(origin={75,-19}, extent={{-8,-8},{8,8}})));
  LandingGear.Units.Velocity v "aircraft speed (flow of the aircraft 1-junction)";
  LandingGear.Units.Force lift "lift, 0.5*rho*CL*S*v^2 (seed 000 eq. 5.9)";
  LandingGear.Units.Force normalForce "normal force per main wheel (seed 001 eq. 3)";
  LandingGear.Units.Distance s(start=0, fixed=true) "distance run";
  LandingGear.Units.Time tRun(start=0, fixed=true) "time run while above the stop speed";
  LandingGear.Units.Distance sRun(start=0, fixed=true) "distance run while above the stop speed";
  Real slipIntegral(start=0, fixed=true, unit="s") "time integral of the mean slip while controlled";
  LandingGear.Units.Time tControlled(start=0, fixed=true) "time under anti-skid control";
  LandingGear.Units.Pressure pTrackMax(start=data.pReturn, fixed=true) "running maximum of the line pressures";
  LandingGear.Units.Temperature TTrackMax(start=data.T_amb, fixed=true) "running maximum of the disc temperatures";
  LandingGear.Units.Pressure pMaxNow "largest of the four line pressures now";
  LandingGear.Units.Temperature TMaxNow "largest of the four disc temperatures now";
  Boolean running "aircraft still above the stop speed";
protected
  parameter LandingGear.Units.Time tTrack = 1e-3 "time constant of the running-maximum trackers";
initial equation
  assert(failedSystem >= 0 and failedSystem <= 2, getInstanceName() + ": failedSystem must be 0, 1 or 2, got " + String(failedSystem));
  assert(aircraftMass > 0, getInstanceName() + ": aircraftMass must be > 0, got " + String(aircraftMass));
equation
  v = jAircraft.f;
  der(s) = v;
  lift = 0.5*data.rho*data.CL*data.wingArea*v^2;
  normalForce = noEvent(max(0, (g*0.85*aircraftMass - 0.2*lift)/4));
  drag.u = 0.5*data.rho*data.CD*data.wingArea*noEvent(abs(v));
  runwayFriction.u = 0.015*aircraftMass*g/sqrt(v*v + 0.01);
  innerLeft.N = normalForce;
  innerLeft.v = v;
  innerRight.N = normalForce;
  innerRight.v = v;
  outerLeft.N = normalForce;
  outerLeft.v = v;
  outerRight.N = normalForce;
  outerRight.v = v;
  running = v > stopSpeed;
  der(tRun) = if running then 1 else 0;
  der(sRun) = if running then v else 0;
  der(slipIntegral) = if running and innerLeft.active then (innerLeft.slip + innerRight.slip + outerLeft.slip + outerRight.slip)/4 else 0;
  der(tControlled) = if running and innerLeft.active then 1 else 0;
  pMaxNow = max(max(innerLeft.pressure, innerRight.pressure), max(outerLeft.pressure, outerRight.pressure));
  TMaxNow = max(max(innerLeft.discTemperature, innerRight.discTemperature), max(outerLeft.discTemperature, outerRight.discTemperature));
  der(pTrackMax) = noEvent(if pMaxNow > pTrackMax then (pMaxNow - pTrackMax)/tTrack else 0);
  der(TTrackMax) = noEvent(if TMaxNow > TTrackMax then (TMaxNow - TTrackMax)/tTrack else 0);
  stopTime = tRun;
  stopDistance = sRun;
  finalSpeed = v;
  linePressureMax = pTrackMax;
  discTemperatureMax = TTrackMax;
  slipMean = slipIntegral/noEvent(max(tControlled, 1e-6));
  aircraftSpeed = v;
  wheelSpeed = innerLeft.wheelSpeed;
  slip = innerLeft.slip;
  linePressure = innerLeft.pressure;
  discTemperature = innerLeft.discTemperature;
  stopped = not running;
  when not running and terminateAtStop then
    terminate("aircraft below the stop speed (seed 001: 15 km/h)");
  end when;
  connect(supply1.port, jSupply1.ports[1]) annotation (Line(points={{-84,76},{-72,76}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSupply1.ports[2], supplyLoss1.port) annotation (Line(points={{-72,76},{-64,88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSupply1.ports[3], nodeS1.ports[1]) annotation (Line(points={{-72,76},{-45,76}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeS1.ports[2], supplyVolume1.port) annotation (Line(points={{-45,76},{-36,88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeT1.ports[3], returnVolume1.port) annotation (Line(points={{-30,24},{-39,10}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeT1.ports[4], jReturn1.ports[1]) annotation (Line(points={{-30,24},{-62,24}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jReturn1.ports[2], returnLoss1.port) annotation (Line(points={{-62,24},{-69,10}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jReturn1.ports[3], return1.port) annotation (Line(points={{-62,24},{-84,24}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(supply2.port, jSupply2.ports[1]) annotation (Line(points={{-84,-18},{-72,-18}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSupply2.ports[2], supplyLoss2.port) annotation (Line(points={{-72,-18},{-64,-6}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSupply2.ports[3], nodeS2.ports[1]) annotation (Line(points={{-72,-18},{-45,-18}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeS2.ports[2], supplyVolume2.port) annotation (Line(points={{-45,-18},{-36,-6}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeT2.ports[3], returnVolume2.port) annotation (Line(points={{-30,-70},{-39,-84}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeT2.ports[4], jReturn2.ports[1]) annotation (Line(points={{-30,-70},{-62,-70}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jReturn2.ports[2], returnLoss2.port) annotation (Line(points={{-62,-70},{-69,-84}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jReturn2.ports[3], return2.port) annotation (Line(points={{-62,-70},{-84,-70}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(nodeS1.ports[3], innerLeft.supply) annotation (Line(points={{-45,76},{-12,76}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(innerLeft.ret, nodeT1.ports[1]) annotation (Line(points={{-12,64},{-30,64},{-30,24}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jAircraft.ports[4], innerLeft.axle) annotation (Line(points={{45,3},{12,70}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeS1.ports[4], innerRight.supply) annotation (Line(points={{-45,76},{-45,36},{-12,36}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(innerRight.ret, nodeT1.ports[2]) annotation (Line(points={{-12,24},{-30,24}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jAircraft.ports[5], innerRight.axle) annotation (Line(points={{45,3},{12,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeS2.ports[3], outerLeft.supply) annotation (Line(points={{-45,-18},{-12,-18}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(outerLeft.ret, nodeT2.ports[1]) annotation (Line(points={{-12,-30},{-30,-30},{-30,-70}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jAircraft.ports[6], outerLeft.axle) annotation (Line(points={{45,3},{12,-24}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeS2.ports[4], outerRight.supply) annotation (Line(points={{-45,-18},{-45,-58},{-12,-58}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(outerRight.ret, nodeT2.ports[2]) annotation (Line(points={{-12,-70},{-30,-70}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jAircraft.ports[7], outerRight.axle) annotation (Line(points={{45,3},{12,-64}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jAircraft.ports[1], aircraftInertia.port) annotation (Line(points={{45,3},{67,25}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jAircraft.ports[2], drag.port) annotation (Line(points={{45,3},{67,3}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jAircraft.ports[3], runwayFriction.port) annotation (Line(points={{45,3},{67,-19}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  annotation (experiment(StopTime=60, Interval=0.01, Tolerance=1e-6),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-75,-20.2},{-75,-15.8}}, color={0,0,0}, thickness=0.75), Line(points={{-75,73.8},{-75,78.2}}, color={0,0,0}, thickness=0.75), Line(points={{-70.16,-81.41},{-66.23,-83.37}}, color={0,0,0}, thickness=0.75), Line(points={{-70.16,12.59},{-66.23,10.63}}, color={0,0,0}, thickness=0.75), Line(points={{-69,-15.8},{-69,-20.2}}, color={0,0,0}, thickness=0.75), Line(points={{-69,78.2},{-69,73.8}}, color={0,0,0}, thickness=0.75), Line(points={{-65,-72.2},{-65,-67.8}}, color={0,0,0}, thickness=0.75), Line(points={{-65,21.8},{-65,26.2}}, color={0,0,0}, thickness=0.75), Line(points={{-63.17,-8.72},{-66.83,-6.28}}, color={0,0,0}, thickness=0.75), Line(points={{-63.17,85.28},{-66.83,87.72}}, color={0,0,0}, thickness=0.75), Line(points={{-59,-67.8},{-59,-72.2}}, color={0,0,0}, thickness=0.75), Line(points={{-59,26.2},{-59,21.8}}, color={0,0,0}, thickness=0.75), Line(points={{41.29,3.2},{44.07,6.6}}, color={0,0,0}, thickness=0.75), Line(points={{41.7,4.72},{45.65,6.66}}, color={0,0,0}, thickness=0.75), Line(points={{44.07,-0.6},{41.29,2.8}}, color={0,0,0}, thickness=0.75), Line(points={{45.65,-0.66},{41.7,1.28}}, color={0,0,0}, thickness=0.75), Line(points={{48,5.2},{48,0.8}}, color={0,0,0}, thickness=0.75), Line(points={{48.68,2.43},{45.57,-0.68}}, color={0,0,0}, thickness=0.75), Line(points={{67.28,22.17},{64.17,25.28}}, color={0,0,0}, thickness=0.75),
        Text(extent={{-100,-92},{20,-100}}, textString="Seed 001 Fig. 5: bond graph of the anti-skid landing"),
        Text(extent={{24,-40},{100,-46}}, textString="N, v of the channels: eq. 3 and the aircraft speed,", textColor={0,0,127}, fontSize=6, horizontalAlignment=TextAlignment.Left),
        Text(extent={{24,-47},{100,-53}}, textString="u of drag and runwayFriction: eq. 4, 5", textColor={0,0,127}, fontSize=6, horizontalAlignment=TextAlignment.Left),
        Text(extent={{24,-54},{100,-60}}, textString="(set in the equation section)", textColor={0,0,127}, fontSize=6, horizontalAlignment=TextAlignment.Left)}),
    Documentation(info="<html>
<p>The system of <a href=\"modelica://LandingGear.Examples.AntiSkidLanding\">AntiSkidLanding</a> drawn
as the bond graph of seed 001 &sect;4 (Fig. 5) with the elements of
<a href=\"modelica://LandingGear.BondGraph\">LandingGear.BondGraph</a>. Per hydraulic system:
Se - supply &rarr; 1-junction with the supply line loss R2 &rarr; supply 0-junction with the line
capacitance C, shared by the two brake channels of the system; the return side mirrors it with C,
R3 and Se - return. Each wheel is a
<a href=\"modelica://LandingGear.BrakeHydraulics.BondGraphBrakeChannel\">BondGraphBrakeChannel</a>
(PID &rarr; GY &rarr; spool I1/R1/C1; valve lands MR; actuator line R8 with C6, C7; piston TF, I2, R4,
C1; actuator body C5/R5 and the contact patch MSf1 that stops once the 1 mm gap has closed; disc MR
brake, disc inertia I, Stribeck MR, thermal C, convection R and radiation MR; link
C k_rel; tyre I3, R5, TF 1/R; tyre-runway friction). The aircraft is the 1-junction of the
aircraft speed with the inertia I5, the drag R7 (eq. 4) and the constant friction (eq. 5); its four
remaining bonds go to the ground 0-junctions of the wheels. Normal force per wheel (eq. 3) and
slip are signals, as in Fig. 8 of the seed. With <code>terminateAtStop = false</code> the model does not call terminate(): the output <code>stopped</code> turns true when the speed falls below <code>stopSpeed</code> and the simulation goes on to the stop time, for importers that treat terminate() as an error (some co-simulation masters; OpenModelica releases before late 2026, which turn terminate() in FMUs into fmi2Error).</p>
<p>Same parameters (record <a href=\"modelica://LandingGear.Examples.AntiSkidData\">AntiSkidData</a>)
and outputs as AntiSkidLanding. Seed 001 proposed the bond graph but never ran it (&sect;5: \"future
studies will involve simulating Bond Graph model and comparing it to Amesim results\"); the
validation compares the two drawings (case <code>antiskid-bondgraph-vs-components</code>).
Differences in the physics: the wheel inertia is split into a rotor disc (0.4 kg.m2) and the tyre
joined by a torsional stiffness, bearing friction is added, the chamber volume is constant and the
contact damping is the linear body damping R5. Result (rumoca, dry case): 7.406 s, 282.0 m,
1.242e7 Pa, 333.9 K, mean slip 0.1275, within 0.03 % of AntiSkidLanding; the FMU (Co-Simulation)
reproduces the rumoca run within 1e-5 (<code>tests/test_bondgraph.py</code>).</p>
<p>Signals (what <code>landinggear run --plot</code> draws): <code>aircraftSpeed</code>,
<code>wheelSpeed</code>, <code>slip</code>, <code>linePressure</code>, <code>discTemperature</code>.</p>
</html>"));
end AntiSkidLandingBondGraph;
