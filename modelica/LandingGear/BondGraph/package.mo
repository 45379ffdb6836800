within LandingGear;
package BondGraph "Bond-graph elements, junctions and adapters to the domain connectors"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-30,30},{30,-30}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-20,20},{20,-20}}, textString="1", textColor={0,0,0}), Line(points={{-80,0},{-30,0}}, color={255,170,0}, thickness=0.5, arrow={Arrow.None,Arrow.Half}, arrowSize=14), Line(points={{30,0},{80,0}}, color={255,170,0}, thickness=0.5, arrow={Arrow.None,Arrow.Half}, arrowSize=14), Line(points={{0,30},{0,80}}, color={255,170,0}, thickness=0.5, arrow={Arrow.None,Arrow.Half}, arrowSize=14), Line(points={{0,-30},{0,-80}}, color={255,170,0}, thickness=0.5, arrow={Arrow.None,Arrow.Half}, arrowSize=14)}),
    Documentation(info="<html>
<p>Acausal bond graphs on <code>BondGraph.Interfaces.BondPort</code> (effort e, flow f positive into
the element, power e*f), as in the 20-sim model of seed 001 &sect;4:</p>
<ul>
<li>sources <code>Se(e0)</code>, <code>Sf(f0)</code>, <code>MSe</code>, <code>MSf</code> (input u);</li>
<li>storage <code>C(C, q_start)</code> (der(q) = f, e = q/C), <code>I(I, p_start)</code> (der(p) = e,
f = p/I); dissipation <code>R(R)</code>, <code>MR</code> (input u);</li>
<li>two-ports <code>TF(m)</code>/<code>MTF</code> (e1 = m*e2, f2 = m*f1), <code>GY(r)</code>/<code>MGY</code>
(e1 = r*f2, e2 = r*f1);</li>
<li>junctions <code>ZeroJunction(n)</code> (common effort; connecting ports at one point is also a
0-junction) and <code>OneJunction(n, s, strongBond)</code> (common flow, bond orientation s[i] = +1
in / -1 out; <code>strongBond</code> = the bond that sets the flow, the causal stroke, so that the
effort balance is written explicitly for the effort the junction determines);</li>
<li>sensors <code>EffortSensor</code>, <code>FlowSensor</code>;</li>
<li>adapters <code>HydraulicAdapter</code>, <code>TranslationalAdapter</code>,
<code>RotationalAdapter</code>, <code>ThermalAdapter</code>: the domain network appears to the bond graph
as one more element whose bond points into it, so e*f leaving the bond graph is the power entering
the domain connector.</li>
</ul>
<p>The elements are domain-generic, so their parameters (C, I, R, m, r, e0, f0) take the units of
the domain they are used in. Verified in <code>LandingGear.Tests.BondGraph</code>: the series RLC
against its closed form and against a translational mass-spring-damper, mixed bond-graph/domain
models, energy balances across the adapters, and the strong-bond forms of the 1-junction.</p>
<p>All elements use scalar equations, for-equations and reductions <code>sum(... for i in 1:n)</code>
only, so that the FMU export (<code>landinggear build</code>, rumoca target) translates them; the
seed-001 landing drawn with them, <a href=\"modelica://LandingGear.Examples.AntiSkidLandingBondGraph\">AntiSkidLandingBondGraph</a>,
builds to an FMU whose Co-Simulation run reproduces rumoca's.</p>
</html>"));
end BondGraph;
