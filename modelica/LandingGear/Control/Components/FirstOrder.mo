within LandingGear.Control.Components;
block FirstOrder "First-order lag k/(T*s + 1)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real k = 1 "static gain";
  parameter LandingGear.Units.Time T = 1 "time constant (> 0)";
  parameter Boolean steadyStateInit = false "= true: start in steady state (der(y) = 0) instead of y = y_start";
  parameter Real y_start = 0 "initial output (steadyStateInit = false)";
initial equation
  assert(T > 0, getInstanceName() + ": T must be > 0, got " + String(T));
  if steadyStateInit then
    der(y) = 0;
  else
    y = y_start;
  end if;
equation
  T*der(y) = k*u - y;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-70},{-60,-10},{-40,20},{-20,38},{0,48},{30,56},{80,60}}, color={0,0,127}, smooth=Smooth.Bezier),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{0,0},{80,-60}}, textString="PT1", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>T*der(y) + y = k*u</code>: after a unit step from rest the
output reaches <code>k*(1 - exp(-1)) = 63.2 %</code> of its final value at <code>t = T</code>.
Used for sensor and actuator lags. <code>T &le; 0</code> is rejected.</p></html>"));
end FirstOrder;
