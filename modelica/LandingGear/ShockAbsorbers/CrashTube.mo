within LandingGear.ShockAbsorbers;
model CrashTube "Crash tube load limiter: elastic, then crushing at a constant force over a limited stroke; the crush is permanent"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliant;
  parameter LandingGear.Units.Length lengthUndeformed = 0 "flange_b.s - flange_a.s of the unloaded, uncrushed tube";
  parameter LandingGear.Units.TranslationalSpringConstant stiffness = 5e7 "elastic stiffness of the tube";
  parameter LandingGear.Units.Force crushForce = 130e3 "crush (initiation and plateau) force F_int (seed 004: 130 kN)";
  parameter LandingGear.Units.Length crushStrokeMax = 0.23 "usable crush stroke (seed 004: 230 mm)";
  parameter LandingGear.Units.Time relaxationTime = 2e-6 "viscoplastic relaxation time of the crush law";
  LandingGear.Units.Length compression "total shortening of the tube (elastic + crush)";
  LandingGear.Units.Length crush(start=0, fixed=true) "permanent (plastic) crush";
  LandingGear.Units.Force force "compressive force in the tube";
  LandingGear.Units.Energy energyAbsorbed(start=0, fixed=true) "energy dissipated by crushing";
  Boolean crushing "tube is crushing now";
  Boolean crushed(start=false, fixed=true) "tube has started to crush";
  LandingGear.Control.Interfaces.RealOutput crushOutput(unit="m") "permanent crush as a signal (= crush)"
    annotation (Placement(transformation(origin={0,-110}, extent={{-10,-10},{10,10}}, rotation=-90)));
protected
  LandingGear.Units.Velocity crushRate "der(crush), never negative";
initial equation
  assert(stiffness > 0, getInstanceName() + ": stiffness must be > 0, got " + String(stiffness));
  assert(crushForce > 0, getInstanceName() + ": crushForce must be > 0, got " + String(crushForce));
  assert(crushStrokeMax > 0, getInstanceName() + ": crushStrokeMax must be > 0, got " + String(crushStrokeMax));
  assert(relaxationTime > 0, getInstanceName() + ": relaxationTime must be > 0, got " + String(relaxationTime));
equation
  compression = lengthUndeformed - s_rel;
  force = stiffness*(compression - crush);
  crushRate = noEvent(max(force - crushForce, 0)*max(min((crushStrokeMax - crush)/1e-4, 1), 0))
    /(stiffness*relaxationTime);
  der(crush) = crushRate;
  der(energyAbsorbed) = force*crushRate;
  f = -force;
  crushing = noEvent(crushRate > 0);
  crushOutput = crush;
  when force > crushForce then
    crushed = true;
  end when;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-70,30},{70,-30}}, lineColor={0,0,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Line(points={{-40,30},{-30,-30},{-20,30},{-10,-30},{0,30},{10,-30},{20,30}}, color={0,0,0}),
      Line(points={{-100,0},{-70,0}}, color={0,127,0}), Line(points={{70,0},{100,0}}, color={0,127,0}),
      Text(extent={{-150,80},{150,40}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-40},{150,-70}}, textString="%crushForce N", textColor={0,0,0})}),
    Documentation(info="<html>
<p>Crash tube of the NH90 TTH nose gear (seed 004 &sect;2.4, fig. 2.6 and 3.4), in series with the
shock absorber. Compression <code>x = lengthUndeformed - (flange_b.s - flange_a.s)</code>, permanent crush
<code>c</code>:</p>
<pre>  F = k*(x - c)
  der(c) = max(F - F_crush, 0)/(k*tau)     while c &lt; crushStrokeMax, else 0</pre>
<p>Below the crush force the tube is an elastic spring; above it the tube flows plastically at a
force that exceeds <code>F_crush</code> only by <code>k*tau*der(c)</code> (a viscoplastic overstress,
about 1 kN at 10 m/s with the defaults), so the force-stroke curve is elastic up to 130 kN and then a
flat plateau, as in fig. 3.4. <code>der(c) &ge; 0</code>: the crush never recovers, and on unloading the
tube springs back elastically only by <code>F/k</code>. After the usable crush stroke (230 mm) the tube
is solid again (elastic). No events are needed (the law is continuous), which avoids the stiction
lock-up and relaxation problems that seed 004 &sect;3.5 reports for the DADS friction and damper elements.
<code>energyAbsorbed</code> is the plastic work, the shaded area of fig. 3.4. <code>crushOutput</code> is the
crush as a signal, for a model that fits the tube conditionally and reads the crush through a connector
(<code>Examples.NH90PartialLanding</code>).</p>
</html>"));
end CrashTube;
