within LandingGear.Control.Components;
block FixedDelay "Pure time delay y(t) = u(t - delayTime)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter LandingGear.Units.Time delayTime = 0.1 "delay (>= 0)";
initial equation
  assert(delayTime >= 0, getInstanceName() + ": delayTime must be >= 0, got " + String(delayTime));
equation
  y = delay(u, delayTime);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-60,-60},{-60,40},{-20,40},{-20,-60},{80,-60}}, color={192,192,192}),
      Line(points={{-80,-60},{-20,-60},{-20,40},{20,40},{20,-60},{80,-60}}, color={0,0,127}, thickness=1),
      Text(extent={{-80,90},{80,50}}, textString="%delayTime s", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = delay(u, delayTime)</code>, the built-in Modelica delay
operator (supported by rumoca 0.10.2 and by OpenModelica). Before <code>t = delayTime</code> the
output is the initial input u(0). For a finite-dimensional approximation (linearisation, FMU
targets without delay buffers such as this library's rumoca target, whose build stops at
<code>delay()</code>) use <code>PadeDelay</code>.</p></html>"));
end FixedDelay;
