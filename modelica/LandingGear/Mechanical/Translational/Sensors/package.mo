within LandingGear.Mechanical.Translational;
package Sensors "Sensors of the translational domain"
  extends LandingGear.Icons.SensorsPackage;

  annotation (Documentation(info="<html><p>Sensors of the translational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sensors;
