within LandingGear;
package Tyres "Tyre vertical models, rolling resistance and tyre-runway friction"
  extends LandingGear.Icons.Package;
  annotation (Icon(coordinateSystem(preserveAspectRatio=false, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid), Ellipse(extent={{-32,32},{32,-32}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid), Line(points={{-90,-76},{90,-76}}, color={0,0,0}, thickness=0.5)}),
    Documentation(info="<html>
<p>Tyre models of the library:</p>
<ul>
<li><a href=\"modelica://LandingGear.Tyres.Friction\">Friction</a>: the runway-condition enumeration
(dry, wet, snow, ice), the Burckhardt law with its published constants (seed 001 eq. 2) and the
magic formula with the constants of seed 002 eq. 5a-5c;</li>
<li><a href=\"modelica://LandingGear.Tyres.WheelContact\">WheelContact</a>: braked wheel on the runway
(wheel inertia, slip ratio regularised at low speed, friction law, rolling resistance of seed 000
eq. 5.13-5.14, spin-up at touchdown);</li>
<li><a href=\"modelica://LandingGear.Tyres.BondGraphContact\">BondGraphContact</a>: the same
friction as a bond-graph resistance (seed 001 &sect;4);</li>
<li><code>Vertical</code>: vertical tyre force from deflection.</li>
</ul>
</html>"));
end Tyres;
