within LandingGear.Mechanical.Rotational;
package BaseClasses "Partial models shared by the components of the rotational domain"
  extends LandingGear.Icons.BaseClassesPackage;

  annotation (Documentation(info="<html><p>Partial models shared by the components of the rotational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end BaseClasses;
