within LandingGear.Control.Components;
block Table1D "Piecewise-linear characteristic y = f(u) from a table {{u1, y1}, {u2, y2}, ...}"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real table[:, 2] = {{0, 0}, {1, 1}} "rows {u, y}, u increasing";
equation
  y = LandingGear.Control.Internal.interpolate(table, u);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}),
      Line(points={{-60,20},{60,20}}), Line(points={{-60,-20},{60,-20}}), Line(points={{0,60},{0,-60}}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Static characteristic by linear interpolation in a table, first/last
ordinate held outside (e.g. the friction-coefficient versus slip table of seed 001 &sect;4).</p></html>"));
end Table1D;
