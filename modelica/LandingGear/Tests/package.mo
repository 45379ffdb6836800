within LandingGear;
package Tests "Verification models checked by the test suite against closed-form results"
  extends LandingGear.Icons.TestsPackage;
  annotation (Documentation(info="<html><p>Verification models checked by the test suite against closed-form results.</p></html>"));
end Tests;
