within LandingGear.Control.Components;
block DeadZone "Dead band: zero output inside [uMin, uMax]"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real uMax = 1 "upper end of the dead band";
  parameter Real uMin = -uMax "lower end of the dead band";
initial equation
  assert(uMax >= uMin, getInstanceName() + ": uMax must be >= uMin, got uMax = " + String(uMax) + ", uMin = " + String(uMin));
equation
  y = if u > uMax then u - uMax elseif u < uMin then u - uMin else 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-60},{-20,0},{20,0},{80,60}}, color={0,0,127}, thickness=1),
      Line(points={{0,-80},{0,80}}, color={192,192,192}), Line(points={{-80,0},{80,0}}, color={192,192,192}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = u - uMax</code> above the band, <code>u - uMin</code> below it,
0 inside (continuous). <code>uMax &lt; uMin</code> is rejected.</p></html>"));
end DeadZone;
