within LandingGear.Control.Components;
block Integrator "Integrator y = k * integral(u), optional output limits with anti-windup and reset"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real k = 1 "integrator gain (1/s)";
  parameter Real y_start = 0 "initial output";
  parameter Boolean useLimits = false "= true: hold y within [yMin, yMax] (integration stops at a limit)"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter Real yMax = 1 "upper output limit (useLimits = true)" annotation (Dialog(enable=useLimits));
  parameter Real yMin = -yMax "lower output limit (useLimits = true)" annotation (Dialog(enable=useLimits));
  parameter Boolean useReset = false "= true: the rising edge of the input reset sets y = y_reset"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter Real y_reset = 0 "output after a reset (useReset = true)" annotation (Dialog(enable=useReset));
  LandingGear.Control.Interfaces.BooleanInput reset if useReset "reset y to y_reset on a rising edge"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={60,-120})));
  Boolean saturated "= true while the output is held at a limit";
protected
  LandingGear.Control.Interfaces.BooleanInput reset_internal "reset or false";
initial equation
  assert(not useLimits or yMax >= yMin, getInstanceName() + ": yMax must be >= yMin, got yMax = "
    + String(yMax) + ", yMin = " + String(yMin));
  assert(not useLimits or (y_start >= yMin and y_start <= yMax), getInstanceName()
    + ": y_start must lie within [yMin, yMax], got " + String(y_start));
  y = y_start;
equation
  connect(reset, reset_internal);
  if not useReset then
    reset_internal = false;
  end if;
  saturated = useLimits and ((y >= yMax and k*u > 0) or (y <= yMin and k*u < 0));
  der(y) = if saturated then 0 else k*u;
  when reset_internal then
    reinit(y, y_reset);
  end when;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-70},{70,70}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{0,-10},{80,-70}}, textString="I", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>der(y) = k*u</code>, <code>y(0) = y_start</code>.</p>
<p>With <code>useLimits = true</code> integration stops while the output sits at a limit and the
input would drive it further (conditional integration, the simplest anti-windup): the output never
leaves [yMin, yMax] and leaves the limit as soon as the input changes sign. With
<code>useReset = true</code> a rising edge of the Boolean input <code>reset</code> re-initialises
<code>y = y_reset</code> (e.g. at touchdown).</p></html>"));
end Integrator;
