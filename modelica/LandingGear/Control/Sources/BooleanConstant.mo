within LandingGear.Control.Sources;
block BooleanConstant "Constant Boolean output"
  extends LandingGear.Control.Interfaces.BooleanSO;
  parameter Boolean k = true "output value";
equation
  y = k;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-90,40},{90,-40}}, textString="%k", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = k</code>.</p></html>"));
end BooleanConstant;
