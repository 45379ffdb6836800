within LandingGear.Thermal.Sensors;
model TemperatureSensor "Ideal temperature sensor (no heat flow)"
  LandingGear.Thermal.Interfaces.HeatPort_a port "measured port" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Control.Interfaces.RealOutput T(unit="K") "temperature of the port [K]"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  T = port.T;
  port.Q_flow = 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-30,-60},{30,-100}}, lineColor={191,0,0}, fillColor={191,0,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-12,80},{12,-70}}, lineColor={191,0,0}, fillColor={191,0,0}, fillPattern=FillPattern.Solid),
      Line(points={{-90,0},{-12,0}}, color={191,0,0}), Line(points={{12,0},{100,0}}, color={0,0,127}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Outputs <code>T = port.T</code> [K]; draws no heat
(<code>port.Q_flow = 0</code>).</p></html>"));
end TemperatureSensor;
