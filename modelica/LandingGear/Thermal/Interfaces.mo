within LandingGear.Thermal;
package Interfaces "Heat port (temperature, heat flow) and partial models"
  extends LandingGear.Icons.InterfacesPackage;

  connector HeatPort "Thermal port: temperature T and heat flow Q_flow (positive into the component)"
    LandingGear.Units.Temperature T "port temperature";
    flow LandingGear.Units.HeatFlowRate Q_flow "heat flow into the component";
    annotation (defaultComponentName="port",
      Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
        graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={191,0,0}, fillColor={191,0,0},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Thermal port. Effort: temperature <code>T</code> [K]; flow: heat
flow rate <code>Q_flow</code> [W], positive into the component. (Heat flow is itself a power; the
bond-graph pseudo pair is T and Q_flow.)</p></html>"));
  end HeatPort;

  connector HeatPort_a "Heat port drawn filled"
    extends HeatPort;
    annotation (defaultComponentName="port_a",
      Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={191,0,0}, fillColor={191,0,0},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Heat port drawn filled.</p></html>"));
  end HeatPort_a;

  connector HeatPort_b "Heat port drawn hollow"
    extends HeatPort;
    annotation (defaultComponentName="port_b",
      Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={191,0,0}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Heat port drawn hollow.</p></html>"));
  end HeatPort_b;

  partial model PartialElement1D "Two heat ports, no storage: Q_flow from port_a to port_b"
    HeatPort_a port_a annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    HeatPort_b port_b annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    LandingGear.Units.TemperatureDifference dT "port_a.T - port_b.T";
    LandingGear.Units.HeatFlowRate Q_flow "heat flow from port_a to port_b";
  equation
    dT = port_a.T - port_b.T;
    port_a.Q_flow = Q_flow;
    port_b.Q_flow = -Q_flow;
    annotation (Documentation(info="<html><p>Base of conduction, convection and radiation elements.</p></html>"));
  end PartialElement1D;

  partial model PartialConditionalHeatPort "Optional heat port through which dissipated power leaves"
    parameter Boolean useHeatPort = false "= true to show the heat port (dissipated power flows out of it)"
      annotation (Evaluate=true, HideResult=true, choices(checkBox=true));
    parameter LandingGear.Units.Temperature T = 293.15 "fixed device temperature when useHeatPort = false"
      annotation (Dialog(enable=not useHeatPort));
    HeatPort_b heatPort(final T=T_heatPort, final Q_flow=-lossPower) if useHeatPort
      "heat port (optional)" annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
    LandingGear.Units.Temperature T_heatPort "temperature of the heat port";
    LandingGear.Units.Power lossPower "power dissipated into heat";
  equation
    if not useHeatPort then
      T_heatPort = T;
    end if;
    annotation (Documentation(info="<html><p>Components that dissipate energy (orifices, dampers,
friction, brakes) extend this model and define <code>lossPower</code>. With
<code>useHeatPort = true</code> the power leaves through <code>heatPort</code> and the device
temperature is that of the port; otherwise the temperature is the parameter <code>T</code>.</p></html>"));
  end PartialConditionalHeatPort;

  annotation (Documentation(info="<html><p>Thermal connector and partial models.</p></html>"));
end Interfaces;
