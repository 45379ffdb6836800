within LandingGear;
package Brakes "Multi-disc brakes with temperature-dependent friction and heat sink"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Multi-disc brakes with temperature-dependent friction and heat sink.</p></html>"));
end Brakes;
