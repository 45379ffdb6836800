within LandingGear.Control.Components;
block Derivative "Filtered derivative k*s/(T*s + 1)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real k = 1 "gain (s)";
  parameter LandingGear.Units.Time T = 0.01 "filter time constant (> 0)";
  parameter Boolean steadyStateInit = false "= true: filter state starts at u (y(0) = 0); false: x = x_start";
  parameter Real x_start = 0 "initial filter state (steadyStateInit = false)";
  Real x "filter state (low-pass filtered u)";
protected
  parameter LandingGear.Units.Time T_checked = if T > 0 then T else 1
    "T, replaced by 1 when invalid so that initialization reaches the assert on T";
initial equation
  assert(T > 0, getInstanceName() + ": T must be > 0, got " + String(T));
  if steadyStateInit then
    x = u;
  else
    x = x_start;
  end if;
equation
  T_checked*der(x) = u - x;
  y = k*(u - x)/T_checked;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-70},{-70,60},{-60,10},{-40,-40},{0,-65},{80,-70}}, color={0,0,127}, smooth=Smooth.Bezier),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Line(points={{-90,-70},{80,-70}}, color={192,192,192}), Text(extent={{0,60},{80,0}}, textString="DT1", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Realisable derivative <code>y = k*s/(T*s + 1) * u</code>: state
<code>T*der(x) = u - x</code>, output <code>y = k*(u - x)/T</code>. For signals slower than T it is
k*der(u). The state starts at <code>x_start</code> (default) or, with
<code>steadyStateInit = true</code>, at <code>u(0)</code> so that y(0) = 0. <code>T &le; 0</code> is rejected.</p></html>"));
end Derivative;
