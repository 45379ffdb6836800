within LandingGear;
package Airframe "Airframe models: longitudinal aircraft, vertical sprung mass, gear-leg compliance"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Polygon(points={{-80,6},{-60,14},{50,14},{70,40},{82,40},{76,10},{80,0},{70,-6},{-60,-6},{-80,6}}, lineColor={0,0,0}, fillColor={200,220,255}, fillPattern=FillPattern.Solid), Polygon(points={{-14,8},{14,8},{-4,-44},{-22,-44},{-14,8}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid), Line(points={{0,-6},{0,-50}}, color={0,0,0}), Ellipse(extent={{-10,-50},{10,-70}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html><p>Airframe models: longitudinal aircraft, vertical sprung mass, gear-leg compliance.</p></html>"));
end Airframe;
