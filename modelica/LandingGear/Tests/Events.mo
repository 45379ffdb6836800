within LandingGear.Tests;
package Events "Event semantics of the FMU export: discrete-time relations, edge/change, event iteration, Integer equations, Zeno"
  extends LandingGear.Icons.Package;

  model DiscreteRelations "Relations on parameters and discrete variables, and a relation that jumps at another relation's event"
    extends LandingGear.Icons.TestCase;
    parameter Real a(unit="1") = 2 "factor";
    parameter Real b(unit="1") = 0.5 "factor";
    output Real x(start=0, fixed=true) "x = time";
    discrete output Real d(start=0, fixed=true) "0 until x > 0.5, then 2";
    output Real yParameter "1/(a b - 1/3) when a b - 1/3 > 1e-3, else 0: 1.5";
    output Real yDiscrete "-10 while d <= 1, 10 after";
    output Real e "0 until x > 0.25, then 2 x (jumps from 0 to 0.5)";
    output Real s "1 once e > 0.4 (from t = 0.25 on), else 0";
    output Real w(start=0, fixed=true) "der(w) = 1, then 3 from x > 0.25 on: w(1) = 2.5";
  equation
    der(x) = 1;
    der(w) = if x > 0.25 then 3 else 1;
    yParameter = if a*b - 1/3 > 1e-3 then 1/(a*b - 1/3) else 0;
    when x > 0.5 then
      d = 2;
    end when;
    yDiscrete = if d > 1 then 10 else -10;
    e = if x > 0.25 then 2*x else 0;
    s = if e - 0.4 > 0 then 1 else 0;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Line(points={{-80,-40},{0,-40},{0,40},{80,40}}, color={0,0,127}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>yParameter</code> is a relation on parameters only
(<code>a b - 1/3 = 2/3 &gt; 1e-3</code>, so <code>1/(2/3) = 1.5</code>), <code>yDiscrete</code> a relation
on a discrete variable (<code>-10</code> before <code>t = 0.5</code>, <code>10</code> after). Neither
has a zero-crossing function: both are evaluated at initialization and at events. At
<code>t = 0.25</code> the relation <code>x &gt; 0.25</code> switches <code>e</code> from 0 to 0.5, which
makes <code>e - 0.4 &gt; 0</code> true at the same instant without a zero crossing: the event
iteration must find <code>s = 1</code> from <code>t = 0.25</code> on. The same event switches the
right-hand side of <code>w</code> from 1 to 3: <code>w(t) = 0.25 + 3 (t - 0.25)</code> after it,
<code>w(1) = 2.5</code>.</p></html>"));
  end DiscreteRelations;

  model EdgeChange "when edge(b) and when change(b) on b = time > 0.5, and a chain of when-clauses that needs three rounds of event iteration"
    extends LandingGear.Icons.TestCase;
    Boolean b(start=false, fixed=true) "time > 0.5";
    output Integer nEdge(start=0, fixed=true) "number of rising edges of b: 1 after t = 0.5";
    output Integer nChange(start=0, fixed=true) "number of changes of b: 1 after t = 0.5";
    discrete output Real tEdge(start=-1, fixed=true) "time of the rising edge: 0.5";
    output Integer n1(start=0, fixed=true) "1 after t = 0.5 (round 1)";
    output Integer n2(start=0, fixed=true) "1 after t = 0.5 (round 2: change(n1))";
    output Integer n3(start=0, fixed=true) "1 after t = 0.5 (round 3: n2 > pre(n2))";
    output Integer nInitial(start=0, fixed=true) "7, set by when initial()";
  equation
    b = time > 0.5;
    when edge(b) then
      nEdge = pre(nEdge) + 1;
      tEdge = time;
    end when;
    when change(b) then
      nChange = pre(nChange) + 1;
    end when;
    when b then
      n1 = pre(n1) + 1;
    end when;
    when change(n1) then
      n2 = pre(n2) + 1;
    end when;
    when n2 > pre(n2) then
      n3 = pre(n3) + 1;
    end when;
    when initial() then
      nInitial = 7;
    end when;
    annotation (experiment(StopTime=1, Interval=0.01),
      Icon(graphics={Line(points={{-80,-40},{0,-40},{0,40},{80,40}}, color={255,0,255}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p><code>b = time &gt; 0.5</code> rises once, at <code>t = 0.5</code>:
<code>edge(b)</code> and <code>change(b)</code> fire once there (<code>nEdge = nChange = 1</code>,
<code>tEdge = 0.5</code>). <code>n1</code>, <code>n2</code>, <code>n3</code> are a chain: each is set in
the round of the event iteration after the one that changed the previous, so the iteration must
reach its fixed point (<code>n1 = n2 = n3 = 1</code>). <code>when initial()</code> sets
<code>nInitial = 7</code>.</p></html>"));
  end EdgeChange;

  model IntegerEquations "Integers defined by ordinary equations with div, abs, sign, mod and rem, checked at initialization"
    extends LandingGear.Icons.TestCase;
    parameter Integer p = 45 "argument";
    output Integer iDiv "div(p, 4) = 11";
    output Integer iAbs "abs(3 - p) = 42";
    output Integer iSign "sign(3 - p) = -1";
    output Integer iMod "mod(-p, 7) = 4";
    output Integer iRem "rem(-p, 7) = -3";
    output Real x(start=0, fixed=true) "x = time";
  equation
    der(x) = 1;
    iDiv = div(p, 4);
    iAbs = abs(3 - p);
    iSign = sign(3 - p);
    iMod = mod(-p, 7);
    iRem = rem(-p, 7);
    assert(iDiv == 11, "div(45, 4) must be 11, got " + String(iDiv));
    assert(iAbs == 42, "abs(3 - 45) must be 42, got " + String(iAbs));
    assert(iSign == -1, "sign(3 - 45) must be -1, got " + String(iSign));
    assert(iMod == 4, "mod(-45, 7) must be 4, got " + String(iMod));
    assert(iRem == -3, "rem(-45, 7) must be -3, got " + String(iRem));
    annotation (experiment(StopTime=1, Interval=0.1),
      Icon(graphics={Text(extent={{-80,40},{80,-40}}, textString="div", textColor={255,127,0}),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Integer arithmetic of Modelica 3 (section 3.7.1): <code>div(45, 4) = 11</code>
(truncated), <code>abs(-42) = 42</code>, <code>sign(-42) = -1</code>, <code>mod(-45, 7) = -45 -
floor(-45/7)*7 = 4</code>, <code>rem(-45, 7) = -45 - div(-45, 7)*7 = -3</code>. The asserts hold from
initialization on.</p></html>"));
  end IntegerEquations;

  model ZenoBall "Bouncing ball with restitution 0.5: the bounces accumulate at t = t1 (1 + e)/(1 - e) = 1.355 s (Zeno)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Length h0 = 1 "drop height";
    parameter Real e(unit="1") = 0.5 "coefficient of restitution";
    parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
    output LandingGear.Units.Position h(start=h0, fixed=true) "height of the ball";
    output LandingGear.Units.Velocity v(start=0, fixed=true) "velocity of the ball (up positive)";
  equation
    der(h) = v;
    der(v) = -g;
    when h < 0 then
      reinit(v, -e*pre(v));
    end when;
    annotation (experiment(StopTime=2, Interval=0.01),
      Icon(graphics={Ellipse(extent={{-30,70},{30,10}}, lineColor={0,0,0}, fillColor={255,0,0}, fillPattern=FillPattern.Solid),
        Line(points={{-80,-60},{80,-60}}, color={0,0,0}, thickness=1),
        Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>First impact at <code>t1 = sqrt(2 h0/g) = 0.4515 s</code>; the flights
after it last <code>2 e^n v1/g</code>, a geometric series that ends at <code>t1 (1 + e)/(1 - e) =
1.3546 s</code>. Past that instant the model has no solution (Zeno): a simulation must stop there with
a message naming the relation <code>h &lt; 0</code>, not run on.</p></html>"));
  end ZenoBall;
  annotation (Documentation(info="<html><p>Event semantics of the FMU export (Modelica 3 sections 3.7.5,
8.5-8.6 and appendix B): relations on discrete-time expressions, <code>edge</code>/<code>change</code>/<code>initial</code>,
event iteration to a fixed point, Integer equations at initialization and a Zeno model.</p></html>"));
end Events;
