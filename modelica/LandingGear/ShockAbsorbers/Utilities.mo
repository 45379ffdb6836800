within LandingGear.ShockAbsorbers;
package Utilities "Functions and blocks shared by the shock-absorber models (tables, peak hold)"
  extends LandingGear.Icons.Package;

  function interpolate "Linear interpolation in a table given as abscissa and ordinate vectors, constant beyond the ends"
    extends LandingGear.Icons.Function;
    input Real xs[:] "abscissae, strictly increasing";
    input Real ys[size(xs, 1)] "ordinates";
    input Real x "abscissa";
    output Real y "interpolated ordinate";
  protected
    Integer n "number of points";
    Integer i "interval index";
  algorithm
    n := size(xs, 1);
    i := 1;
    for k in 1:n - 1 loop
      i := if x > xs[k] then k else i;
    end for;
    y := if n == 1 or x <= xs[1] then ys[1] elseif x >= xs[n] then ys[n]
      else ys[i] + (ys[i + 1] - ys[i])*(x - xs[i])/(xs[i + 1] - xs[i]);
    annotation (Documentation(info="<html><p>Piecewise-linear interpolation of the points
<code>(xs[i], ys[i])</code>, held constant outside the table (DADS curve elements with
<code>SLOPE.LEFT = SLOPE.RIGHT = 0</code>, seed 004 PRESSCU/EMERCU). Written with a for loop and
if-expressions (rumoca 0.10.2 cannot lower general while loops in functions).</p></html>"));
  end interpolate;

  function firstOpening "Abscissa after which the ordinate of a table first becomes positive"
    extends LandingGear.Icons.Function;
    input Real xs[:] "abscissae";
    input Real ys[size(xs, 1)] "ordinates";
    output Real x0 "last abscissa with y <= 0 before the first y > 0 (valve cracking value)";
  protected
    Boolean closed "no positive ordinate met yet";
  algorithm
    x0 := xs[size(xs, 1)];
    closed := true;
    for k in 1:size(xs, 1) loop
      x0 := if closed and ys[k] <= 0 then xs[k] else x0;
      closed := closed and ys[k] <= 0;
    end for;
    annotation (Documentation(info="<html><p>Cracking pressure of a valve given as area-vs-pressure
table: the abscissa of the last zero-area point before the area becomes positive
(170 bar for PRESSCU, 230 bar for EMERCU, seed 004).</p></html>"));
  end firstOpening;

  function endStopForce "Push of a damped end stop: max(k*delta + d*min(delta/deltaD, 1)*der(delta), 0)"
    extends LandingGear.Icons.Function;
    input Real delta(unit="m") "penetration of the stop (>= 0)";
    input Real deltaRate(unit="m/s") "rate of the penetration";
    input Real k(unit="N/m") "stop stiffness k_l";
    input Real d(unit="N.s/m") "stop damping d_l";
    input Real deltaD(unit="m") "penetration over which the damping rises from zero to d_l (> 0)";
    output Real f(unit="N") "force of the stop, >= 0 (it pushes only)";
  algorithm
    f := max(k*delta + d*min(delta/deltaD, 1)*deltaRate, 0);
    annotation (Documentation(info="<html><p>The end-stop law of
<a href=\"modelica://LandingGear.ShockAbsorbers.OleoPneumaticStrut\">OleoPneumaticStrut</a> (seed 002
eq. 12 with its damping): <code>F = max(k_l*delta + d_l*min(delta/delta_d, 1)*der(delta), 0)</code>,
zero at contact (<code>delta = 0</code>), continuous, and never pulling. Both stops use it, each with its
own penetration and penetration rate. Example: <code>k = 1e8</code>, <code>d = 4e4</code> (zeta_l = 0.2 on 100 kg),
<code>delta_d = 1e-5</code>, <code>delta = 5e-6</code> closing at 0.1 m/s: 500 + 2000 = 2500 N; opening at 1 m/s: 0 (not -19500).</p></html>"));
  end endStopForce;

  block PeakHold "Running maximum of a signal (exact at the peak, no events)"
    extends LandingGear.Control.Interfaces.SISO;
    parameter LandingGear.Units.Time T = 1e-4 "tracking time constant while the input rises";
    parameter Real yNominal = 1 "scale of the signal (numerics only, > 0): the solver's absolute tolerance on yState is rtol*yNominal";
    Real yState(start=0, nominal=yNominal) "held maximum";
  initial equation
    assert(T > 0, getInstanceName() + ": T must be > 0, got " + String(T));
    assert(yNominal > 0, getInstanceName() + ": yNominal must be > 0, got " + String(yNominal));
    yState = u;
  equation
    der(yState) = noEvent(max(u - yState, 0))/T;
    y = max(u, yState);
    annotation (Icon(graphics={Line(points={{-80,-60},{-40,20},{0,60},{40,10},{80,-40}}, color={0,0,127}),
      Line(points={{-80,60},{80,60}}, color={255,0,0}, pattern=LinePattern.Dash),
      Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Running maximum <code>y(t) = max over [0,t] of u</code>. The held
value <code>yState</code> follows the input with time constant <code>T</code> while the input is
above it (<code>der(yState) = max(u - yState, 0)/T</code>, continuous, so no event is needed), and
the output is <code>y = max(u, yState)</code>, which is exactly the current input while it rises
and therefore exact at the peak itself. <code>yNominal</code> is the size of the signal (e.g. 1e5 N
for a gear force): importers scale their absolute tolerance on <code>yState</code> by it.</p></html>"));
  end PeakHold;

  annotation (Documentation(info="<html><p>Table interpolation and a running-maximum block used by
<code>OleoPneumaticStrut</code>, <code>CrashTube</code> and the landing-impact examples. The orifice
law of the struts is the library's
<a href=\"modelica://LandingGear.Hydraulic.orificeFlow\">Hydraulic.orificeFlow</a> (with
<code>dpTransition = dpLaminar</code>).</p></html>"));
end Utilities;
