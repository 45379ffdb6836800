within LandingGear.Control.Internal;
function interpolate "Piecewise-linear interpolation in a table {{x1, y1}, {x2, y2}, ...} (ends held)"
  extends LandingGear.Icons.Function;
  input Real table[:, 2] "rows {x, y}, x strictly increasing";
  input Real x "abscissa";
  output Real y "interpolated ordinate (first/last y outside the table)";
protected
  Integer n "number of rows";
algorithm
  n := size(table, 1);
  y := table[n, 2];
  for k in 1:n - 1 loop
    if x >= table[k, 1] and x < table[k + 1, 1] then
      y := table[k, 2] + (table[k + 1, 2] - table[k, 2])*(x - table[k, 1])/(table[k + 1, 1] - table[k, 1]);
    end if;
  end for;
  if x < table[1, 1] then
    y := table[1, 2];
  end if;
  annotation (Documentation(info="<html><p>Linear interpolation between the table rows bracketing
<code>x</code>; constant extrapolation (first or last ordinate) outside the table.</p></html>"));
end interpolate;
