within LandingGear.BondGraph;
package Interfaces "Bond port (effort, flow) and partial bond-graph elements"
  extends LandingGear.Icons.InterfacesPackage;

  connector BondPort "Bond-graph port: effort e and flow f (positive into the element)"
    Real e "effort (pressure, force, torque, temperature, voltage, ...)";
    flow Real f "flow into the element (volume flow, speed, angular speed, heat/entropy flow, current, ...)";
    annotation (defaultComponentName="port",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,0},
        fillColor={255,170,0}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Acausal bond: effort <code>e</code> and flow <code>f</code>,
positive into the element, so <code>e&middot;f</code> is the power the element receives. Connecting
several bond ports at one point is a 0-junction (common effort, flows sum to zero).</p></html>"));
  end BondPort;

  partial model PartialOnePort "Bond-graph element with one port"
    BondPort port "bond" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    Real e "effort at the port";
    Real f "flow into the element";
  equation
    e = port.e;
    f = port.f;
    annotation (Documentation(info="<html><p>Base of Se, Sf, C, I and R elements. The bond's
half-arrow points into the element, so power e&middot;f enters it.</p></html>"));
  end PartialOnePort;

  partial model PartialTwoPort "Bond-graph element with two ports (TF, GY)"
    BondPort port_a "input bond (power in)" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    BondPort port_b "output bond (power out)" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    Real e1 "effort at port_a";
    Real f1 "flow into port_a";
    Real e2 "effort at port_b";
    Real f2 "flow out of port_b";
  equation
    e1 = port_a.e;
    f1 = port_a.f;
    e2 = port_b.e;
    f2 = -port_b.f;
    annotation (Documentation(info="<html><p>Base of two-port elements: power e1&middot;f1 enters at
<code>port_a</code> and e2&middot;f2 leaves at <code>port_b</code>.</p></html>"));
  end PartialTwoPort;

  annotation (Documentation(info="<html><p>The bond-graph connector and the partial elements.</p></html>"));
end Interfaces;
