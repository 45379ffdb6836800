within LandingGear.Control.Components;
block SecondOrder "Second-order system k*w^2/(s^2 + 2*D*w*s + w^2)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real k = 1 "static gain";
  parameter LandingGear.Units.AngularFrequency w = 1 "natural angular frequency (> 0)";
  parameter LandingGear.Units.DampingRatio D = 0.7 "damping ratio (>= 0)";
  parameter Real y_start = 0 "initial output";
  parameter Real yd_start = 0 "initial derivative of the output";
  Real yd(nominal=if w > 0 then w else 1) "derivative of the output (nominal w: the output's unit scale over 1/w)";
initial equation
  assert(w > 0, getInstanceName() + ": w must be > 0, got " + String(w));
  assert(D >= 0, getInstanceName() + ": D must be >= 0, got " + String(D));
  y = y_start;
  yd = yd_start;
equation
  der(y) = yd;
  der(yd) = w*w*(k*u - y) - 2*D*w*yd;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-70},{-50,40},{-30,70},{-10,50},{10,20},{30,30},{50,36},{80,34}}, color={0,0,127}, smooth=Smooth.Bezier),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Line(points={{-90,-70},{80,-70}}, color={192,192,192}), Text(extent={{0,0},{80,-60}}, textString="PT2", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>der(der(y)) + 2*D*w*der(y) + w^2*y = k*w^2*u</code>. The step
response of an under-damped system (D &lt; 1) overshoots by <code>exp(-pi*D/sqrt(1 - D^2))</code>
at <code>t = pi/(w*sqrt(1 - D^2))</code>. Seed 001 &sect;4: the servo-valve spool \"linear second
order dynamics\". <code>w &le; 0</code> or <code>D &lt; 0</code> are rejected.</p>
<p>Scaling: <code>yd</code> has the nominal value <code>w</code>, the output's scale (nominal 1)
over the time 1/w in which it moves, so that an integrator that takes its absolute tolerances from
the nominals (atol = rtol*nominal, as fmpy's CVODE does) asks the same relative accuracy of
<code>y</code> and <code>yd</code>. With the unit nominal the rate was held w times tighter than the
output (251 times in the 40 Hz servo valve of <code>BrakeHydraulics.TransferFunctionBrakeLine</code>),
which only costs steps.</p></html>"));
end SecondOrder;
