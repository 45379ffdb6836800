within LandingGear.Hydraulic;
function orificeFlow "Orifice flow with smooth laminar-turbulent transition at a critical flow number"
  extends LandingGear.Icons.Function;
  input LandingGear.Units.PressureDifference dp "pressure drop across the orifice";
  input LandingGear.Units.Area A "flow area (>= 0)";
  input Real Cd(unit="1") "discharge coefficient (turbulent)";
  input LandingGear.Units.Density rho "oil density";
  input LandingGear.Units.KinematicViscosity nu "kinematic viscosity";
  input Real lambda_crit(unit="1") "critical flow number";
  input LandingGear.Units.PressureDifference dpTransition = 0
    "transition pressure drop, if > 0 (a valve rated by its flow); 0 (default): from lambda_crit";
  output LandingGear.Units.VolumeFlowRate q "volume flow in the direction of dp";
protected
  LandingGear.Units.Area A_pos "non-negative area";
  LandingGear.Units.Length Dh "hydraulic diameter of a circular hole of area A";
  LandingGear.Units.PressureDifference dp_tr "transition pressure drop (flow number = lambda_crit)";
algorithm
  A_pos := max(A, 0);
  Dh := sqrt(4*max(A, 1e-14)/3.14159265358979);
  dp_tr := if dpTransition > 0 then dpTransition else rho/2*(lambda_crit*nu/Dh)^2;
  q := Cd*A_pos*sqrt(2/rho)*dp/(dp*dp + dp_tr*dp_tr)^0.25;
  annotation (smoothOrder=1, Documentation(info="<html>
<p>Turbulent orifice law with a smooth (C&infin; in dp) laminar transition:</p>
<pre>  q = Cd*A*sqrt(2/rho) * dp / (dp^2 + dp_tr^2)^(1/4)
  dp_tr = rho/2 * (lambda_crit*nu/Dh)^2,   Dh = sqrt(4*A/pi)</pre>
<p>For |dp| &gt;&gt; dp_tr this is the turbulent law <code>q = Cd*A*sqrt(2|dp|/rho)*sign(dp)</code>;
for |dp| &lt;&lt; dp_tr it is laminar, <code>q = Cd*A*(2/rho)*Dh/(lambda_crit*nu)*dp</code>. The
transition lies where the flow number <code>lambda = Dh/nu*sqrt(2|dp|/rho)</code> equals
<code>lambda_crit</code> (Amesim-style flow number; about 1000 for a sharp-edged orifice).</p>
<p>With <code>dpTransition &gt; 0</code> the transition pressure drop is that value for every
opening instead (<code>nu</code> and <code>lambda_crit</code> are then not used): the form of a
servo valve rated by its flow <code>qNom</code> at <code>dpNom</code>, whose land area
<code>A = opening*qNom/(Cd*sqrt(2*dpNom/rho))</code> gives
<code>q = opening*qNom/sqrt(dpNom)*dp/(dp^2 + dpTransition^2)^(1/4)</code>
(<code>BrakeHydraulics.ServoValve</code>, <code>BrakeHydraulics.BondGraphOrifice</code>).
This is the one orifice law of the hydraulic components.</p></html>"));
end orificeFlow;
