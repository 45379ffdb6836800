within LandingGear.Tests;
model Smoke "temporary"
  LandingGear.Units.Pressure p(start=1e5, fixed=true);
equation
  der(p) = 1e5;
end Smoke;
