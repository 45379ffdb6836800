within LandingGear.Tyres;
package RunwayProfile "Runway unevenness under a rolling tyre: 1-cosine bump, step, table of measured points (the ground input y_g of seed 003)"
  extends LandingGear.Icons.Package;

  type Shape = enumeration(
      flat "flat runway",
      oneMinusCosine "1-cosine bump of height h over the length L",
      step "step of height h, rising over the length L (a ramp; L small for a sharp step)",
      table "piecewise linear table of measured points (distance, height)")
    "Shape of the runway profile"
    annotation (Documentation(info="<html><p>Shape of
<a href=\"modelica://LandingGear.Tyres.RunwayProfile.ProfileSource\">ProfileSource</a>.</p></html>"));

  function height "Runway height at a distance x along the runway"
    extends LandingGear.Icons.Function;
    input Shape shape "profile shape";
    input LandingGear.Units.Length x "distance along the runway";
    input LandingGear.Units.Length x0 "start of the bump or step";
    input LandingGear.Units.Length L "length of the bump, or rise length of the step (> 0)";
    input LandingGear.Units.Length h "height of the bump or step";
    input Real xs[:] "table: distances, strictly increasing";
    input Real ys[size(xs, 1)] "table: heights";
    output LandingGear.Units.Position y "runway height";
  protected
    Real u "(x - x0)/L";
  algorithm
    u := (x - x0)/L;
    y := if shape == Shape.oneMinusCosine then (if u <= 0 or u >= 1 then 0
        else 0.5*h*(1 - cos(2*3.14159265358979*u)))
      elseif shape == Shape.step then (if u <= 0 then 0 elseif u >= 1 then h else h*u)
      elseif shape == Shape.table then LandingGear.ShockAbsorbers.Utilities.interpolate(xs, ys, x)
      else 0;
    annotation (Documentation(info="<html><p>1-cosine bump
<code>y = h/2 (1 - cos(2 pi (x - x0)/L))</code> on <code>x0 &lt; x &lt; x0 + L</code> (zero elsewhere);
step <code>y = h (x - x0)/L</code> rising to <code>h</code> at <code>x0 + L</code>; table: linear
interpolation, constant beyond the ends.</p></html>"));
  end height;

  function heightRate "Rate of the runway height under a tyre rolling at a speed: V dy/dx (the derivative of height)"
    extends LandingGear.Icons.Function;
    input Shape shape "profile shape";
    input LandingGear.Units.Velocity speed "rolling speed V";
    input LandingGear.Units.Length x "distance along the runway";
    input LandingGear.Units.Length x0 "start of the bump or step";
    input LandingGear.Units.Length L "length of the bump, or rise length of the step (> 0)";
    input LandingGear.Units.Length h "height of the bump or step";
    input Real xs[:] "table: distances, strictly increasing";
    input Real ys[size(xs, 1)] "table: heights";
    output LandingGear.Units.Velocity yRate "V dy/dx";
  protected
    Real u "(x - x0)/L";
    Integer n "number of table points";
    Integer i "table segment";
  algorithm
    u := (x - x0)/L;
    n := size(xs, 1);
    i := 1;
    for k in 1:n - 1 loop
      i := if x > xs[k] then k else i;
    end for;
    yRate := speed*(if shape == Shape.oneMinusCosine then (if u <= 0 or u >= 1 then 0
        else 3.14159265358979*h/L*sin(2*3.14159265358979*u))
      elseif shape == Shape.step then (if u <= 0 or u >= 1 then 0 else h/L)
      elseif shape == Shape.table then (if n < 2 or x <= xs[1] or x >= xs[n] then 0
        else (ys[i + 1] - ys[i])/(xs[i + 1] - xs[i]))
      else 0);
    annotation (Documentation(info="<html><p>The speed times the derivative of
<a href=\"modelica://LandingGear.Tyres.RunwayProfile.height\">height</a> with respect to the distance, the slope
<code>pi h/L sin(2 pi (x - x0)/L)</code> on the bump, <code>h/L</code> on the step's rise, the slope of the
table segment.</p></html>"));
  end heightRate;

  function increasing "True if a vector is strictly increasing"
    extends LandingGear.Icons.Function;
    input Real xs[:] "vector";
    output Boolean ok "xs[k+1] > xs[k] for every k";
  algorithm
    ok := true;
    for k in 1:size(xs, 1) - 1 loop
      ok := ok and xs[k + 1] > xs[k];
    end for;
    annotation (Documentation(info="<html><p>Checks a table's abscissae.</p></html>"));
  end increasing;

  model ProfileSource "Runway height under a tyre rolling at a constant speed: a prescribed vertical position (ground input y_g)"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
    parameter Shape shape = Shape.oneMinusCosine "profile shape";
    parameter LandingGear.Units.Velocity speed = 10 "rolling (taxi) speed";
    parameter LandingGear.Units.Length x_start = 0 "distance rolled at t = 0";
    parameter LandingGear.Units.Length bumpStart = 2 "where the bump or step starts";
    parameter LandingGear.Units.Length bumpLength = 3 "length of the bump, or rise length of the step";
    parameter LandingGear.Units.Length bumpHeight = 0.03 "height of the bump or step";
    parameter Real tableX[:](each unit="m") = {0, 1} "table: distances (strictly increasing)";
    parameter Real tableY[size(tableX, 1)](each unit="m") = {0, 0} "table: heights";
    LandingGear.Units.Length x "distance rolled";
    LandingGear.Units.Position y "runway height (the flange position)";
    LandingGear.Units.Velocity yRate "der(y) = speed*dy/dx";
  protected
    parameter LandingGear.Units.Length L = max(bumpLength, 1e-12) "guarded length (the assert reports a bad value)";
  initial equation
    assert(speed >= 0, getInstanceName() + ": speed must be >= 0, got " + String(speed));
    assert(bumpLength > 0, getInstanceName() + ": bumpLength must be > 0, got " + String(bumpLength));
    assert(size(tableX, 1) >= 2, getInstanceName() + ": the table needs at least 2 points, got "
      + String(size(tableX, 1)));
    assert(increasing(tableX), getInstanceName() + ": tableX must be strictly increasing");
    y = height(shape, x, bumpStart, L, bumpHeight, tableX, tableY);
  equation
    x = x_start + speed*time;
    yRate = heightRate(shape, speed, x, bumpStart, L, bumpHeight, tableX, tableY);
    der(y) = yRate;
    flange.s = y;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Line(points={{-90,-20},{-40,-20},{-30,-14},{-20,2},{-10,14},{0,20},{10,14},{20,2},{30,-14},{40,-20},{90,-20}},
          color={0,0,0}, thickness=1, smooth=Smooth.Bezier),
        Line(points={{-80,-20},{-100,-40}}), Line(points={{-40,-20},{-60,-40}}), Line(points={{0,-20},{-20,-40}}),
        Line(points={{40,-20},{20,-40}}), Line(points={{80,-20},{60,-40}}),
        Line(points={{-60,40},{0,40}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
        Text(extent={{-60,80},{0,50}}, textString="V", textColor={0,0,255}),
        Line(points={{90,0},{100,0}}, color={0,127,0}),
        Text(extent={{-150,-50},{150,-90}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>The ground under a tyre that rolls along the runway at <code>speed</code>: the vertical position
<code>y_g(t) = y(x_start + V t)</code> of seed 003's two-mass model, for the flange that the vertical tyre
stands on (<code>Vertical.LoadDeflection.flange_a</code>). Shapes
(<a href=\"modelica://LandingGear.Tyres.RunwayProfile.height\">height</a>): a 1-cosine bump, a step
rising over <code>bumpLength</code>, or a table of measured (distance, height) points. The height is
integrated from its rate <code>V dy/dx</code>, which is known in closed form, so that the tyre's damping
sees the ground velocity without differentiating the profile.</p>
</html>"));
  end ProfileSource;

  annotation (Documentation(info="<html><p>Runway unevenness for taxi and take-off runs: the ground input
<code>y_g</code> of the seed 003 two-mass gear model (see
<a href=\"modelica://LandingGear.Examples.TaxiBump\">Examples.TaxiBump</a>).</p></html>"));
end RunwayProfile;
