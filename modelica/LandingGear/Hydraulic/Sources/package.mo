within LandingGear.Hydraulic;
package Sources "Sources of the hydraulic domain"
  extends LandingGear.Icons.SourcesPackage;

  annotation (Documentation(info="<html><p>Sources of the hydraulic domain (the layout of the Modelica Standard Library: Components, Sensors, Sources, Interfaces, BaseClasses). See <a href=\"modelica://LandingGear.UsersGuide.Conventions\">UsersGuide.Conventions</a>.</p></html>"));
end Sources;
