within LandingGear;
package ShockAbsorbers "Oleo-pneumatic shock absorbers, valves and crash tubes"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-30,80},{30,-10}}, lineColor={0,0,0}, fillColor={160,160,164}, fillPattern=FillPattern.Solid), Rectangle(extent={{-24,74},{24,30}}, lineColor={0,0,0}, fillColor={170,213,255}, fillPattern=FillPattern.Solid), Rectangle(extent={{-24,30},{24,-4}}, lineColor={0,0,0}, fillColor={255,170,85}, fillPattern=FillPattern.Solid), Rectangle(extent={{-10,0},{10,-80}}, lineColor={0,0,0}, fillColor={210,210,210}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Vertical energy absorbers of the landing gear:</p>
<ul>
<li><code>OleoPneumaticStrut</code>: polytropic gas spring (seed 002 eq. 10, seed 000 eq. 5.1),
compressible lower oil chamber with direction-dependent main orifice (seed 002 eq. 11, seed 004),
optional metering pin (area vs stroke), recoil/snubber chamber (seed 003), pressure-relief valve in
parallel with the main orifice (PRESSCU) and two-stage emergency valve (EMERCU) of seed 004,
structural end stops (seed 002 eq. 12), seal and bearing friction;</li>
<li><code>CrashTube</code>: elastic-plastic load limiter with permanent crush (seed 004 &sect;2.4, 3.5);</li>
<li><code>StrutEfficiency</code>: efficiency of the first compression (seed 000 eq. 5.2);</li>
<li><code>Utilities</code>: table interpolation, a running-maximum block (the orifice law is <code>Hydraulic.orificeFlow</code>).</li>
</ul>
<p>Verification models: <code>LandingGear.Tests.ShockAbsorbers</code>; examples:
<code>LandingGear.Examples.DropTest</code>, <code>NH90HardLanding</code>, <code>NH90CrashLanding</code>.</p>
</html>"));
end ShockAbsorbers;
