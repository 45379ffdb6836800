within LandingGear.Control.Components;
block Or "Logical or of two Boolean inputs"
  extends LandingGear.Control.Interfaces.Block;
  LandingGear.Control.Interfaces.BooleanInput u1 "first input" annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.BooleanInput u2 "second input" annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  LandingGear.Control.Interfaces.BooleanOutput y "u1 or u2" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = u1 or u2;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-90,40},{90,-40}}, textString="or", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = u1 or u2</code>.</p></html>"));
end Or;
