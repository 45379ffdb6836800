within LandingGear.Control.Sources;
block Constant "Constant output"
  extends LandingGear.Control.Interfaces.SO;
  parameter Real k = 1 "output value";
equation
  y = k;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,0},{80,0}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-80,60},{80,20}}, textString="%k", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = k</code>.</p></html>"));
end Constant;
