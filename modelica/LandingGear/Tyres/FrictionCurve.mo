within LandingGear.Tyres;
block FrictionCurve "Friction coefficient versus slip for a law and runway condition (block form of Tyres.Friction)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "friction law";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition";
  parameter Real scale(unit="1") = 1 "multiplier on the friction coefficient";
  final parameter Real c1(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 1.2801
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 0.857
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 0.1946 else 0.05 "Burckhardt c1";
  final parameter Real c2(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 23.99
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 33.822
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 94.129 else 306.39 "Burckhardt c2";
  final parameter Real c3(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 0.52
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 0.347
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 0.0646 else 0.0 "Burckhardt c3";
  final parameter Real B(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 14.0326
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 8.2098
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 16.67 else 7.201788 "magic formula B";
  final parameter Real C(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 1.5344
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 2.0192
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 2.0 else 2.0875 "magic formula C";
  final parameter Real D(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 0.8
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 0.4
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 0.19 else 0.2 "magic formula D";
  final parameter Real E(unit="1") = 0 "magic formula E (seed 002: 0)";
  parameter Real slopeFraction(unit="1") = 0.01
    "slipStable is the slip where d(mu)/d(slip) has fallen to this fraction of its value at zero slip (0 < . < 1)";
  final parameter Real slipPeak(unit="1") =
    if law == LandingGear.Tyres.Friction.FrictionLaw.burckhardt then
      (if c3 > 0 then min(1.0, log(c1*c2/c3)/c2) else 1.0)
    else (if C > 1 then min(1.0, tan(0.5*3.14159265358979/C)/B) else 1.0)
    "slip of the friction peak of the curve (1 when it has none below slip 1)";
  final parameter Real slipStable(unit="1") =
    if law == LandingGear.Tyres.Friction.FrictionLaw.burckhardt then
      min(1.0, log(c1*c2/(c3 + slopeFraction*(c1*c2 - c3)))/c2)
    else (if C > 1 then min(1.0, tan((0.5*3.14159265358979 - slopeFraction*(1 + tan(0.5*3.14159265358979/C)^2))/C)/B) else 1.0)
    "largest slip of the stable branch: d(mu)/d(slip) = slopeFraction*d(mu)/d(slip) at 0 (the anti-skid's set-point limit)";
  final parameter Real wBurckhardt(unit="1") = if law == LandingGear.Tyres.Friction.FrictionLaw.burckhardt then 1 else 0
    "1 for the Burckhardt law, 0 for the magic formula (a Real weight, not a Boolean, so that the law can be changed without recompiling)";
initial equation
  assert(slopeFraction > 0 and slopeFraction < 1, getInstanceName() + ": slopeFraction must be in (0, 1), got " + String(slopeFraction));
  assert(scale > 0, getInstanceName() + ": scale must be > 0, got " + String(scale));
equation
  y = scale*(wBurckhardt*(c1*(1 - exp(-c2*noEvent(abs(u))))*noEvent(if u >= 0 then 1 else -1) - c3*u)
    + (1 - wBurckhardt)*D*sin(C*atan(B*u - E*(B*u - atan(B*u)))));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Line(points={{-90,-70},{80,-70}}, color={192,192,192}),
      Line(points={{-80,-70},{-60,40},{-40,50},{0,40},{80,20}}, color={0,0,127}, thickness=0.5),
      Text(extent={{-40,-20},{90,-60}}, textString="%runway", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The friction laws of <a href=\"modelica://LandingGear.Tyres.Friction\">Tyres.Friction</a> as a
block: <code>y = mu(u)</code> with the slip ratio <code>u</code>, for the Burckhardt law (seed 001
eq. 2, Burckhardt's constants) or the magic formula (seed 002 eq. 5a-5c), odd in the slip. The
constants are selected by parameter bindings (evaluated once, at initialization). The values are those of
<code>Friction.burckhardtConstants</code> and <code>Friction.magicFormulaConstants</code>; the test
suite checks that both give the same coefficients.</p>
<p><code>slipPeak</code> is the slip of the friction peak, where d(mu)/d(slip) = 0 and beyond which
more slip gives less friction (seed 000 &sect;5.15: the wheel then runs towards lock): for the
Burckhardt law <code>ln(c1*c2/c3)/c2</code> (dry 0.170, wet 0.131, snow 0.060; the ice curve, c3 = 0,
has none: it saturates at c1, 1), for the magic formula with E = 0 the slip where C*atan(B*s) = pi/2,
<code>tan(pi/(2*C))/B</code> (dry 0.117, wet 0.120, snow 0.060, ice 0.130; C &le; 1 has no peak: 1).</p>
<p><code>slipStable</code> is the largest slip an anti-skid should hold
(<a href=\"modelica://LandingGear.Controllers.AntiSkid.SlipController\">SlipController</a>
<code>slipMax</code>, set so by the brake channels): the slip where the slope of the curve has fallen to
<code>slopeFraction</code> (1 %) of its slope at zero slip, so that the ground still gives the wheel a
restoring rate N*R^2*mu'/(J*V). Burckhardt, from c1*c2*exp(-c2*s) - c3 = f*(c1*c2 - c3):</p>
<pre>  slipStable = ln(c1*c2/(c3 + f*(c1*c2 - c3)))/c2</pre>
<p>dry 0.1509 (mu 1.1674, 0.23 % below the peak), wet 0.1131 (0.7991, 0.29 %), snow 0.0457 (0.1890,
0.54 %), ice 0.0150 (0.0495: within f of the saturation c1). Magic formula (E = 0), from
cos(C*atan(x))/(1 + x^2) = f with x = B*s, near the peak cos(C*atan(x)) &asymp; pi/2 - C*atan(x):</p>
<pre>  slipStable = tan((pi/2 - f*(1 + x*^2))/C)/B,   x* = tan(pi/(2*C))</pre>
<p>(dry 0.1109, wet 0.1177, snow 0.0588, ice 0.1277; within 0.4 % of the exact root of the slope
condition, from below).</p>
</html>"));
end FrictionCurve;
