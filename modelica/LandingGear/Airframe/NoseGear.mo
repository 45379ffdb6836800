within LandingGear.Airframe;
package NoseGear "Castoring nose gear in yaw (seed 003 trailing-wheel model) and a monitor of its oscillation"
  extends LandingGear.Icons.Package;

  model Castoring "Castoring nose gear: swivelling wheel with trail, yaw inertia, strut torsion with free play, shimmy damper, lateral tyre"
    parameter LandingGear.Units.Inertia yawInertia = 1.0 "yaw inertia I_zz of the swivelling part about the swivel axis";
    parameter LandingGear.Units.Length trail = 0.0762 "mechanical trail e";
    parameter LandingGear.Units.RotationalSpringConstant torsionalStiffness = 0
      "torsional stiffness k about the swivel axis (0: free castor)";
    parameter LandingGear.Units.RotationalDampingConstant structuralDamping = 0 "torsional structural damping";
    parameter LandingGear.Units.Angle freePlay = 0 "free play of the torsional spring";
    parameter LandingGear.Units.RotationalDampingConstant damperCoefficient = 0 "shimmy damper coefficient c";
    parameter Boolean useBlowOff = false "= true: shimmy damper with a blow-off valve";
    parameter LandingGear.Units.Torque tau_blowOff = 2000 "shimmy damper blow-off torque";
    parameter Boolean useMagicFormula = false "= true: lateral magic formula; false: linear C_f, C_m";
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry
      "runway condition (magic formula)";
    parameter LandingGear.Units.Length halfContactLength = 0.09 "tyre half contact length a";
    parameter LandingGear.Units.Length relaxationLength = 0.25 "tyre relaxation length sigma";
    parameter Real corneringStiffness(unit="N/rad") = 1.5e5 "cornering stiffness C_f";
    parameter Real aligningStiffness(unit="N.m/rad") = 4.5e3 "self-aligning stiffness C_m";
    parameter Real c1(unit="N/rad") = 1.69e5 "magic formula: maximum cornering stiffness";
    parameter LandingGear.Units.Force c2 = 4e4 "magic formula: load of maximum cornering stiffness";
    parameter LandingGear.Units.Angle psi_start = 0 "initial yaw angle (disturbance)";
    parameter LandingGear.Units.AngularVelocity w_start = 0 "initial yaw rate";
    LandingGear.Mechanical.Rotational.Interfaces.Flange_b flange_strut "the strut (airframe side of the swivel)"
      annotation (Placement(transformation(extent={{-10,90},{10,110}})));
    LandingGear.Mechanical.Rotational.Interfaces.Flange_a flange_steering
      "steering collar on the swivelling part: the steering actuators act here (leave unconnected for a castoring gear)"
      annotation (Placement(transformation(extent={{90,50},{110,70}})));
    LandingGear.Control.Interfaces.RealInput forwardSpeed(unit="m/s") "forward speed V"
      annotation (Placement(transformation(extent={{-140,20},{-100,60}})));
    LandingGear.Control.Interfaces.RealInput normalLoad(unit="N") "vertical tyre load Fz"
      annotation (Placement(transformation(extent={{-140,-60},{-100,-20}})));
    LandingGear.Mechanical.Rotational.Components.TorsionFreePlay torsion(c=torsionalStiffness, d=structuralDamping,
      freePlay=freePlay)
      annotation (Placement(transformation(origin={-30,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Mechanical.Rotational.Components.ShimmyDamper damper(d=damperCoefficient, useBlowOff=useBlowOff,
      tau_blowOff=tau_blowOff)
      annotation (Placement(transformation(origin={30,50}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Mechanical.Rotational.Components.Inertia wheel(J=max(yawInertia, 1e-12), phi(start=psi_start,
      nominal=1e-3), w(start=w_start, nominal=0.1))
      annotation (Placement(transformation(origin={0,10}, extent={{-10,-10},{10,10}}, rotation=-90)));
    LandingGear.Tyres.Lateral.StraightTangentTyre tyre(useMagicFormula=useMagicFormula, runway=runway,
      trail=trail, halfContactLength=halfContactLength, relaxationLength=relaxationLength,
      corneringStiffness=corneringStiffness, aligningStiffness=aligningStiffness, c1=c1, c2=c2,
      deflection(nominal=1e-4))
      annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
    LandingGear.Units.Angle psi "yaw angle of the wheel";
    LandingGear.Units.AngularVelocity psiDot "yaw rate";
  initial equation
    assert(yawInertia > 0, getInstanceName() + ": yawInertia must be > 0, got " + String(yawInertia));
    wheel.phi = psi_start;
    wheel.w = w_start;
  equation
    connect(flange_strut, torsion.flange_a) annotation (Line(points={{0,100},{0,80},{-30,80},{-30,60}}, color={0,0,0}));
    connect(flange_strut, damper.flange_a) annotation (Line(points={{0,100},{0,80},{30,80},{30,60}}, color={0,0,0}));
    connect(torsion.flange_b, wheel.flange_a) annotation (Line(points={{-30,40},{-30,30},{0,30},{0,20}}, color={0,0,0}));
    connect(damper.flange_b, wheel.flange_a) annotation (Line(points={{30,40},{30,30},{0,30},{0,20}}, color={0,0,0}));
    connect(flange_steering, wheel.flange_a) annotation (Line(points={{100,60},{60,60},{60,30},{0,30},{0,20}}, color={0,0,0}));
    connect(wheel.flange_b, tyre.flange) annotation (Line(points={{0,0},{0,-30}}, color={0,0,0}));
    connect(forwardSpeed, tyre.forwardSpeed) annotation (Line(points={{-120,40},{-60,40},{-60,-36},{-12,-36}}, color={0,0,127}));
    connect(normalLoad, tyre.normalLoad) annotation (Line(points={{-120,-40},{-60,-40},{-60,-44},{-12,-44}}, color={0,0,127}));
    psi = wheel.phi;
    psiDot = wheel.w;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Line(points={{0,90},{0,40}}, color={0,0,0}, thickness=1),
        Line(points={{0,40},{30,10}}, color={0,0,0}, thickness=1),
        Rectangle(extent={{10,20},{60,-70}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid,
          radius=15),
        Line(points={{0,40},{0,-90}}, color={0,0,0}, pattern=LinePattern.Dash),
        Line(points={{0,-80},{35,-80}}, color={255,0,0}, arrow={Arrow.Filled,Arrow.Filled}),
        Text(extent={{0,-82},{40,-100}}, textString="e", textColor={255,0,0}),
        Text(extent={{-150,-100},{150,-140}}, textString="%name", textColor={0,0,255})}),
      Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
      Documentation(info="<html>
<p>Castoring (free-swivelling) nose gear in yaw, the seed 003 trailing-wheel model: the swivelling part
(wheel, fork, lower strut) of yaw inertia <code>I_zz</code> turns about the swivel axis; between it and the
strut act the torsional spring (with free play, <code>TorsionFreePlay</code>) and the shimmy damper
(<code>ShimmyDamper</code>, linear or with blow-off); the runway acts through the straight-tangent lateral
tyre (<code>Tyres.Lateral.StraightTangentTyre</code>) at the trail <code>e</code> behind the axis.
The vertical load of the tyre is the input <code>normalLoad</code> (connect the vertical tyre's
<code>normalForce</code>), the forward speed the input <code>forwardSpeed</code>. The flange
<code>flange_steering</code> is the steering collar on the swivelling part: the nose-wheel steering
actuators of seed 000 fig. 5.8 (<a href=\"modelica://LandingGear.Steering.PushPullActuators\">Steering.PushPullActuators</a>)
connect there, so that one nose-gear assembly serves steering and shimmy
(<a href=\"modelica://LandingGear.Examples.NoseGearSteeringShimmy\">Examples.NoseGearSteeringShimmy</a>);
unconnected, the gear castors freely.</p>
<p>Linearised about the straight run (seed 003), with <code>x = (psi', psi, alpha')</code>:</p>
<pre>  I_zz psi'' = -k psi - c psi' - C_f (e + t_p) alpha'
  sigma der(alpha') = (e - a) psi' + V psi - V alpha'</pre>
<p>The stability boundary of this third-order system is worked out in
<a href=\"modelica://LandingGear.Examples.NoseGearShimmy\">Examples.NoseGearShimmy</a>.</p>
</html>"));
  end Castoring;

  block OscillationMonitor "Growth rate and frequency of an oscillation from successive peaks (exponential rate when it does not oscillate)"
    extends LandingGear.Control.Interfaces.Block;
    parameter LandingGear.Units.Time tStart = 0 "peaks before this time are ignored (transients)";
    parameter Real uSmall(unit="1") = 1e-12 "below this |u| the rate du/u is not formed";
    LandingGear.Control.Interfaces.RealInput u "oscillating signal"
      annotation (Placement(transformation(extent={{-140,20},{-100,60}})));
    LandingGear.Control.Interfaces.RealInput du "its time derivative"
      annotation (Placement(transformation(extent={{-140,-60},{-100,-20}})));
    LandingGear.Control.Interfaces.RealOutput growthRate(unit="1/s") "growth rate of the amplitude (< 0: decaying)"
      annotation (Placement(transformation(extent={{100,50},{120,70}})));
    LandingGear.Control.Interfaces.RealOutput frequency(unit="Hz") "oscillation frequency (0: not oscillating)"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Control.Interfaces.BooleanOutput stable "growthRate < 0"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
    discrete LandingGear.Units.Time tPeak1(start=0, fixed=true) "time of the last-but-one peak";
    discrete LandingGear.Units.Time tPeak2(start=0, fixed=true) "time of the last peak";
    discrete Real aPeak1(start=0, fixed=true) "|u| at the last-but-one peak";
    discrete Real aPeak2(start=0, fixed=true) "|u| at the last peak";
    Integer nPeaks(start=0, fixed=true) "peaks counted after tStart";
    Boolean oscillating "two peaks found, and the last is recent (within two half periods)";
  initial equation
    assert(tStart >= 0, getInstanceName() + ": tStart must be >= 0, got " + String(tStart));
  equation
    when {du < 0, du > 0} then
      tPeak1 = if time > tStart then pre(tPeak2) else pre(tPeak1);
      aPeak1 = if time > tStart then pre(aPeak2) else pre(aPeak1);
      tPeak2 = if time > tStart then time else pre(tPeak2);
      aPeak2 = if time > tStart then abs(u) else pre(aPeak2);
      nPeaks = if time > tStart then pre(nPeaks) + 1 else pre(nPeaks);
    end when;
    oscillating = nPeaks >= 3 and tPeak2 > tPeak1 and aPeak1 > 0 and aPeak2 > 0
      and time - tPeak2 < 2*(tPeak2 - tPeak1);
    // du/u only for a signal that has not turned after tStart (aperiodic); 0 while the first peaks are
    // collected, so that an oscillating u does not make du/u (and stable) switch at each zero of u
    growthRate = if oscillating then log(aPeak2/aPeak1)/(tPeak2 - tPeak1)
      elseif nPeaks == 0 and time > tStart then (if noEvent(abs(u) > uSmall) then du/u else 0) else 0;
    frequency = if oscillating then 1/(2*(tPeak2 - tPeak1)) else 0;
    stable = growthRate < 0;
    annotation (Icon(graphics={
        Line(points={{-80,0},{-60,10},{-40,-14},{-20,20},{0,-26},{20,34},{40,-42},{60,50},{80,0}}, color={0,0,127},
          smooth=Smooth.Bezier),
        Line(points={{-80,6},{80,56}}, color={255,0,0}, pattern=LinePattern.Dash),
        Line(points={{-80,-6},{80,-56}}, color={255,0,0}, pattern=LinePattern.Dash)}),
      Documentation(info="<html>
<p>Measures the growth rate and frequency of an oscillating signal <code>u</code> from its peaks: a peak is
where <code>du</code> changes sign (an event, located by root finding). From the last two peaks (half a period
apart)</p>
<pre>  growthRate = ln(|u_n|/|u_(n-1)|)/(t_n - t_(n-1)),   frequency = 1/(2 (t_n - t_(n-1)))</pre>
<p>For <code>u = A exp(s t) sin(w t + phi)</code> the peaks are exactly <code>pi/w</code> apart and the
ratio of their magnitudes is <code>exp(s pi/w)</code>, so the growth rate is the real part <code>s</code> of
the eigenvalue and the frequency <code>w/(2 pi)</code>, once the other modes have died out (peaks before
<code>tStart</code> are ignored). When <code>u</code> does not turn after <code>tStart</code> the growth rate is
<code>du/u</code>, which tends to the dominant real eigenvalue; while the first three peaks are collected,
or when no peak came in the last two half periods, it is 0; the frequency is 0 when not oscillating. <code>stable = growthRate &lt; 0</code>.</p></html>"));
  end OscillationMonitor;

  annotation (Documentation(info="<html><p>Nose gear in yaw for shimmy analysis (seed 003 trailing-wheel
model; seed 004 &sect;2.4: the NH90 nose gear is shimmy-sensitive and is damped by a shimmy damper on the
TTH): the <code>NoseGear.Castoring</code> assembly and an <code>OscillationMonitor</code> that measures the
growth rate and frequency of the yaw oscillation of a time simulation.</p></html>"));
end NoseGear;
