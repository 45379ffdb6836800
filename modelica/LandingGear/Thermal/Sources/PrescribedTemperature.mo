within LandingGear.Thermal.Sources;
model PrescribedTemperature "Temperature boundary given by an input signal"
  LandingGear.Control.Interfaces.RealInput T(unit="K") "prescribed temperature [K]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Thermal.Interfaces.HeatPort_b port "heat port" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
equation
  port.T = T;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,80},{80,-80}}, lineColor={191,0,0}, fillColor={159,159,223},
      fillPattern=FillPattern.Backward), Text(extent={{-60,30},{60,-30}}, textString="T(t)", textColor={0,0,0}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Infinite reservoir whose temperature follows the input:
<code>port.T = T</code> [K].</p></html>"));
end PrescribedTemperature;
