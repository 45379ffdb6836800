within LandingGear.Control.Components;
block Not "Logical not"
  extends LandingGear.Control.Interfaces.BooleanSISO;
equation
  y = not u;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-90,40},{90,-40}}, textString="not", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = not u</code>.</p></html>"));
end Not;
