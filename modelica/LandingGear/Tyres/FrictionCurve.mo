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
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 26.44 else 7.201788 "magic formula B";
  final parameter Real C(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 1.5344
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 2.0192
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 1.558 else 2.0875 "magic formula C";
  final parameter Real D(unit="1") =
    if runway == LandingGear.Tyres.Friction.RunwayCondition.dry then 0.8
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.wet then 0.4
    elseif runway == LandingGear.Tyres.Friction.RunwayCondition.snow then 0.19 else 0.2 "magic formula D";
  final parameter Real E(unit="1") = 0 "magic formula E (seed 002: 0)";
  final parameter Real wBurckhardt(unit="1") = if law == LandingGear.Tyres.Friction.FrictionLaw.burckhardt then 1 else 0
    "1 for the Burckhardt law, 0 for the magic formula (a Real weight, not a Boolean, so that the law can be changed without recompiling)";
initial equation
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
<p>The slip of the friction peak s*, where d(mu)/d(slip) = 0 and beyond which more slip gives less
friction (seed 000 &sect;5.15: the wheel then runs towards lock), is for the Burckhardt law
<code>ln(c1*c2/c3)/c2</code> (dry 0.170, wet 0.131, snow 0.060; the ice curve, c3 = 0, has none: it
saturates at c1), for the magic formula with E = 0 the slip where C*atan(B*s) = pi/2,
<code>tan(pi/(2*C))/B</code> (dry 0.117, wet 0.120, snow 0.060, ice 0.130; C &le; 1 has no peak).
The anti-skid brake channels limit their slip set point to the stable side of it, where the slope
of this curve has fallen to 1 % of its value at zero slip
(<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>
<code>slipStable</code>, with the closed forms and the friction given up). (No parameter of this block holds
these slips: a parameter that no equation of a model reads is folded by rumoca, and its binding
would make <code>runway</code> and <code>law</code> structural in the FMU of every model with a tyre.)</p>
</html>"));
end FrictionCurve;
