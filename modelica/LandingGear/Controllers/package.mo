within LandingGear;
package Controllers "Braking controllers: anti-skid slip control, deceleration law, PBM, fuzzy, auto-brake"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-70,70},{-70,-70},{74,-70}}, color={0,0,0}), Line(points={{-70,-70},{-50,30},{-30,50},{0,40},{40,24},{74,14}}, color={0,0,127}, thickness=0.5, smooth=Smooth.Bezier), Line(points={{-30,-70},{-30,60}}, color={255,0,0}, pattern=LinePattern.Dash), Ellipse(extent={{-36,56},{-24,44}}, lineColor={255,0,0}, fillColor={255,0,0}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html><p>Braking controllers: anti-skid slip control, deceleration law, PBM, fuzzy, auto-brake.</p></html>"));
end Controllers;
