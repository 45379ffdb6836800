within LandingGear.Thermal;
package Components "Components of the thermal domain"
  extends LandingGear.Icons.Package;

  annotation (Documentation(info="<html><p>Components of the thermal domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Components;
