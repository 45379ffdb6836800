within LandingGear;
package Mechanical "Mechanical components: translational and rotational"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{10,40},{70,-40}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid), Line(points={{-80,0},{-66,0},{-58,30},{-42,-30},{-26,30},{-10,-30},{-2,0},{10,0}}, color={0,0,0}, thickness=0.5), Line(points={{-80,-60},{80,-60}}, color={0,0,0})}),
    Documentation(info="<html><p>Mechanical components: translational and rotational.</p></html>"));
end Mechanical;
