within LandingGear.Hydraulic;
package Sensors "Sensors of the hydraulic domain"
  extends LandingGear.Icons.SensorsPackage;

  annotation (Documentation(info="<html><p>Sensors of the hydraulic domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sensors;
