within LandingGear;
package Controllers "Braking controllers: anti-skid slip control, deceleration law, PBM, fuzzy, auto-brake"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Braking controllers: anti-skid slip control, deceleration law, PBM, fuzzy, auto-brake.</p></html>"));
end Controllers;
