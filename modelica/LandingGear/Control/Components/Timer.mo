within LandingGear.Control.Components;
block Timer "Time elapsed since the Boolean input became true (0 while false)"
  extends LandingGear.Control.Interfaces.Block;
  LandingGear.Control.Interfaces.BooleanInput u "timer runs while u is true" annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput y(unit="s") "time since the last rising edge of u, 0 while u is false"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
protected
  discrete LandingGear.Units.Time t_on(start=0, fixed=true) "time of the last rising edge of u";
equation
  when u then
    t_on = time;
  end when;
  y = if u then time - t_on else 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-70,70},{70,-70}}, lineColor={255,0,255}), Line(points={{0,0},{0,60}}, color={0,0,127}),
      Line(points={{0,0},{40,-20}}, color={0,0,127}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = time - t_on</code> while <code>u</code> is true, where
<code>t_on</code> is the time of its last rising edge; <code>y = 0</code> while <code>u</code> is false.</p></html>"));
end Timer;
