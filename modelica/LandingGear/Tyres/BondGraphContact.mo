within LandingGear.Tyres;
model BondGraphContact "Bond-graph R element of the tyre-runway contact: friction force from the slip velocity"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter LandingGear.Tyres.Friction.FrictionLaw law = LandingGear.Tyres.Friction.FrictionLaw.burckhardt "friction law";
  parameter LandingGear.Tyres.Friction.RunwayCondition runway = LandingGear.Tyres.Friction.RunwayCondition.dry "runway condition";
  parameter LandingGear.Units.Velocity v_eps = 1 "speed below which the slip denominator is held (> 0)";
  LandingGear.Control.Interfaces.RealInput N(unit="N") "normal force on the tyre"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={-40,120})));
  LandingGear.Control.Interfaces.RealInput v(unit="m/s") "aircraft (axle) speed"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={40,120})));
  LandingGear.Control.Interfaces.RealOutput slip "slip ratio f/max(|v|, v_eps)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  LandingGear.Units.Power P_loss "power dissipated in the contact patch";
  LandingGear.Tyres.FrictionCurve curve(final law=law, final runway=runway) "mu(slip)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
initial equation
  assert(v_eps > 0, getInstanceName() + ": v_eps must be > 0, got " + String(v_eps));
equation
  slip = f/noEvent(max(abs(v), v_eps));
  curve.u = slip;
  e = curve.y*N;
  P_loss = e*f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,30},{70,-30}}, textString="MR mu", textColor={0,0,0}),
      Text(extent={{-150,-50},{150,-90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Tyre-runway friction as a nonlinear resistance of the bond graph of seed 001 &sect;4 (Fig. 8,
\"friction coeff\" table): the flow is the slip velocity v - omega*R of a 0-junction between the
aircraft and the tyre (through a TF of modulus 1/R), the effort is the friction force</p>
<pre>  slip = f/max(|v|, v_eps),   e = mu(slip; law, runway)*N</pre>
<p>with the laws of <a href=\"modelica://LandingGear.Tyres.Friction\">Friction</a> (seed 001 eq. 2).
Power e*f &ge; 0 is dissipated in the contact patch.</p>
</html>"));
end BondGraphContact;
