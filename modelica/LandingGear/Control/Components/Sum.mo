within LandingGear.Control.Components;
block Sum "Output = weighted sum of the input vector"
  extends LandingGear.Control.Interfaces.MISO;
  parameter Real k[nin] = ones(nin) "weights of the inputs";
equation
  y = sum(k .* u);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{40,60},{-40,60},{10,0},{-40,-60},{40,-60}}, color={0,0,127}, thickness=1), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = sum(k[i]*u[i], i = 1..nin)</code>.</p></html>"));
end Sum;
