within LandingGear;
package Tyres "Tyre vertical models, rolling resistance and tyre-runway friction"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Tyre vertical models, rolling resistance and tyre-runway friction.</p></html>"));
end Tyres;
