within LandingGear.Tyres;
package Vertical "Tyre vertical force from deflection: linear with bottoming (seed 004) or ESDU (seed 000 eq. 5.12, seed 002 eq. 2-3)"
  extends LandingGear.Icons.Package;

  function esduForce "ESDU 86005 tyre load at a deflection (seed 002 eq. 2, with a C1 quadratic start)"
    extends LandingGear.Icons.Function;
    input LandingGear.Units.Length deflection "tyre deflection";
    input LandingGear.Units.Length width "tyre section width W";
    input LandingGear.Units.Length diameter "tyre outer diameter D";
    input LandingGear.Units.Pressure inflationPressure "inflation pressure p0 (gauge)";
    input LandingGear.Units.Pressure ratedPressure "rated inflation pressure pr (gauge)";
    output LandingGear.Units.Force F "vertical tyre force";
  protected
    Real x = max(deflection, 0)/width "deflection / width";
    Real fhat "dimensionless load F/((p0 + 0.08 pr) W sqrt(W D))";
  algorithm
    fhat := if x <= 0.06 then 20*x*x else 2.4*x - 0.072;
    F := (inflationPressure + 0.08*ratedPressure)*width*sqrt(width*diameter)*fhat;
    annotation (Documentation(info="<html><p>Seed 002 eq. 2 solved for the load,
<code>F = 2.4 (p0 + 0.08 pr) sqrt(W D) (delta - 0.03 W)</code>, valid above the small-deflection
range; below <code>delta = 0.06 W</code> the load is the parabola <code>20 (delta/W)^2</code> (in units
of <code>(p0 + 0.08 pr) W sqrt(W D)</code>) that starts at zero and joins the straight line with
the same value and slope (seed 000 eq. 5.12a has a quadratic small-deflection branch; its constants
are not legible in our copy).</p></html>"));
  end esduForce;

  function esduDeflection "Tyre deflection under a load: the inverse of esduForce (seed 002 eq. 2)"
    extends LandingGear.Icons.Function;
    input LandingGear.Units.Force F "vertical tyre force (>= 0)";
    input LandingGear.Units.Length width "tyre section width W";
    input LandingGear.Units.Length diameter "tyre outer diameter D";
    input LandingGear.Units.Pressure inflationPressure "inflation pressure p0 (gauge)";
    input LandingGear.Units.Pressure ratedPressure "rated inflation pressure pr (gauge)";
    output LandingGear.Units.Length deflection "tyre deflection";
  protected
    Real fhat "dimensionless load F/((p0 + 0.08 pr) W sqrt(W D))";
  algorithm
    fhat := max(F, 0)/((inflationPressure + 0.08*ratedPressure)*width*sqrt(width*diameter));
    deflection := width*(if fhat <= 0.072 then sqrt(fhat/20) else (fhat + 0.072)/2.4);
    annotation (Documentation(info="<html><p>The deflection at which
<a href=\"modelica://LandingGear.Tyres.Vertical.esduForce\">esduForce</a> gives the load <code>F</code>.
Above the small-deflection range (<code>delta &gt; 0.06 W</code>) it is seed 002 eq. 2 as published,</p>
<pre>  delta = F/(2.4 (p0 + 0.08 pr) sqrt(W D)) + 0.03 W</pre>
<p>and below it the inverse of the parabola <code>20 (delta/W)^2</code>. Worked example (the tyre of
<code>Examples.GearWalkData</code>): W = 0.31 m, D = 0.86 m, p0 = pr = 1.0 MPa, F = 0.9*5500*9.80665 =
48543 N: fhat = 0.28081, delta = 0.31*(0.28081 + 0.072)/2.4 = 0.04557 m.</p></html>"));
  end esduDeflection;

  model LoadDeflection "Tyre normal force from deflection: linear or ESDU, bottoming on the rim, damping, no pull"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliantWithRelativeStates;
    parameter Integer nTyres(min=1) = 1 "number of identical tyres lumped in parallel";
    parameter LandingGear.Units.Length radius = 0.334 "unloaded tyre radius R (axle height at first contact)";
    parameter Boolean useESDU = false "= true: ESDU load-deflection law instead of the linear stiffness";
    parameter LandingGear.Units.TranslationalSpringConstant stiffness = 8e5 "linear tyre stiffness T_stiff (per tyre)";
    parameter LandingGear.Units.Length width = 0.2 "section width W (ESDU)";
    parameter LandingGear.Units.Pressure inflationPressure = 9e5 "inflation pressure p0, gauge (ESDU, pressure output)";
    parameter LandingGear.Units.Pressure ratedPressure = 9e5 "rated inflation pressure pr, gauge (ESDU)";
    parameter LandingGear.Units.Length bottomingDeflection = 0.1 "deflection at which the tyre bottoms on the rim, Delta RB";
    parameter LandingGear.Units.TranslationalSpringConstant rimStiffness = 2e7 "stiffness after bottoming R_stiff (per tyre)";
    parameter LandingGear.Units.TranslationalDampingConstant damping = 0 "tyre damping coefficient (per tyre)";
    LandingGear.Units.Length deflection "tyre deflection radius - (axle - ground)";
    LandingGear.Units.Velocity deflectionRate "der(deflection)";
    LandingGear.Units.Force elasticForce "elastic force of the lumped tyres";
    LandingGear.Units.Force normalForce "ground normal force on the tyres (>= 0, no pull)";
    LandingGear.Units.Length rollingRadius "effective rolling radius R - deflection/3";
    LandingGear.Units.Pressure tyrePressure "internal pressure, seed 002 eq. 3 (gauge)";
    Boolean contact "tyre touches the ground";
    Boolean bottoming "tyre deflection beyond the bottoming deflection";
    Boolean tyreBottomed(start=false, fixed=true) "tyre has bottomed at least once";
  protected
    parameter LandingGear.Units.Force bottomingForce = if useESDU then esduForce(bottomingDeflection, width,
      2*radius, inflationPressure, ratedPressure) else stiffness*bottomingDeflection "tyre force at bottoming";
  initial equation
    assert(nTyres >= 1, getInstanceName() + ": nTyres must be >= 1, got " + String(nTyres));
    assert(radius > 0, getInstanceName() + ": radius must be > 0, got " + String(radius));
    assert(stiffness > 0, getInstanceName() + ": stiffness must be > 0, got " + String(stiffness));
    assert(width > 0, getInstanceName() + ": width must be > 0, got " + String(width));
    assert(not useESDU or inflationPressure > 0, getInstanceName() + ": inflationPressure must be > 0, got "
      + String(inflationPressure));
    assert(bottomingDeflection > 0 and bottomingDeflection < radius, getInstanceName()
      + ": bottomingDeflection must be in (0, radius), got " + String(bottomingDeflection));
    assert(rimStiffness > 0, getInstanceName() + ": rimStiffness must be > 0, got " + String(rimStiffness));
    assert(damping >= 0, getInstanceName() + ": damping must be >= 0, got " + String(damping));
  equation
    deflection = radius - s_rel;
    deflectionRate = -v_rel;
    // contact starts with zero deflection at touchdown: the force is continuous in the deflection, so the
    // contact switch is written without an event (an event indicator that starts at exactly zero is
    // not seen by every FMU master); bottoming still generates an event for the latched flag
    contact = noEvent(deflection > 0);
    bottoming = deflection > bottomingDeflection;
    elasticForce = nTyres*noEvent(if deflection <= 0 then 0 elseif deflection > bottomingDeflection then bottomingForce
      + rimStiffness*(deflection - bottomingDeflection) elseif useESDU then esduForce(deflection, width, 2*radius,
      inflationPressure, ratedPressure) else stiffness*deflection);
    normalForce = noEvent(if deflection > 0 then max(elasticForce + nTyres*damping*deflectionRate, 0) else 0);
    f = -normalForce;
    rollingRadius = radius - max(deflection, 0)/3;
    tyrePressure = inflationPressure*(1 + 1.5*max(deflection, 0)^2/(width*2*radius));
    when bottoming then
      tyreBottomed = true;
    end when;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Ellipse(extent={{-70,90},{70,-50}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid),
        Ellipse(extent={{-30,50},{30,-10}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
        Rectangle(extent={{-100,-50},{100,-70}}, lineColor={0,0,0}, fillColor={170,170,170}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,-70},{150,-110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>Vertical tyre between the runway (<code>flange_a</code>) and the axle (<code>flange_b</code>,
above it). Deflection <code>delta = radius - (flange_b.s - flange_a.s)</code>.</p>
<ul>
<li>Linear with bottoming (seed 004 &sect;3.3): <code>F = T_stiff*delta</code> for
<code>delta &lt; Delta RB</code>, <code>F = T_stiff*Delta RB + R_stiff*(delta - Delta RB)</code> beyond.</li>
<li>ESDU (<code>useESDU = true</code>; seed 002 eq. 2, seed 000 eq. 5.12):
<code>F = 2.4 (p0 + 0.08 pr) sqrt(W D) (delta - 0.03 W)</code> with a C1 quadratic start (see
<code>esduForce</code>); the rim stiffness applies beyond bottoming as well.</li>
<li>Damping <code>c*der(delta)</code>; the force acts only in contact (<code>delta &gt; 0</code>) and never
pulls (<code>F = max(F_el + c der(delta), 0)</code>). The force is a continuous function of the
deflection, so contact and the bottoming kink are handled without events (a touchdown starts at
exactly zero deflection); only the latched <code>tyreBottomed</code> flag uses an event. With damping
the force jumps by <code>c der(delta)</code> at first contact.</li>
<li>Outputs: <code>normalForce</code>, <code>rollingRadius = R - delta/3</code>, internal pressure
<code>p = p0 (1 + 1.5 delta^2/(W D))</code> (seed 002 eq. 3, seed 000 eq. 5.12c), <code>bottoming</code>
and the latched <code>tyreBottomed</code>.</li>
</ul>
<p><code>nTyres</code> identical tyres (twin wheels, or both main gears of a planar model) are lumped.</p>
</html>"));
  end LoadDeflection;

  annotation (Documentation(info="<html><p>Vertical (radial) tyre models for landing impact.</p></html>"));
end Vertical;
