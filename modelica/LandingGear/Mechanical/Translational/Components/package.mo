within LandingGear.Mechanical.Translational;
package Components "Components of the translational domain"
  extends LandingGear.Icons.Package;

  annotation (Documentation(info="<html><p>Components of the translational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Components;
