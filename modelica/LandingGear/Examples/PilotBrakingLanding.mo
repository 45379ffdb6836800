within LandingGear.Examples;
model PilotBrakingLanding "Seed 000 5.16: the landing run of AntiSkidLanding braked by a pilot without anti-skid, with its braking efficiency (eq. 5.28)"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Mass aircraftMass = 13500 "landing mass (seed 001: 13,500 kg)";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition";
  parameter LandingGear.Units.Velocity touchdownSpeed = 61.7 "ground speed at touchdown";
  parameter LandingGear.Units.Velocity stopSpeed = 15/3.6 "stop condition (seed 001: 15 km/h)";
  parameter Boolean terminateAtStop = true "true: the run ends by terminate() below stopSpeed; false: no terminate(), the output stopped turns true instead (for importers that treat terminate() as an error)";
  output Boolean stopped "the aircraft is below stopSpeed: the run is over (the summary outputs hold their values)";
  parameter LandingGear.Units.Pressure pedalPressureMax = 2.07e7 "largest pressure of the pedals (the 3000 psi supply)";
  parameter LandingGear.Units.Time reactionDelay = 1 "pilot reaction time after touchdown";
  parameter LandingGear.Units.Time perceptionDelay = 0.3 "time from the skid to the pedal release";
  parameter Real releaseFraction(unit="1") = 0.5 "the pilot releases to this fraction of the pressure";
  parameter AntiSkidData data "open parameters of the seed 001 aircraft (see AntiSkidData)"
    annotation (Placement(transformation(extent={{-96,-96},{-84,-84}})));
  output Real brakingEfficiency(unit="1") "braking efficiency of seed 000 eq. 5.28 while the pilot brakes";
  output LandingGear.Units.Time stopTime "time from touchdown to 15 km/h";
  output LandingGear.Units.Distance stopDistance "distance from touchdown to 15 km/h";
  output Integer pedalReleases "number of pedal releases (wheel skids felt and answered)";
  output LandingGear.Units.Velocity aircraftSpeed "aircraft ground speed";
  output LandingGear.Units.Velocity wheelSpeed "wheel circumferential speed";
  output LandingGear.Units.SlipRatio slip "slip ratio of the wheel";
  output LandingGear.Units.Pressure brakePressure "brake pressure commanded by the pedals";
  LandingGear.Airframe.Longitudinal.Aircraft aircraft(M=aircraftMass/4, v_start=touchdownSpeed,
    S=data.wingArea/4, CL=data.CL, CD=data.CD, rho=data.rho, nWheels=1, vStop=stopSpeed)
    "a quarter of the aircraft per braked wheel (the four wheels brake alike)"
    annotation (Placement(transformation(extent={{-40,-80},{-20,-60}})));
  LandingGear.Controllers.PilotBraking pilot(reactionDelay=reactionDelay, pMax=pedalPressureMax,
    perceptionDelay=perceptionDelay, releaseFraction=releaseFraction) "pilot on the pedals, no anti-skid"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  LandingGear.Brakes.MultiDiscBrake brake(nFaces=data.nFaces, rMean=data.rMean, muDisc=data.muDisc, fade=data.fade,
    T_ref=data.T_amb, APiston=data.APiston, P0=data.F0/data.APiston) "disc brake"
    annotation (Placement(transformation(origin={40,0}, extent={{10,-10},{-10,10}})));
  LandingGear.Brakes.HeatSink heatSink(m=data.mSink, cv=data.cv, H=data.H, ADisc=data.ADisc, eps=data.eps,
    T_amb=data.T_amb, T_start=data.T_amb) "disc stack heat sink"
    annotation (Placement(transformation(origin={40,-40}, extent={{-10,-10},{10,10}})));
  LandingGear.Mechanical.Rotational.Components.Fixed stator "stator discs keyed to the axle"
    annotation (Placement(transformation(origin={10,0}, extent={{-10,-10},{10,10}})));
  LandingGear.Tyres.WheelContact wheel(runway=runway, R=data.R, J=data.J, muRoll=data.muRoll) "tyre on the runway"
    annotation (Placement(transformation(origin={72,0}, extent={{-10,-10},{10,10}})));
  LandingGear.Controllers.BrakingEfficiency efficiency "eq. 5.28; TM and TMmax fed by equations"
    annotation (Placement(transformation(origin={-30,20}, extent={{-10,-10},{10,10}})));
  Boolean running "aircraft still above the stop speed";
  LandingGear.Units.Time tRun(start=0, fixed=true) "time run while above the stop speed";
  LandingGear.Units.Distance sRun(start=0, fixed=true) "distance run while above the stop speed";
protected
  parameter LandingGear.Units.SlipRatio slipPeak = if wheel.curve.c3 > 0 then min(1.0, log(wheel.curve.c1*wheel.curve.c2/wheel.curve.c3)/wheel.curve.c2) else 1.0
    "slip of the Burckhardt friction peak";
  parameter LandingGear.Units.FrictionCoefficient muPeak = wheel.curve.scale*(wheel.curve.c1*(1 - exp(-wheel.curve.c2*slipPeak)) - wheel.curve.c3*slipPeak)
    "peak mu_max of the friction law (eq. 5.23a)";
initial equation
  assert(aircraftMass > 0, getInstanceName() + ": aircraftMass must be > 0, got " + String(aircraftMass));
  assert(touchdownSpeed > stopSpeed, getInstanceName() + ": touchdownSpeed must be > stopSpeed, got " + String(touchdownSpeed));
equation
  running = aircraft.v > stopSpeed;
  der(tRun) = if running then 1 else 0;
  der(sRun) = if running then aircraft.v else 0;
  efficiency.TM = wheel.Fx;
  efficiency.TMmax = muPeak*wheel.N;
  brakingEfficiency = efficiency.eta;
  stopTime = tRun;
  stopDistance = sRun;
  pedalReleases = pilot.releases;
  aircraftSpeed = aircraft.v;
  wheelSpeed = wheel.wheelSpeed;
  slip = wheel.slip;
  brakePressure = pilot.y;
  connect(wheel.axle, aircraft.flange) annotation (Line(points={{82,6},{92,6},{92,-90},{-50,-90},{-50,-70},{-40,-70}}, color={0,127,0}));
  connect(aircraft.normalForce, wheel.N) annotation (Line(points={{-19,-64},{72,-64},{72,-12}}, color={0,0,127}));
  connect(wheel.slip, pilot.slip) annotation (Line(points={{83,-6},{88,-6},{88,80},{-90,80},{-90,50},{-82,50}}, color={0,0,127}));
  connect(pilot.y, brake.p) annotation (Line(points={{-59,50},{40,50},{40,12}}, color={0,0,127}));
  connect(pilot.braking, efficiency.braking) annotation (Line(points={{-59,44},{-54,44},{-54,0},{-30,0},{-30,8}}, color={255,0,255}));
  connect(wheel.flange, brake.flange_a) annotation (Line(points={{72,0},{50,0}}, color={0,0,0}));
  connect(brake.flange_b, stator.flange) annotation (Line(points={{30,0},{10,0}}, color={0,0,0}));
  connect(brake.heatPort, heatSink.port) annotation (Line(points={{40,-10},{40,-30}}, color={191,0,0}));
  stopped = not running;
  when not running and terminateAtStop then
    terminate("aircraft below the stop speed (seed 001: 15 km/h)");
  end when;
  annotation (experiment(StopTime=60, Interval=0.01, Tolerance=1e-6),
    Diagram(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Text(extent={{-60,98},{60,88}}, textString="Seed 000 5.16: pilot braking, no anti-skid (one of four wheels)")}),
    Documentation(info="<html>
<p>The comparison case of seed 000 &sect;5.16: the landing run of
<a href=\"modelica://LandingGear.Examples.AntiSkidLanding\">AntiSkidLanding</a> (the seed 001
business jet, 13.5 t at 61.7 m/s, same aircraft, tyre and brake data from
<a href=\"modelica://LandingGear.Examples.AntiSkidData\">AntiSkidData</a>) braked by a pilot with
the pedals and no anti-skid
(<a href=\"modelica://LandingGear.Controllers.PilotBraking\">PilotBraking</a>): pedals 1 s after
touchdown, pressure built up at 1e7 Pa/s towards the 3000 psi supply, released to half when the
pilot feels the wheel skid (slip above 0.5) 0.3 s later, and reapplied. The four main wheels brake
alike, so the model carries one wheel and a quarter of the aircraft (mass, wing area, one wheel
sharing the main-gear load). The pedal pressure acts on the brake pistons directly (ideal metering
valve, no line dynamics). With <code>terminateAtStop = false</code> the model does not call terminate(): the output <code>stopped</code> turns true when the speed falls below <code>stopSpeed</code> and the simulation goes on to the stop time, for importers that treat terminate() as an error (some co-simulation masters; OpenModelica releases before late 2026, which turn terminate() in FMUs into fmi2Error).</p>
<p>Output <code>brakingEfficiency</code>: eq. 5.28, the integral of the tyre braking force over the
integral of mu_max*N while the pilot brakes
(<a href=\"modelica://LandingGear.Controllers.BrakingEfficiency\">BrakingEfficiency</a>), to be
compared with the 50-60 % the seed gives for a well trained pilot and with the
<code>brakingEfficiency</code> of AntiSkidLanding (about 90 % in the seed for a modern anti-skid).
Also <code>stopTime</code>, <code>stopDistance</code>, <code>pedalReleases</code> and the time
histories of speed, wheel speed, slip and brake pressure. The run ends at 15 km/h.</p>
</html>"));
end PilotBrakingLanding;
