within LandingGear.Controllers;
block BrakingEfficiency "Braking efficiency eta = T_M,mean/T_M,max over the braking time (seed 000 eq. 5.28)"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Force TMmaxMin = 1 "smallest integral of TMmax per second taken as 'braking has started' (> 0)";
  LandingGear.Control.Interfaces.RealInput TM(unit="N") "braking force T_M delivered by the tyre"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.RealInput TMmax(unit="N") "largest braking force available, mu_max*N_M at the current load (eq. 5.23a)"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  LandingGear.Control.Interfaces.BooleanInput braking "true while the brakes are applied (the averaging window)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  LandingGear.Control.Interfaces.RealOutput eta(unit="1") "braking efficiency: integral of TM over integral of TMmax in the window"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  Real impulse(start=0, fixed=true, unit="N.s") "time integral of TM while braking";
  Real impulseMax(start=0, fixed=true, unit="N.s") "time integral of TMmax while braking";
  LandingGear.Units.Time tBraking(start=0, fixed=true) "time spent braking";
  LandingGear.Units.Force TMmean "mean braking force in the window";
initial equation
  assert(TMmaxMin > 0, getInstanceName() + ": TMmaxMin must be > 0, got " + String(TMmaxMin));
equation
  der(impulse) = if braking then TM else 0;
  der(impulseMax) = if braking then TMmax else 0;
  der(tBraking) = if braking then 1 else 0;
  TMmean = impulse/noEvent(max(tBraking, 1e-9));
  // seed 000 eq. 5.28 with the load-dependent maximum: eta = mean(T_M)/mean(T_M,max)
  eta = impulse/noEvent(max(impulseMax, TMmaxMin*max(tBraking, 1e-9)));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,60},{80,60}}, color={255,0,0}, pattern=LinePattern.Dash),
      Line(points={{-80,-60},{-60,40},{-40,-20},{-20,50},{0,-10},{20,45},{40,0},{60,40},{80,10}}, color={0,0,127}, thickness=0.5),
      Line(points={{-80,22},{80,22}}, color={0,0,127}, pattern=LinePattern.Dot),
      Text(extent={{-90,-60},{90,-90}}, textString="eta", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The braking efficiency of seed 000 &sect;5.16:</p>
<pre>  eta = T_M,mean / T_M,max                                   (seed 000 eq. 5.28)
      = integral(T_M dt) / integral(T_M,max dt)   over the time the brakes are applied</pre>
<p>T_M,max = mu_max*N_M is the largest force the tyre can give at the current load (eq. 5.23a): the
peak of the friction law times the normal force. Because the load changes during the run (lift,
load transfer), both forces are averaged over the same window, so eta is the share of the available
braking that was used. The seed gives 50-60 % for a well trained pilot and about 90 % for a modern
adaptive anti-skid system.</p>
<p>Worked example (the test): TM = 1000*t N, TMmax = 2000 N, braking from t = 0.5 s: at t = 1.5 s
integral(TM) = 500*(1.5^2 - 0.5^2) = 1000 N.s, integral(TMmax) = 2000 N.s, eta = 0.5.</p>
<p>Before braking starts the output is 0. <code>TMmaxMin</code> only guards the division.</p>
</html>"));
end BrakingEfficiency;
