within LandingGear.Control.Components;
block OnDelay "Output becomes true delayTime after the input became true (and stays true with it)"
  extends LandingGear.Control.Interfaces.BooleanSISO;
  parameter LandingGear.Units.Time delayTime = 1 "on delay (>= 0)";
protected
  discrete LandingGear.Units.Time t_on(start=0, fixed=true) "time of the last rising edge of u";
initial equation
  assert(delayTime >= 0, getInstanceName() + ": delayTime must be >= 0, got " + String(delayTime));
equation
  when u then
    t_on = time;
  end when;
  y = u and time >= t_on + delayTime;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-80,-60},{-40,-60},{-40,40},{80,40}}, color={192,192,192}),
      Line(points={{-80,-60},{10,-60},{10,40},{80,40}}, color={255,0,255}, thickness=1),
      Text(extent={{-80,90},{80,50}}, textString="%delayTime s", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>On-delay: <code>y</code> turns true <code>delayTime</code> after the
rising edge of <code>u</code>, and false as soon as <code>u</code> does. Seed 001 &sect;2: the
anti-skid controller acts \"after one second of waiting, corresponding to the pilot's reaction time\"
after touchdown.</p></html>"));
end OnDelay;
