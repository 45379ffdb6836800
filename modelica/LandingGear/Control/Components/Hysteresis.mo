within LandingGear.Control.Components;
block Hysteresis "Relay with hysteresis: on above uHigh, off below uLow (Boolean and Real outputs)"
  extends LandingGear.Control.Interfaces.RealToBoolean;
  parameter Real uLow = 0 "switch off when u falls below uLow";
  parameter Real uHigh = 1 "switch on when u rises above uHigh";
  parameter Boolean pre_y_start = false "initial state of the relay";
  parameter Real yLow = 0 "value of y_real when off";
  parameter Real yHigh = 1 "value of y_real when on";
  LandingGear.Control.Interfaces.RealOutput y_real "yHigh when on, yLow when off"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
initial equation
  assert(uHigh > uLow, getInstanceName() + ": uHigh must be > uLow, got uHigh = " + String(uHigh) + ", uLow = " + String(uLow));
  pre(y) = pre_y_start;
equation
  y = (not pre(y) and u > uHigh) or (pre(y) and u >= uLow);
  y_real = if y then yHigh else yLow;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-50},{20,-50},{20,50},{80,50}}, color={255,0,255}, thickness=1),
      Line(points={{-20,-50},{-20,50},{20,50}}, color={255,0,255}, thickness=1),
      Line(points={{0,-80},{0,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Relay: the output switches on when <code>u &gt; uHigh</code> and off
when <code>u &lt; uLow</code>; between the two it keeps its previous state. <code>y</code> is Boolean,
<code>y_real</code> is <code>yHigh</code>/<code>yLow</code>. Used for bang-bang anti-skid logic and for
the relief valve hysteresis. <code>uHigh &le; uLow</code> is rejected.</p></html>"));
end Hysteresis;
