within LandingGear.Controllers;
package AntiSkid "Slip-ratio anti-skid controllers (seed 001, seed 000 fig. 5.21)"
  extends LandingGear.Icons.Package;

  block SlipController "Slip-ratio PID anti-skid controller with pilot-reaction delay (seed 001 §2-§4, seed 000 fig. 5.21)"
    extends LandingGear.Control.Interfaces.Block;
    parameter LandingGear.Units.SlipRatio slipSetpoint = 0.14 "slip-ratio set point (0 < . < 1)";
    parameter LandingGear.Units.SlipRatio slipMax = 1
      "largest slip the loop holds: the stable side of the tyre's friction peak (1: no limit; 0 < . <= 1)";
    final parameter LandingGear.Units.SlipRatio slipTarget = min(slipSetpoint, slipMax)
      "slip the loop holds: the set point, limited to slipMax";
    parameter LandingGear.Units.Time tTouchdown = 0 "time of touchdown";
    parameter LandingGear.Units.Time pilotDelay = 1 "pilot reaction time: control starts pilotDelay after touchdown (>= 0)";
    parameter Real kp(unit="1") = 10 "proportional gain: valve command per unit slip error (> 0)";
    parameter Boolean withI = false "= true: integral action" annotation (Evaluate=true, choices(checkBox=true));
    parameter LandingGear.Units.Time Ti = 1 "integral time (withI)" annotation (Dialog(enable=withI));
    parameter LandingGear.Units.Time Td = 0 "derivative time (0: no derivative action)";
    parameter Real uOff(unit="1") = -1 "valve command before the control starts (-1: brakes vented to return)";
    parameter Real uMax(unit="1") = 1 "command limit (servo-valve full opening)";
    LandingGear.Control.Interfaces.RealInput slip "measured slip ratio of the wheel"
      annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    LandingGear.Control.Interfaces.RealOutput y "servo-valve command, -uMax .. uMax"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Control.Interfaces.BooleanOutput active "true while the anti-skid control acts"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    parameter Real Nd(unit="1") = 10 "derivative filter: time constant Td/Nd (> 0)";
    LandingGear.Units.SlipRatio slipError "slipTarget - slip while active, else 0";
    Real I(start=0, fixed=true) "integral part (slip units)";
    Real D "derivative part (slip units)";
    Real yUnlimited "kp*(slipError + I + D) before the limit";
  protected
    Real xD(start=0, fixed=true) "state of the derivative filter (follows the slip)";
  initial equation
    assert(slipSetpoint > 0 and slipSetpoint < 1, getInstanceName() + ": slipSetpoint must be in (0, 1), got " + String(slipSetpoint));
    assert(slipMax > 0 and slipMax <= 1, getInstanceName() + ": slipMax must be in (0, 1], got " + String(slipMax));
    assert(pilotDelay >= 0, getInstanceName() + ": pilotDelay must be >= 0, got " + String(pilotDelay));
    assert(kp > 0, getInstanceName() + ": kp must be > 0, got " + String(kp));
    assert(not withI or Ti > 0, getInstanceName() + ": Ti must be > 0, got " + String(Ti));
    assert(Td >= 0, getInstanceName() + ": Td must be >= 0, got " + String(Td));
    assert(Nd > 0, getInstanceName() + ": Nd must be > 0, got " + String(Nd));
  equation
    active = time >= tTouchdown + pilotDelay;
    slipError = if active then slipTarget - slip else 0;
    if Td > 0 then
      der(xD) = (slip - xD)*Nd/Td;
      D = if active then -Nd*(slip - xD) else 0;
    else
      der(xD) = 0;
      D = 0;
    end if;
    yUnlimited = kp*(slipError + I + D);
    der(I) = if withI and active then (slipError + (y - yUnlimited)/kp)/Ti else 0;
    y = if active then min(max(yUnlimited, -uMax), uMax) else uOff;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-80,-60},{-60,-60},{-40,40},{-20,10},{0,25},{20,18},{80,20}}, color={0,0,127}, thickness=0.5),
        Line(points={{-80,20},{80,20}}, color={255,0,0}, pattern=LinePattern.Dash),
        Text(extent={{-90,90},{90,50}}, textString="slip PID", textColor={0,0,0}),
        Text(extent={{-90,-70},{90,-95}}, textString="set %slipSetpoint", textColor={0,0,0})}),
      Documentation(info="<html>
<p>Anti-skid slip controller of seed 001: \"a proportional controller, which activates the servo
valve based on the error signal between the system slip and the set point after one second of
waiting, corresponding to the pilot's reaction time\" (&sect;2), a PID in the bond-graph version
(&sect;4); the block diagram is seed 000 fig. 5.21 (SR, kp, kd, ki, I_abs).</p>
<pre>  active = time &ge; tTouchdown + pilotDelay
  e      = min(slipSetpoint, slipMax) - slip    (while active, else 0)
  y      = kp*(e + I + D) limited to &plusmn;uMax   (while active),   y = uOff before
  der(I) = (e + (y - y_unlimited)/kp)/Ti        (withI)
  D      = -Td*s/(1 + s*Td/Nd)*slip             (Td &gt; 0)</pre>
<p>A positive command opens the servo valve to the supply (more brake pressure, more slip), a
negative command vents the brake to return. Because the valve integrates its flow into the
brake volume, the proportional controller already has integral action on the pressure; the
integral part (with back-calculation anti-windup) and the derivative part (on the measured slip,
filtered with Td/Nd) are optional (<code>withI</code>, <code>Td</code>). Before activation the error is
held at zero, so the controller starts from rest. (The equations are written out here rather than
instantiating <code>Control.Components.PID</code>: with the PID block inside the wheel loop rumoca 0.10.2 failed
to initialise the model.)</p>
<p><b>Set point beyond the friction peak.</b> Past the peak of the tyre's mu-slip curve more slip
gives less friction (seed 000 &sect;5.15): the wheel's own slip dynamics are then unstable, the
wheel runs towards lock, and no set point there can be held. Linearised about a slip s0 (aircraft
speed V, normal load N, wheel inertia J, rolling radius R):</p>
<pre>  d(delta s)/dt = (R/(J*V))*(delta T_brake - N*R*mu'(s0)*delta s)</pre>
<p>the ground gives the wheel a restoring rate N*R^2*mu'(s0)/(J*V) that vanishes at the peak and
turns negative beyond it. With the servo valve integrating the command into the brake pressure, the
proportional loop is then a double integrator with a lag: seed 001's controller with the set point
0.149 on the wet runway (peak 0.131) goes into a limit cycle between slip 0.06 and 0.28 at 4 Hz for
the whole stop, the valve at its full opening half of each period (14700 CVODE steps in 10 s
against 800 when the set point is on the stable side). A real anti-skid does not hold a slip past the
peak: it detects the incipient skid (wheel deceleration, the mu-slip slope) and releases the brake
to the slip of the peak or below (seed 000 &sect;5.16, seed 001 &sect;1). Here the set point is limited
to <code>slipMax</code>, which the brake channels set to <code>slipStable</code> of their tyre's own
curve (<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>: the
controller knows the runway condition, as from the runway recognition of an adaptive anti-skid): the slip where the
slope d(mu)/d(slip) has fallen to 1 % of its value at zero slip, 0.1509 on dry, 0.1130 wet, 0.0457
snow, 0.0150 ice with the Burckhardt law, giving up 0.23 %, 0.29 %, 0.54 % and 1.0 % of the largest
friction. A limit at a fixed fraction of the peak slip is not enough: at 0.9 of it the slope on
snow is only 0.05 (the curve is low and sharp), and the loop went on oscillating across the peak
(slip mean 0.066 with the limit 0.054, 0.48 s of CPU for a 34 s stop against 0.06 s at 0.045); on
ice, whose curve has no peak but saturates at c1 (slope 2e-7 at slip 0.06), the wheel slid at slip
0.3-0.85 for most of the 60 s run. Set points on the stable side are not changed (<code>min</code>:
the published cases of seed 001, 0.08-0.15 on dry, 0.08 on wet, 0.03 on snow, are below the limits).</p>
</html>"));
  end SlipController;

  annotation (Documentation(info="<html><p>Slip-ratio anti-skid control (seed 001, seed 000 &sect;5.16).</p></html>"));
end AntiSkid;
