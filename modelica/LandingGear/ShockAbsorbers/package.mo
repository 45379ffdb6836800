within LandingGear;
package ShockAbsorbers "Oleo-pneumatic shock absorbers, valves and crash tubes"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Oleo-pneumatic shock absorbers, valves and crash tubes.</p></html>"));
end ShockAbsorbers;
