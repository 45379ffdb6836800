within LandingGear;
package Retraction "Landing-gear extension and retraction (seed 000 §5.3): gear leg with its actuator linkage, gravity and drag loads, uplock and downlock"
  extends LandingGear.Icons.Package;

  model Leg "Gear leg pivoting on the airframe, moved by an actuator between an airframe anchor and the leg (seed 000 §5.3, fig. 5.6)"
    parameter LandingGear.Units.Mass m = 150 "mass of the moving gear (leg, wheels, brakes), > 0";
    parameter LandingGear.Units.Length lcg = 1.0 "distance from the pivot to the centre of gravity (> 0)";
    parameter LandingGear.Units.Inertia J = 180 "inertia of the moving gear about the pivot (> 0)";
    parameter LandingGear.Units.Length ax = -0.6 "anchor of the actuator on the airframe, forward coordinate from the pivot";
    parameter LandingGear.Units.Length ay = -0.1 "anchor of the actuator on the airframe, upward coordinate from the pivot";
    parameter LandingGear.Units.Length b = 0.3 "distance from the pivot to the actuator attachment on the leg (> 0)";
    parameter LandingGear.Units.Angle gamma = 0 "angle of the attachment ahead of the leg axis";
    parameter LandingGear.Units.Area CdA = 0.4 "drag area of the extended gear normal to the flow (>= 0)";
    parameter LandingGear.Units.Length lcp = 1.2 "distance from the pivot to the centre of pressure (>= 0)";
    parameter LandingGear.Units.Density rho = 1.225 "air density (> 0)";
    parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
    parameter LandingGear.Units.Angle phi_start = 0 "leg angle at t = 0 (0: extended, down)";
    LandingGear.Mechanical.Rotational.Interfaces.Flange_a pivot "leg pivot on the airframe (for the uplock and downlock)"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Mechanical.Translational.Interfaces.Flange_b rod "actuator end on the leg: s = actuator length L(phi), f = actuator force along it"
      annotation (Placement(transformation(extent={{90,50},{110,70}})));
    LandingGear.Control.Interfaces.RealInput airspeed(unit="m/s") "true airspeed"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Control.Interfaces.RealOutput angle(unit="rad") "leg angle (0 down, positive towards retracted)"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    LandingGear.Units.Angle phi(start=phi_start, fixed=true) "leg angle";
    LandingGear.Units.AngularVelocity w(start=0, fixed=true) "leg angular speed";
    LandingGear.Units.Length L "actuator length |B - A|";
    LandingGear.Units.Length h "lever arm dL/dphi of the actuator force about the pivot";
    LandingGear.Units.Torque tauActuator "moment of the actuator force about the pivot";
    LandingGear.Units.Torque tauGravity "moment of gravity about the pivot (negative: towards extension)";
    LandingGear.Units.Torque tauDrag "moment of the aerodynamic drag about the pivot";
    LandingGear.Units.Energy potentialEnergy "m*g*lcg*(1 - cos(phi)) above the extended position";
  protected
    LandingGear.Units.Length Bx "attachment on the leg, forward";
    LandingGear.Units.Length By "attachment on the leg, up";
  initial equation
    assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
    assert(lcg > 0, getInstanceName() + ": lcg must be > 0, got " + String(lcg));
    assert(J >= m*lcg*lcg, getInstanceName() + ": J must be >= m*lcg^2 = " + String(m*lcg*lcg) + ", got " + String(J));
    assert(b > 0, getInstanceName() + ": b must be > 0, got " + String(b));
    assert(CdA >= 0, getInstanceName() + ": CdA must be >= 0, got " + String(CdA));
    assert(lcp >= 0, getInstanceName() + ": lcp must be >= 0, got " + String(lcp));
    assert(rho > 0, getInstanceName() + ": rho must be > 0, got " + String(rho));
    assert(ax*ax + ay*ay > b*b, getInstanceName() + ": the anchor must lie outside the circle of the attachment, got |A| = " + String(sqrt(ax*ax + ay*ay)) + " <= b = " + String(b));
  equation
    pivot.phi = phi;
    angle = phi;
    w = der(phi);
    // the attachment B turns with the leg about the pivot; the actuator is the bar A-B of variable length
    Bx = b*sin(phi + gamma);
    By = -b*cos(phi + gamma);
    L = sqrt((Bx - ax)^2 + (By - ay)^2);
    h = b*(-ax*cos(phi + gamma) - ay*sin(phi + gamma))/L;
    rod.s = L;
    tauActuator = rod.f*h;  // virtual work: F*dL = tau*dphi
    tauGravity = -m*g*lcg*sin(phi);
    tauDrag = -0.5*rho*airspeed^2*CdA*lcp*cos(phi)*abs(cos(phi));
    potentialEnergy = m*g*lcg*(1 - cos(phi));
    J*der(w) = tauActuator + tauGravity + tauDrag + pivot.tau;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Rectangle(extent={{-100,20},{100,10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Backward),
        Line(points={{0,0},{0,-70}}, color={0,0,0}, thickness=2),
        Ellipse(extent={{-20,-60},{20,-100}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
        Line(points={{-60,10},{0,-30}}, color={0,0,255}, thickness=1),
        Line(points={{0,-30},{60,-30},{60,60},{90,60}}, color={0,127,0}, pattern=LinePattern.Dash),
        Text(extent={{-150,70},{150,30}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>The gear leg of seed 000 &sect;5.3: a rigid leg pivoting on the airframe, hanging down when
extended (phi = 0) and retracting forward (phi &gt; 0), moved by an actuator between an anchor A on
the airframe and an attachment B on the leg. Airframe, leg and actuator form the linkage of fig. 5.6
(the actuator is its bar of variable length), a one-degree-of-freedom transmission:</p>
<pre>  B = b*(sin(phi + gamma), -cos(phi + gamma)),   A = (ax, ay)   (x forward, y up, pivot at 0)
  L(phi) = |B - A|,   h(phi) = dL/dphi = b*(-ax*cos(phi + gamma) - ay*sin(phi + gamma))/L
  J*dw/dt = F*h - m*g*lcg*sin(phi) - q*CdA*lcp*cos(phi)*|cos(phi)| + tau_locks</pre>
<p>F is the actuator force along A-B (the flange <code>rod</code>: s = L, f = F); the seed's load-stroke
diagram (fig. 5.7) follows from F = tau/h. Gravity and the drag of the extended gear (q = rho*V^2/2 on the
projected area CdA*cos(phi), at the centre of pressure lcp) both act towards extension, as the notes ask of
a good design, so that the gear can extend with no hydraulic power. With the defaults (A = (-0.6, -0.1) m,
b = 0.3 m) L = 0.63246, 0.81984, 0.90554 m and h = 0.28460, 0.18112, 0.03313 m at 0, 45 and 90&deg;: the
actuator approaches its dead centre (h = 0 at 99.5&deg;) at full retraction.</p>
<p>Invalid mass, inertia (below that of the mass at lcg), geometry or drag data are rejected at initialization.</p>
</html>"));
  end Leg;

  model Latch "Uplock or downlock: captures the leg within a tolerance of its lock angle, holds it until released (seed 000 §5.3)"
    parameter LandingGear.Units.Angle phiLock = 0 "lock angle of the leg";
    parameter LandingGear.Units.Angle tolerance = 0.0349065850 "capture tolerance: the latch closes within +-tolerance of phiLock (2 deg), > 0";
    parameter LandingGear.Units.RotationalSpringConstant c = 1e7 "stiffness of the closed latch (> 0)";
    parameter LandingGear.Units.RotationalDampingConstant d = 1e5 "damping of the closed latch (>= 0)";
    parameter Boolean startLocked = false "latch closed at t = 0";
    LandingGear.Mechanical.Rotational.Interfaces.Flange_b flange "to the leg pivot"
      annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    LandingGear.Control.Interfaces.BooleanInput release "release command (true: open and stay open)"
      annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    LandingGear.Control.Interfaces.BooleanOutput locked "latch closed"
      annotation (Placement(transformation(origin={0,-110}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Units.Angle phi "leg angle";
    LandingGear.Units.Torque tau "torque of the latch on the leg";
    Boolean inReach "leg within the capture tolerance";
    Boolean closed(start=startLocked, fixed=true) "state of the latch";
  initial equation
    assert(tolerance > 0, getInstanceName() + ": tolerance must be > 0, got " + String(tolerance));
    assert(c > 0, getInstanceName() + ": c must be > 0, got " + String(c));
    assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
  equation
    phi = flange.phi;
    inReach = abs(phi - phiLock) < tolerance;
    // closed keeps pre(closed) (from start = startLocked) unless a branch fires at the solution of
    // the event: a release command that passes through true while the initial event settles does
    // not open it (MLS 8.3.5.1, Tests.Hybrid.LatchAtStart)
    when release then
      closed = false;
    elsewhen not release and inReach then
      closed = true;
    end when;
    locked = closed;
    tau = if closed then -c*(phi - phiLock) - d*der(phi) else 0;
    flange.tau = -tau;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Rectangle(extent={{-80,60},{40,-60}}, lineColor={0,0,0}, fillColor={230,230,230}, fillPattern=FillPattern.Solid),
        Polygon(points={{40,20},{90,0},{40,-20},{40,20}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
        Line(points={{-60,30},{20,30},{20,-30},{-60,-30}}, color={0,0,0}, thickness=1),
        Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>A hybrid latch for the gear (seed 000 &sect;5.3: &laquo;in both extracted and retracted
configurations the mechanism must be blocked, downlock and uplock respectively&raquo;). While the
release command is false and the leg comes within <code>tolerance</code> of <code>phiLock</code>,
the latch closes and holds the leg with a stiff spring and damper about phiLock; a true release
command opens it at once and keeps it open. <code>locked</code> reports the state. Invalid
parameters are rejected at initialization.</p>
</html>"));
  end Latch;


  block GearSelector "Gear lever logic: selector valve command and lock releases from the lever and the locks, free-fall (emergency) extension"
    extends LandingGear.Control.Interfaces.Block;
    LandingGear.Control.Interfaces.BooleanInput gearDown "gear lever down (false: up)"
      annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    LandingGear.Control.Interfaces.BooleanInput freeFall "emergency extension: selector to neutral, uplock released, no hydraulic power"
      annotation (Placement(transformation(extent={{-140,0},{-100,40}})));
    LandingGear.Control.Interfaces.BooleanInput upLocked "uplock closed"
      annotation (Placement(transformation(extent={{-140,-40},{-100,0}})));
    LandingGear.Control.Interfaces.BooleanInput downLocked "downlock closed"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Control.Interfaces.RealOutput u(unit="1") "selector command: 1 up, 0 neutral, -1 down"
      annotation (Placement(transformation(extent={{100,50},{120,70}})));
    LandingGear.Control.Interfaces.BooleanOutput releaseUplock "release command of the uplock"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Control.Interfaces.BooleanOutput releaseDownlock "release command of the downlock"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  equation
    // lever up: downlock released, selector up until the uplock holds the gear, then neutral;
    // lever down: uplock released, selector down until the downlock holds it, then neutral;
    // free fall: uplock released, selector neutral (float), gravity and drag extend the gear
    u = if freeFall then 0 elseif gearDown then (if downLocked then 0 else -1) else (if upLocked then 0 else 1);
    releaseUplock = freeFall or gearDown;
    releaseDownlock = not (freeFall or gearDown);
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Rectangle(extent={{-20,70},{20,-70}}, lineColor={0,0,0}, fillColor={230,230,230}, fillPattern=FillPattern.Solid),
        Line(points={{0,0},{40,50}}, color={0,0,0}, thickness=2),
        Ellipse(extent={{30,60},{50,40}}, lineColor={0,0,0}, fillColor={255,0,0}, fillPattern=FillPattern.Solid),
        Text(extent={{-90,-72},{90,-96}}, textString="UP/DN", textColor={0,0,0})}),
      Documentation(info="<html>
<p>The sequencing of a gear extension/retraction circuit (seed 000 &sect;5.3): the lever selects up or
down; the selector valve (<a href=\"modelica://LandingGear.Hydraulic.Components.SelectorValve\">Hydraulic.Components.SelectorValve</a>)
is driven until the lock of the selected position (<a href=\"modelica://LandingGear.Retraction.Latch\">Latch</a>)
holds the gear, then returns to neutral, where the lines are depressurised and the locks carry the gear.
The lock of the other position is released while that position is not selected.</p>
<pre>  u = 0 if freeFall, else (gear down: -1 until downlocked, then 0), (gear up: 1 until uplocked, then 0)
  releaseUplock = freeFall or gearDown,   releaseDownlock = not (freeFall or gearDown)</pre>
<p><code>freeFall</code> is the emergency extension: the uplock is released mechanically and the selector
stays in neutral, so that gravity and drag alone bring the gear down, throttled by the float path of
the selector, and the downlock captures it.</p>
</html>"));
  end GearSelector;

  annotation (Documentation(info="<html>
<p>Extension and retraction of seed 000 &sect;5.3: the gear leg with its actuator linkage and its
gravity and drag loads (<a href=\"modelica://LandingGear.Retraction.Leg\">Leg</a>), and the uplock
and downlock (<a href=\"modelica://LandingGear.Retraction.Latch\">Latch</a>), and the lever logic
(<a href=\"modelica://LandingGear.Retraction.GearSelector\">GearSelector</a>). The hydraulic parts are
<a href=\"modelica://LandingGear.Hydraulic.Components.DoubleActingActuator\">Hydraulic.Components.DoubleActingActuator</a> and
<a href=\"modelica://LandingGear.Hydraulic.Components.SelectorValve\">Hydraulic.Components.SelectorValve</a>; the example is
<a href=\"modelica://LandingGear.Examples.GearRetraction\">Examples.GearRetraction</a>.</p>
</html>"));
end Retraction;
