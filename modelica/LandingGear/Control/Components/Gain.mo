within LandingGear.Control.Components;
block Gain "Output = k * input"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real k = 1 "gain";
equation
  y = k*u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Polygon(points={{-80,80},{-80,-80},{80,0},{-80,80}}, lineColor={0,0,127}),
      Text(extent={{-70,30},{40,-30}}, textString="%k", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = k*u</code>.</p></html>"));
end Gain;
