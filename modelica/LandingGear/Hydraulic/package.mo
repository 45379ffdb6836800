within LandingGear;
package Hydraulic "Hydraulic components: sources, volumes, orifices, lines, valves, actuators, accumulators"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Hydraulic components: sources, volumes, orifices, lines, valves, actuators, accumulators.</p></html>"));
end Hydraulic;
