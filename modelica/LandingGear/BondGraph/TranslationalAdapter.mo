within LandingGear.BondGraph;
model TranslationalAdapter "Bond port to translational flange: e = force on the network, f = flange velocity"
  LandingGear.BondGraph.Interfaces.BondPort port "bond side" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Mechanical.Translational.Interfaces.Flange_b flange "translational side" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  Real P "power passing from the bond graph into the domain network, port.e*port.f";
  LandingGear.Units.Velocity v "flange velocity der(flange.s)";
equation
  v = der(flange.s);
  port.f = v;
  port.e = -flange.f;
  P = port.e*port.f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-90,0},{-20,0},{-40,20}}, color={0,0,0}), Line(points={{20,0},{90,0}}, color={0,127,0}, thickness=1),
      Text(extent={{-150,80},{150,45}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Effort = force [N] that the bond graph applies on the translational network at
<code>flange</code> (the flange variable <code>flange.f</code> is the force the network applies on the
adapter, hence <code>port.e = -flange.f</code>); flow = flange velocity <code>der(flange.s)</code> [m/s].
Power into the network: <code>-flange.f*v = port.e*port.f</code>. The flange position is integrated from
the velocity, so the adapter may add a state (position, start value 0).</p>
<p>Sign convention (all adapters): seen from the bond graph, the adapter <em>is</em> the domain
network, i.e. one more element whose bond points into it: <code>port.e</code> is the effort applied to
the network and <code>port.f</code> the flow into it, so the power <code>port.e*port.f</code> that
leaves the bond graph is exactly the power that enters the network through the domain connector
(nothing is stored or lost; tested in <code>LandingGear.Tests.BondGraph.AdapterEnergy</code>).</p></html>"));
end TranslationalAdapter;
