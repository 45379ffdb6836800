within LandingGear.Examples;
model NH90CrashLanding "NH90 TTH crash landing: 8700 kg, 6.0 or 11.0 m/s, lift equal to the weight, nose crash tube (seed 004 4.2)"
  extends NH90PartialLanding(helicopterMass=8700, sinkSpeed=11.0, liftRatio=1, crashTubeFitted=true);
  annotation (experiment(StopTime=0.3, Interval=2e-4, Tolerance=1e-6),
    Documentation(info="<html><p>Crash landing of the tactical transport TTH version (seed 004 &sect;4.2):
8700 kg, level landing with lift equal to the weight, crash tube (130 kN) in the nose gear;
<code>sinkSpeed</code> 6.0 or 11.0 m/s (default 11.0). Published: at 11 m/s the main-gear emergency
valve (230 bar) opens, the main tyres bottom, the nose relief valve opens, and the fuselage is down to
8.5 m/s after about 0.064 s with about 65 mm of crash-tube crush; at 6 m/s the crash tube crushes
nearly 10 mm, the emergency valve hardly opens, the relief valve stays closed and the main tyres do not bottom.
See <code>NH90PartialLanding</code>.</p>
<p>Ours (rumoca): 11 m/s: both valves open, nose and main tyres bottom, 8.5 m/s at 0.058 s with 66.9 mm of crush
(a prediction); 6 m/s: emergency valve opens (P1 257 bar), relief valve closed (P1 - P2 168.5 bar), main
tyres not bottomed, nose tyres bottomed, 10.05 mm of crush (the scale of the nose metering pin is calibrated to this
number). The nose orifice follows a constant-load metering-pin law whose design load is the 130 kN crash-tube load;
why a fixed orifice cannot meet both crush numbers and what else was measured: see <code>NH90Data</code>.</p>
<p>The fuselage contact with the ground that takes over at 8.5 m/s in the 11 m/s case is not modelled:
beyond that point (about 0.06 s) the gear alone stops the helicopter, the crash tube reaches its real
230 mm and the results are no longer meaningful, so the 11 m/s cases are evaluated up to 0.1 s (the
DADS ENDING.TIME); the 6 m/s case needs the full 0.3 s.</p></html>"));
end NH90CrashLanding;
