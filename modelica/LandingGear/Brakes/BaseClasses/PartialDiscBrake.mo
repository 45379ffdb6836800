within LandingGear.Brakes.BaseClasses;
partial model PartialDiscBrake "Multi-disc friction brake between wheel (flange_a) and axle (flange_b) with heat port"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliant;
  parameter Integer nFaces = 4 "number of rotor-stator friction faces N_m (>= 1)";
  parameter LandingGear.Units.Length rMean = 0.1 "mean friction radius (R + r)/2 of the lining (> 0)";
  parameter LandingGear.Units.FrictionCoefficient muDisc = 0.3 "disc friction coefficient at T_ref (> 0)";
  parameter LandingGear.Units.Temperature T_ref = 288.15 "temperature at which mu = muDisc";
  parameter Real fade(unit="1/K") = 0 "linear fade d(mu)/dT / muDisc (negative: friction falls with heat)";
  parameter LandingGear.Units.FrictionCoefficient muMin = 0.05 "lower bound of the faded coefficient (> 0)";
  parameter LandingGear.Units.AngularVelocity w_eps = 0
    "0: Coulomb law with a locked mode (exact stiction, events at lock and break-away); > 0: regularisation speed of a smooth Coulomb law (>= 0)";
  LandingGear.Thermal.Interfaces.HeatPort_b heatPort "disc stack: the dissipated power leaves here"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
  LandingGear.Units.Force fn "clamping (normal) force on the disc stack, >= 0";
  LandingGear.Units.FrictionCoefficient mu "temperature-dependent disc friction coefficient";
  LandingGear.Units.Torque tauMax "sliding friction torque mu*nFaces*fn*rMean";
  LandingGear.Units.AngularVelocity w_rel "relative speed der(flange_b.phi - flange_a.phi)";
  LandingGear.Units.Power lossPower "power dissipated into heat, tau*w_rel >= 0";
  LandingGear.Units.Temperature T "disc temperature (from heatPort)";
  LandingGear.Units.AngularAcceleration a_rel "relative angular acceleration der(w_rel) (exact law; 0 with w_eps > 0)";
  Boolean locked "rotor and stator discs stick (w_eps = 0): w_rel is held, tau is the holding torque";
  Integer dir "sliding direction of the exact law: +1 (w_rel > 0), -1 (w_rel < 0), 0 while locked or not yet moving";
  Real sa(unit="1") "mode curve parameter: holding torque [N.m] while locked, relative acceleration [rad/s2] while sliding";
protected
  final parameter Boolean exact = not w_eps > 0 "the Coulomb law with a locked mode (w_eps = 0)"
    annotation (Evaluate=true);
  // the mode conditions as Boolean variables read by the when-condition and its body (as in
  // Mechanical.Rotational.BaseClasses.PartialFriction): the body sees the condition that fired it
  Boolean breakForward "locked and the holding torque above +tauMax";
  Boolean breakBackward "locked and the holding torque below -tauMax";
  Boolean armed "sliding, and w_rel has been on the side of dir since the mode began";
  Boolean sticks "sliding and armed, and w_rel crosses zero against the sliding direction";
  Boolean turnsBack "sliding, not yet armed (w_rel still at its locked value), and accelerating against dir";
  Boolean arms "sliding, not yet armed, and w_rel reaches the side of dir (or, with no direction yet, leaves zero)";
  constant LandingGear.Units.Torque unitTorque = 1 "1 N.m";
  constant LandingGear.Units.AngularAcceleration unitAngularAcceleration = 1 "1 rad/s2";
  parameter LandingGear.Units.Time t_check = 1e-9 "time of the start-up break-away check";
initial equation
  assert(nFaces >= 1, getInstanceName() + ": nFaces must be >= 1, got " + String(nFaces));
  assert(rMean > 0, getInstanceName() + ": rMean must be > 0, got " + String(rMean));
  assert(muDisc > 0, getInstanceName() + ": muDisc must be > 0, got " + String(muDisc));
  assert(muMin > 0, getInstanceName() + ": muMin must be > 0, got " + String(muMin));
  assert(w_eps >= 0, getInstanceName() + ": w_eps must be >= 0, got " + String(w_eps));
  // exact law: a clamped disc stack at rest starts locked; a free one (tauMax = 0) or a turning
  // one slides (a free wheel at rest gets its direction when it starts to turn)
  if exact then
    pre(locked) = not (w_rel > 0 or w_rel < 0) and tauMax > 0;
    pre(dir) = if w_rel > 0 then 1 elseif w_rel < 0 then -1 else 0;
    pre(armed) = w_rel > 0 or w_rel < 0;
  end if;
equation
  w_rel = der(phi_rel);
  T = heatPort.T;
  mu = noEvent(max(muMin, muDisc*(1 + fade*(T - T_ref))));
  tauMax = mu*nFaces*fn*rMean;
  if exact then
    // locked: the discs do not turn against each other and tau is whatever holds them; sliding:
    // the Coulomb torque tauMax against the sliding direction (seed 000 eq. 5.19, seed 002 eq. 22)
    a_rel = der(w_rel);
    a_rel = if locked then 0 else sa*unitAngularAcceleration;
    tau = if locked then sa*unitTorque else tauMax*dir;
    // each zero-crossing function matters in one mode only and is a constant away from zero in the
    // others (no event while the wheel slides from a comparison of its acceleration with tauMax,
    // none from the sign of a_rel while it turns)
    breakForward = pre(locked) and (if pre(locked) then sa*unitTorque - tauMax else -unitTorque) > 0;
    breakBackward = pre(locked) and (if pre(locked) then sa*unitTorque + tauMax else unitTorque) < 0;
    sticks = not pre(locked) and pre(armed) and (pre(dir) > 0 and w_rel < 0 or pre(dir) < 0 and w_rel > 0);
    turnsBack = not pre(locked) and not pre(armed) and pre(dir) <> 0
      and (if pre(locked) or pre(armed) or pre(dir) == 0 then unitAngularAcceleration else pre(dir)*a_rel) < 0;
    arms = not pre(locked) and not pre(armed) and (pre(dir) >= 0 and w_rel > 0 or pre(dir) <= 0 and w_rel < 0);
    when {breakForward, breakBackward, sticks, turnsBack, arms, time >= t_check} then
      locked = if pre(locked) then not (breakForward or breakBackward) else sticks or turnsBack;
      dir = if pre(locked) then (if breakForward then 1 elseif breakBackward then -1 else 0)
            elseif sticks or turnsBack then 0 elseif arms then (if w_rel > 0 then 1 else -1) else pre(dir);
      armed = not pre(locked) and not (sticks or turnsBack) and (pre(armed) or arms);
    end when;
  else
    // regularised law: no modes, no events, no relative acceleration
    tau = tauMax*w_rel/sqrt(w_rel*w_rel + w_eps*w_eps);
    a_rel = 0;
    sa = 0;
    breakForward = false;
    breakBackward = false;
    sticks = false;
    turnsBack = false;
    arms = false;
    locked = false;
    dir = 0;
    armed = false;
  end if;
  lossPower = if locked then 0 else tau*w_rel;
  heatPort.Q_flow = -lossPower;
  annotation (Documentation(info="<html>
<p>Common part of the disc brakes: a Coulomb friction torque between the rotor discs (keyed to the
wheel, <code>flange_a</code>) and the stator discs (keyed to the axle, <code>flange_b</code>),
<code>w_rel = der(flange_b.phi - flange_a.phi)</code>, <code>tau</code> acting on <code>flange_b</code>:</p>
<pre>  tauMax = mu(T)*nFaces*fn*rMean                    (seed 000 eq. 5.19, seed 002 eq. 22)
  mu(T)  = max(muMin, muDisc*(1 + fade*(T - T_ref))) (temperature-dependent friction, seed 001 &sect;2, &sect;4)
  heatPort.Q_flow = -tau*w_rel                       (all the friction power goes to the heat sink)</pre>
<p><b>Friction law, w_eps = 0 (default): Coulomb law with a locked mode.</b> The seeds give the
sliding torque only; at rest the discs stick and carry whatever torque holds them, up to the same
limit (no separate static coefficient):</p>
<pre>  sliding (dir = &plusmn;1):  tau = tauMax*dir                 w_rel has the sign of dir
  locked  (dir = 0):      a_rel = der(w_rel) = 0,  tau = sa   the holding torque, |sa| &le; tauMax
  lock:        w_rel crosses zero against dir (the wheel decelerated through rest)
  break-away:  |sa| &gt; tauMax; sliding starts in the direction of sa</pre>
<p>The mode logic is that of
<a href=\"modelica://LandingGear.Mechanical.Rotational.BaseClasses.PartialFriction\">PartialFriction</a>
(one curve parameter <code>sa</code>: holding torque while locked, relative acceleration while
sliding, so the equation structure does not change; the holding torque comes from the rest of the
system, e.g. the tyre torque on the wheel inertia). It has no error of its own: a locked wheel
does not turn (the former regularised law made it creep at
<code>w_eps*|tau|/tauMax</code>) and a sliding one gets the full Coulomb torque. Each lock and each
break-away is one event. There is no chattering: a held wheel leaves the locked mode only when
the load exceeds tauMax, and after a break-away the wheel has to turn past zero in its sliding
direction (the event <code>arms</code>) before a zero crossing of <code>w_rel</code> can lock it
again; a wheel that accelerates back before that is locked again at once (<code>turnsBack</code>).
A locked wheel under a large clamping force therefore fires no event at all while it is held.
Each zero-crossing function matters in one mode and is a constant away from zero in the other
(no events from the sliding acceleration). The locked speed is the value of <code>w_rel</code>
at the located zero crossing (zero within the event tolerance; it is not reset).</p>
<p>Start: a clamped disc stack (<code>tauMax &gt; 0</code>) at <code>w_rel = 0</code> starts
locked, a time event at <code>t_check</code> = 1 ns checks the break-away of a load present from
t = 0; a free one (a wheel spun up at touchdown before the brake closes) slides with no direction
and takes the direction in which it starts to turn.</p>
<p><b>w_eps &gt; 0: regularised Coulomb law</b> (a structural choice, evaluated at translation):</p>
<pre>  tau = tauMax*w_rel/sqrt(w_rel^2 + w_eps^2)</pre>
<p>with no modes and no events. Its error: the torque is below tauMax by the factor
<code>|w_rel|/sqrt(w_rel^2 + w_eps^2)</code> (1 - 1e-6 at w_rel = 700*w_eps), and a wheel that
should be held creeps at <code>w_rel = w_eps*tau/sqrt(tauMax^2 - tau^2)</code>, about
<code>w_eps*tau/tauMax</code>. Near a locked wheel the law is a near-kink of width w_eps with the
stiffness <code>tauMax/w_eps</code>: a braked wheel passing through lock forced CVODE to steps of a
few microseconds (PilotBrakingLanding, 4003 steps with the regularised law, 2466 with the exact
one). It suits a wheel that does not lock (AntiSkidBrakeChannel under anti-skid control, w_eps =
0.05) or a model that wants no events (GearWalkBraking, w_eps = 0.5).</p>
<p>Extensions define the clamping force <code>fn</code>. Tests: <code>Tests.Brakes.BrakeLockBreakaway</code>
(time to lock J*w0/(tauMax - tau), held torque, break-away time, speed after it, energy) and
<code>Tests.Brakes.BrakeHeldAtRest</code> (held under an oscillating load with no event), checked by
<code>tests/test_brakes.py</code>.</p>
</html>"));
end PartialDiscBrake;
