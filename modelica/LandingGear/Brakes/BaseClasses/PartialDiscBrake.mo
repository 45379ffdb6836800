within LandingGear.Brakes.BaseClasses;
partial model PartialDiscBrake "Multi-disc friction brake between wheel (flange_a) and axle (flange_b) with heat port"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliant;
  parameter Integer nFaces = 4 "number of rotor-stator friction faces N_m (>= 1)";
  parameter LandingGear.Units.Length rMean = 0.1 "mean friction radius (R + r)/2 of the lining (> 0)";
  parameter LandingGear.Units.FrictionCoefficient muDisc = 0.3 "disc friction coefficient at T_ref (> 0)";
  parameter LandingGear.Units.Temperature T_ref = 288.15 "temperature at which mu = muDisc";
  parameter Real fade(unit="1/K") = 0 "linear fade d(mu)/dT / muDisc (negative: friction falls with heat)";
  parameter LandingGear.Units.FrictionCoefficient muMin = 0.05 "lower bound of the faded coefficient (> 0)";
  parameter LandingGear.Units.AngularVelocity w_eps = 0.05 "regularisation speed of the Coulomb torque (> 0)";
  LandingGear.Thermal.Interfaces.HeatPort_b heatPort "disc stack: the dissipated power leaves here"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
  LandingGear.Units.Force fn "clamping (normal) force on the disc stack, >= 0";
  LandingGear.Units.FrictionCoefficient mu "temperature-dependent disc friction coefficient";
  LandingGear.Units.Torque tauMax "sliding friction torque mu*nFaces*fn*rMean";
  LandingGear.Units.AngularVelocity w_rel "relative speed der(flange_b.phi - flange_a.phi)";
  LandingGear.Units.Power lossPower "power dissipated into heat, tau*w_rel >= 0";
  LandingGear.Units.Temperature T "disc temperature (from heatPort)";
initial equation
  assert(nFaces >= 1, getInstanceName() + ": nFaces must be >= 1, got " + String(nFaces));
  assert(rMean > 0, getInstanceName() + ": rMean must be > 0, got " + String(rMean));
  assert(muDisc > 0, getInstanceName() + ": muDisc must be > 0, got " + String(muDisc));
  assert(muMin > 0, getInstanceName() + ": muMin must be > 0, got " + String(muMin));
  assert(w_eps > 0, getInstanceName() + ": w_eps must be > 0, got " + String(w_eps));
equation
  w_rel = der(phi_rel);
  T = heatPort.T;
  mu = noEvent(max(muMin, muDisc*(1 + fade*(T - T_ref))));
  tauMax = mu*nFaces*fn*rMean;
  tau = tauMax*w_rel/sqrt(w_rel*w_rel + w_eps*w_eps);
  lossPower = tau*w_rel;
  heatPort.Q_flow = -lossPower;
  annotation (Documentation(info="<html>
<p>Common part of the disc brakes: a Coulomb friction torque between the rotor discs (keyed to the
wheel, <code>flange_a</code>) and the stator discs (keyed to the axle, <code>flange_b</code>):</p>
<pre>  tauMax = mu(T)*nFaces*fn*rMean                    (seed 000 eq. 5.19, seed 002 eq. 22)
  tau    = tauMax*w_rel/sqrt(w_rel^2 + w_eps^2)     (regularised Coulomb law)
  mu(T)  = max(muMin, muDisc*(1 + fade*(T - T_ref))) (temperature-dependent friction, seed 001 &sect;2, &sect;4)
  heatPort.Q_flow = -tau*w_rel                       (all the friction power goes to the heat sink)</pre>
<p>The regularisation (a smooth sign function with the width <code>w_eps</code>) replaces
stick/slip switching: a locked wheel under a large clamping force creeps at an angular speed of
order w_eps*tau/tauMax instead of chattering between stuck and sliding. Extensions define the
clamping force <code>fn</code>.</p>
</html>"));
end PartialDiscBrake;
