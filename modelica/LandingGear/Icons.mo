within LandingGear;
package Icons "Icons shared by the classes of the library"
  extends Icons.Package;

  partial package Package "Icon for a package"
    annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
      graphics={Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
        Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25)}),
      Documentation(info="<html><p>Icon for a package.</p></html>"));
  end Package;

  partial package Library "Icon for the library: a landing-gear leg with its wheel"
    extends Icons.Package;
    annotation (Icon(graphics={
      Line(points={{-20,80},{-20,-10}}, thickness=2),
      Rectangle(extent={{-34,60},{-6,20}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-60,-10},{20,-90}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-36,-34},{-4,-66}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Line(points={{-90,-90},{90,-90}}, color={0,0,0})}),
      Documentation(info="<html><p>Icon for the LandingGear library.</p></html>"));
  end Library;

  partial package ExamplesPackage "Icon for a package of runnable examples"
    extends Icons.Package;
    annotation (Icon(graphics={Polygon(origin={8,14}, lineColor={78,138,73}, fillColor={78,138,73},
      pattern=LinePattern.None, fillPattern=FillPattern.Solid, points={{-58,46},{42,-14},{-58,-74},{-58,46}})}),
      Documentation(info="<html><p>Icon for a package of examples.</p></html>"));
  end ExamplesPackage;

  partial package TestsPackage "Icon for a package of verification models"
    extends Icons.Package;
    annotation (Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="T", textColor={0,0,127})}),
      Documentation(info="<html><p>Icon for a package of verification models.</p></html>"));
  end TestsPackage;

  partial package InterfacesPackage "Icon for a package of connectors and partial models"
    extends Icons.Package;
    annotation (Icon(graphics={
      Polygon(points={{-10,10},{10,10},{10,-10},{-10,-10},{-10,10}}, lineColor={0,0,0}),
      Line(points={{-60,0},{-10,0}}), Line(points={{10,0},{60,0}})}),
      Documentation(info="<html><p>Icon for a package of interfaces.</p></html>"));
  end InterfacesPackage;

  partial package SensorsPackage "Icon for a package of sensors"
    extends Icons.Package;
    annotation (Icon(graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}),
      Line(points={{0,0},{40,40}}, color={0,0,0})}),
      Documentation(info="<html><p>Icon for a package of sensors.</p></html>"));
  end SensorsPackage;

  partial package SourcesPackage "Icon for a package of sources"
    extends Icons.Package;
    annotation (Icon(graphics={Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,0}),
      Line(points={{-50,0},{50,0}}, color={0,0,0})}),
      Documentation(info="<html><p>Icon for a package of sources.</p></html>"));
  end SourcesPackage;

  partial package BaseClassesPackage "Icon for a package of partial models shared by the components"
    extends Icons.Package;
    annotation (Icon(graphics={
      Ellipse(extent={{-30,30},{30,-30}}, lineColor={128,128,128}, pattern=LinePattern.Dash),
      Line(points={{-60,0},{-30,0}}, color={128,128,128}), Line(points={{30,0},{60,0}}, color={128,128,128})}),
      Documentation(info="<html><p>Icon for a package of base classes (partial models the components of a
package extend; not for direct use in a diagram).</p></html>"));
  end BaseClassesPackage;

  partial class Information "Icon for an information-only class (users' guide)"
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={75,138,73}, fillColor={75,138,73},
        fillPattern=FillPattern.Solid),
        Ellipse(extent={{-12,74},{12,50}}, lineColor={255,255,255}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid),
        Rectangle(extent={{-10,36},{10,-70}}, lineColor={255,255,255}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Icon for a class that only carries documentation.</p></html>"));
  end Information;

  partial package UnitsPackage "Icon for the package of units"
    extends Icons.Package;
    annotation (Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="SI", textColor={0,0,0})}),
      Documentation(info="<html><p>Icon for the units package.</p></html>"));
  end UnitsPackage;

  partial record Record "Icon for a record of parameters"
    annotation (Icon(graphics={
      Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid),
      Line(points={{-100,40},{100,40}}), Line(points={{-100,-20},{100,-20}}), Line(points={{0,100},{0,-100}}),
      Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Icon for a parameter record.</p></html>"));
  end Record;

  partial function Function "Icon for a function"
    annotation (Icon(graphics={
      Ellipse(extent={{-100,100},{100,-100}}, lineColor={108,88,49}, fillColor={255,215,136}, fillPattern=FillPattern.Solid),
      Text(extent={{-80,60},{80,-60}}, textString="f", textColor={108,88,49}),
      Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Icon for a function.</p></html>"));
  end Function;

  partial model Example "Icon for a runnable example"
    annotation (Icon(graphics={
      Ellipse(extent={{-100,100},{100,-100}}, lineColor={75,138,73}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Polygon(points={{-36,60},{64,0},{-36,-60},{-36,60}}, lineColor={0,0,255}, pattern=LinePattern.None,
        fillColor={75,138,73}, fillPattern=FillPattern.Solid)}),
      Documentation(info="<html><p>Icon for an example model.</p></html>"));
  end Example;

  partial model TestCase "Icon for a verification model checked by the test suite"
    annotation (Icon(graphics={
      Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={230,240,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-90,60},{90,-60}}, textString="test", textColor={0,0,127})}),
      Documentation(info="<html><p>Icon for a verification model.</p></html>"));
  end TestCase;

  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-70,70},{-10,10}}, lineColor={0,0,0}, fillColor={255,170,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{10,70},{70,10}}, lineColor={0,0,0}, fillColor={0,128,255}, fillPattern=FillPattern.Solid),
      Polygon(points={{-70,-70},{-40,-10},{-10,-70},{-70,-70}}, lineColor={0,0,0}, fillColor={0,127,0}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{10,-10},{70,-70}}, lineColor={0,0,0}, fillColor={191,0,0}, fillPattern=FillPattern.Solid, radius=15)}),
    Documentation(info="<html><p>Icons that the classes of the library extend.</p></html>"));
end Icons;
