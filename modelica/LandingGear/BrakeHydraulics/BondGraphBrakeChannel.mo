within LandingGear.BrakeHydraulics;
model BondGraphBrakeChannel "One braked wheel with its anti-skid loop drawn as the bond graph of seed 001 §4"
  import LandingGear.Tyres.Friction;
  parameter Friction.FrictionLaw law = Friction.FrictionLaw.burckhardt "tyre-runway friction law" annotation (Dialog(group="Tyre"));
  parameter Friction.RunwayCondition runway = Friction.RunwayCondition.dry "runway condition" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Length R = 0.3 "rolling radius" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Inertia J = 1.2 "total inertia of wheel, tyre and rotor discs" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Inertia JDisc = 0.4 "rotor-disc share of J (disc inertia I)" annotation (Dialog(group="Tyre"));
  parameter Real muRoll(unit="1") = 0.02 "rolling friction factor (R5)" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.RotationalSpringConstant kLink = 5e5 "disc-tyre link stiffness (C k_rel)" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.RotationalDampingConstant dLink = 200 "disc-tyre link damping" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Torque TCoulomb = 1 "bearing Coulomb friction (Stribeck MR)" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.Torque TStatic = 2 "bearing break-away friction (Stribeck MR)" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.AngularVelocity wStribeck = 1 "Stribeck speed" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.AngularVelocity w_eps = 0.05 "regularisation speed of the Coulomb torques" annotation (Dialog(group="Tyre"));
  parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "slip set point" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time pilotDelay = 1 "control starts this long after touchdown" annotation (Dialog(group="Anti-skid"));
  parameter Real kp(unit="1") = 10 "controller gain" annotation (Dialog(group="Anti-skid"));
  parameter Real slopeFraction(unit="1") = 0.01
    "the set point is limited to slipStable, where the slope d(mu)/d(slip) of the tyre curve has fallen to this fraction of its value at zero slip (0 < . < 1)"
    annotation (Dialog(group="Anti-skid"));
  final parameter LandingGear.Units.SlipRatio slipStable = LandingGear.Tyres.Friction.stableSlip(law,
    tyreContact.curve.c1, tyreContact.curve.c2, tyreContact.curve.c3, tyreContact.curve.B, tyreContact.curve.C,
    slopeFraction)
    "largest slip the anti-skid holds: the stable side of the tyre curve's friction peak (see the documentation)";
  parameter Boolean withI = false "integral action" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time Ti = 1 "integral time" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.Time Td = 0 "derivative time" annotation (Dialog(group="Anti-skid"));
  parameter LandingGear.Units.AngularFrequency w_n = 2*3.14159265358979*50 "spool natural frequency" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.DampingRatio zeta = 0.7 "spool damping ratio" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.VolumeFlowRate qNom = 1.2/60000 "rated flow per land at dpNom" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.PressureDifference dpNom = 7e6 "rated pressure drop" annotation (Dialog(group="Servo valve"));
  parameter Real xLeak(unit="1") = 0.005 "underlap of each land" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.HydraulicResistance RLine = 2e10 "actuator line resistance R8" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.Volume VLine = 5e-5 "actuator line volume (C6)" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.BulkModulus beta = 1.2e9 "effective bulk modulus" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.Pressure pReturn = 101325 "return pressure (initial pressure)" annotation (Dialog(group="Servo valve"));
  parameter LandingGear.Units.Area APiston = 6.9e-3 "total piston area" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Volume V0 = 2e-5 "chamber dead volume" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Mass mPiston = 1 "moving mass (I2)" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalDampingConstant dPiston = 2e4 "piston damping (R4)" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalSpringConstant kSpring = 2e5 "return-spring rate (C1)" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Force F0 = 2000 "return-spring preload" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Length gap = 1e-3 "running clearance" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalSpringConstant kContact = 5e7 "disc-stack stiffness" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.TranslationalDampingConstant dBody = 2e4 "damping along the actuator body and disc stack (R5, > 0)" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Force fRelease = 10 "tension the closed contact bears before the patch leaves the discs (hysteresis of MSf1, >= 0)" annotation (Dialog(group="Actuator"));
  parameter LandingGear.Units.Pressure pScale = 1e7 "pressure scale of the oil volumes C6, C7 (numerics only: their nominal charge V/beta*pScale)" annotation (Dialog(tab="Advanced"));
  parameter LandingGear.Units.Force fScale = 1e4 "force scale of the disc stack (numerics only: nominal body compression fScale/kContact)" annotation (Dialog(tab="Advanced"));
  parameter Integer nFaces = 4 "friction faces" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Length rMean = 0.1 "mean friction radius" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.FrictionCoefficient muDisc = 0.3 "disc friction coefficient at T_amb" annotation (Dialog(group="Brake"));
  parameter Real fade(unit="1/K") = 0 "relative friction fade per kelvin" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Mass mSink = 232 "heat-sink mass" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.SpecificHeatCapacity cv = 460 "heat-sink specific heat" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.CoefficientOfHeatTransfer H = 50 "convection coefficient" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Area ADisc = 0.3 "disc surface area" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Emissivity eps = 0.6 "disc emissivity (radiation)" annotation (Dialog(group="Brake"));
  parameter LandingGear.Units.Temperature T_amb = 288.15 "ambient and initial disc temperature" annotation (Dialog(group="Brake"));

  LandingGear.BondGraph.Interfaces.BondPort supply "bond from the supply node of the hydraulic system"
    annotation (Placement(transformation(origin={-200,30}, extent={{-10,-10},{10,10}}), iconTransformation(origin={-100,50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.Interfaces.BondPort ret "bond to the return node of the hydraulic system"
    annotation (Placement(transformation(origin={-200,0}, extent={{-10,-10},{10,10}}), iconTransformation(origin={-100,-50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.Interfaces.BondPort axle "bond from the aircraft 1-junction (flow = aircraft speed)"
    annotation (Placement(transformation(origin={-200,-45}, extent={{-10,-10},{10,10}}), iconTransformation(origin={100,0}, extent={{-10,-10},{10,10}})));
  LandingGear.Control.Interfaces.RealInput N(unit="N") "normal force on the tyre"
    annotation (Placement(transformation(origin={-200,-60}, extent={{-6,-6},{6,6}}), iconTransformation(origin={-40,-120}, extent={{-20,-20},{20,20}}, rotation=90)));
  LandingGear.Control.Interfaces.RealInput v(unit="m/s") "aircraft speed"
    annotation (Placement(transformation(origin={-200,-100}, extent={{-6,-6},{6,6}}), iconTransformation(origin={40,-120}, extent={{-20,-20},{20,20}}, rotation=90)));
  LandingGear.Control.Interfaces.RealOutput slip "slip ratio"
    annotation (Placement(transformation(origin={200,90}, extent={{-6,-6},{6,6}}), iconTransformation(origin={110,80}, extent={{-10,-10},{10,10}})));
  LandingGear.Control.Interfaces.RealOutput wheelSpeed(unit="m/s") "tyre circumferential speed"
    annotation (Placement(transformation(origin={200,70}, extent={{-6,-6},{6,6}}), iconTransformation(origin={110,60}, extent={{-10,-10},{10,10}})));
  LandingGear.Control.Interfaces.RealOutput pressure(unit="Pa") "piston chamber (brake) pressure"
    annotation (Placement(transformation(origin={200,50}, extent={{-6,-6},{6,6}}), iconTransformation(origin={110,40}, extent={{-10,-10},{10,10}})));
  LandingGear.Control.Interfaces.RealOutput discTemperature(unit="K") "disc temperature"
    annotation (Placement(transformation(origin={200,-50}, extent={{-6,-6},{6,6}}), iconTransformation(origin={110,-40}, extent={{-10,-10},{10,10}})));
  LandingGear.Control.Interfaces.BooleanOutput active "anti-skid control active"
    annotation (Placement(transformation(origin={200,-90}, extent={{-6,-6},{6,6}}), iconTransformation(origin={110,-80}, extent={{-10,-10},{10,10}})));
  LandingGear.Controllers.AntiSkid.SlipController controller(slipSetpoint=slipSetpoint, slipMax=slipStable, pilotDelay=pilotDelay, kp=kp, withI=withI, Ti=Ti, Td=Td) "PID on the slip (electrical domain)"
    annotation (Placement(transformation(origin={-168,88}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MSf current "servo-valve current, i = controller output"
    annotation (Placement(transformation(origin={-135,88}, extent={{8,-8},{-8,8}})));
  LandingGear.BondGraph.GY motor(r=1) "torque motor: force = r*i (GY)"
    annotation (Placement(transformation(origin={-105,88}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jSpool(n=4, s={1, -1, -1, -1}, strongBond=2) "spool velocity (1-junction)"
    annotation (Placement(transformation(origin={-75,88}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.I spoolMass(I=1/w_n^2, p_nominal=1/w_n) "spool inertia I1 (normalised stroke)"
    annotation (Placement(transformation(origin={-50,110}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.R spoolDamping(R=2*zeta/w_n) "spool damping R1"
    annotation (Placement(transformation(origin={-50,88}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.C spoolSpring(C=1) "spool centring spring C1 (its displacement is the spool position)"
    annotation (Placement(transformation(origin={-50,66}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jPA(n=3, s={1, -1, -1}, strongBond=2) "flow supply -> control port"
    annotation (Placement(transformation(origin={-170,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BrakeHydraulics.BondGraphOrifice landPA(qNom=qNom, dpNom=dpNom) "valve land P-A (MR)"
    annotation (Placement(transformation(origin={-150,50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.ZeroJunction nodeA(n=4) "control port pressure (0-junction)"
    annotation (Placement(transformation(origin={-130,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.C lineVolume(C=VLine/beta, q_start=VLine/beta*pReturn, q_nominal=VLine/beta*pScale) "actuator line compressibility C6"
    annotation (Placement(transformation(origin={-110,50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jAT(n=3, s={1, -1, -1}, strongBond=2) "flow control port -> return"
    annotation (Placement(transformation(origin={-130,0}, extent={{-6,-6},{6,6}})));
  LandingGear.BrakeHydraulics.BondGraphOrifice landAT(qNom=qNom, dpNom=dpNom) "valve land A-T (MR)"
    annotation (Placement(transformation(origin={-105,0}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jLine(n=3, s={1, -1, -1}, strongBond=2) "actuator line flow"
    annotation (Placement(transformation(origin={-90,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.R lineLoss(R=RLine) "actuator line loss R8"
    annotation (Placement(transformation(origin={-70,50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.ZeroJunction nodeC(n=3) "piston chamber pressure (0-junction)"
    annotation (Placement(transformation(origin={-50,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.C chamber(C=(V0 + APiston*gap)/beta, q_start=(V0 + APiston*gap)/beta*pReturn, q_nominal=(V0 + APiston*gap)/beta*pScale) "piston chamber compressibility C7"
    annotation (Placement(transformation(origin={-30,50}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.TF area(m=1/APiston) "piston area: force = p*A, flow = A*v"
    annotation (Placement(transformation(origin={-15,30}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jPiston(n=6, s={1, -1, -1, -1, -1, -1}, strongBond=2) "piston velocity (1-junction)"
    annotation (Placement(transformation(origin={20,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.I pistonMass(I=mPiston, p_nominal=mPiston*1e-2) "piston inertia I2 (momentum scale: 1 cm/s)"
    annotation (Placement(transformation(origin={45,70}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.R pistonDamping(R=dPiston) "piston damping R4"
    annotation (Placement(transformation(origin={45,48}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.C returnSpring(C=1/kSpring, q_nominal=gap) "return spring C1 (its displacement is the piston stroke)"
    annotation (Placement(transformation(origin={45,14}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MSe pistonLoad "spring preload, back pressure and retracted end stop"
    annotation (Placement(transformation(origin={45,-10}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.ZeroJunction bodyNode(n=3) "force along the actuator body (0-junction between piston and contact patch)"
    annotation (Placement(transformation(origin={80,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.OneJunction jBody(n=3, s={1, -1, -1}, strongBond=1) "compression rate of the actuator body"
    annotation (Placement(transformation(origin={120,30}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.C bodyStiffness(C=1/kContact, q_nominal=fScale/kContact) "actuator body and disc-stack stiffness C5"
    annotation (Placement(transformation(origin={150,42}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.R bodyDamping(R=dBody) "actuator body damping R5"
    annotation (Placement(transformation(origin={150,18}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MSf contactPatch "MSf1: contact-patch speed, zero once the 1 mm gap has closed"
    annotation (Placement(transformation(origin={110,2}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jDisc(n=4, s={1, -1, -1, -1}, strongBond=2) "disc (rotor) speed"
    annotation (Placement(transformation(origin={-15,-45}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.I discInertia(I=JDisc) "rotor disc inertia I"
    annotation (Placement(transformation(origin={10,-22}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MR brake "brake friction torque (modulated by clamp force and disc temperature)"
    annotation (Placement(transformation(origin={10,-45}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MR stribeck "bearing Stribeck friction MR"
    annotation (Placement(transformation(origin={10,-68}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MSf heat "brake power into the disc body"
    annotation (Placement(transformation(origin={45,-80}, extent={{8,-8},{-8,8}})));
  LandingGear.BondGraph.ZeroJunction nodeTh(n=4) "disc temperature (0-junction, pseudo bond)"
    annotation (Placement(transformation(origin={80,-80}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.C discHeat(C=mSink*cv, q_start=mSink*cv*T_amb, q_nominal=mSink*cv*T_amb) "disc body heat capacity C (heat scale: the heat held at ambient)"
    annotation (Placement(transformation(origin={105,-62}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jConv(n=3, s={1, -1, -1}, strongBond=2) "convection heat flow"
    annotation (Placement(transformation(origin={115,-80}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.R convection(R=1/(H*ADisc)) "convection with air R"
    annotation (Placement(transformation(origin={140,-68}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.Se ambient(e0=T_amb) "ambient air temperature"
    annotation (Placement(transformation(origin={155,-88}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jRad(n=3, s={1, -1, -1}, strongBond=2) "radiated heat flow"
    annotation (Placement(transformation(origin={115,-104}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.MR radiation "radiation to the surroundings (nonlinear R)"
    annotation (Placement(transformation(origin={140,-110}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.ZeroJunction link(n=3) "disc-tyre link torque"
    annotation (Placement(transformation(origin={-55,-45}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.OneJunction jLink(n=3, s={1, -1, -1}, strongBond=1) "disc-tyre relative speed"
    annotation (Placement(transformation(origin={-55,-15}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.C linkStiffness(C=1/kLink) "disc-tyre link stiffness C k_rel"
    annotation (Placement(transformation(origin={-30,-5}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.R linkDamping(R=dLink) "disc-tyre link damping"
    annotation (Placement(transformation(origin={-30,-25}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.OneJunction jTyre(n=4, s={1, -1, -1, -1}, strongBond=2) "tyre speed"
    annotation (Placement(transformation(origin={-105,-45}, extent={{-6,-6},{6,6}})));
  LandingGear.BondGraph.I tyreInertia(I=J - JDisc) "wheel and tyre inertia I3"
    annotation (Placement(transformation(origin={-80,-62}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.MR rolling "rolling resistance moment N*mu_R*R (R5)"
    annotation (Placement(transformation(origin={-80,-88}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.TF rollingRadius(m=1/R) "rolling radius: v = omega*R, torque = F*R"
    annotation (Placement(transformation(origin={-140,-45}, extent={{-10,-10},{10,10}})));
  LandingGear.BondGraph.ZeroJunction contact(n=3) "ground force (0-junction): slip velocity v - omega*R"
    annotation (Placement(transformation(origin={-170,-45}, extent={{-6,-6},{6,6}})));
  LandingGear.Tyres.BondGraphContact tyreContact(law=law, runway=runway) "tyre-runway friction (friction coeff table)"
    annotation (Placement(transformation(origin={-140,-85}, extent={{-10,-10},{10,10}})));
  LandingGear.Units.Position spool "spool position, limited to -1..1";
  LandingGear.Units.Position stroke "piston stroke (return-spring displacement)";
  LandingGear.Units.Force fClamp "clamping force on the disc stack";
  LandingGear.Units.Position xPatch(start=0, fixed=true, nominal=gap) "contact-patch position (pressure-plate end of the actuator body)";
  LandingGear.Units.Velocity vPatch "contact-patch speed imposed by MSf1";
  Boolean inContact "contact patch on the disc stack (1 mm gap closed)";
  LandingGear.Units.Force fHeld "body force kContact*q5 + dBody*vPiston if the patch stands still (MSf1 switch function)";
  LandingGear.Units.FrictionCoefficient mu "disc friction coefficient at the disc temperature";
  LandingGear.Units.Torque brakeTorqueMax "sliding brake torque mu*nFaces*fClamp*rMean";
  LandingGear.Units.AngularVelocity wDisc "rotor disc speed";
  LandingGear.Units.AngularVelocity wTyre "tyre speed";
initial equation
  assert(slopeFraction > 0 and slopeFraction < 1, getInstanceName() + ": slopeFraction must be in (0, 1), got " + String(slopeFraction));
  assert(JDisc > 0 and JDisc < J, getInstanceName() + ": JDisc must be in (0, J), got " + String(JDisc));
  assert(dBody > 0, getInstanceName() + ": dBody must be > 0, got " + String(dBody));
  assert(kContact > 0, getInstanceName() + ": kContact must be > 0, got " + String(kContact));
  assert(fRelease >= 0, getInstanceName() + ": fRelease must be >= 0, got " + String(fRelease));
  assert(gap > 0, getInstanceName() + ": gap must be > 0, got " + String(gap));
  pre(inContact) = false;
equation
  spool = noEvent(min(max(spoolSpring.q, -1), 1));
  landPA.opening = noEvent(max(spool, 0)) + xLeak;
  landAT.opening = noEvent(max(-spool, 0)) + xLeak;
  stroke = returnSpring.q;
  // MSf1 (seed 001 section 4, Fig. 6): the contact patch is free (massless: the body force relaxes to
  // zero) until it reaches the disc stack 1 mm away; then it stops. It leaves the discs when the body
  // would have to pull by more than fRelease (hysteresis: a patch resting on the discs with a body
  // force near zero switches once, not at every step); it comes back when it reaches the discs moving
  // forward (fHeld = dBody*vPatch >= 0 while free).
  der(xPatch) = vPatch;
  fHeld = kContact*bodyStiffness.q + dBody*jPiston.f;
  // one relation, one switch function: a >= 0 and b >= 0 written as min(a, b) >= 0 with the thresholds
  // set by the mode (in contact xPatch stands still within the solver's error of gap, and fHeld rests
  // near 0 while the pad touches lightly; off the discs fHeld = dBody*vPatch rests near 0 while the
  // vented piston stands on its stop, and min(a, b) stays at kContact*(xPatch - gap) < 0 there)
  inContact = noEvent(min(kContact*(xPatch - (if pre(inContact) then 0 else gap)), fHeld - (if pre(inContact) then -fRelease else 0))) >= 0;
  vPatch = if inContact then 0 else fHeld/dBody;
  contactPatch.u = -vPatch;
  fClamp = if inContact then noEvent(max(0, bodyNode.e)) else 0;
  pistonLoad.u = F0 + pReturn*APiston + kContact*noEvent(min(stroke, 0));
  radiation.u = 1/noEvent(max(eps*5.670374419e-8*ADisc*(discHeat.e + T_amb)*(discHeat.e^2 + T_amb^2), 1e-12));
  mu = noEvent(max(0.05, muDisc*(1 + fade*(discHeat.e - T_amb))));
  brakeTorqueMax = mu*nFaces*fClamp*rMean;
  wDisc = jDisc.f;
  wTyre = jTyre.f;
  brake.u = brakeTorqueMax/sqrt(wDisc*wDisc + w_eps*w_eps);
  stribeck.u = (TCoulomb + (TStatic - TCoulomb)*exp(-(wDisc/wStribeck)^2))/sqrt(wDisc*wDisc + w_eps*w_eps);
  rolling.u = N*muRoll*R/sqrt(wTyre*wTyre + w_eps*w_eps);
  heat.u = brake.P_loss;
  slip = tyreContact.slip;
  wheelSpeed = wTyre*R;
  pressure = nodeC.e;
  discTemperature = discHeat.e;
  active = controller.active;
  connect(current.port, motor.port_a) annotation (Line(points={{-127,88},{-115,88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(motor.port_b, jSpool.ports[1]) annotation (Line(points={{-95,88},{-75,88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSpool.ports[2], spoolMass.port) annotation (Line(points={{-75,88},{-60,110}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSpool.ports[3], spoolDamping.port) annotation (Line(points={{-75,88},{-60,88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jSpool.ports[4], spoolSpring.port) annotation (Line(points={{-75,88},{-60,66}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(supply, jPA.ports[1]) annotation (Line(points={{-200,30},{-170,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPA.ports[2], landPA.port) annotation (Line(points={{-170,30},{-160,50}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPA.ports[3], nodeA.ports[1]) annotation (Line(points={{-170,30},{-130,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeA.ports[2], lineVolume.port) annotation (Line(points={{-130,30},{-120,50}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeA.ports[3], jAT.ports[1]) annotation (Line(points={{-130,30},{-130,0}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jAT.ports[2], landAT.port) annotation (Line(points={{-130,0},{-115,0}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jAT.ports[3], ret) annotation (Line(points={{-130,0},{-200,0}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeA.ports[4], jLine.ports[1]) annotation (Line(points={{-130,30},{-90,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jLine.ports[2], lineLoss.port) annotation (Line(points={{-90,30},{-80,50}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jLine.ports[3], nodeC.ports[1]) annotation (Line(points={{-90,30},{-50,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeC.ports[2], chamber.port) annotation (Line(points={{-50,30},{-40,50}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeC.ports[3], area.port_a) annotation (Line(points={{-50,30},{-25,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(area.port_b, jPiston.ports[1]) annotation (Line(points={{-5,30},{20,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPiston.ports[2], pistonMass.port) annotation (Line(points={{20,30},{35,70}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPiston.ports[3], pistonDamping.port) annotation (Line(points={{20,30},{35,48}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPiston.ports[4], returnSpring.port) annotation (Line(points={{20,30},{35,14}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jPiston.ports[5], pistonLoad.port) annotation (Line(points={{20,30},{35,-10}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jPiston.ports[6], bodyNode.ports[1]) annotation (Line(points={{20,30},{80,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(bodyNode.ports[2], jBody.ports[1]) annotation (Line(points={{80,30},{120,30}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jBody.ports[2], bodyStiffness.port) annotation (Line(points={{120,30},{140,42}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jBody.ports[3], bodyDamping.port) annotation (Line(points={{120,30},{140,18}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(bodyNode.ports[3], contactPatch.port) annotation (Line(points={{80,30},{100,2}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(link.ports[2], jDisc.ports[1]) annotation (Line(points={{-55,-45},{-15,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jDisc.ports[2], discInertia.port) annotation (Line(points={{-15,-45},{0,-22}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jDisc.ports[3], brake.port) annotation (Line(points={{-15,-45},{0,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jDisc.ports[4], stribeck.port) annotation (Line(points={{-15,-45},{0,-68}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(heat.port, nodeTh.ports[1]) annotation (Line(points={{53,-80},{80,-80}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeTh.ports[2], discHeat.port) annotation (Line(points={{80,-80},{95,-62}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(nodeTh.ports[3], jConv.ports[1]) annotation (Line(points={{80,-80},{115,-80}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jConv.ports[2], convection.port) annotation (Line(points={{115,-80},{130,-68}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jConv.ports[3], ambient.port) annotation (Line(points={{115,-80},{145,-88}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(nodeTh.ports[4], jRad.ports[1]) annotation (Line(points={{80,-80},{115,-104}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jRad.ports[2], radiation.port) annotation (Line(points={{115,-104},{130,-110}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jRad.ports[3], ambient.port) annotation (Line(points={{115,-104},{145,-88}}, color={255,170,0}, arrow={Arrow.Half,Arrow.None}, arrowSize=5));
  connect(jTyre.ports[4], link.ports[1]) annotation (Line(points={{-105,-45},{-55,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(link.ports[3], jLink.ports[1]) annotation (Line(points={{-55,-45},{-55,-15}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jLink.ports[2], linkStiffness.port) annotation (Line(points={{-55,-15},{-40,-5}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jLink.ports[3], linkDamping.port) annotation (Line(points={{-55,-15},{-40,-25}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(rollingRadius.port_b, jTyre.ports[1]) annotation (Line(points={{-130,-45},{-105,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jTyre.ports[2], tyreInertia.port) annotation (Line(points={{-105,-45},{-90,-62}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(jTyre.ports[3], rolling.port) annotation (Line(points={{-105,-45},{-90,-88}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(axle, contact.ports[1]) annotation (Line(points={{-200,-45},{-170,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(contact.ports[2], rollingRadius.port_a) annotation (Line(points={{-170,-45},{-150,-45}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(contact.ports[3], tyreContact.port) annotation (Line(points={{-170,-45},{-150,-85}}, color={255,170,0}, arrow={Arrow.None,Arrow.Half}, arrowSize=5));
  connect(controller.y, current.u) annotation (Line(points={{-157,88},{-151,88},{-151,102},{-135,102},{-135,96}}, color={0,0,127}));
  connect(tyreContact.slip, controller.slip) annotation (Line(points={{-129,-85},{-124,-85},{-124,-116},{-186,-116},{-186,88},{-180,88}}, color={0,0,127}));
  connect(N, tyreContact.N) annotation (Line(points={{-200,-60},{-144,-60},{-144,-73}}, color={0,0,127}));
  connect(v, tyreContact.v) annotation (Line(points={{-200,-100},{-120,-100},{-120,-65},{-136,-65},{-136,-73}}, color={0,0,127}));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={255,245,230}, fillPattern=FillPattern.Solid),
      Text(extent={{-90,60},{90,0}}, textString="BG", textColor={255,128,0}),
      Text(extent={{-90,-10},{90,-60}}, textString="0 1 I C R", textColor={0,0,0}),
      Text(extent={{-150,140},{150,105}}, textString="%name", textColor={0,0,255})}),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-200,-120},{200,120}}),
      graphics={Line(points={{-173.6,27.8},{-173.6,32.2}}, color={0,0,0}, thickness=0.75), Line(points={{-166.4,32.2},{-166.4,27.8}}, color={0,0,0}, thickness=0.75), Line(points={{-158.84,47.41},{-162.77,49.37}}, color={0,0,0}, thickness=0.75), Line(points={{-133.6,-2.2},{-133.6,2.2}}, color={0,0,0}, thickness=0.75), Line(points={{-132.2,3.6},{-127.8,3.6}}, color={0,0,0}, thickness=0.75), Line(points={{-116.8,-2.2},{-116.8,2.2}}, color={0,0,0}, thickness=0.75), Line(points={{-108.6,-47.2},{-108.6,-42.8}}, color={0,0,0}, thickness=0.75), Line(points={{-101.74,-47.67},{-105.89,-49.12}}, color={0,0,0}, thickness=0.75), Line(points={{-101.4,-42.8},{-101.4,-47.2}}, color={0,0,0}, thickness=0.75), Line(points={{-93.6,27.8},{-93.6,32.2}}, color={0,0,0}, thickness=0.75), Line(points={{-92.84,-62.11},{-89.54,-59.19}}, color={0,0,0}, thickness=0.75), Line(points={{-86.4,32.2},{-86.4,27.8}}, color={0,0,0}, thickness=0.75), Line(points={{-78.84,47.41},{-82.77,49.37}}, color={0,0,0}, thickness=0.75), Line(points={{-78.6,85.8},{-78.6,90.2}}, color={0,0,0}, thickness=0.75), Line(points={{-71.4,90.2},{-71.4,85.8}}, color={0,0,0}, thickness=0.75), Line(points={{-71.15,86.26},{-74.79,83.79}}, color={0,0,0}, thickness=0.75), Line(points={{-59.2,107.27},{-62.83,109.75}}, color={0,0,0}, thickness=0.75), Line(points={{-57.2,-43.2},{-52.8,-43.2}}, color={0,0,0}, thickness=0.75), Line(points={{-53.22,-11.17},{-50.78,-14.83}}, color={0,0,0}, thickness=0.75), Line(points={{-50.78,-15.17},{-53.22,-18.83}}, color={0,0,0}, thickness=0.75), Line(points={{-18.6,-47.2},{-18.6,-42.8}}, color={0,0,0}, thickness=0.75), Line(points={{-11.4,-42.8},{-11.4,-47.2}}, color={0,0,0}, thickness=0.75), Line(points={{-11.19,-46.81},{-14.88,-49.22}}, color={0,0,0}, thickness=0.75), Line(points={{0.86,-24.71},{-2.83,-22.31}}, color={0,0,0}, thickness=0.75), Line(points={{16.4,27.8},{16.4,32.2}}, color={0,0,0}, thickness=0.75), Line(points={{20.61,34.17},{23.99,31.36}}, color={0,0,0}, thickness=0.75), Line(points={{23.32,27.4},{19.2,25.86}}, color={0,0,0}, thickness=0.75), Line(points={{23.6,32.2},{23.6,27.8}}, color={0,0,0}, thickness=0.75), Line(points={{24.07,28.88},{20.86,25.87}}, color={0,0,0}, thickness=0.75), Line(points={{36.43,67.54},{32.31,69.09}}, color={0,0,0}, thickness=0.75), Line(points={{81.8,32.2},{81.8,27.8}}, color={0,0,0}, thickness=0.75), Line(points={{110.79,-103.78},{113.28,-100.15}}, color={0,0,0}, thickness=0.75), Line(points={{111.4,-82.2},{111.4,-77.8}}, color={0,0,0}, thickness=0.75), Line(points={{117.14,-100.36},{119.21,-104.25}}, color={0,0,0}, thickness=0.75), Line(points={{119.05,-78.8},{117.91,-83.05}}, color={0,0,0}, thickness=0.75), Line(points={{121.96,33.74},{124.22,29.97}}, color={0,0,0}, thickness=0.75), Line(points={{124.22,30.03},{121.96,26.26}}, color={0,0,0}, thickness=0.75), Line(points={{127.51,-111.37},{129.15,-107.29}}, color={0,0,0}, thickness=0.75), Line(points={{129.97,-70.84},{127.22,-67.41}}, color={0,0,0}, thickness=0.75)}),
    Documentation(info="<html>
<p>One braked wheel of seed 001 drawn as the bond graph of &sect;4 (Fig. 5-8) with the elements of
<a href=\"modelica://LandingGear.BondGraph\">LandingGear.BondGraph</a>:</p>
<ul>
<li><b>Electrical/spool</b>: the PID output (its set point limited to
<code>slipStable</code>, the stable side of the tyre's friction peak, as in
<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>; see
<a href=\"modelica://LandingGear.Controllers.AntiSkid.SlipController\">SlipController</a>) is the current of an MSf; the torque motor GY turns
it into force on the spool 1-junction with the spool inertia I1, damping R1 and centring spring C1
(normalised stroke: I1 = 1/w_n^2, R1 = 2*zeta/w_n, C1 = 1, so the spool position, the displacement of
C1, follows the command with the second-order dynamics of seed 002 eq. 19).</li>
<li><b>Hydraulic</b>: supply bond &rarr; 1-junction with the land P-A (MR, turbulent orifice
modulated by the spool position) &rarr; 0-junction of the control port with the line
capacitance C6 &rarr; land A-T (MR) &rarr; return bond; control port &rarr; line loss R8 &rarr;
0-junction of the piston chamber with C7 &rarr; TF (piston area).</li>
<li><b>Actuator</b> (seed 001 Fig. 6): piston 1-junction with inertia I2, damping R4, return
spring C1 and an MSe for the spring preload, the back pressure and the retracted end stop. The
actuator has two points, the hydraulic side (the piston) and the contact patch: between them a
0-junction (the body force) and a 1-junction with the body stiffness C5 (C = 1/kContact, the
actuator body and disc stack) and damping R5 (dBody); the patch speed is imposed by the modulated
flow source <b>MSf1</b>:
<pre>  der(xPatch) = vPatch
  fHeld       = kContact*q5 + dBody*vPiston        (the body force if the patch stands still)
  inContact   = if pre(inContact) then fHeld &gt;= -fRelease        (closed: stays until the body pulls)
                else xPatch &gt;= gap and fHeld &gt;= 0                (open: closes on reaching the discs)
  vPatch      = if inContact then 0 else fHeld/dBody   (= vPiston + kContact/dBody*q5)
  fClamp      = if inContact then max(0, e_body) else 0</pre>
While the 1 mm gap is open the patch moves with the piston (a free, massless patch: the body
force <code>kContact*q5 + dBody*der(q5)</code> is zero, any compression q5 relaxes with
dBody/kContact, and <code>fHeld = dBody*vPatch</code>); once the patch reaches the discs it stops
(vPatch = 0) and the body is compressed by the piston, so the clamp force is the effort of the body
0-junction. The stroke needed for a clamp force F is gap + F/kContact, as in the Hunt-Crossley
contact of <a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a>, whose
nonlinear contact damping is replaced by the linear R5.
<p><b>Switching of MSf1 (hysteresis <code>fRelease</code>).</b> The patch leaves the discs when the
body would have to pull by more than <code>fRelease</code> (default 10 N); it closes again only when
it reaches the discs while moving forward. Without the band (the law <code>inContact = xPatch &gt;=
gap and fHeld &gt;= 0</code>) a patch that rests on the discs with a body force near zero (the
pressure at which the return spring holds the piston exactly at the gap, 420 kPa with the
defaults) switches on every sign change of the integration error of <code>fHeld</code>: driven
slowly across that pressure (<code>Tests.Switching.PadContactDriven</code>, 5 s, 10 physical
switches) fmpy's CVODE made 47419 switches in the first 0.5 s, and the Co-Simulation FMU with its
Jacobian kept across events 28012. With the band a resting patch switches once, and the driven case
10 times in either interface. The two conditions are one relation, one switch function, whose
thresholds the mode sets:</p>
<pre>  inContact = min(kContact*(xPatch - (if pre(inContact) then 0 else gap)),
                  fHeld - (if pre(inContact) then -fRelease else 0)) &gt;= 0</pre>
<p>(min(a, b) &ge; 0 is a &ge; 0 and b &ge; 0, the same law). A condition that only matters in the
other mode fires no events: in contact xPatch stands still within the solver's error of gap; off the
discs, while the vented piston stands on its retracted stop before the anti-skid starts, fHeld =
dBody*vPatch rests near 0, and as a relation of its own (<code>fHeld &gt;= 0</code>) it crossed zero
at every sign change of the integration error: 712 events in the first second of the wet run of the
robustness sweep (set point 0.062, fmpy's CVODE at rtol 1e-6; 1.13 s of CPU, 19 times the sweep's median),
where min(a, b) stays at kContact*(xPatch - gap), about -5e4 N. How often the former relation fired
depended on the solver's step sequence: the Co-Simulation run of AntiSkidLandingBondGraph with a
0.01 s output interval found 4 roots, and 53 when CVODE's third step after a restart was limited to
3x growth; fmpy's CVODE at rtol 1e-4 54, the 60 s ice run 2730 (CS) and 3904 (ME). With the one
relation the same runs find 1-5 roots: the four closings (one per wheel, within 1e-9 s of each other,
grouped by the solver into 1-4 roots) and the stop, over rtol 1e-4 to 1e-7, output intervals of 1 ms
to 50 ms and the points of the robustness sweep, in either interface. Error of the band: while the body pulls by less than <code>fRelease</code> the patch stays on
the discs and the piston is held by that tension (its position error is at most
<code>fRelease/kContact</code> = 0.2 &micro;m, the clamp force max(0, e_body) is 0 and exact); the
release comes later by <code>fRelease</code>/(rate of fall of the body force), 7 &micro;s in an
anti-skid release at 1.4e6 N/s; at the release the patch speed jumps from 0 to
<code>-fRelease/dBody</code> (0.5 mm/s) instead of leaving continuously. <code>fRelease = 0</code>
gives the exact law back.</p>
<p><b>Scaling.</b> The oil volumes C6, C7 hold charges of order V/beta*pScale (8e-7 m&sup3; at
20 MPa) and the spool inertia a momentum of order 1/w_n: their states get those nominals, and the
stroke, body compression and patch position the nominals gap, fScale/kContact and gap,
so that an integrator that scales its absolute tolerance by the nominal (atol = rtol*nominal)
controls the pressures and the contact force (with the unit nominal the oil charges lay below their
own absolute tolerance).</p></li>
<li><b>Disc and thermal</b>: the brake is an MR on the disc 1-junction (disc inertia I, bearing
Stribeck MR) whose resistance is mu(T)*nFaces*fClamp*rMean/sqrt(w^2 + w_eps^2); its dissipated power
enters the thermal 0-junction (MSf) with the disc heat capacity C, the convection R to the
ambient Se and, on a second 1-junction to the same Se, the radiation as a nonlinear MR
(seed 000 eq. 5.17b: Q = eps*sigma*A*(T^4 - T_amb^4), so the resistance is
1/(eps*sigma*A*(T + T_amb)*(T^2 + T_amb^2)), finite at T = T_amb); pseudo bonds T, Q.</li>
<li><b>Tyre</b>: disc and tyre are linked by the stiffness C k_rel (with a damping R); the tyre
1-junction has the inertia I3 and the rolling-resistance R5; a TF of modulus 1/R leads to the
ground 0-junction whose third bond is the tyre-runway friction (friction coeff table) and whose
first bond comes from the aircraft 1-junction.</li>
</ul>
<p>Same physics and parameters as
<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a> except the
split of the wheel inertia into disc and tyre with an elastic link, the bearing friction, the line
drawn as R-C instead of R/2-C-R/2, the constant chamber volume and the linear body damping R5
instead of the Hunt-Crossley contact damping.</p>
<p>Every 1-junction names its strong bond (<code>strongBond</code>, the causal stroke of the
20-sim drawing: the I, or the R fed by efforts), so that the effort balance is written explicitly
for the effort the junction determines (see
<a href=\"modelica://LandingGear.BondGraph.OneJunction\">OneJunction</a>).</p>
</html>"));
end BondGraphBrakeChannel;
