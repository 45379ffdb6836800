within LandingGear;
package BrakeHydraulics "Brake hydraulic systems: supply, servo valve, lines, brake actuator"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Brake hydraulic systems: supply, servo valve, lines, brake actuator.</p></html>"));
end BrakeHydraulics;
