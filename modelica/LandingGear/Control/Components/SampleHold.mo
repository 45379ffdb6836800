within LandingGear.Control.Components;
block SampleHold "Ideal sampler with zero-order hold"
  extends LandingGear.Control.Interfaces.SISO;
  parameter LandingGear.Units.Time samplePeriod = 0.01 "sample period (> 0)";
  parameter LandingGear.Units.Time startTime = 0 "time of the first sample";
  parameter Real y_start = 0 "output before the first sample";
initial equation
  assert(samplePeriod > 0, getInstanceName() + ": samplePeriod must be > 0, got " + String(samplePeriod));
  pre(y) = y_start;
equation
  when sample(startTime, samplePeriod) then
    y = u;
  end when;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-40,-60},{-40,-10},{0,-10},{0,30},{40,30},{40,60},{80,60}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>At <code>t = startTime + i*samplePeriod</code> the output takes the
input value and holds it until the next sample (digital controller, ECU sampling). Before the
first sample <code>y = y_start</code>. <code>samplePeriod &le; 0</code> is rejected.</p></html>"));
end SampleHold;
