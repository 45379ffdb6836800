within LandingGear.Tests;
package Algorithms "Algorithm sections in models: when/elsewhen with pre(), for and while loops, if/elseif, several outputs"
  extends LandingGear.Icons.Package;

  model WhenCounter "Discrete controller: a when statement on sample() with pre() and a reassigned variable"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Time T = 0.1 "sample period";
    output Integer n(start=0, fixed=true) "samples so far";
    output Real y(unit="1", start=0, fixed=true) "2^n - 1 (doubled after adding one half, at each sample)";
    output Real x(unit="s", start=0, fixed=true) "integral of y";
  algorithm
    when sample(0, T) then
      n := pre(n) + 1;
      y := pre(y) + 0.5;
      y := 2*y;
    end when;
  equation
    der(x) = y;
    annotation (experiment(StopTime=0.95, Interval=0.01),
      Icon(graphics={
        Line(points={{-80,-60},{-40,-60},{-40,-20},{0,-20},{0,20},{40,20},{40,60},{80,60}}, color={0,0,127}),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>A when statement (MLS 11.2.7) in an algorithm section. At each
sample <code>y := pre(y) + 0.5; y := 2 y</code>: the second statement reads the value the first
one assigned, so <code>y = 2^n - 1</code> after <code>n</code> samples (samples at 0, 0.1, ...).
Closed form at <code>t = 0.95 s</code>: <code>n = 10</code>, <code>y = 1023</code>,
<code>x = 0.1 (1 + 3 + ... + 511) + 0.05*1023 = 0.1 (2^10 - 11) + 51.15 = 152.45</code>.</p></html>"));
  end WhenCounter;

  model Elsewhen "when/elsewhen on state and time events: the first branch that fires wins"
    extends LandingGear.Icons.TestCase;
    output Real x(unit="s", start=0, fixed=true) "time, as a state";
    output Integer k(start=0, fixed=true) "1 from x = 0.25, 2 from x = 0.5, 12 from t = 0.75";
    output Real tHit(unit="s", start=-1, fixed=true) "time of the first branch";
  algorithm
    when x >= 0.25 then
      k := 1;
      tHit := time;
    elsewhen x >= 0.5 then
      k := 2;
    elsewhen time >= 0.75 then
      k := pre(k) + 10;
    end when;
  equation
    der(x) = 1;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={
        Line(points={{-80,-60},{-20,-60},{-20,0},{20,0},{20,60},{80,60}}, color={0,0,127}),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>A when statement with elsewhen branches on a state event and a time
event. Closed form: <code>k = 0, 1, 2, 12</code> from <code>t = 0, 0.25, 0.5, 0.75</code>,
<code>tHit = 0.25</code> (set by the first branch only).</p></html>"));
  end Elsewhen;

  model ForSum "for loops accumulating sums: sum of k and of k^2, a polynomial of time"
    extends LandingGear.Icons.TestCase;
    parameter Integer n = 5 "number of terms";
    output Real s(unit="s") "sum over k = 1..n of k*time = n(n+1)/2 time";
    output Real q(unit="1") "sum over k = 1..n of k^2 = n(n+1)(2n+1)/6";
    output Real x(unit="s2", start=0, fixed=true) "integral of s = n(n+1)/4 time^2";
  algorithm
    s := 0;
    q := 0;
    for k in 1:n loop
      s := s + k*time;
      q := q + k^2;
    end for;
  equation
    der(x) = s;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={
        Text(extent={{-80,60},{80,-60}}, textString="sum k", textColor={0,0,127}),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>A for loop (MLS 11.2.2) whose range is a tunable parameter,
accumulating into variables assigned before the loop. Closed forms:
<code>s = n(n+1)/2 t</code>, <code>q = n(n+1)(2n+1)/6</code>, <code>x = n(n+1)/4 t^2</code>
(n = 5: s = 15 t, q = 55, x(1) = 7.5).</p></html>"));
  end ForSum;

  model WhileLoops "while loops: integer square root by bisection, a Real bisection, a halving count"
    extends LandingGear.Icons.TestCase;
    parameter Integer m = 2026 "number of the integer square root";
    parameter Real tol(unit="1") = 1e-12 "width at which the Real bisection stops";
    output Integer r "floor(sqrt(m))";
    output Real z(unit="1") "sqrt(1 + time) by bisection";
    output Integer c "halvings of 1 + 10 time down to 1 or less = ceil(log2(1 + 10 time))";
  protected
    Integer lo "lower end of the integer bisection";
    Integer hi "upper end of the integer bisection";
    Integer mid "midpoint of the integer bisection";
    Real a(unit="1") "lower end of the Real bisection";
    Real b(unit="1") "upper end of the Real bisection";
    Real v(unit="1") "value being halved";
  algorithm
    lo := 0;
    hi := m + 1;
    while hi - lo > 1 loop
      mid := div(lo + hi, 2);
      if mid*mid > m then
        hi := mid;
      else
        lo := mid;
      end if;
    end while;
    r := lo;
    a := 1;
    b := 2;
    while b - a > tol loop
      if ((a + b)/2)^2 > 1 + time then
        b := (a + b)/2;
      else
        a := (a + b)/2;
      end if;
    end while;
    z := (a + b)/2;
    c := 0;
    v := 1 + 10*time;
    while v > 1 loop
      v := v/2;
      c := c + 1;
    end while;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={
        Line(points={{-80,0},{-40,40},{0,-40},{40,20},{80,0}}, color={0,0,127}),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>while loops (MLS 11.2.4); their relations do not generate events.
Closed forms: <code>r = floor(sqrt(m))</code> (m = 2026: r = 45), <code>z = sqrt(1 + t)</code>
within <code>tol</code>, <code>c = ceil(log2(1 + 10 t))</code> (an Integer that changes at the
events of its own value: 1 + 10 t = 2^k).</p></html>"));
  end WhileLoops;

  model IfElseif "if/elseif/else in an algorithm: a staircase of time and a relation on a state"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Time t1 = 0.3 "end of the first stair";
    parameter LandingGear.Units.Time t2 = 0.6 "end of the second stair";
    output Real y(unit="1") "1 before t1, 2 before t2, 3 after";
    output Real g(unit="1") "1 while x < 0.5, else -1";
    output Real x(unit="1", start=0, fixed=true) "integral of g: t up to 0.5, then held at 0.5 by chattering-free switching";
    output Boolean high "x >= 0.5";
  algorithm
    if time < t1 then
      y := 1;
    elseif time < t2 then
      y := 2;
    else
      y := 3;
    end if;
    high := false;
    if x < 0.5 then
      g := 1;
    else
      g := 0;
      high := true;
    end if;
  equation
    der(x) = g;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={
        Line(points={{-80,-40},{-20,-40},{-20,0},{20,0},{20,40},{80,40}}, color={0,0,127}),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>if statements (MLS 11.2.6) whose relations generate events.
Closed forms: <code>y = 1, 2, 3</code> on <code>[0, t1)</code>, <code>[t1, t2)</code>,
<code>[t2, 1]</code>; <code>x = min(t, 0.5)</code> (g = 1 until x reaches 0.5, then 0), and
<code>high</code> is true from t = 0.5.</p></html>"));
  end IfElseif;

  model Oscillator "An algorithm computing several variables that the equations use: x = cos(w t)"
    extends LandingGear.Icons.TestCase;
    parameter Real w(unit="rad/s") = 6 "angular frequency";
    output Real x(unit="1", start=1, fixed=true) "cos(w t)";
    output Real v(unit="1/s", start=0, fixed=true) "-w sin(w t)";
    output Real p(unit="1/s") "w x";
    output Real acc(unit="1/s2") "-w^2 x";
    output Real energy(unit="1") "(v/w)^2 + x^2 = 1";
  algorithm
    p := x;
    p := p*w;
    acc := -p*w;
    energy := (v/w)^2 + x^2;
  equation
    der(x) = v;
    der(v) = acc;
    annotation (experiment(StopTime=1, Interval=0.01, Tolerance=1e-8),
      Icon(graphics={
        Line(points={{-80,0},{-60,40},{-40,0},{-20,-40},{0,0},{20,40},{40,0},{60,-40},{80,0}}, color={0,0,127}, smooth=Smooth.Bezier),
        Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>The right-hand side of an oscillator computed by an algorithm
section in statements that reassign one variable (<code>p := x; p := p w</code>), used by the
equations. Closed form: <code>x = cos(w t)</code>, <code>v = -w sin(w t)</code>,
<code>energy = 1</code>.</p></html>"));
  end Oscillator;

  block GeometricSum "Block with an algorithm: y = u + u^2 + ... + u^n"
    parameter Integer n = 3 "number of terms";
    LandingGear.Control.Interfaces.RealInput u "input" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
    LandingGear.Control.Interfaces.RealOutput y "sum of the powers of u" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  protected
    Real p "power of u";
  algorithm
    y := 0;
    p := 1;
    for k in 1:n loop
      p := p*u;
      y := y + p;
    end for;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
        Text(extent={{-80,40},{80,-40}}, textString="sum u^k", textColor={0,0,127}),
        Text(extent={{-150,140},{150,100}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>y = u + u^2 + ... + u^n = u (1 - u^n)/(1 - u)</code>,
computed by a for loop in an algorithm section of a block.</p></html>"));
  end GeometricSum;

  model TwoBlocks "Two instances of a block with an algorithm section, of different parameters"
    extends LandingGear.Icons.TestCase;
    GeometricSum g3(n=3) "n = 3" annotation (Placement(transformation(extent={{-10,20},{10,40}})));
    GeometricSum g5(n=5) "n = 5" annotation (Placement(transformation(extent={{-10,-40},{10,-20}})));
    output Real y3(unit="1") "g3.y";
    output Real y5(unit="1") "g5.y";
  equation
    g3.u = 0.5*time;
    g5.u = 0.5*time;
    y3 = g3.y;
    y5 = g5.y;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Text(extent={{-150,100},{150,70}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Closed form with <code>u = t/2</code>:
<code>y3 = u + u^2 + u^3</code>, <code>y5 = u + ... + u^5</code> (at t = 1: 0.875 and 0.96875).</p></html>"));
  end TwoBlocks;

  annotation (Documentation(info="<html><p>Verification models for algorithm sections in models and
blocks (MLS chapter 11): the FMU build translates them itself (landinggear.fmu.algorithms), since
rumoca 0.10.2 refuses loops in a model's algorithm. Each has a closed form, checked in
tests/test_fmu_algorithms.py against the FMU (ME and CS) and, where rumoca can compile the model,
against rumoca's simulator.</p></html>"));
end Algorithms;
