within LandingGear.Control.Sources;
block BooleanStep "Boolean step: startValue before startTime, not startValue afterwards"
  extends LandingGear.Control.Interfaces.BooleanSO;
  parameter LandingGear.Units.Time startTime = 0 "time of the step";
  parameter Boolean startValue = false "output before startTime";
equation
  y = if time >= startTime then not startValue else startValue;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Line(points={{-80,-60},{0,-60},{0,60},{80,60}}, color={255,0,255}, thickness=1), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = startValue</code> for <code>time &lt; startTime</code>,
<code>not startValue</code> from <code>startTime</code> on.</p></html>"));
end BooleanStep;
