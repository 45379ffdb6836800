within LandingGear.BrakeHydraulics;
model BondGraphOrifice "Bond-graph R element of a servo-valve land: turbulent orifice modulated by the spool opening"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter LandingGear.Units.VolumeFlowRate qNom = 1.2/60000 "flow of the fully open land at dpNom (> 0)";
  parameter LandingGear.Units.PressureDifference dpNom = 7e6 "pressure drop at which qNom is rated (> 0)";
  parameter LandingGear.Units.PressureDifference dpTurb = 1e5 "laminar-turbulent transition (> 0)";
  parameter LandingGear.Hydraulic.OilProperties oil "oil (its density turns the rating into a land area)";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient of the land (turns the rating into a land area), > 0";
  final parameter LandingGear.Units.Area AFull = qNom/(Cd*sqrt(2*dpNom/oil.rho))
    "area of the fully open land: Cd*AFull*sqrt(2*dpNom/rho) = qNom";
  LandingGear.Control.Interfaces.RealInput opening "land opening, fraction of full opening (>= 0)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  LandingGear.Units.Power P_loss "dissipated power e*f";
  LandingGear.Units.Area A "open area of the land";
initial equation
  assert(qNom > 0, getInstanceName() + ": qNom must be > 0, got " + String(qNom));
  assert(dpNom > 0, getInstanceName() + ": dpNom must be > 0, got " + String(dpNom));
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
equation
  A = AFull*opening;
  f = LandingGear.Hydraulic.orificeFlow(e, A, Cd, oil.rho, oil.nu, 1000, dpTurb);
  P_loss = e*f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,30},{70,-30}}, textString="MR", textColor={0,0,0}),
      Line(points={{-40,-60},{40,60}}, color={0,0,127}, arrow={Arrow.None,Arrow.Filled}),
      Text(extent={{-150,-50},{150,-90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Modulated hydraulic resistance of one servo-valve land in the bond graph of seed 001 &sect;4
(\"through the spool positioning, it is possible to control hydraulic flow rate within the valve\"):
the effort e is the pressure drop across the land, the flow f the volume flow through it:</p>
<pre>  f = k*opening*e/(e^2 + dpTurb^2)^(1/4),   k = qNom/sqrt(dpNom)</pre>
<p>the orifice law of <a href=\"modelica://LandingGear.Hydraulic.orificeFlow\">Hydraulic.orificeFlow</a>
with the fixed transition <code>dpTurb</code> and the land area <code>AFull*opening</code>,
<code>AFull = qNom/(Cd*sqrt(2*dpNom/rho))</code>, as in
<a href=\"modelica://LandingGear.BrakeHydraulics.ServoValve\">ServoValve</a>.
Attach it to a 1-junction between the two pressure nodes (0-junctions).</p>
</html>"));
end BondGraphOrifice;
