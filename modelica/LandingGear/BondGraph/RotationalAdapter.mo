within LandingGear.BondGraph;
model RotationalAdapter "Bond port to rotational flange: e = torque on the network, f = angular velocity"
  LandingGear.BondGraph.Interfaces.BondPort port "bond side" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Mechanical.Rotational.Interfaces.Flange_b flange "rotational side" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  Real P "power passing from the bond graph into the domain network, port.e*port.f";
  LandingGear.Units.AngularVelocity w "flange angular velocity der(flange.phi)";
equation
  w = der(flange.phi);
  port.f = w;
  port.e = -flange.tau;
  P = port.e*port.f;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-90,0},{-20,0},{-40,20}}, color={0,0,0}), Line(points={{20,0},{90,0}}, color={95,95,95}, thickness=1),
      Text(extent={{-150,80},{150,45}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Effort = torque [N.m] that the bond graph applies on the rotational network
(<code>port.e = -flange.tau</code>); flow = angular velocity <code>der(flange.phi)</code> [rad/s].</p>
<p>Sign convention (all adapters): seen from the bond graph, the adapter <em>is</em> the domain
network, i.e. one more element whose bond points into it: <code>port.e</code> is the effort applied to
the network and <code>port.f</code> the flow into it, so the power <code>port.e*port.f</code> that
leaves the bond graph is exactly the power that enters the network through the domain connector
(nothing is stored or lost; tested in <code>LandingGear.Tests.BondGraph.AdapterEnergy</code>).</p></html>"));
end RotationalAdapter;
