within LandingGear.Tests;
package Validation "Models that exercise the validation runner"
  extends LandingGear.Icons.TestsPackage;

  type Surface = enumeration(
      dry "dry asphalt",
      wet "wet asphalt",
      ice "ice") "Runway surface of the coast-down test";

  model CoastDown "Mass braked by Coulomb friction mu*m*g: stops at t = v0/(mu*g) after v0^2/(2*mu*g)"
    extends LandingGear.Icons.TestCase;
    parameter Surface surface = Surface.dry "runway surface";
    parameter LandingGear.Units.Velocity v0(min=0) = 20 "initial speed";
    parameter LandingGear.Units.Acceleration g = 9.81 "gravity";
    parameter Boolean frictionless = false "= true: no friction at all (a structural switch)"
      annotation (Evaluate=true, choices(checkBox=true));
    final parameter LandingGear.Units.FrictionCoefficient mu =
      if surface == Surface.dry then 0.8 else if surface == Surface.wet then 0.5 else 0.1
      "friction coefficient of the surface";
    LandingGear.Units.Velocity v(start=v0, fixed=true) "speed";
    LandingGear.Units.Position x(start=0, fixed=true) "distance travelled";
    output LandingGear.Units.Time stopTime(start=0, fixed=true) "time the mass stopped";
    output LandingGear.Units.Distance stopDistance "distance to stop";
  initial equation
    assert(v0 > 0, getInstanceName() + ": v0 must be > 0, got v0 = " + String(v0) + " m/s");
  equation
    der(x) = v;
    if frictionless then
      der(v) = 0;
    else
      der(v) = if v > 0 then -mu*g else 0;
    end if;
    der(stopTime) = if v > 0 then 1 else 0;
    stopDistance = x;
    annotation (experiment(StopTime=10, Interval=0.001),
      Documentation(info="<html><p>Closed form: stop time v0/(mu g), distance v0<sup>2</sup>/(2 mu g).
With v0 = 20 m/s and mu = 0.8 (dry): 2.548 s and 25.48 m; wet (mu 0.5): 4.077 s and 40.77 m.</p></html>"));
  end CoastDown;

  annotation (Documentation(info="<html><p>Small models with closed-form results that the tests of
<code>landinggear validate</code> run, including an enumeration parameter given by literal name.</p></html>"));
end Validation;
