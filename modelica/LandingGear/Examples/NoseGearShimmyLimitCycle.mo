within LandingGear.Examples;
model NoseGearShimmyLimitCycle "Shimmy with the lateral magic formula: a weak damper, the growth saturates in a limit cycle"
  extends LandingGear.Examples.NoseGearShimmy(useMagicFormula=true, damperCoefficient=60);
  annotation (experiment(StopTime=1.5, Interval=5e-4, Tolerance=1e-8),
    Documentation(info="<html>
<p><a href=\"modelica://LandingGear.Examples.NoseGearShimmy\">NoseGearShimmy</a> with the lateral magic formula
of seed 003 (dry runway, <code>D = mu Fz</code>) and a damper of 60 N m s/rad, below the closed-form critical
value of 89.8 N m s/rad at 26.4 m/s: the linearised gear is unstable (growth rate 9.96 1/s), and the saturating
side force ends the growth in a limit cycle (yaw amplitude about 0.32 rad at about 12 Hz, where the measured
growth rate falls to zero). <code>useMagicFormula</code> selects a branch of an if-equation, so rumoca builds
its value into the FMU's code (a structural parameter, a constant of the FMU); <code>landinggear run
NoseGearShimmy --set useMagicFormula=true</code> builds a variant FMU with it, and this model gives the case an
FMU of its own.</p>
</html>"));
end NoseGearShimmyLimitCycle;
