within LandingGear;
package Mechanical "Mechanical components: translational and rotational"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Mechanical components: translational and rotational.</p></html>"));
end Mechanical;
