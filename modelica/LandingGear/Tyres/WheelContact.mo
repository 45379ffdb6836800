within LandingGear.Tyres;
model WheelContact "Braked wheel on the runway: wheel inertia, slip, friction law, rolling resistance, spin-up"
  import LandingGear.Tyres.Friction;
  parameter Friction.FrictionLaw law = Friction.FrictionLaw.burckhardt "tyre-runway friction law";
  parameter Friction.RunwayCondition runway = Friction.RunwayCondition.dry "runway condition";
  parameter Real frictionScale(unit="1") = 1 "multiplier on the friction coefficient (> 0)";
  parameter LandingGear.Units.Length R = 0.3 "rolling radius R_R (> 0)";
  parameter LandingGear.Units.Inertia J = 1.5 "polar inertia of wheel, tyre and rotor discs (> 0)";
  parameter Real muRoll(unit="1") = 0.02 "rolling friction factor mu_R (seed 000 eq. 5.13), >= 0";
  parameter LandingGear.Units.Velocity v_eps = 1 "speed below which the slip denominator is held (> 0)";
  parameter LandingGear.Units.AngularVelocity w_eps = 0.1 "angular speed regularising the rolling-resistance moment (> 0)";
  parameter LandingGear.Units.AngularVelocity w_start = 0 "wheel speed at t = 0 (0: spin-up at touchdown)";
  parameter Boolean useAxleSpeed = false
    "= true: the axle speed is the input axleSpeed (causal form, e.g. from Airframe.GearLeg.ForeAftCompliance.axleSpeed), else der(axle.s)"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter Boolean useWetRunway = false
    "= true: the inputs frictionRatio and fluidDrag (from a Tyres.WetRunway) act on the contact (seed 000 eq. 5.25-5.26)"
    annotation (Evaluate=true, choices(checkBox=true));
  LandingGear.Mechanical.Rotational.Interfaces.Flange_a flange "wheel hub (brake rotor side)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b axle "axle, longitudinal (positive forward)"
    annotation (Placement(transformation(extent={{90,50},{110,70}})));
  LandingGear.Control.Interfaces.RealInput N(unit="N") "normal (vertical) force on the tyre, >= 0"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  LandingGear.Control.Interfaces.RealOutput slip "slip ratio (V - omega*R)/max(|V|, v_eps)"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  LandingGear.Control.Interfaces.RealOutput wheelSpeed(unit="m/s") "wheel circumferential speed omega*R"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}})));
  LandingGear.Control.Interfaces.RealInput axleSpeed(unit="m/s") if useAxleSpeed
    "forward speed of the axle over the ground (useAxleSpeed = true)"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.RealInput frictionRatio(unit="1") if useWetRunway
    "available friction over that of the runway curve, e.g. Tyres.WetRunway.frictionRatio (useWetRunway = true)"
    annotation (Placement(transformation(extent={{-140,-50},{-100,-10}})));
  LandingGear.Control.Interfaces.RealInput fluidDrag(unit="N") if useWetRunway
    "fluid displacement drag T_F on the tyre, positive backwards, e.g. Tyres.WetRunway.TF (useWetRunway = true)"
    annotation (Placement(transformation(extent={{-140,-100},{-100,-60}})));
  LandingGear.Units.Velocity v "axle (aircraft) speed";
  LandingGear.Units.AngularVelocity w(start=w_start, fixed=true) "wheel angular speed";
  LandingGear.Units.Angle phi(start=0, fixed=true) "wheel rotation angle";
  LandingGear.Units.AngularAcceleration a_w "wheel angular acceleration";
  LandingGear.Units.FrictionCoefficient mu(min=-2) "longitudinal friction coefficient";
  LandingGear.Units.Force Fx "ground friction force on the tyre, positive backwards (braking)";
  LandingGear.Units.Torque tauRoll "rolling-resistance moment N*x_c on the wheel (seed 000 eq. 5.14)";
  LandingGear.Units.Length xc "centre-of-pressure offset x_c = mu_R*R (seed 000 eq. 5.14)";
  LandingGear.Units.Power slipPower "power dissipated in the contact patch Fx*(v - omega*R)";
  LandingGear.Units.Force TF "fluid displacement drag on the tyre, positive backwards (0 unless useWetRunway)";
  Real gripRatio(unit="1") "available friction / runway curve (1 unless useWetRunway)";
  LandingGear.Tyres.FrictionCurve curve(final law=law, final runway=runway, final scale=frictionScale) "mu(slip)"
    annotation (Placement(transformation(extent={{-60,-60},{-40,-40}})));
protected
  LandingGear.Control.Interfaces.RealInput vAxle "axle speed (internal: input or der(axle.s))";
  LandingGear.Control.Interfaces.RealInput ratioIn "friction ratio (internal: input or 1)";
  LandingGear.Control.Interfaces.RealInput dragIn "fluid drag (internal: input or 0)";
initial equation
  assert(R > 0, getInstanceName() + ": R must be > 0, got " + String(R));
  assert(J > 0, getInstanceName() + ": J must be > 0, got " + String(J));
  assert(muRoll >= 0, getInstanceName() + ": muRoll must be >= 0, got " + String(muRoll));
  assert(v_eps > 0, getInstanceName() + ": v_eps must be > 0, got " + String(v_eps));
  assert(w_eps > 0, getInstanceName() + ": w_eps must be > 0, got " + String(w_eps));
  assert(frictionScale > 0, getInstanceName() + ": frictionScale must be > 0, got " + String(frictionScale));
equation
  connect(axleSpeed, vAxle);
  connect(frictionRatio, ratioIn);
  connect(fluidDrag, dragIn);
  if not useAxleSpeed then
    vAxle = der(axle.s);
  end if;
  if not useWetRunway then
    ratioIn = 1;
    dragIn = 0;
  end if;
  v = vAxle;
  gripRatio = ratioIn;
  TF = dragIn;
  flange.phi = phi;
  w = der(phi);
  wheelSpeed = w*R;
  slip = (v - w*R)/noEvent(max(abs(v), v_eps));
  curve.u = slip;
  mu = curve.y*gripRatio;
  Fx = mu*N;
  xc = muRoll*R;
  tauRoll = N*xc*w/sqrt(w*w + w_eps*w_eps);
  a_w = der(w);
  J*a_w = (Fx + TF)*R - tauRoll + flange.tau;
  axle.f = Fx + TF;
  slipPower = Fx*(v - w*R);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0}, fillColor={64,64,64},
      fillPattern=FillPattern.Solid), Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0},
      fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Line(points={{-100,-88},{100,-88}}, color={0,0,0}, thickness=1),
      Line(points={{40,60},{90,60}}, color={0,127,0}),
      Line(points={{-30,-92},{30,-92}}, color={255,0,0}, arrow={Arrow.Filled,Arrow.None}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-36,16},{36,-16}}, textString="%runway", textColor={0,0,0})}),
    Documentation(info="<html>
<p>A braked main wheel rolling on the runway. The model holds the wheel inertia (wheel, tyre and
rotor discs) so that the wheel can be spun up from rest at touchdown; the brake (or nothing)
connects to the hub <code>flange</code>, the aircraft to the <code>axle</code> flange, and the
normal force <code>N</code> comes from the airframe or from a vertical tyre model.</p>
<pre>  slip  = (v - omega*R)/max(|v|, v_eps)                    (seed 001 eq. 1, seed 002 eq. 4, seed 000 eq. 5.22)
  mu    = mu(slip; law, runway)                           (seed 001 eq. 2 or seed 002 eq. 5a-5c)
  Fx    = mu*N                                            (seed 000 eq. 5.21, seed 002 eq. 8)
  x_c   = mu_R*R,  tauRoll = N*x_c*w/sqrt(w^2 + w_eps^2)   (seed 000 eq. 5.13-5.14)
  J*der(omega) = Fx*R - tauRoll + tau_hub                  (seed 000 eq. 5.27, seed 002 eq. 6)
  axle.f = Fx   (the friction force acts backwards on the aircraft)</pre>
<p><b>Rolling resistance.</b> The centre of pressure ahead of the axle (x_c = mu_R*(D/2 - d), here
mu_R*R with R the rolling radius) gives the moment N*x_c against the rotation; in steady free
rolling the wheel then runs at the small slip at which Fx*R = N*x_c, so the drag on the axle is
Fx = mu_R*N, the rolling resistance T_R of eq. 5.13, with no double counting.</p>
<p><b>Low speed.</b> The slip denominator is held at <code>v_eps</code> (default 1 m/s) so that the
slip stays defined as the aircraft stops; the friction laws are odd in the slip, so a wheel that
turns faster than the aircraft is pulled back.</p>
<p><b>Spin-up.</b> With <code>w_start = 0</code> the wheel touches down locked (slip 1) and is spun
up by the ground friction in a few hundredths of a second.</p>
<p><b>Causal axle speed.</b> With <code>useAxleSpeed = true</code> the slip takes the axle speed
from the input <code>axleSpeed</code> instead of <code>der(axle.s)</code>; the force still acts on
<code>axle</code>. A leg model that has the axle speed as a state and an output
(<code>Airframe.GearLeg.ForeAftCompliance.axleSpeed</code>) then needs no differentiation of its
position, which keeps the exported model free of an alias state and of an algebraic loop through the
friction law (<code>Examples.GearWalkBraking</code>).</p>
<p><b>Wet runway.</b> With <code>useWetRunway = true</code> the friction coefficient of the runway
curve is multiplied by the input <code>frictionRatio</code> (grip falling towards aquaplaning) and the
fluid displacement drag <code>fluidDrag</code> (zone 1) is added to the tangential force on the axle
and to the moment on the wheel, as T_F in eq. 5.25 and 5.26 of seed 000 (no sideslip:
cos(alpha) = 1); both come from <a href=\"modelica://LandingGear.Tyres.WetRunway\">WetRunway</a>:</p>
<pre>  mu = mu(slip; law, runway)*frictionRatio
  axle.f = Fx + T_F,   J*der(omega) = (Fx + T_F)*R - tauRoll + tau_hub</pre>
<p>Without it, <code>frictionRatio</code> = 1 and <code>T_F</code> = 0.</p>
<p>Invalid R, J, muRoll, v_eps, w_eps or frictionScale are rejected at initialization.</p>
</html>"));
end WheelContact;
