within LandingGear;
package BondGraph "Bond-graph elements, junctions and adapters to the domain connectors"
  extends LandingGear.Icons.Package;
  annotation (Documentation(info="<html><p>Bond-graph elements, junctions and adapters to the domain connectors.</p></html>"));
end BondGraph;
