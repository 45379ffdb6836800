within LandingGear.Control.Sources;
block ContinuousClock "Output = time - startTime (+ offset) after startTime"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real offset = 0 "output before startTime";
  parameter LandingGear.Units.Time startTime = 0 "start time";
equation
  y = offset + (if time < startTime then 0 else time - startTime);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,127}), Line(points={{0,0},{0,60}}, color={0,0,127}),
      Line(points={{0,0},{40,-20}}, color={0,0,127}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Elapsed time since <code>startTime</code>. (Named ContinuousClock
because <code>Clock</code> is a built-in type name of Modelica 3.3 synchronous clocks.)</p></html>"));
end ContinuousClock;
