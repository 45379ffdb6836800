within LandingGear.Tyres;
package Lateral "Lateral tyre dynamics: slip angle, straight-tangent string relaxation, side force and self-aligning moment (seed 003)"
  extends LandingGear.Icons.Package;

  function magicFormulaSideForce "Lateral magic formula Fy = D sin(C atan(B alpha - E (B alpha - atan(B alpha)))) (seed 003)"
    extends LandingGear.Icons.Function;
    input LandingGear.Units.Angle alpha "slip angle";
    input LandingGear.Units.Force normalLoad "vertical tyre load Fz (>= 0)";
    input LandingGear.Units.FrictionCoefficient muPeak "peak friction coefficient of the runway";
    input Real corneringStiffness(unit="N/rad") "cornering stiffness C_F = B*C*D at this load";
    input Real C "shape factor (> 1 for a peak)";
    input Real E = 0 "curvature factor (<= 1)";
    output LandingGear.Units.Force Fy "side force (same sign as alpha)";
  protected
    Real D "peak side force mu*Fz";
    Real B "stiffness factor C_F/(C*D)";
    Real x "B*alpha";
  algorithm
    D := muPeak*max(normalLoad, 0);
    if D > 0 then
      B := corneringStiffness/(C*D);
      x := B*alpha;
      Fy := D*sin(C*atan(x - E*(x - atan(x))));
    else
      Fy := 0;
    end if;
    annotation (smoothOrder=2, Documentation(info="<html>
<p>The lateral magic formula of seed 003:</p>
<pre>  Fy = D sin( C atan( B alpha - E (B alpha - atan(B alpha)) ) ),   D = mu Fz,   B = C_F/(C D)</pre>
<p>so that the slope at the origin is <code>B C D = C_F</code> (for every <code>E</code>: the
derivative of <code>x - E (x - atan x)</code> is 1 at <code>x = 0</code>) and the peak is
<code>D = mu Fz</code>, reached where <code>C atan(B alpha - E(...)) = pi/2</code>; for
<code>E = 0</code> at <code>alpha = tan(pi/(2C))/B</code>. No load, no force.</p></html>"));
  end magicFormulaSideForce;

  function corneringStiffness "Cornering stiffness versus load C_F = c1 sin(2 atan(Fz/c2)) (seed 003)"
    extends LandingGear.Icons.Function;
    input LandingGear.Units.Force normalLoad "vertical tyre load Fz";
    input Real c1(unit="N/rad") "maximum cornering stiffness";
    input LandingGear.Units.Force c2 "load at which the cornering stiffness is largest";
    output Real C_F(unit="N/rad") "cornering stiffness";
  algorithm
    C_F := c1*sin(2*atan(max(normalLoad, 0)/c2));
    annotation (smoothOrder=2, Documentation(info="<html><p>Seed 003:
<code>C_F = B C D = c1 sin(2 arctan(Fz/c2))</code>: zero without load, largest (<code>c1</code>) at
<code>Fz = c2</code>, falling again beyond.</p></html>"));
  end corneringStiffness;

  function peakFriction "Peak friction coefficient of a runway condition (the D of seed 002 eq. 5a-5c)"
    extends LandingGear.Icons.Function;
    input LandingGear.Tyres.Friction.RunwayCondition runway "runway condition";
    output LandingGear.Units.FrictionCoefficient mu "peak friction coefficient";
  protected
    Real B "stiffness factor";
    Real C "shape factor";
    Real E "curvature factor";
  algorithm
    (B, C, mu, E) := LandingGear.Tyres.Friction.magicFormulaConstants(runway);
    annotation (Documentation(info="<html><p>The peak value <code>D</code> of
<a href=\"modelica://LandingGear.Tyres.Friction.magicFormulaConstants\">magicFormulaConstants</a>: dry 0.8,
wet 0.4, snow 0.19, ice 0.2; the lateral magic formula uses it as <code>D = mu Fz</code>.</p></html>"));
  end peakFriction;

  model StraightTangentTyre "Lateral tyre of a trailing wheel: slip angle, straight-tangent string (relaxation length), side force and aligning moment"
    parameter Boolean useMagicFormula = false "= true: lateral magic formula by runway condition; false: linear C_f, C_m";
    parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry
      "runway condition (magic formula: peak friction coefficient)";
    parameter LandingGear.Units.Length trail = 0.0762 "mechanical trail e: contact centre behind the swivel axis";
    parameter LandingGear.Units.Length halfContactLength = 0.09 "half contact length a";
    parameter LandingGear.Units.Length relaxationLength = 0.25 "relaxation length sigma";
    parameter Real corneringStiffness(unit="N/rad") = 1.5e5 "cornering stiffness C_f (linear law)";
    parameter Real aligningStiffness(unit="N.m/rad") = 4.5e3 "self-aligning stiffness C_m (linear law)";
    parameter Real c1(unit="N/rad") = 1.69e5 "maximum cornering stiffness (magic formula, C_F = c1 sin(2 atan(Fz/c2)))";
    parameter LandingGear.Units.Force c2 = 4e4 "load of maximum cornering stiffness (magic formula)";
    parameter Real C(unit="1") = 1.3 "lateral shape factor (magic formula)";
    parameter Real E(unit="1") = 0 "lateral curvature factor (magic formula, <= 1)";
    parameter LandingGear.Units.Angle alpha_start = 0 "initial transient slip angle";
    final parameter LandingGear.Units.Length pneumaticTrail = aligningStiffness/max(corneringStiffness, 1e-12) "t_p = C_m/C_f";
    LandingGear.Mechanical.Rotational.Interfaces.Flange_a flange "swivel axis: yaw angle psi of the wheel, torque about the axis"
      annotation (Placement(transformation(extent={{-10,90},{10,110}})));
    LandingGear.Control.Interfaces.RealInput forwardSpeed(unit="m/s") "forward speed V of the swivel axis (> 0)"
      annotation (Placement(transformation(extent={{-140,20},{-100,60}})));
    LandingGear.Control.Interfaces.RealInput normalLoad(unit="N") "vertical tyre load Fz (from the vertical tyre)"
      annotation (Placement(transformation(extent={{-140,-60},{-100,-20}})));
  protected
    parameter LandingGear.Units.Length sigma = max(relaxationLength, 1e-12) "relaxation length (guarded: the assert reports a bad value)";
  public
    LandingGear.Units.Angle psi "yaw angle of the wheel plane relative to the direction of travel";
    LandingGear.Units.AngularVelocity psiDot "yaw rate der(psi)";
    LandingGear.Units.Length deflection(start=alpha_start*relaxationLength, fixed=true)
      "lateral string deflection v1 at the leading contact point";
    LandingGear.Units.Angle alpha "transient slip angle alpha' = v1/sigma (what the forces see)";
    LandingGear.Units.Angle alphaKinematic "kinematic slip angle of the contact centre, tan = V_cy/V_x";
    LandingGear.Units.Force sideForce "side force Fy of the runway on the tyre, along the wheel's lateral axis";
    LandingGear.Units.Torque aligningMoment "self-aligning moment Mz (restoring, positive with alpha)";
    LandingGear.Units.Torque swivelTorque "torque of the tyre on the wheel about the swivel axis";
    Real muPeak(unit="1") "peak friction coefficient of the runway";
    Real corneringStiffnessLoad(unit="N/rad") "cornering stiffness at the current load (magic formula)";
  initial equation
    assert(relaxationLength > 0, getInstanceName() + ": relaxationLength must be > 0, got " + String(relaxationLength));
    assert(halfContactLength >= 0, getInstanceName() + ": halfContactLength must be >= 0, got " + String(halfContactLength));
    assert(corneringStiffness > 0, getInstanceName() + ": corneringStiffness must be > 0, got " + String(corneringStiffness));
    assert(aligningStiffness >= 0, getInstanceName() + ": aligningStiffness must be >= 0, got " + String(aligningStiffness));
    assert(not useMagicFormula or c1 > 0, getInstanceName() + ": c1 must be > 0, got " + String(c1));
    assert(not useMagicFormula or c2 > 0, getInstanceName() + ": c2 must be > 0, got " + String(c2));
    assert(not useMagicFormula or C > 0, getInstanceName() + ": C must be > 0, got " + String(C));
    assert(E <= 1, getInstanceName() + ": E must be <= 1, got " + String(E));
  equation
    psi = flange.phi;
    psiDot = der(psi);
    muPeak = LandingGear.Tyres.Lateral.peakFriction(runway);
    // seed 003 straight-tangent string: sigma d(alpha')/dt + V alpha' = V psi + (e - a) der(psi)
    // (linearised; here the leading point's lateral slip velocity in the wheel frame, exact in psi)
    der(deflection) = forwardSpeed*sin(psi) + (trail - halfContactLength)*psiDot
      - forwardSpeed*cos(psi)*deflection/sigma;
    alpha = deflection/sigma;
    alphaKinematic = atan2(forwardSpeed*sin(psi) + trail*psiDot, forwardSpeed*cos(psi));
    corneringStiffnessLoad = LandingGear.Tyres.Lateral.corneringStiffness(normalLoad, c1, c2);
    if useMagicFormula then
      sideForce = LandingGear.Tyres.Lateral.magicFormulaSideForce(alpha, normalLoad, muPeak, corneringStiffnessLoad, C, E);
      aligningMoment = pneumaticTrail*sideForce;
    else
      sideForce = noEvent(if normalLoad > 0 then corneringStiffness*alpha else 0);
      aligningMoment = noEvent(if normalLoad > 0 then aligningStiffness*alpha else 0);
    end if;
    // the side force acts at the contact centre, trail e behind the axis: torque -e Fy; plus -Mz (seed 003)
    swivelTorque = -trail*sideForce - aligningMoment;
    flange.tau = -swivelTorque;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Rectangle(extent={{-30,70},{30,-70}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid,
          radius=20),
        Line(points={{0,90},{0,20}}, color={0,0,0}, pattern=LinePattern.Dash),
        Line(points={{0,20},{0,-20}}, color={0,0,0}, thickness=1),
        Line(points={{-90,-80},{90,-80}}, color={0,0,0}),
        Line(points={{40,-40},{80,-40}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
        Text(extent={{40,-10},{100,-40}}, textString="Fy", textColor={0,0,255}),
        Line(points={{-100,40},{-60,40}}, color={0,0,127}),
        Line(points={{-100,-40},{-60,-40}}, color={0,0,127}),
        Text(extent={{-98,70},{-40,44}}, textString="V", textColor={0,0,127}),
        Text(extent={{-98,-10},{-40,-36}}, textString="Fz", textColor={0,0,127}),
        Text(extent={{-150,-90},{150,-130}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>Lateral tyre of a trailing (castoring) wheel, the seed 003 trailing-wheel model. The swivel axis moves
straight ahead at <code>forwardSpeed</code> <code>V</code>; the wheel plane is turned by the yaw angle
<code>psi = flange.phi</code>; the contact centre is the trail <code>e</code> behind the axis.</p>
<ul>
<li>Kinematic slip angle of the contact centre (seed 003, <code>tan alpha = V_cy/V_x</code>): the contact
centre moves at <code>(V + e psi' sin psi, -e psi' cos psi)</code>, so in the wheel frame
<code>V_x = V cos psi</code>, <code>V_cy = V sin psi + e psi'</code>.</li>
<li>Straight-tangent stretched-string model (seed 003): the string deflection <code>v1</code> at the
leading contact point, a distance <code>e - a</code> behind the axis, relaxes over the length
<code>sigma</code>,
<pre>  der(v1) = V sin psi + (e - a) psi' - V cos psi v1/sigma,    alpha' = v1/sigma</pre>
linearised <code>sigma der(alpha') + V alpha' = V psi + (e - a) psi'</code>: a first-order lag of time
constant <code>sigma/V</code> (the seed writes it with the opposite sign of <code>psi</code>). With the
axis held at a fixed <code>psi</code>, <code>alpha'</code> tends to <code>psi</code>.</li>
<li>Forces: linear <code>Fy = C_f alpha'</code>, <code>Mz = C_m alpha'</code>
(<code>t_p = C_m/C_f</code> is the pneumatic trail), or the lateral magic formula of seed 003
(<a href=\"modelica://LandingGear.Tyres.Lateral.magicFormulaSideForce\">magicFormulaSideForce</a>) with
<code>D = mu Fz</code> (<code>mu</code> the peak of the runway condition,
<a href=\"modelica://LandingGear.Tyres.Friction.magicFormulaConstants\">magicFormulaConstants</a>),
<code>C_F = c1 sin(2 atan(Fz/c2))</code> and <code>Mz = t_p Fy</code>. Without load
(<code>Fz &le; 0</code>) there is no force.</li>
<li>Torque of the tyre on the wheel about the swivel axis: <code>-e Fy - Mz = -(e + t_p) Fy</code>.</li>
</ul>
<p>The vertical load <code>normalLoad</code> is the input the vertical tyre feeds
(<code>Vertical.LoadDeflection.normalForce</code>, see
<a href=\"modelica://LandingGear.Airframe.NoseGear.Castoring\">Castoring</a>).
The sign convention: a positive <code>psi</code> (wheel turned left while the axis goes straight) gives a
positive <code>alpha</code> and a side force to the left that turns the wheel back.</p>
</html>"));
  end StraightTangentTyre;

  annotation (Documentation(info="<html><p>Lateral (side) tyre dynamics for shimmy analysis (seed 003,
seed 004 &sect;2.4: shimmy needs a lateral transient tyre model): the lateral magic formula, the
load-dependent cornering stiffness and the straight-tangent string model of a trailing wheel.</p></html>"));
end Lateral;
