within LandingGear.Control.Sources;
block Sine "Sine wave y = offset + amplitude*sin(2*pi*f*(t - startTime) + phase)"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real amplitude = 1 "amplitude";
  parameter LandingGear.Units.Frequency f = 1 "frequency";
  parameter LandingGear.Units.Angle phase = 0 "phase at startTime";
  parameter Real offset = 0 "offset";
  parameter LandingGear.Units.Time startTime = 0 "output = offset before startTime";
  constant Real pi = 3.14159265358979323846;
equation
  y = offset + (if time < startTime then 0 else amplitude*sin(2*pi*f*(time - startTime) + phase));
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,0},{-60,50},{-40,70},{-20,50},{0,0},{20,-50},{40,-70},{60,-50},{80,0}},
      color={0,0,127}, smooth=Smooth.Bezier), Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = offset + amplitude*sin(2*pi*f*(time - startTime) + phase)</code>
for <code>time &ge; startTime</code>, <code>offset</code> before.</p></html>"));
end Sine;
