within LandingGear;
package Thermal "Lumped thermal components: capacitors, conduction, convection, radiation, sources, sensors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Lumped thermal components: capacitors, conduction, convection, radiation, sources, sensors.</p></html>"));
end Thermal;
