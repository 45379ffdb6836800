within LandingGear.Airframe;
package GearLeg "Fore-aft compliance of a main-gear leg and the half-axle gear-walk plant of seed 002"
  extends LandingGear.Icons.Package;

  model ForeAftCompliance "Fore-aft compliance of the gear leg: axle mass on a spring-damper to the airframe"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialTwoFlanges;
    parameter LandingGear.Units.TranslationalSpringConstant k = 1.04e6
      "equivalent longitudinal stiffness of the strut (seed 002: 1.04e6 N/m)";
    parameter LandingGear.Units.TranslationalDampingConstant c = 1500 "structural damping of the leg";
    parameter LandingGear.Units.Mass mAxle = 200 "effective fore-aft mass at the axle (wheel, brake, lower leg)";
    parameter LandingGear.Units.Length x0 = 0 "initial deflection (axle ahead of its rest position > 0)";
    parameter LandingGear.Units.Velocity v_start = 0 "initial forward speed of the axle (= that of the airframe)";
    parameter LandingGear.Units.Position sAttachmentStart = 0 "initial position of the attachment (flange_a)";
    parameter Boolean useAttachmentSpeed = false
      "= true: the attachment speed comes from the input attachmentSpeed (else der(flange_a.s))";
    final parameter LandingGear.Units.Frequency naturalFrequency = sqrt(abs(k)/max(mAxle, 1e-9))/(2*3.14159265358979)
      "undamped natural frequency sqrt(k/m)/(2 pi) of the axle on a fixed airframe";
    LandingGear.Units.Length deflection "fore-aft deflection s_axle - s_attachment";
    LandingGear.Units.Position sAxle(start=sAttachmentStart + x0, fixed=true) "absolute axle position (= flange_b.s)";
    LandingGear.Units.Velocity vAxle(start=v_start, fixed=true) "absolute axle speed";
    LandingGear.Units.Acceleration aAxle "absolute axle acceleration";
    LandingGear.Control.Interfaces.RealOutput axleSpeed "absolute axle speed [m/s] (for the wheel)"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    LandingGear.Control.Interfaces.RealInput attachmentSpeed if useAttachmentSpeed
      "speed of the airframe attachment [m/s] (useAttachmentSpeed = true)"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  protected
    LandingGear.Control.Interfaces.RealInput vAttachment "speed of the attachment (internal)";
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
  end ForeAftCompliance;

  model AircraftShare "Share of the aircraft carried by one braked main wheel: longitudinal mass, drag and lift"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
    parameter LandingGear.Units.Mass m = 8000 "aircraft mass decelerated by this wheel";
    parameter Real mainGearShare(unit="1") = 0.9 "share of (weight - lift) carried by this main wheel";
    parameter LandingGear.Units.Area S = 30 "reference wing area of this share";
    parameter Real CD(unit="1") = 0.08 "drag coefficient on the ground (flaps, spoilers)";
    parameter Real CL(unit="1") = 0.2 "lift coefficient on the ground after lift dump";
    parameter LandingGear.Units.Density rho = 1.225 "air density";
    parameter LandingGear.Units.Velocity v_start = 77 "speed at touchdown";
    parameter Real impactLoadFactor(unit="1") = 1
      "peak wheel load of the touchdown impact / static wheel load (1: no impact)";
    parameter LandingGear.Units.Time impactDuration = 0.3 "duration of the half-sine touchdown impact pulse (> 0)";
    constant LandingGear.Units.Acceleration g = 9.80665;
    LandingGear.Control.Interfaces.RealOutput speed "ground speed [m/s]"
      annotation (Placement(transformation(extent={{-100,50},{-120,70}})));
    LandingGear.Control.Interfaces.RealOutput gearLoad "vertical load on the main wheel [N]"
      annotation (Placement(transformation(extent={{-100,-70},{-120,-50}})));
    LandingGear.Units.Position s(start=0, fixed=true) "position";
    LandingGear.Units.Velocity v(start=v_start, fixed=true) "ground speed";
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

  annotation (Documentation(info="<html><p><code>GearLeg.ForeAftCompliance</code> is the fore-aft compliance of a
main-gear leg (seed 002, equivalent longitudinal stiffness 1.04e6 N/m), through which brake torque
oscillations become gear walk; <code>AircraftShare</code> is the part of the aircraft one braked main
wheel decelerates, with drag, lift and the touchdown impact load. <code>Examples.GearWalkBraking</code>
builds the seed 002 half-axle plant from them and the library's wheel
(<code>Tyres.WheelContact</code> with the magic formula), brake (<code>Brakes.ThresholdDiscBrake</code>,
eq. 22) and brake hydraulics (<code>BrakeHydraulics.TransferFunctionBrakeLine</code>, eq. 19-20).</p></html>"));
end GearLeg;
