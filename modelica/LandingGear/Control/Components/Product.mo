within LandingGear.Control.Components;
block Product "Output = u1 * u2"
  extends LandingGear.Control.Interfaces.SI2SO;
equation
  y = u1*u2;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-40,40},{40,-40}}, color={0,0,127}, thickness=1),
      Line(points={{-40,-40},{40,40}}, color={0,0,127}, thickness=1), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p><code>y = u1*u2</code> (e.g. friction coefficient times normal force).</p></html>"));
end Product;
