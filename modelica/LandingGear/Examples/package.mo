within LandingGear;
package Examples "Examples that reproduce the published cases of the seed documents"
  extends LandingGear.Icons.ExamplesPackage;
  annotation (Documentation(info="<html><p>Examples that reproduce the published cases of the seed documents.</p></html>"));
end Examples;
