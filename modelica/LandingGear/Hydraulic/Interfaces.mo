within LandingGear.Hydraulic;
package Interfaces "Hydraulic connector (pressure, volume flow) and partial models"
  extends LandingGear.Icons.InterfacesPackage;

  connector Port "Hydraulic port: pressure p and volume flow q (positive into the component)"
    LandingGear.Units.Pressure p "pressure at the port";
    flow LandingGear.Units.VolumeFlowRate q "volume flow into the component";
    annotation (defaultComponentName="port",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,255}, fillColor={0,0,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Hydraulic port. Effort: pressure <code>p</code> [Pa]; flow:
volume flow rate <code>q</code> [m3/s], positive when oil enters the component. Power p&middot;q.</p></html>"));
  end Port;

  connector Port_a "Hydraulic port drawn filled (conventional inlet)"
    extends Port;
    annotation (defaultComponentName="port_a",
      Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,255}, fillColor={0,0,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Hydraulic port drawn filled.</p></html>"));
  end Port_a;

  connector Port_b "Hydraulic port drawn hollow (conventional outlet)"
    extends Port;
    annotation (defaultComponentName="port_b",
      Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,255}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Hydraulic port drawn hollow.</p></html>"));
  end Port_b;

  partial model PartialTwoPort "Two ports with no storage: q enters at port_a and leaves at port_b"
    Port_a port_a "inlet" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    Port_b port_b "outlet" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    LandingGear.Units.PressureDifference dp "pressure drop port_a.p - port_b.p";
    LandingGear.Units.VolumeFlowRate q "volume flow from port_a to port_b";
  equation
    dp = port_a.p - port_b.p;
    q = port_a.q;
    port_a.q + port_b.q = 0;
    annotation (Documentation(info="<html><p>Base of resistive hydraulic elements (orifices, valves,
lines without storage): the flow <code>q</code> entering <code>port_a</code> leaves at
<code>port_b</code>; <code>dp = port_a.p - port_b.p</code>. Dissipated power dp&middot;q.</p></html>"));
  end PartialTwoPort;

  partial model PartialOnePort "One hydraulic port"
    Port_a port "hydraulic port" annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
    annotation (Documentation(info="<html><p>Base of one-port hydraulic components (sources,
volumes, accumulators).</p></html>"));
  end PartialOnePort;

  annotation (Documentation(info="<html><p>The hydraulic connector and the partial models hydraulic
components extend.</p></html>"));
end Interfaces;
