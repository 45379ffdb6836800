within LandingGear.Control.Components;
block Limiter "Saturation: y = min(max(u, uMin), uMax)"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real uMax = 1 "upper limit";
  parameter Real uMin = -uMax "lower limit";
initial equation
  assert(uMax >= uMin, getInstanceName() + ": uMax must be >= uMin, got uMax = " + String(uMax) + ", uMin = " + String(uMin));
equation
  y = min(max(u, uMin), uMax);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-50},{-30,-50},{30,50},{80,50}}, color={0,0,127}, thickness=1),
      Line(points={{0,-80},{0,80}}, color={192,192,192}), Line(points={{-80,0},{80,0}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Static saturation <code>y = min(max(u, uMin), uMax)</code> (e.g.
servo-valve current limits). <code>uMax &lt; uMin</code> is rejected.</p></html>"));
end Limiter;
