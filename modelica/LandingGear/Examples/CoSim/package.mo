within LandingGear.Examples;
package CoSim "Split models with causal inputs and outputs for co-simulation, and their monolithic references"
  extends LandingGear.Icons.ExamplesPackage;
  annotation (Documentation(info="<html>
<p>Models cut at a causal interface so that each part builds to its own FMU, plus a monolithic
reference model of each split system that connects the very same parts inside one model.
<code>landinggear cosim</code> couples the part FMUs with a fixed-step master (Jacobi or Gauss-Seidel),
writes the system as SSP 1.0, and reports the co-simulation error against the monolithic FMU for
a range of communication steps.</p>
<ul>
<li><code>StrutAirframe</code> + <code>Tyre</code> = <code>DropTestMonolithic</code>: the two-body drop test
(seed 000 &sect;5.6-5.8) cut at the axle: the tyre FMU receives the axle velocity and returns the tyre force.</li>
</ul>
</html>"));
end CoSim;
