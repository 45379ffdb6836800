within LandingGear.Controllers;
block PilotBraking "Pilot braking without anti-skid: pedal pressure after a reaction delay, released on a felt skid and reapplied (seed 000 5.16)"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Time tTouchdown = 0 "time of touchdown";
  parameter LandingGear.Units.Time reactionDelay = 1 "pilot reaction time from touchdown to the first pedal input (>= 0)";
  parameter LandingGear.Units.Pressure pMax = 2.07e7 "largest brake pressure the pedals command (> 0)";
  parameter Real applyRate(unit="Pa/s") = 1e7 "rate at which the pilot builds up the pressure (> 0)";
  parameter LandingGear.Units.Time tauApply = 0.1 "time constant of the approach to pMax (> 0)";
  parameter LandingGear.Units.SlipRatio skidSlip = 0.5 "slip at which the pilot feels the wheel skid, in (0, 1)";
  parameter LandingGear.Units.Time perceptionDelay = 0.3 "time from the skid to the pedal release (>= 0)";
  parameter Real releaseFraction(unit="1") = 0.5 "the pilot releases down to this fraction of the pressure at release, in [0, 1)";
  parameter Real releaseRate(unit="Pa/s") = 1e8 "rate of the pedal release (> 0)";
  LandingGear.Control.Interfaces.RealInput slip "slip ratio of the wheel (what the pilot feels as a skid)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput y(unit="Pa") "brake pressure commanded by the pedals"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  LandingGear.Control.Interfaces.BooleanOutput braking "true once the pilot brakes"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  LandingGear.Units.Pressure p(start=0, fixed=true) "pedal pressure";
  Integer phase(start=0, fixed=true) "0 applying, 1 skid felt (still applying), 2 releasing";
  discrete LandingGear.Units.Time tSkid(start=0, fixed=true) "time the skid was felt";
  discrete LandingGear.Units.Pressure pLow(start=0, fixed=true) "pressure the pilot releases to";
  Integer releases(start=0, fixed=true) "number of pedal releases";
initial equation
  assert(reactionDelay >= 0, getInstanceName() + ": reactionDelay must be >= 0, got " + String(reactionDelay));
  assert(pMax > 0, getInstanceName() + ": pMax must be > 0, got " + String(pMax));
  assert(applyRate > 0, getInstanceName() + ": applyRate must be > 0, got " + String(applyRate));
  assert(tauApply > 0, getInstanceName() + ": tauApply must be > 0, got " + String(tauApply));
  assert(skidSlip > 0 and skidSlip < 1, getInstanceName() + ": skidSlip must be in (0, 1), got " + String(skidSlip));
  assert(perceptionDelay >= 0, getInstanceName() + ": perceptionDelay must be >= 0, got " + String(perceptionDelay));
  assert(releaseFraction >= 0 and releaseFraction < 1, getInstanceName() + ": releaseFraction must be in [0, 1), got " + String(releaseFraction));
  assert(releaseRate > 0, getInstanceName() + ": releaseRate must be > 0, got " + String(releaseRate));
equation
  braking = time >= tTouchdown + reactionDelay;
  when braking and pre(phase) == 0 and slip > skidSlip then
    phase = 1;
    tSkid = time;
    pLow = pre(pLow);
    releases = pre(releases);
  elsewhen pre(phase) == 1 and time >= pre(tSkid) + perceptionDelay then
    phase = 2;
    tSkid = pre(tSkid);
    pLow = releaseFraction*p;
    releases = pre(releases) + 1;
  elsewhen pre(phase) == 2 and p <= pre(pLow) then
    phase = 0;
    tSkid = pre(tSkid);
    pLow = pre(pLow);
    releases = pre(releases);
  end when;
  der(p) = if not braking then 0 elseif phase == 2 then -releaseRate
    else noEvent(min(applyRate, (pMax - p)/tauApply));
  y = p;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-50,-60},{-20,40},{-10,40},{-4,0},{16,50},{24,50},{30,10},{50,55},{80,55}}, color={0,0,127}, thickness=0.5),
      Ellipse(extent={{-70,90},{-50,70}}, lineColor={0,0,0}, fillColor={255,213,170}, fillPattern=FillPattern.Solid),
      Text(extent={{-40,90},{90,60}}, textString="pilot", textColor={0,0,0})}),
    Documentation(info="<html>
<p>A pilot braking with the pedals and no anti-skid, the comparison case of seed 000 &sect;5.16
(a well trained pilot reaches a braking efficiency of 50-60 %, eq. 5.28):</p>
<ul>
<li>the pedals are pressed <code>reactionDelay</code> after touchdown; the pressure then rises at
<code>applyRate</code> and approaches <code>pMax</code> with the time constant <code>tauApply</code>:
<code>dp/dt = min(applyRate, (pMax - p)/tauApply)</code>;</li>
<li>when the slip exceeds <code>skidSlip</code> the pilot feels the skid (phase 1) and, after
<code>perceptionDelay</code>, releases the pedals at <code>releaseRate</code> (phase 2) down to
<code>releaseFraction</code> of the pressure at the moment of release;</li>
<li>then presses again (phase 0) at <code>applyRate</code>, which is the typical modulation of a
trained pilot: the wheel is let lock, felt, released and reapplied.</li>
</ul>
<p>The output is the brake pressure; the pedal-to-brake valve is taken as ideal. Hand check of the
test: from rest, braking from 1 s at 1e7 Pa/s: p = 5e6 Pa at 1.5 s; a skid felt at 1.8 s gives a
release at 2.1 s from p(2.1) = 1.1e7 Pa down to 5.5e6 Pa, reached 0.055 s later at 1e8 Pa/s.
Invalid parameters are rejected at initialization.</p>
</html>"));
end PilotBraking;
