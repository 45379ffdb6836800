within LandingGear.Mechanical;
package Translational "Translational mechanics: masses, springs, dampers, stops, friction, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Translational mechanics: masses, springs, dampers, stops, friction, sources, sensors.</p></html>"));
end Translational;
