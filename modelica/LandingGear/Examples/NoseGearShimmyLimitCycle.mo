within LandingGear.Examples;
model NoseGearShimmyLimitCycle "Shimmy with the lateral magic formula: a weak damper, the growth saturates in a limit cycle"
  extends LandingGear.Examples.NoseGearShimmy(useMagicFormula=true, damperCoefficient=60);
  annotation (experiment(StopTime=1.5, Interval=5e-4, Tolerance=1e-8),
    Documentation(info="<html>
<p><a href=\"modelica://LandingGear.Examples.NoseGearShimmy\">NoseGearShimmy</a> with the lateral magic formula
of seed 003 (dry runway, <code>D = mu Fz</code>) and a damper of 60 N m s/rad, below the closed-form critical
value of 89.8 N m s/rad at 26.4 m/s: the linearised gear is unstable (growth rate 9.96 1/s), and the saturating
side force ends the growth in a limit cycle (yaw amplitude about 0.32 rad at about 12 Hz, where the measured
growth rate falls to zero). The FMU fixes Boolean parameters at build time, so the tyre law is chosen by this
model rather than by a parameter set at run time.</p>
</html>"));
end NoseGearShimmyLimitCycle;
