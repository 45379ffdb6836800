within LandingGear.Control;
package Sources "Sources of the signal domain"
  extends LandingGear.Icons.SourcesPackage;

  annotation (Documentation(info="<html><p>Sources of the signal domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sources;
