within LandingGear;
package Airframe "Airframe models: longitudinal aircraft, vertical sprung mass, gear-leg compliance"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Airframe models: longitudinal aircraft, vertical sprung mass, gear-leg compliance.</p></html>"));
end Airframe;
