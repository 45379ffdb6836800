within LandingGear.Control.Sources;
block Step "Step: y = offset, then offset + height from startTime"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real height = 1 "height of the step";
  parameter Real offset = 0 "output before the step";
  parameter LandingGear.Units.Time startTime = 0 "time of the step";
equation
  y = offset + (if time < startTime then 0 else height);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{0,-60},{0,60},{80,60}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = offset</code> for <code>time &lt; startTime</code>,
<code>offset + height</code> afterwards.</p></html>"));
end Step;
