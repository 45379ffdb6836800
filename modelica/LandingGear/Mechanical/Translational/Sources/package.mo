within LandingGear.Mechanical.Translational;
package Sources "Sources of the translational domain"
  extends LandingGear.Icons.SourcesPackage;

  annotation (Documentation(info="<html><p>Sources of the translational domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sources;
