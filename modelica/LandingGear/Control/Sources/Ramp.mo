within LandingGear.Control.Sources;
block Ramp "Ramp from offset to offset + height over duration, starting at startTime"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real height = 1 "height of the ramp";
  parameter LandingGear.Units.Time duration(min=0) = 1 "duration of the ramp (0: step)";
  parameter Real offset = 0 "output before the ramp";
  parameter LandingGear.Units.Time startTime = 0 "start time of the ramp";
initial equation
  assert(duration >= 0, getInstanceName() + ": duration must be >= 0, got " + String(duration));
equation
  y = offset + (if time < startTime then 0 elseif time < startTime + duration then height*(time - startTime)/duration else height);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-40,-60},{40,60},{80,60}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Linear ramp: <code>y = offset</code> before <code>startTime</code>,
rising linearly by <code>height</code> over <code>duration</code>, then constant
<code>offset + height</code>.</p></html>"));
end Ramp;
