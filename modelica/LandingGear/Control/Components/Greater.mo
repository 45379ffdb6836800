within LandingGear.Control.Components;
block Greater "y = u1 > u2"
  extends LandingGear.Control.Interfaces.Block;
  LandingGear.Control.Interfaces.RealInput u1 "first input" annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  LandingGear.Control.Interfaces.RealInput u2 "second input" annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  LandingGear.Control.Interfaces.BooleanOutput y "u1 > u2" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = u1 > u2;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-90,40},{90,-40}}, textString="u1 > u2", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Boolean output <code>y = u1 &gt; u2</code>.</p></html>"));
end Greater;
