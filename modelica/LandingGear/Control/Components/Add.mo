within LandingGear.Control.Components;
block Add "Output = k1*u1 + k2*u2"
  extends LandingGear.Control.Interfaces.SI2SO;
  parameter Real k1 = 1 "gain of u1";
  parameter Real k2 = 1 "gain of u2";
equation
  y = k1*u1 + k2*u2;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,127}),
      Line(points={{-30,0},{30,0}}, color={0,0,127}), Line(points={{0,30},{0,-30}}, color={0,0,127}),
      Text(extent={{-100,90},{-40,60}}, textString="%k1", textColor={0,0,0}),
      Text(extent={{-100,-60},{-40,-90}}, textString="%k2", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = k1*u1 + k2*u2</code>. With <code>k2 = -1</code> it is a
difference (error signal).</p></html>"));
end Add;
