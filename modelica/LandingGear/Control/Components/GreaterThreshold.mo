within LandingGear.Control.Components;
block GreaterThreshold "y = u > threshold"
  extends LandingGear.Control.Interfaces.RealToBoolean;
  parameter Real threshold = 0 "comparison threshold";
equation
  y = u > threshold;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-90,40},{90,-40}}, textString="> %threshold", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Boolean output <code>y = u &gt; threshold</code> (e.g. touchdown
detection from the strut force).</p></html>"));
end GreaterThreshold;
