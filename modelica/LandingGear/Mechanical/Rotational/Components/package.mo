within LandingGear.Mechanical.Rotational;
package Components "Components of the rotational domain"
  extends LandingGear.Icons.Package;

  annotation (Documentation(info="<html><p>Components of the rotational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Components;
