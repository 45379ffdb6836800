within LandingGear;
package Control "Signal blocks: math, continuous, discrete, nonlinear, sources, logical"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Signal blocks: math, continuous, discrete, nonlinear, sources, logical.</p></html>"));
end Control;
