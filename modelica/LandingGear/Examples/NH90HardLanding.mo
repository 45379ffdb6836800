within LandingGear.Examples;
model NH90HardLanding "NH90 NFH hard landing: 9100 kg, 4.0 m/s, rotor lift 2/3 of the weight (seed 004 4.1)"
  extends NH90PartialLanding(helicopterMass=9100, sinkSpeed=4.0, liftRatio=2/3, crashTubeFitted=false);
  annotation (experiment(StopTime=0.3, Interval=2e-4, Tolerance=1e-6),
    Documentation(info="<html><p>Hard landing of the naval NFH version (seed 004 &sect;4.1, table 4.1):
9100 kg, vertical level landing at 4.0 m/s, lift 2/3 of the weight, no crash tube. Published: the
relief valve of the nose gear and the emergency valve of the main gear do not open, the tyres do not
bottom (smooth tyre forces). See <code>NH90PartialLanding</code> for the model. The geometry and
masses are those of the only published deck (TTH, 2D_TTH_1100) with the NFH mass; the NFH nose gear has no trail
and the NFH wheelbase is 6.18 m instead of 6.10 m (&sect;2.1), which is not modelled. Ours: nose P1 - P2 at most
94 bar, main P1 185 bar, nose stroke 0.395 of 0.40 m, no tyre bottoming (same nose strut and metering pin
as the TTH, see <code>NH90Data</code>).</p></html>"));
end NH90HardLanding;
