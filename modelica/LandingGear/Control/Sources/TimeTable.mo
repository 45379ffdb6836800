within LandingGear.Control.Sources;
block TimeTable "Piecewise-linear function of time from a table {{t1, y1}, {t2, y2}, ...}"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real table[:, 2] = {{0, 0}, {1, 1}} "rows {time, value}, times increasing";
  parameter Real offset = 0 "added to the table value";
  parameter LandingGear.Units.Time startTime = 0 "table time 0 corresponds to startTime";
initial equation
  assert(size(table, 1) >= 1, getInstanceName() + ": table must have at least one row");
equation
  y = offset + LandingGear.Control.Internal.interpolate(table, time - startTime);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-40,20},{0,0},{40,60},{80,60}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = offset + interp(table, time - startTime)</code>: linear
interpolation between the rows, first/last value held outside the table (e.g. a pilot brake-pedal
history or a measured pressure trace).</p></html>"));
end TimeTable;
