within LandingGear.ShockAbsorbers;
block StrutEfficiency "Shock-absorber efficiency over the first compression stroke, eta = integral F ds/(F_max s_max) (seed 000 eq. 5.2)"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Length strokeThreshold = 1e-3 "stroke beyond which a reversal ends the first compression";
  parameter LandingGear.Units.Time T = 1e-4 "tracking time constant of the force maximum";
  parameter LandingGear.Units.Energy energyFloor = 1e-3
    "E0 of eta = W*E/(E^2 + E0^2), E = F_max*s_max: relative error (E0/E)^2, 1e-12 for E > 1 kJ";
  LandingGear.Control.Interfaces.RealInput force(unit="N") "strut force"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.RealInput stroke(unit="m") "strut stroke"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealInput strokeRate(unit="m/s") "strut stroke rate der(stroke)"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  LandingGear.Control.Interfaces.RealOutput efficiency(unit="1") "efficiency of the first compression"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  LandingGear.Control.Interfaces.RealOutput energy(unit="J") "energy absorbed in the first compression"
    annotation (Placement(transformation(extent={{100,10},{120,30}})));
  LandingGear.Control.Interfaces.RealOutput strokeMax(unit="m") "maximum stroke of the first compression"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}})));
  LandingGear.Control.Interfaces.RealOutput forceMax(unit="N") "maximum force of the first compression"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  Boolean compressionEnded(start=false, fixed=true) "the first compression stroke has ended";
  LandingGear.Units.Energy work(start=0, fixed=true) "integral of F ds while compressing";
  LandingGear.Units.Force forceHeld(start=0, fixed=true) "running maximum of the force";
  discrete LandingGear.Units.Length strokeAtEnd(start=0, fixed=true) "stroke at the end of the first compression";
initial equation
  assert(energyFloor > 0, getInstanceName() + ": energyFloor must be > 0, got " + String(energyFloor));
  assert(strokeThreshold > 0, getInstanceName() + ": strokeThreshold must be > 0, got " + String(strokeThreshold));
equation
  der(work) = if compressionEnded then 0 else force*strokeRate;
  der(forceHeld) = if compressionEnded then 0 else noEvent(max(force - forceHeld, 0))/T;
  // the first reversal beyond strokeThreshold (stroke > strokeThreshold and strokeRate < 0), latched: the
  // functions of both relations are negative constants once the compression has ended, so the when fires
  // once and a strut at rest after it fires no events; the rate relation is min(stroke - strokeThreshold,
  // -strokeRate*T), so it does not switch either while the strut rests on its extension stop before the
  // stroke. The former `when stroke > strokeThreshold and strokeRate < 0` fired again at every later
  // reversal (strokeMax took the stroke of the last one) and on every sign change of the integration error
  // of strokeRate at rest: DropTest sinkSpeed 0.1, liftRatio 0.67, 10 s: 180 events (CS), efficiency
  // 2.58 (Tests.Switching.EfficiencyLatch, tests/test_switching.py)
  when (if pre(compressionEnded) then -strokeThreshold else stroke - strokeThreshold) > 0
    and (if pre(compressionEnded) then -strokeThreshold else min(stroke - strokeThreshold, -strokeRate*T)) > 0 then
    compressionEnded = true;
    strokeAtEnd = stroke;
  end when;
  strokeMax = if compressionEnded then strokeAtEnd else max(stroke, 0);
  forceMax = if compressionEnded then forceHeld else max(force, forceHeld);
  energy = work;
  // eta = W/E with E = F_max*s_max, written W*E/(E^2 + E0^2): no division by zero at the start of the
  // stroke and no event (the former `if E > 1e-12` switched by an event: between events a Jacobian
  // perturbation of an integrator could make E = 0 with the branch still taken, and W/0 stopped it)
  efficiency = work*(forceMax*strokeMax)/((forceMax*strokeMax)^2 + energyFloor^2);
  annotation (Icon(graphics={
      Line(points={{-80,-70},{-80,70}}, color={0,0,0}), Line(points={{-80,-70},{80,-70}}, color={0,0,0}),
      Polygon(points={{-80,-70},{-60,40},{-20,30},{40,35},{60,-70},{-80,-70}}, lineColor={0,0,127},
        fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-80,40},{60,-70}}, lineColor={255,0,0}, pattern=LinePattern.Dash),
      Text(extent={{-40,0},{40,-40}}, textString="eta", textColor={0,0,0})}),
    Documentation(info="<html>
<p>Efficiency of a shock absorber (seed 000 eq. 5.2, seed 004 footnote of &sect;4.2): the energy absorbed
during the first compression divided by the maximum force times the maximum stroke,</p>
<pre>  eta = integral(F ds)/(F_max*s_max)</pre>
<p>The work <code>integral F der(s) dt</code> and the running maximum of the force are accumulated until
the stroke first reverses (<code>strokeRate &lt; 0</code> after <code>strokeThreshold</code>), the
stroke is sampled at that event (exact maximum). An ideal rigid-plastic absorber has eta = 1, a
linear spring 0.5.</p>
<p>The end of the first compression is latched: the two relations of the condition are written
<code>(if pre(compressionEnded) then -strokeThreshold else stroke - strokeThreshold) &gt; 0</code> and
<code>(if pre(compressionEnded) then -strokeThreshold else min(stroke - strokeThreshold,
-strokeRate*T)) &gt; 0</code>, whose functions are negative constants once the compression has ended
(the second one stays negative while the strut rests on its extension stop before the stroke, where the
stroke rate is zero to rounding). The condition fires
once, at the first reversal; later reversals (the rebound, a strut that settles at rest, where the
stroke rate changes sign with the integration error) leave <code>strokeMax</code>,
<code>forceMax</code> and the work alone and fire no events. The law has no regularisation: the
outputs are exact to the integration error.</p>
<p>The quotient is written <code>eta = W*E/(E^2 + E0^2)</code> with <code>E = F_max*s_max</code> and
<code>E0 = energyFloor</code> (1 mJ): it is 0 before the stroke starts, continuous, needs no event,
and differs from <code>W/E</code> by the factor <code>1/(1 + (E0/E)^2)</code>, a relative error
below <code>(E0/E)^2</code>: 1e-6 at E = 1 J, 1e-12 at E = 1 kJ (a landing gear absorbs 10-1000 kJ).</p>
</html>"));
end StrutEfficiency;
