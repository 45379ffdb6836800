within LandingGear.Tyres;
block WetRunway "Wet runway (seed 000 §5.14): fluid displacement drag of zone 1 and loss of grip with speed up to dynamic aquaplaning"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Length waterDepth = 0.0127 "depth h of the water layer on the runway (0: dry), >= 0";
  parameter LandingGear.Units.Length tyreWidth = 0.3 "width b of the tyre at the water surface (> 0)";
  parameter LandingGear.Units.Pressure tyrePressure = 1e6 "tyre inflation pressure p (> 0)";
  parameter Real Cd(unit="1") = 0.75 "drag coefficient of the displaced water (> 0)";
  parameter LandingGear.Units.Density rhoWater = 1000 "density of the runway fluid (> 0)";
  parameter LandingGear.Units.Length criticalDepth = 0.0025 "depth from which the full loss of grip applies (tread depth), > 0";
  parameter Real residualGrip(unit="1") = 0.05 "friction ratio left above the aquaplaning speed, in [0, 1)";
  parameter LandingGear.Units.FrictionCoefficient muWet0 = 0.5 "friction factor of the wet runway at low speed (seed 000: 0.5), > 0";
  final parameter Real pPsi(unit="1") = tyrePressure/6894.757293168 "tyre pressure in psi";
  final parameter LandingGear.Units.Velocity vAquaplaning = 9*sqrt(pPsi)*0.514444444444 "dynamic aquaplaning speed 9*sqrt(p[psi]) knots (Horne and Dreher, NASA TN D-2056)";
  final parameter Real depthWeight(unit="1") = min(waterDepth/criticalDepth, 1) "share of the speed-dependent grip loss, 0 on a dry runway";
  LandingGear.Control.Interfaces.RealInput v(unit="m/s") "ground speed of the tyre"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput TF(unit="N") "fluid displacement drag T_F, against the motion (positive backwards for v > 0)"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  LandingGear.Control.Interfaces.RealOutput frictionRatio(unit="1") "available friction over its low-speed value (1 at rest, residualGrip above aquaplaning)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  LandingGear.Control.Interfaces.RealOutput mu(unit="1") "available friction factor muWet0*frictionRatio"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  Real speedRatio(unit="1") "|v|/vAquaplaning, held at 1 above";
initial equation
  assert(waterDepth >= 0, getInstanceName() + ": waterDepth must be >= 0, got " + String(waterDepth));
  assert(tyreWidth > 0, getInstanceName() + ": tyreWidth must be > 0, got " + String(tyreWidth));
  assert(tyrePressure > 0, getInstanceName() + ": tyrePressure must be > 0, got " + String(tyrePressure));
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
  assert(rhoWater > 0, getInstanceName() + ": rhoWater must be > 0, got " + String(rhoWater));
  assert(criticalDepth > 0, getInstanceName() + ": criticalDepth must be > 0, got " + String(criticalDepth));
  assert(residualGrip >= 0 and residualGrip < 1, getInstanceName() + ": residualGrip must be in [0, 1), got " + String(residualGrip));
  assert(muWet0 > 0, getInstanceName() + ": muWet0 must be > 0, got " + String(muWet0));
equation
  // zone 1: the water layer in front of the footprint is displaced at the speed of the tyre
  TF = 0.5*rhoWater*Cd*tyreWidth*waterDepth*v*noEvent(abs(v));
  // zones 2 and 3 shrink with speed; at vAquaplaning the tyre is lifted off (C1 at both ends)
  speedRatio = noEvent(min(abs(v)/vAquaplaning, 1));
  frictionRatio = 1 - depthWeight*(1 - residualGrip)*(1 - (1 - speedRatio^2)^2);
  mu = muWet0*frictionRatio;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-50,70},{50,-30}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-90,-30},{90,-50}}, lineColor={0,0,255}, fillColor={85,170,255}, fillPattern=FillPattern.Solid),
      Polygon(points={{-70,-30},{-50,-10},{-40,-30},{-70,-30}}, lineColor={0,0,255}, fillColor={85,170,255}, fillPattern=FillPattern.Solid),
      Line(points={{-90,-50},{90,-50}}, color={0,0,0}, thickness=1),
      Text(extent={{-90,-56},{90,-90}}, textString="h=%waterDepth", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The two effects of fluid on the runway (seed 000 &sect;5.14, fig. 5.20): an additional fluid
dynamic drag from zone 1, where the tyre ejects the water ahead of the footprint, and the loss of
grip as zones 2 and 3 shrink with speed, up to aquaplaning.</p>
<pre>  T_F = 1/2*rho*Cd*b*h*v*|v|                                  (zone 1 displacement drag)
  V_P = 9*sqrt(p [psi]) knots                                  (dynamic aquaplaning speed)
  x   = min(|v|/V_P, 1),   w = min(h/h_crit, 1)
  frictionRatio = 1 - w*(1 - r)*(1 - (1 - x^2)^2),   mu = muWet0*frictionRatio</pre>
<p><b>Drag.</b> The water of depth h across the tyre width b is brought to the tyre speed: a
dynamic pressure on the frontal area b*h, with the displacement drag coefficient Cd (0.75 by
default, the order of the values used in ESDU 83042 and in the NLR work of van Es on contaminated
runways). It grows linearly with depth and with the square of speed and is zero on a dry runway
(h = 0). Worked example: b = 0.3 m, h = 12.7 mm (half an inch), 50 m/s: T_F = 0.5*1000*0.75*0.3
*0.0127*2500 = 3571.9 N. The drag enters the resultant of eq. 5.25
(<a href=\"modelica://LandingGear.Tyres.Sideslip.Resultant\">Sideslip.Resultant</a>) and the
rotational balance of eq. 5.26 as T_F*cos(alpha). The decrease of the drag above V_P, when the tyre
rides on the water, is not modelled.</p>
<p><b>Aquaplaning speed.</b> The dynamic aquaplaning speed is Horne's rule from NASA's tyre tests,
V_P = 9*sqrt(p) knots with p the tyre inflation pressure in psi (W. B. Horne and R. C. Dreher,
<i>Phenomena of pneumatic tire hydroplaning</i>, NASA TN D-2056, 1963). p = 10 bar (145.04 psi)
gives V_P = 108.39 kn = 55.76 m/s.</p>
<p><b>Grip.</b> The available friction falls from its low-speed value to the residual
<code>residualGrip</code> at V_P and stays there above; the polynomial has zero slope at rest and at
V_P. At half the aquaplaning speed the ratio is r + (1 - r)*0.5625 = 0.5844 (r = 0.05). The loss
applies in full when the water is deeper than <code>criticalDepth</code> (about a tread depth:
dynamic aquaplaning needs a layer deeper than the tread can drain) and in proportion below, so that
a dry runway (h = 0) keeps its friction and has no drag.</p>
<p>The outputs are signals for a wheel model (a multiplier on its friction factor) and for the
force sum. Invalid parameters are rejected at initialization.</p>
</html>"));
end WetRunway;
