within LandingGear.Control;
package Internal "Functions used by the Control blocks"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Helper functions of the Control blocks (table
interpolation, Pade coefficients). They are also usable directly from equations.</p></html>"));
end Internal;
