within LandingGear.Control.Components;
block Switch "y = if u2 then u1 else u3"
  extends LandingGear.Control.Interfaces.Block;
  LandingGear.Control.Interfaces.RealInput u1 "selected when u2 = true" annotation (Placement(transformation(extent={{-140,60},{-100,100}})));
  LandingGear.Control.Interfaces.BooleanInput u2 "selector" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealInput u3 "selected when u2 = false" annotation (Placement(transformation(extent={{-140,-100},{-100,-60}})));
  LandingGear.Control.Interfaces.RealOutput y "output" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = if u2 then u1 else u3;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-100,80},{-40,80}}, color={0,0,127}), Line(points={{-100,-80},{-40,-80}}, color={0,0,127}),
      Line(points={{-40,80},{40,0},{100,0}}, color={0,0,127}, thickness=1), Line(points={{-100,0},{-20,0}}, color={255,0,255}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Real switch selected by a Boolean: <code>y = u1</code> when
<code>u2</code> is true, otherwise <code>y = u3</code> (e.g. brake command enabled after touchdown).</p></html>"));
end Switch;
