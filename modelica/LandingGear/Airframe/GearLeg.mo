within LandingGear.Airframe;
package GearLeg "Fore-aft compliance of a main-gear leg and the half-axle gear-walk plant of seed 002"
  extends LandingGear.Icons.Package;

  model GearLegForeAft "Fore-aft compliance of the gear leg: axle mass on a spring-damper to the airframe"
    extends LandingGear.Interfaces.Translational.PartialTwoFlanges;
    parameter LandingGear.Units.TranslationalSpringConstant k = 1.04e6
      "equivalent longitudinal stiffness of the strut (seed 002: 1.04e6 N/m)";
    parameter LandingGear.Units.TranslationalDampingConstant c = 1500 "structural damping of the leg";
    parameter LandingGear.Units.Mass mAxle = 200 "effective fore-aft mass at the axle (wheel, brake, lower leg)";
    parameter LandingGear.Units.Length x0 = 0 "initial deflection (axle ahead of its rest position > 0)";
    parameter LandingGear.Units.Velocity vStart = 0 "initial forward speed of the axle (= that of the airframe)";
    parameter LandingGear.Units.Position sAttachmentStart = 0 "initial position of the attachment (flange_a)";
    parameter Boolean useAttachmentSpeed = false
      "= true: the attachment speed comes from the input attachmentSpeed (else der(flange_a.s))";
    final parameter LandingGear.Units.Frequency naturalFrequency = sqrt(abs(k)/max(mAxle, 1e-9))/(2*3.14159265358979)
      "undamped natural frequency sqrt(k/m)/(2 pi) of the axle on a fixed airframe";
    LandingGear.Units.Length deflection "fore-aft deflection s_axle - s_attachment";
    LandingGear.Units.Position sAxle(start=sAttachmentStart + x0, fixed=true) "absolute axle position (= flange_b.s)";
    LandingGear.Units.Velocity vAxle(start=vStart, fixed=true) "absolute axle speed";
    LandingGear.Units.Acceleration aAxle "absolute axle acceleration";
    LandingGear.Interfaces.Signals.RealOutput axleSpeed "absolute axle speed [m/s] (for the wheel)"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    LandingGear.Interfaces.Signals.RealInput attachmentSpeed if useAttachmentSpeed
      "speed of the airframe attachment [m/s] (useAttachmentSpeed = true)"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  protected
    LandingGear.Interfaces.Signals.RealInput vAttachment "speed of the attachment (internal)";
  public
    LandingGear.Units.Force legForce "force of the leg on the axle (spring + damper)";
  initial equation
    assert(k > 0, getInstanceName() + ": k must be > 0, got " + String(k));
    assert(mAxle > 0, getInstanceName() + ": mAxle must be > 0, got " + String(mAxle));
    assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
  equation
    sAxle = flange_b.s;
    deflection = flange_b.s - flange_a.s;
    vAxle = der(sAxle);
    aAxle = der(vAxle);
    axleSpeed = vAxle;
    // relative speed from the absolute speeds (no der(deflection): keeps the DAE index 1)
    connect(attachmentSpeed, vAttachment);
    if not useAttachmentSpeed then
      vAttachment = der(flange_a.s);
    end if;
    legForce = -k*deflection - c*(vAxle - vAttachment);
    mAxle*aAxle = legForce + flange_b.f;
    flange_a.f = legForce;
    annotation (Icon(graphics={
        Rectangle(extent={{-100,10},{-70,-10}}, lineColor={0,127,0}, fillColor={0,127,0}, fillPattern=FillPattern.Solid),
        Line(points={{-70,0},{-60,0},{-52,24},{-36,-24},{-20,24},{-4,-24},{4,0},{20,0}}, color={0,0,0}),
        Rectangle(extent={{-50,-40},{0,-60}}, lineColor={0,0,0}),
        Line(points={{-70,0},{-70,-50},{-50,-50}}), Line(points={{-20,-50},{20,-50},{20,0}}),
        Rectangle(extent={{20,40},{80,-40}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Line(points={{80,0},{100,0}}),
        Text(extent={{20,20},{80,-20}}, textString="m", textColor={0,0,0}),
        Text(extent={{-100,-64},{100,-94}}, textString="k=%k", textColor={0,0,0}),
        Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Fore-aft (longitudinal) compliance of a main landing-gear leg, the
degree of freedom in which gear walk appears (seed 002 sections 2.4 and 3.2). <code>flange_a</code>
is the attachment to the airframe, <code>flange_b</code> the axle, where the tyre ground force
acts. The axle carries the effective mass <code>mAxle</code> (wheel, tyre, brake and lower leg) and
is tied to the attachment by the equivalent longitudinal stiffness <code>k</code> (seed 002:
1.04e6 N/m) and a structural damper <code>c</code>:</p>
<pre>  x = s_axle - s_attachment
  mAxle der(v_axle) = -k x - c der(x) + F_axle
  F_attachment = -k x - c der(x)   (cut force acting on the leg at flange_a)</pre>
<p>The damper needs the attachment speed: <code>der(flange_a.s)</code>, or, with
<code>useAttachmentSpeed = true</code>, the signal <code>attachmentSpeed</code> (e.g. the airframe's speed
output), which keeps the model free of alias position states and the FMU export free of algebraic
loops through the tyre friction. <code>axleSpeed</code> gives the axle speed to the wheel.</p>
<p>On a fixed airframe the axle oscillates at <code>f = sqrt(k/mAxle)/(2 pi)</code>
(<code>naturalFrequency</code>; 11.5 Hz for 200 kg). Seed 002 does not give the mass; Fig. 4 and 5
(touchdown: about &plusmn;20 g for a deflection of -0.06..+0.03 m) imply
<code>omega^2 = a/x</code> of roughly 3300..6500 1/s2, i.e. 9..13 Hz, i.e. 160..320 kg for k = 1.04e6 N/m.
The 72..92 Hz first longitudinal mode of seed 002 Table 1 is a mode of the flexible structure that this
one-degree-of-freedom model does not represent.</p></html>"));
  end GearLegForeAft;

  function frictionSeed002 "Tyre-runway friction coefficient vs slip, seed 002 eq. 5a-5c"
    extends LandingGear.Icons.Function;
    input Real slip "slip ratio (v_x - v_w)/v_x";
    input Integer runway = 1 "runway condition as Integer(Tyres.Friction.RunwayCondition): 1 dry, 2 wet, 3 snow, 4 ice, 5 icy";
    output Real mu "friction coefficient (odd in slip)";
  algorithm
    // an Integer input: rumoca 0.10.2 cannot export enumeration literals inside functions to C, and
    // Integer(enumeration) inside a function breaks its simulator
    if runway == 1 then
      mu := 0.8*sin(1.5344*atan(14.0326*slip));
    elseif runway == 2 then
      mu := 0.4*sin(2.0192*atan(8.2098*slip));
    elseif runway == 3 then
      mu := 0.19*sin(2.0*atan(16.67*slip));
    else
      mu := 0.2*sin(2.0875*atan(7.201788*slip));
    end if;
    annotation (Documentation(info="<html><p>Magic-formula friction of seed 002 eq. 5 (Pacejka,
eq. 1, with E = 0), selected by the index of the library's runway enumeration
<code>Tyres.Friction.RunwayCondition</code> (<code>Integer(runway)</code>):</p>
<pre>  dry:       mu = 0.8 sin(1.5344 atan(14.0326 s))
  wet:       mu = 0.4 sin(2.0192 atan(8.2098 s))
  ice, icy:  mu = 0.2 sin(2.0875 atan(7.201788 s))</pre>
<p>Seed 002 has no snow curve; <code>snow</code> gives a peak of 0.19 at slip 0.06 (C = 2, B = 16.67), the
same choice as <code>Tyres.Friction.magicFormulaConstants</code>. A compact copy of the law of
<code>Tyres.Friction</code> for the gear-walk wheel (that package was being reworked while this was
written).</p></html>"));
  end frictionSeed002;

  function tyreDeflectionSeed002 "Tyre deflection under load, seed 002 eq. 2"
    extends LandingGear.Icons.Function;
    input LandingGear.Units.Force F "vertical tyre force";
    input LandingGear.Units.Pressure p0 "actual inflation pressure";
    input LandingGear.Units.Pressure pt "rated inflation pressure";
    input LandingGear.Units.Length W "section width";
    input LandingGear.Units.Length D "outer diameter";
    output LandingGear.Units.Length delta "deflection";
  algorithm
    delta := F/(2.4*(p0 + 0.08*pt)*sqrt(W*D)) + 0.03*W;
    annotation (Documentation(info="<html><p>Seed 002 eq. 2:
<code>delta = F/(2.4 (p0 + 0.08 pt) sqrt(W D)) + 0.03 W</code> (dimensionally consistent in SI).</p></html>"));
  end tyreDeflectionSeed002;

  model HalfAxleWheel "Braked wheel with seed 002 slip friction (eq. 4-8) on the axle flange"
    parameter LandingGear.Units.Inertia J = 10 "rotational inertia of wheel, tyre and brake rotors";
    parameter LandingGear.Units.Length R = 0.37 "rolling radius R_g";
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry
      "runway condition (seed 002: dry, wet, icy)";
    parameter LandingGear.Units.AngularVelocity omegaStart = 0 "wheel speed at touchdown (0: spin-up)";
    parameter LandingGear.Units.Velocity vEps = 1 "slip is computed with max(v_x, vEps) (slip defined at rest)";
    final parameter Integer runwayIndex = Integer(runway) "index of the runway literal (passed to frictionSeed002)";
    parameter LandingGear.Units.AngularVelocity omegaEps = 0.5 "regularisation of the brake torque sign near lock";
    LandingGear.Interfaces.Translational.Flange_a flange "axle (the ground force acts here)"
      annotation (Placement(transformation(extent={{-10,90},{10,110}})));
    LandingGear.Interfaces.Signals.RealInput brakeTorque "brake torque magnitude [N.m]"
      annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    LandingGear.Interfaces.Signals.RealInput normalForce "vertical load on the tyre [N]"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Interfaces.Signals.RealOutput wheelSpeed "wheel linear speed omega*R [m/s]"
      annotation (Placement(transformation(extent={{100,50},{120,70}})));
    LandingGear.Interfaces.Signals.RealOutput slip "slip ratio (eq. 4)"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Units.AngularVelocity omega(start=omegaStart, fixed=true) "wheel angular speed";
    LandingGear.Interfaces.Signals.RealInput axleSpeed "forward speed of the axle over the ground [m/s]"
      annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    LandingGear.Units.Velocity vx "forward speed of the axle over the ground";
    LandingGear.Units.FrictionCoefficient mu(min=-1) "tyre-runway friction coefficient";
    LandingGear.Units.Force Fx "ground force on the tyre, positive forward";
    LandingGear.Units.Torque frictionTorque "friction torque M_f (eq. 8)";
    LandingGear.Units.Torque appliedBrakeTorque "brake torque acting against the rotation";
  initial equation
    assert(J > 0, getInstanceName() + ": J must be > 0, got " + String(J));
    assert(R > 0, getInstanceName() + ": R must be > 0, got " + String(R));
  equation
    // the axle speed comes as a signal from GearLegForeAft.axleSpeed (the same as der(flange.s)); taking
    // der(flange.s) here makes rumoca 0.10.2 keep an alias state and an algebraic loop through the friction
    vx = axleSpeed;
    wheelSpeed = omega*R;
    slip = (vx - wheelSpeed)/noEvent(max(vx, vEps));
    mu = frictionSeed002(slip, runwayIndex);
    Fx = -mu*normalForce;
    flange.f = -Fx;
    frictionTorque = mu*normalForce*R;
    appliedBrakeTorque = brakeTorque*omega/sqrt(omega^2 + omegaEps^2);
    J*der(omega) = frictionTorque - appliedBrakeTorque;
    annotation (Icon(graphics={
        Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
        Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
        Line(points={{0,90},{0,0}}, color={0,127,0}),
        Line(points={{-100,-90},{100,-90}}, color={0,0,0}),
        Text(extent={{-150,-92},{150,-122}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Braked wheel of the seed 002 half-axle gear (section 2.2):</p>
<pre>  slip  s = (v_x - omega R)/v_x                       (eq. 4; v_x = axleSpeed, the axle ground speed)
  mu    = magic formula of the runway                   (eq. 5a-c, frictionSeed002)
  J der(omega) = M_f - M_b,  M_f = mu N R              (eq. 6-8)
  F_x   = -mu N  acting on the axle (backwards when braking)</pre>
<p>The slip uses <code>max(v_x, vEps)</code> so it stays defined when the aircraft stops, and the brake
torque changes sign smoothly across <code>|omega| &lt; omegaEps</code> (regularised Coulomb friction of
the discs), so a locked wheel does not spin backwards. The wheel's translational mass belongs to the
axle mass of <code>GearLegForeAft</code>. The runway enumeration is the library's
<code>Tyres.Friction.RunwayCondition</code>; the wheel is a compact stand-in for
<code>Tyres.WheelContact</code> with the slip taken at the axle speed.</p></html>"));
  end HalfAxleWheel;

  block BrakeActuator "Servo valve (seed 002 eq. 19) and brake line (eq. 20) from pressure command to brake pressure"
    extends LandingGear.Interfaces.Signals.SISO;
    parameter Real Ks(unit="1") = 1 "static gain of the servo valve";
    parameter Real Kv(unit="1") = 0.7 "damping ratio of the servo valve";
    parameter LandingGear.Units.AngularFrequency wn = 2*3.14159265358979*40 "natural frequency of the servo valve";
    parameter Real Ku(unit="1") = 1 "static gain of the line";
    parameter LandingGear.Units.Time Tu = 0.02 "time constant of the line";
    parameter LandingGear.Units.Pressure pNominal = 1e7 "scale of the internal states (numerics only)";
    Real xValve(start=0, fixed=true) "valve output / pNominal";
    Real dxValve(unit="1/s", start=0, fixed=true) "rate of xValve";
    Real xLine(start=0, fixed=true) "line (brake) pressure / pNominal";
    LandingGear.Units.Pressure pValve "valve output";
    LandingGear.Units.Pressure pLine "line (brake) pressure";
  initial equation
    assert(wn > 0, getInstanceName() + ": wn must be > 0, got " + String(wn));
    assert(Tu > 0, getInstanceName() + ": Tu must be > 0, got " + String(Tu));
  equation
    // states scaled by pNominal: rumoca 0.10.2's event restart checks states with an absolute tolerance
    der(xValve) = dxValve;
    der(dxValve) = wn^2*(Ks*u/pNominal - xValve) - 2*Kv*wn*dxValve;
    Tu*der(xLine) = Ku*xValve - xLine;
    pValve = pNominal*xValve;
    pLine = pNominal*xLine;
    y = pLine;
    annotation (Icon(graphics={
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Text(extent={{-90,60},{90,10}}, textString="G1(s)G2(s)", textColor={0,0,0}),
        Line(points={{-80,-60},{-40,-60},{-30,-20},{-20,-44},{-10,-30},{0,-36},{80,-34}}, color={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Brake pressure from the metered pressure command through the servo
valve, eq. 19 <code>G1(s) = Ks wn^2/(s^2 + 2 Kv wn s + wn^2)</code>, and the brake line, eq. 20
<code>G2(s) = Ku/(Tu s + 1)</code> (seed 002 section 4.1.2). The coefficients are not published; the
defaults (40 Hz valve, damping 0.7, 20 ms line) are typical of aircraft brake servo valves. A private
stand-in for the library's BrakeHydraulics classes.</p></html>"));
  end BrakeActuator;

  block DiscBrakeTorque "Multi-disc brake torque from pressure with return-spring threshold, seed 002 eq. 22"
    extends LandingGear.Interfaces.Signals.SISO;
    parameter LandingGear.Units.FrictionCoefficient discFriction = 0.25 "friction coefficient mu_m of the discs (seed 002: 0.25)";
    parameter Integer nSurfaces = 6 "number of friction surfaces N_m";
    parameter LandingGear.Units.Area pistonArea = 5.77e-3 "total piston area (turns the pressure into the clamp force)";
    parameter LandingGear.Units.Length Ro = 0.19 "outer radius of the stators R";
    parameter LandingGear.Units.Length Ri = 0.12 "inner radius of the rotors r";
    parameter LandingGear.Units.Pressure P0 = 5e5 "pressure taken by the return springs and the disc gap";
    final parameter Real torquePerPressure(unit="N.m/Pa") = discFriction*nSurfaces*pistonArea*(Ro + Ri)/2
      "torque per pascal above P0";
  initial equation
    assert(discFriction >= 0, getInstanceName() + ": discFriction must be >= 0, got " + String(discFriction));
    assert(Ro > Ri and Ri >= 0, getInstanceName() + ": need Ro > Ri >= 0, got Ro = " + String(Ro) + ", Ri = " + String(Ri));
  equation
    y = if u >= P0 then torquePerPressure*u else 0;
    annotation (Icon(graphics={
        Rectangle(extent={{-60,80},{-40,-80}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{-20,80},{0,-80}}, lineColor={0,0,0}, fillColor={200,120,80}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{20,80},{40,-80}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Seed 002 eq. 22:</p>
<pre>  M_b = 0                                  if P_b &lt; P0
  M_b = mu_m N_m A_p P_b (R + r)/2           if P_b &ge; P0</pre>
<p>Eq. 22 multiplies the pressure by the disc data only; the piston area <code>A_p</code> is added to
make the clamp force a force (dimension). With the defaults, 9.69 MPa give 13000 N.m at
<code>mu_m = 0.25</code>. Disc data are not published in seed 002 (plausible values for a 0.86 m wheel).
A private stand-in for the library's Brakes classes.</p></html>"));
  end DiscBrakeTorque;

  model AircraftShare "Share of the aircraft carried by one braked main wheel: longitudinal mass, drag and lift"
    extends LandingGear.Interfaces.Translational.PartialOneFlange;
    parameter LandingGear.Units.Mass m = 8000 "aircraft mass decelerated by this wheel";
    parameter Real mainGearShare(unit="1") = 0.9 "share of (weight - lift) carried by this main wheel";
    parameter LandingGear.Units.Area S = 30 "reference wing area of this share";
    parameter Real CD(unit="1") = 0.08 "drag coefficient on the ground (flaps, spoilers)";
    parameter Real CL(unit="1") = 0.2 "lift coefficient on the ground after lift dump";
    parameter LandingGear.Units.Density rho = 1.225 "air density";
    parameter LandingGear.Units.Velocity vStart = 77 "speed at touchdown";
    parameter Real impactLoadFactor(unit="1") = 1
      "peak wheel load of the touchdown impact / static wheel load (1: no impact)";
    parameter LandingGear.Units.Time impactDuration = 0.3 "duration of the half-sine touchdown impact pulse (> 0)";
    constant LandingGear.Units.Acceleration g = 9.80665;
    LandingGear.Interfaces.Signals.RealOutput speed "ground speed [m/s]"
      annotation (Placement(transformation(extent={{-100,50},{-120,70}})));
    LandingGear.Interfaces.Signals.RealOutput gearLoad "vertical load on the main wheel [N]"
      annotation (Placement(transformation(extent={{-100,-70},{-120,-50}})));
    LandingGear.Units.Position s(start=0, fixed=true) "position";
    LandingGear.Units.Velocity v(start=vStart, fixed=true) "ground speed";
    LandingGear.Units.Acceleration a "acceleration";
    LandingGear.Units.Force drag "aerodynamic drag";
    LandingGear.Units.Force lift "aerodynamic lift";
    Real impactFactor(unit="1") "wheel load / static wheel load (touchdown impact pulse)";
  initial equation
    assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
    assert(impactLoadFactor >= 1, getInstanceName() + ": impactLoadFactor must be >= 1, got " + String(impactLoadFactor));
    assert(impactDuration > 0, getInstanceName() + ": impactDuration must be > 0, got " + String(impactDuration));
  equation
    s = flange.s;
    v = der(s);
    a = der(v);
    drag = 0.5*rho*S*CD*v*abs(v);
    lift = 0.5*rho*S*CL*v^2;
    m*a = flange.f - drag;
    impactFactor = if time < impactDuration then 1 + (impactLoadFactor - 1)*sin(3.14159265358979*time/impactDuration) else 1;
    gearLoad = impactFactor*mainGearShare*max(m*g - lift, 0);
    speed = v;
    annotation (Icon(graphics={
        Polygon(points={{-90,0},{-60,20},{60,20},{90,0},{60,-20},{-60,-20},{-90,0}}, lineColor={0,0,0},
          fillColor={220,220,230}, fillPattern=FillPattern.Solid),
        Polygon(points={{-10,20},{20,70},{34,70},{20,20},{-10,20}}, lineColor={0,0,0}, fillColor={180,180,200}, fillPattern=FillPattern.Solid),
        Text(extent={{-80,-30},{80,-60}}, textString="m=%m", textColor={0,0,0}),
        Text(extent={{-150,110},{150,80}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>The part of the aircraft that one braked main wheel decelerates
(seed 000 eq. 5.9): <code>m der(v) = F_gear - D</code>, drag <code>D = rho S CD v|v|/2</code>, lift
<code>L = rho S CL v^2/2</code>; the main wheel carries <code>mainGearShare (m g - L)</code> (seed 000
5.12: about 90 % of the weight in static conditions). The flange is the gear-leg attachment; the
outputs are the ground speed (the velocity sensor of seed 002 section 3.1) and the vertical load.</p>
<p>Touchdown impact: during the first <code>impactDuration</code> the wheel load is multiplied by
<code>1 + (impactLoadFactor - 1) sin(pi t/impactDuration)</code>, a half-sine strut impact load (the
spin-up at touchdown happens under the impact load, not under the static weight);
<code>impactLoadFactor = 1</code> switches it off.</p></html>"));
  end AircraftShare;

  annotation (Documentation(info="<html><p><code>GearLegForeAft</code> is the fore-aft compliance of a
main-gear leg (seed 002, equivalent longitudinal stiffness 1.04e6 N/m), through which brake torque
oscillations become gear walk. The other classes are the remaining parts of the seed 002 half-axle
gear-walk plant (magic-formula wheel, servo valve and line, disc brake, aircraft share); they are
compact stand-ins written for <code>Examples.GearWalkBraking</code> while the library's Tyres,
Brakes and BrakeHydraulics packages were being written (the runway enumeration is that of
<code>Tyres.Friction</code>).</p></html>"));
end GearLeg;
