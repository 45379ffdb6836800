within LandingGear.Tyres;
package Friction "Tyre-runway friction laws: runway condition, Burckhardt law, Pacejka magic formula"
  extends LandingGear.Icons.Package;

  type RunwayCondition = enumeration(
      dry "dry asphalt / dry runway",
      wet "wet asphalt / wet runway",
      snow "snow-covered runway",
      ice "ice-covered runway (seed 002 says icy)")
    "Runway surface condition (selects the friction-law constants)"
    annotation (Documentation(info="<html>
<p>Runway condition. Seed 001 (anti-skid, Burckhardt law) names the conditions dry, wet, snow and
ice; seed 002 (gear walk, magic formula) names them dry, wet and <i>icy</i>. The library has one
literal for the frozen runway, <code>ice</code>; the seeds' <i>icy</i> is an alias in the text only
(up to version 0.1.0 the enumeration also had a literal <code>icy</code> that gave exactly the same
constants; the conversion script of
<a href=\"modelica://LandingGear.UsersGuide.ReleaseNotes\">ReleaseNotes</a> maps it to
<code>ice</code>, and the harness's case files use <code>ice</code>).</p>
<table border=\"1\" cellpadding=\"2\">
<tr><th>literal</th><th>index (rumoca, 1-based)</th><th>seed 001</th><th>seed 002</th></tr>
<tr><td>dry</td><td>1</td><td>dry</td><td>dry (eq. 5a)</td></tr>
<tr><td>wet</td><td>2</td><td>wet</td><td>wet (eq. 5b)</td></tr>
<tr><td>snow</td><td>3</td><td>snowy</td><td>&ndash; (derived, see magicFormulaConstants)</td></tr>
<tr><td>ice</td><td>4</td><td>ice</td><td>icy (eq. 5c)</td></tr>
</table>
</html>"));

  type FrictionLaw = enumeration(
      burckhardt "Burckhardt law mu = c1*(1 - exp(-c2*s)) - c3*s (seed 001 eq. 2)",
      magicFormula "Pacejka magic formula mu = D*sin(C*atan(B*s - E*(B*s - atan(B*s)))) (seed 002 eq. 1, 5)")
    "Tyre-runway friction law"
    annotation (Documentation(info="<html><p>Selects the friction law of
<a href=\"modelica://LandingGear.Tyres.WheelContact\">WheelContact</a>: <code>burckhardt</code>
(seed 001 eq. 2, constants of Burckhardt 1993) or <code>magicFormula</code> (seed 002 eq. 5a-5c).</p></html>"));

  record BurckhardtCoefficients "Constants c1, c2, c3 of the Burckhardt friction law"
    extends LandingGear.Icons.Record;
    Real c1 "maximum of the exponential part";
    Real c2 "shape (steepness) of the exponential part";
    Real c3 "slope of the linear decrease beyond the peak";
    annotation (Documentation(info="<html><p>Constants of
<code>mu(s) = c1*(1 - exp(-c2*s)) - c3*s</code> (seed 001 eq. 2).</p></html>"));
  end BurckhardtCoefficients;

  record MagicFormulaCoefficients "Constants B, C, D, E of the longitudinal magic formula"
    extends LandingGear.Icons.Record;
    Real B "stiffness factor";
    Real C "shape factor";
    Real D "peak value (peak friction coefficient)";
    Real E "curvature factor";
    annotation (Documentation(info="<html><p>Constants of
<code>mu(s) = D*sin(C*atan(B*s - E*(B*s - atan(B*s))))</code> (seed 002 eq. 1 with 5a-5c).</p></html>"));
  end MagicFormulaCoefficients;

  function burckhardtFriction "Burckhardt law mu(s) = c1*(1 - exp(-c2*|s|))*sign(s) - c3*s"
    extends LandingGear.Icons.Function;
    input Real slip "slip ratio (V - omega*R)/V; negative when the wheel turns faster than free rolling";
    input Real c1 "Burckhardt constant c1";
    input Real c2 "Burckhardt constant c2";
    input Real c3 "Burckhardt constant c3";
    output Real mu "longitudinal friction coefficient (same sign as slip)";
  algorithm
    mu := c1*(1 - exp(-c2*abs(slip)))*(if slip >= 0 then 1 else -1) - c3*slip;
    annotation (smoothOrder=1, Documentation(info="<html>
<p>Burckhardt's tyre-road friction law (seed 001 eq. 2):</p>
<pre>  mu(s) = c1*(1 - exp(-c2*s)) - c3*s,   0 &le; s &le; 1</pre>
<p>continued as an odd function for negative slip (driven wheel, spin-up overshoot), which is
continuous with a continuous first derivative c1*c2 - c3 at s = 0. The peak is at
<code>s* = ln(c1*c2/c3)/c2</code> (<a href=\"modelica://LandingGear.Tyres.Friction.burckhardtPeakSlip\">burckhardtPeakSlip</a>);
for c3 = 0 (ice) the curve saturates at c1.</p>
</html>"));
  end burckhardtFriction;

  function burckhardtPeakSlip "Slip of maximum friction of the Burckhardt law, ln(c1*c2/c3)/c2"
    extends LandingGear.Icons.Function;
    input Real c1 "Burckhardt constant c1";
    input Real c2 "Burckhardt constant c2";
    input Real c3 "Burckhardt constant c3";
    output Real slipPeak "slip ratio of the friction peak (1 when c3 = 0: no peak)";
  algorithm
    slipPeak := if c3 > 0 then min(1.0, log(c1*c2/c3)/c2) else 1.0;
    annotation (Documentation(info="<html><p>d(mu)/ds = c1*c2*exp(-c2*s) - c3 = 0 gives
<code>s* = ln(c1*c2/c3)/c2</code>. Dry asphalt: s* = 0.170, mu* = 1.17; wet: 0.131, 0.80;
snow: 0.060, 0.19.</p></html>"));
  end burckhardtPeakSlip;

  function stableSlip "Slip where the slope of a friction curve has fallen to a fraction of its value at zero slip"
    extends LandingGear.Icons.Function;
    input FrictionLaw law "friction law";
    input Real c1 "Burckhardt constant c1";
    input Real c2 "Burckhardt constant c2";
    input Real c3 "Burckhardt constant c3";
    input Real B "magic formula stiffness factor";
    input Real C "magic formula shape factor";
    input Real slopeFraction "f: the slope d(mu)/d(slip) there is f times its value at zero slip (0 < f < 1)";
    output Real slip "slip ratio on the stable side of the friction peak (at most 1)";
  algorithm
    slip := if law == FrictionLaw.burckhardt then
        min(1.0, log(c1*c2/(c3 + slopeFraction*(c1*c2 - c3)))/c2)
      elseif C > 1 then min(1.0, tan((0.5*3.14159265358979 - slopeFraction*(1 + tan(0.5*3.14159265358979/C)^2))/C)/B)
      else 1.0;
    annotation (Documentation(info="<html><p>The set-point limit <code>slipStable</code> of the anti-skid
brake channels (<a href=\"modelica://LandingGear.BrakeHydraulics.AntiSkidBrakeChannel\">AntiSkidBrakeChannel</a>,
<a href=\"modelica://LandingGear.BrakeHydraulics.BondGraphBrakeChannel\">BondGraphBrakeChannel</a>).
Burckhardt, from c1*c2*exp(-c2*s) - c3 = f*(c1*c2 - c3): <code>s = ln(c1*c2/(c3 + f*(c1*c2 - c3)))/c2</code>
(f = 0.01, the Burckhardt constants: dry 0.1509, wet 0.1130, snow 0.0457, ice 0.0150). Magic formula (E = 0), from
cos(C*atan(x))/(1 + x^2) = f with x = B*s, one step from the peak x* = tan(pi/(2*C)):
<code>s = tan((pi/2 - f*(1 + x*^2))/C)/B</code> (f = 0.01, the magic-formula constants: dry 0.1109,
wet 0.1177, snow 0.0571, ice 0.1277; within 0.4 % below the exact root; C &le; 1: no peak, 1).</p></html>"));
  end stableSlip;

  function burckhardtConstants "Published Burckhardt constants for a runway condition"
    extends LandingGear.Icons.Function;
    input RunwayCondition runway "runway condition";
    output Real c1 "Burckhardt constant c1";
    output Real c2 "Burckhardt constant c2";
    output Real c3 "Burckhardt constant c3";
  algorithm
    if runway == RunwayCondition.dry then
      c1 := 1.2801; c2 := 23.99; c3 := 0.52;
    elseif runway == RunwayCondition.wet then
      c1 := 0.857; c2 := 33.822; c3 := 0.347;
    elseif runway == RunwayCondition.snow then
      c1 := 0.1946; c2 := 94.129; c3 := 0.0646;
    else
      c1 := 0.05; c2 := 306.39; c3 := 0.0;
    end if;
    annotation (Documentation(info="<html>
<p>The constants of Burckhardt (M. Burckhardt, <i>Fahrwerktechnik: Radschlupf-Regelsysteme</i>,
Vogel, 1993), the set that Kiametis-Filho and seed 001 use for eq. 2
(<code>(c1, c2, c3) := burckhardtConstants(runway)</code>):</p>
<table border=\"1\" cellpadding=\"2\">
<tr><th>runway</th><th>c1</th><th>c2</th><th>c3</th><th>peak slip</th><th>peak mu</th></tr>
<tr><td>dry (asphalt)</td><td>1.2801</td><td>23.99</td><td>0.52</td><td>0.170</td><td>1.17</td></tr>
<tr><td>wet (asphalt)</td><td>0.857</td><td>33.822</td><td>0.347</td><td>0.131</td><td>0.80</td></tr>
<tr><td>snow</td><td>0.1946</td><td>94.129</td><td>0.0646</td><td>0.060</td><td>0.19</td></tr>
<tr><td>ice</td><td>0.05</td><td>306.39</td><td>0</td><td>&ndash;</td><td>0.05</td></tr>
</table>
<p>(Multiple outputs rather than a record: the FMU code generator of rumoca 0.10.2 cannot
translate record constructors inside functions.)</p>
</html>"));
  end burckhardtConstants;

  function magicFormulaFriction "Magic formula mu(s) = D*sin(C*atan(B*s - E*(B*s - atan(B*s))))"
    extends LandingGear.Icons.Function;
    input Real slip "slip ratio";
    input Real B "stiffness factor";
    input Real C "shape factor";
    input Real D "peak value";
    input Real E = 0 "curvature factor";
    output Real mu "longitudinal friction coefficient (same sign as slip)";
  protected
    Real x "B*slip";
  algorithm
    x := B*slip;
    mu := D*sin(C*atan(x - E*(x - atan(x))));
    annotation (smoothOrder=2, Documentation(info="<html>
<p>Pacejka's magic formula (seed 002 eq. 1) for the longitudinal friction coefficient versus slip:</p>
<pre>  mu(s) = D*sin( C*atan( B*s - E*(B*s - atan(B*s)) ) )</pre>
<p>Seed 002 eq. 5a-5c use E = 0 (constants in
<a href=\"modelica://LandingGear.Tyres.Friction.magicFormulaConstants\">magicFormulaConstants</a>).
Odd in s; the peak D is reached where C*atan(B*s) = pi/2.</p>
</html>"));
  end magicFormulaFriction;

  function magicFormulaConstants "Seed 002 magic-formula constants for a runway condition"
    extends LandingGear.Icons.Function;
    input RunwayCondition runway "runway condition";
    output Real B "stiffness factor";
    output Real C "shape factor";
    output Real D "peak value";
    output Real E "curvature factor";
  algorithm
    if runway == RunwayCondition.dry then
      B := 14.0326; C := 1.5344; D := 0.8; E := 0;
    elseif runway == RunwayCondition.wet then
      B := 8.2098; C := 2.0192; D := 0.4; E := 0;
    elseif runway == RunwayCondition.snow then
      B := 26.44; C := 1.558; D := 0.19; E := 0;
    else
      B := 7.201788; C := 2.0875; D := 0.2; E := 0;
    end if;
    annotation (Documentation(info="<html>
<p>Seed 002 eq. 5a-5c (<code>(B, C, D, E) := magicFormulaConstants(runway)</code>):</p>
<pre>  dry:  mu = 0.8*sin(1.5344*atan(14.0326*s))     (5a)
  wet:  mu = 0.4*sin(2.0192*atan(8.2098*s))      (5b)
  ice:  mu = 0.2*sin(2.0875*atan(7.201788*s))    (5c, the seed's icy runway)</pre>
<p>Seed 002 has no snow curve. For <code>snow</code> this library uses (not published)</p>
<pre>  snow: mu = 0.19*sin(1.558*atan(26.44*s))</pre>
<p>fitted by closed forms to the Burckhardt snow curve of
<a href=\"modelica://LandingGear.Tyres.Friction.burckhardtConstants\">burckhardtConstants</a>
(c1 = 0.1946, c2 = 94.129, c3 = 0.0646, seed 001 eq. 2) at two points, its peak and the locked wheel:</p>
<ul>
<li>peak: s* = ln(c1*c2/c3)/c2 = ln(283.55)/94.129 = 0.05999, mu* = c1*(1 - c3/(c1*c2)) - c3*s*
= 0.19391 - 0.00388 = 0.1900. With E = 0 the magic formula peaks at D where C*atan(B*s*) = pi/2, so
D = mu* = 0.19 and B*s* = tan(pi/(2*C));</li>
<li>lock: mu(1) = c1*(1 - exp(-94.129)) - c3 = 0.1300. On the falling side of the peak
D*sin(C*atan(B)) = 0.1300 gives C*atan(B) = pi - asin(0.1300/0.19) = pi - 0.7535 = 2.3881.</li>
</ul>
<p>The two conditions give one equation in C, C*atan(tan(pi/(2*C))/0.05999) = 2.3881, solved by
the fixed point C := 2.3881/atan(B), B := tan(pi/(2*C))/s*: from C = 2.3881/(pi/2) = 1.5203 (B = 27.96)
it gives C = 1.5557 (B = 26.52), 1.5577 (26.45), 1.5578 (26.442), where it stays to four digits.
Rounded, B = 26.44, C = 1.558, D = 0.19: peak 0.1900 at s = 0.05998, lock 0.1300 (0.12995; ice,
eq. 5c, 0.0300; the Burckhardt ice curve 0.0500); the anti-skid limit <code>stableSlip</code> 0.0571
(exact root 0.0573). Away from the two points the fit lies below the Burckhardt curve (slip 0.02: 0.131
against 0.164; 0.2: 0.158 against 0.182; 0.5: 0.138 against 0.162).</p>
<p>These replace B = 16.67, C = 2 (earlier versions; see
<a href=\"modelica://LandingGear.UsersGuide.ReleaseNotes\">ReleaseNotes</a>), which matched only the peak
(C = 2 puts it at B*s = 1): their curve falls to D*sin(2*atan(16.67)) = 0.023 at lock, below the
icy runway's 0.030 and a sixth of the Burckhardt snow curve's 0.130, so that a wheel braked into the
lock on snow had less grip than on ice. <code>Examples.GearWalkBraking</code> with the deceleration
law, whose 13 kN.m lock the wheel on snow and ice, still ran at 19 m/s after 120 s on snow (closed form
of the locked stop with drag and lift: 209 s, against 174 s on ice); with these constants it stops in
58.70 s (closed form 58.73 s).</p>
</html>"));
  end magicFormulaConstants;

  function frictionCoefficient "Friction coefficient for a law and runway at a slip ratio"
    extends LandingGear.Icons.Function;
    input Real slip "slip ratio";
    input FrictionLaw law = FrictionLaw.burckhardt "friction law";
    input RunwayCondition runway = RunwayCondition.dry "runway condition";
    input Real scale = 1 "multiplier on the friction coefficient";
    output Real mu "friction coefficient";
  protected
    Real c1, c2, c3, B, C, D, E;
  algorithm
    if law == FrictionLaw.burckhardt then
      (c1, c2, c3) := burckhardtConstants(runway);
      mu := scale*burckhardtFriction(slip, c1, c2, c3);
    else
      (B, C, D, E) := magicFormulaConstants(runway);
      mu := scale*magicFormulaFriction(slip, B, C, D, E);
    end if;
    annotation (Documentation(info="<html><p>Dispatches to
<a href=\"modelica://LandingGear.Tyres.Friction.burckhardtFriction\">burckhardtFriction</a> or
<a href=\"modelica://LandingGear.Tyres.Friction.magicFormulaFriction\">magicFormulaFriction</a>
with the constants of the runway condition.</p></html>"));
  end frictionCoefficient;

  annotation (Documentation(info="<html>
<p>Runway condition enumeration and the longitudinal tyre-runway friction laws versus slip
ratio <code>s = (V - omega*R)/V</code> (seed 001 eq. 1, seed 002 eq. 4, seed 000 eq. 5.22):</p>
<ul>
<li>Burckhardt law, seed 001 eq. 2, with Burckhardt's published constants for dry asphalt, wet
asphalt, snow and ice;</li>
<li>Pacejka magic formula, seed 002 eq. 1 and 5a-5c (dry, wet, icy: the literal <code>ice</code>).</li>
</ul>
<p>The component that uses them is <a href=\"modelica://LandingGear.Tyres.WheelContact\">WheelContact</a>.</p>
</html>"));
end Friction;
