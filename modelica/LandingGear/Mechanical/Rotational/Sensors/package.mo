within LandingGear.Mechanical.Rotational;
package Sensors "Sensors of the rotational domain"
  extends LandingGear.Icons.SensorsPackage;

  annotation (Documentation(info="<html><p>Sensors of the rotational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sensors;
