within LandingGear.Thermal.Sources;
model FixedHeatFlow "Constant heat flow injected into the connected component"
  parameter LandingGear.Units.HeatFlowRate Q_flow = 0 "heat flow leaving the source into the port's component";
  LandingGear.Thermal.Interfaces.HeatPort_b port "heat port" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
equation
  port.Q_flow = -Q_flow;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,0},{80,0}}, color={191,0,0}, thickness=1, arrow={Arrow.None,Arrow.Filled}),
      Text(extent={{-80,60},{80,10}}, textString="%Q_flow W", textColor={0,0,0}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Heat source: <code>Q_flow</code> [W] flows out of the source into
the component connected to <code>port</code> (<code>port.Q_flow = -Q_flow</code>).</p></html>"));
end FixedHeatFlow;
