within LandingGear.Tests;
package FMUState "Test models for FMU state save/restore and directional derivatives of the FMU export"
  extends LandingGear.Icons.Package;

  model DirectionalDerivatives "Forced mass-spring-damper plus a nonlinear state driven through an implicit algebraic equation: known partial derivatives"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Mass m = 2 "mass (> 0)";
    parameter LandingGear.Units.TranslationalSpringConstant c = 50 "spring stiffness";
    parameter LandingGear.Units.TranslationalDampingConstant d = 3 "damping coefficient";
    parameter Real kq(unit="1/s") = 1.5 "rate of the nonlinear state";
    LandingGear.Control.Interfaces.RealInput F(unit="N", start=1) "external force on the mass"
      annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    output LandingGear.Units.Position x(start=0.1, fixed=true) "position of the mass";
    output LandingGear.Units.Velocity v(start=0.2, fixed=true) "velocity of the mass";
    output LandingGear.Units.Acceleration a "acceleration of the mass";
    output Real w(unit="1", start=0) "solution of the implicit equation w + 0.5 sin(w) = x v + F/c";
    output Real q(unit="1", start=0.5, fixed=true) "nonlinear state";
  initial equation
    assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
  equation
    der(x) = v;
    m*der(v) = F - c*x - d*v;
    a = der(v);
    w + 0.5*sin(w) = x*v + F/c;
    der(q) = kq*(w - q^3);
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={
        Rectangle(extent={{-20,30},{40,-30}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
        Line(points={{-90,0},{-70,0},{-65,15},{-55,-15},{-45,15},{-35,-15},{-30,0},{-20,0}}, color={0,0,0}),
        Line(points={{40,0},{90,0}}, color={0,0,0}, arrow={Arrow.None,Arrow.Filled}),
        Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>A linear oscillator forced by the input <code>F</code> and a nonlinear
state fed by the solution <code>w</code> of an implicit equation (solved by Newton's method in the FMU):</p>
<pre>  der(x) = v
  m der(v) = F - c x - d v,     a = der(v)
  w + 0.5 sin(w) = x v + F/c
  der(q) = kq (w - q^3)</pre>
<p>Partial derivatives in closed form, checked against <code>fmi2GetDirectionalDerivative</code>:
<code>d der(v)/dx = -c/m</code>, <code>d der(v)/dv = -d/m</code>, <code>d der(v)/dF = 1/m</code>,
<code>dw/dx = v/(1 + 0.5 cos w)</code>, <code>dw/dv = x/(1 + 0.5 cos w)</code>,
<code>dw/dF = 1/(c (1 + 0.5 cos w))</code>, <code>d der(q)/dq = -3 kq q^2</code>,
<code>d der(q)/dx = kq dw/dx</code>. Not a component of a seed: a numerical check of the FMU export.</p></html>"));
  end DirectionalDerivatives;

  annotation (Documentation(info="<html><p>Models for the tests of <code>fmi2GetFMUstate</code> /
<code>fmi2SetFMUstate</code> / serialization and <code>fmi2GetDirectionalDerivative</code> of the FMU
export (tests/test_fmu_state.py). The hybrid models of <code>LandingGear.Tests.Hybrid</code> serve
for the state tests; this package adds a model with inputs and closed-form partial derivatives.</p></html>"));
end FMUState;
