within LandingGear.Thermal;
package Sensors "Sensors of the thermal domain"
  extends LandingGear.Icons.SensorsPackage;

  annotation (Documentation(info="<html><p>Sensors of the thermal domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sensors;
