within LandingGear.Mechanical;
package Rotational "Rotational mechanics: inertias, springs, dampers, friction, gears, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Rotational mechanics: inertias, springs, dampers, friction, gears, sources, sensors.</p></html>"));
end Rotational;
