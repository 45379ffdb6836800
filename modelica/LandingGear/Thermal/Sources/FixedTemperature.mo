within LandingGear.Thermal.Sources;
model FixedTemperature "Fixed temperature boundary (ambient, heat sink)"
  parameter LandingGear.Units.Temperature T = 293.15 "fixed temperature";
  LandingGear.Thermal.Interfaces.HeatPort_b port "heat port" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
initial equation
  assert(T > 0, getInstanceName() + ": T must be > 0 K, got " + String(T));
equation
  port.T = T;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,80},{80,-80}}, lineColor={191,0,0}, fillColor={159,159,223},
      fillPattern=FillPattern.Backward), Text(extent={{-60,30},{60,-30}}, textString="%T K", textColor={0,0,0}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Infinite reservoir: <code>port.T = T</code>, any heat flow. Use it
for the ambient air (e.g. 288.15 K). A temperature &le; 0 K is rejected.</p></html>"));
end FixedTemperature;
