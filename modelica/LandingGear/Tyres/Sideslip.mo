within LandingGear.Tyres;
package Sideslip "Sideslip force of a yawed tyre (seed 000 eq. 5.24, fig. 5.19) and the resultant tangential force (eq. 5.25)"
  extends LandingGear.Icons.Package;

  block SideForce "Side force T_S = nu(alpha)*N_M: nu linear below alphaLinear, then tending to the friction factor (seed 000 eq. 5.24)"
    extends LandingGear.Control.Interfaces.Block;
    parameter LandingGear.Units.FrictionCoefficient mu = 0.8 "ground friction factor mu that nu tends to at large slip angle (> 0)";
    parameter LandingGear.Units.Angle alphaLinear = 0.0872664626 "end of the linear range of nu (seed 000: about 5 deg), > 0";
    parameter Real linearFraction(unit="1") = 0.5 "nu(alphaLinear)/mu, the fraction of the friction factor reached at the end of the linear range (fig. 5.19: 0.5), in (0, 1)";
    final parameter Real slope(unit="1/rad") = linearFraction*mu/alphaLinear "d nu/d alpha in the linear range";
    LandingGear.Control.Interfaces.RealInput alpha(unit="rad") "slip angle of the tyre: angle between the wheel plane and the velocity of the contact point"
      annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
    LandingGear.Control.Interfaces.RealInput N(unit="N") "normal force N_M on the tyre (>= 0)"
      annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
    LandingGear.Control.Interfaces.RealOutput TS(unit="N") "side force T_S, same sign as alpha (perpendicular to the wheel plane, against the lateral sliding)"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Units.FrictionCoefficient nu "side friction coefficient nu(alpha), odd in alpha";
  protected
    LandingGear.Units.Angle alphaAbs "|alpha|";
  initial equation
    assert(mu > 0, getInstanceName() + ": mu must be > 0, got " + String(mu));
    assert(alphaLinear > 0, getInstanceName() + ": alphaLinear must be > 0, got " + String(alphaLinear));
    assert(linearFraction > 0 and linearFraction < 1, getInstanceName() + ": linearFraction must be in (0, 1), got " + String(linearFraction));
  equation
    alphaAbs = noEvent(abs(alpha));
    // fig. 5.19: linear to alphaLinear, then an exponential approach to mu with the same slope at alphaLinear
    nu = noEvent(if alpha >= 0 then 1 else -1)*noEvent(if alphaAbs <= alphaLinear then slope*alphaAbs
      else mu*(1 - (1 - linearFraction)*exp(-slope*(alphaAbs - alphaLinear)/(mu*(1 - linearFraction)))));
    TS = nu*N;  // seed 000 eq. 5.24
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Line(points={{-90,-70},{80,-70}}, color={192,192,192}),
        Line(points={{-80,-70},{-40,0},{-20,26},{0,38},{40,48},{80,50}}, color={0,0,127}, thickness=0.5),
        Line(points={{-80,50},{80,50}}, color={160,160,164}, pattern=LinePattern.Dash),
        Text(extent={{-60,-20},{90,-60}}, textString="nu(alpha)", textColor={0,0,0})}),
      Documentation(info="<html>
<p>Side force of a tyre running at a slip angle <code>alpha</code> (seed 000 &sect;5.13, fig. 5.18):</p>
<pre>  T_S = nu(alpha)*N_M                                              (seed 000 eq. 5.24)
  nu  = slope*|alpha|                              |alpha| &le; alphaLinear
  nu  = mu*(1 - (1 - f)*exp(-slope*(|alpha| - alphaLinear)/(mu*(1 - f))))   beyond
  slope = f*mu/alphaLinear,   f = linearFraction,   nu odd in alpha</pre>
<p>The notes say that nu is linear for angles below about 5&deg; and then tends rather rapidly
to the ground friction factor mu (fig. 5.19, where nu reaches half of mu at 5&deg; and nearly all
of it at 10&deg;). The exponential branch starts at the value and the slope of the linear one, so nu
and its derivative are continuous, nu stays below mu and tends to it. With the defaults (mu = 0.8,
5&deg;, f = 0.5) the cornering slope is 4.584 per rad, nu(2&deg;) = 0.16, nu(10&deg;) = 0.6528 and
nu(30&deg;) = 0.7973.</p>
<p>The block takes the slip angle as an input so that it can share the slip-angle kinematics of a
lateral tyre model; the force is perpendicular to the wheel plane. Invalid mu, alphaLinear or
linearFraction are rejected at initialization.</p>
</html>"));
  end SideForce;

  block Resultant "Resultant tangential force T = T_M + T_R + T_S + T_F in wheel axes (seed 000 eq. 5.25)"
    extends LandingGear.Control.Interfaces.Block;
    LandingGear.Control.Interfaces.RealInput TM(unit="N") "braking force T_M, in the wheel plane, positive backwards"
      annotation (Placement(transformation(extent={{-140,60},{-100,100}})));
    LandingGear.Control.Interfaces.RealInput TR(unit="N") "rolling resistance T_R, in the wheel plane, positive backwards"
      annotation (Placement(transformation(extent={{-140,10},{-100,50}})));
    LandingGear.Control.Interfaces.RealInput TS(unit="N") "side force T_S, perpendicular to the wheel plane"
      annotation (Placement(transformation(extent={{-140,-50},{-100,-10}})));
    LandingGear.Control.Interfaces.RealInput TF(unit="N") "fluid drag T_F, along the velocity (at the slip angle from the wheel plane), positive backwards"
      annotation (Placement(transformation(extent={{-140,-100},{-100,-60}})));
    LandingGear.Control.Interfaces.RealInput alpha(unit="rad") "slip angle (angle of the velocity from the wheel plane)"
      annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
    LandingGear.Control.Interfaces.RealOutput Tx(unit="N") "component in the wheel plane: T_M + T_R + T_F*cos(alpha)"
      annotation (Placement(transformation(extent={{100,50},{120,70}})));
    LandingGear.Control.Interfaces.RealOutput Ty(unit="N") "component perpendicular to the wheel plane: T_S + T_F*sin(alpha)"
      annotation (Placement(transformation(extent={{100,-10},{120,10}})));
    LandingGear.Control.Interfaces.RealOutput T(unit="N") "magnitude of the resultant |T|"
      annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  equation
    // seed 000 eq. 5.25 as a vector sum; T_F lies along the velocity, hence the cos(alpha) of eq. 5.26
    Tx = TM + TR + TF*cos(alpha);
    Ty = TS + TF*sin(alpha);
    T = sqrt(Tx*Tx + Ty*Ty);
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
      graphics={Line(points={{-60,-60},{40,-60}}, color={0,0,127}, thickness=0.5, arrow={Arrow.None,Arrow.Filled}),
        Line(points={{40,-60},{40,40}}, color={0,0,127}, thickness=0.5, arrow={Arrow.None,Arrow.Filled}),
        Line(points={{-60,-60},{40,40}}, color={255,0,0}, thickness=1, arrow={Arrow.None,Arrow.Filled}),
        Text(extent={{-90,90},{90,50}}, textString="T = sum", textColor={0,0,0})}),
      Documentation(info="<html>
<p>The resultant tangential force between tyre and ground (seed 000 &sect;5.15):</p>
<pre>  T = T_M + T_R + T_S + T_F                      (seed 000 eq. 5.25, vectors)
  Tx = T_M + T_R + T_F*cos(alpha)               (in the wheel plane, as in eq. 5.26)
  Ty = T_S + T_F*sin(alpha)                     (perpendicular to it)
  |T| = sqrt(Tx^2 + Ty^2)</pre>
<p>Braking force and rolling resistance lie in the wheel plane, the side force perpendicular to it
and the fluid drag along the velocity, at the slip angle alpha from the wheel plane. As in the
notes, the change of the rolling force with sideslip is omitted and the braking force is kept in
the wheel plane: the sum holds for a rolling wheel at limited sideslip, not for a skidding one.
Example: T_M = 3000 N, T_R = 400 N, T_S = 4000 N, T_F = 1000 N at alpha = 3&deg; give
Tx = 4398.63 N, Ty = 4052.34 N, |T| = 5980.75 N.</p>
</html>"));
  end Resultant;

  annotation (Documentation(info="<html>
<p>Sideslip of the tyre (seed 000 &sect;5.13, eq. 5.24 and fig. 5.19):
<a href=\"modelica://LandingGear.Tyres.Sideslip.SideForce\">SideForce</a>, and the resultant
tangential force of &sect;5.15 (eq. 5.25),
<a href=\"modelica://LandingGear.Tyres.Sideslip.Resultant\">Resultant</a>.</p>
</html>"));
end Sideslip;
