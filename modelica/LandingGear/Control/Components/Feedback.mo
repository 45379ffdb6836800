within LandingGear.Control.Components;
block Feedback "Output = u1 - u2 (setpoint minus measurement)"
  extends LandingGear.Control.Interfaces.SI2SO;
equation
  y = u1 - u2;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,127}),
      Line(points={{-100,60},{-60,60},{-60,0},{-40,0}}, color={0,0,127}),
      Line(points={{-100,-60},{-60,-60},{-60,-10},{-40,-10}}, color={0,0,127}),
      Line(points={{40,0},{100,0}}, color={0,0,127}),
      Text(extent={{-30,-20},{10,-60}}, textString="-", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Error signal <code>y = u1 - u2</code>: u1 is the reference
(e.g. slip setpoint), u2 the measured value.</p></html>"));
end Feedback;
