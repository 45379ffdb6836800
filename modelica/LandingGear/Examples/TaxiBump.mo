within LandingGear.Examples;
model TaxiBump "A main gear taxis over a 1-cosine bump: seed 003's linear two-mass model with the ground input y_g"
  extends LandingGear.Icons.Example;
  parameter LandingGear.Units.Velocity taxiSpeed = 10 "taxi speed";
  parameter LandingGear.Units.Length bumpHeight = 0.03 "bump height";
  parameter LandingGear.Units.Length bumpLength = 3 "bump length";
  parameter LandingGear.Units.Length bumpStart = 1 "distance from the tyre to the bump at t = 0";
  parameter LandingGear.Units.Mass sprungMass = 4000 "sprung mass M (DropTest: aircraft share on the gear)";
  parameter LandingGear.Units.Mass unsprungMass = 120 "unsprung mass m (DropTest)";
  parameter LandingGear.Units.TranslationalSpringConstant strutStiffness = 1.3e5
    "strut stiffness k1: the DropTest gas spring linearised at its static position (about 1.3e5 N/m)";
  parameter LandingGear.Units.TranslationalDampingConstant strutDamping = 1e4 "strut damping c1 (damping ratio about 0.22)";
  parameter LandingGear.Units.TranslationalSpringConstant tyreStiffness = 1.2e6 "tyre stiffness k2 (DropTest)";
  parameter LandingGear.Units.TranslationalDampingConstant tyreDamping = 1000 "tyre damping c2";
  parameter LandingGear.Units.Length tyreRadius = 0.38 "tyre radius (DropTest)";
  final parameter LandingGear.Units.Length strutLength = 1.0 "unstretched strut length";
  final parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
  LandingGear.Airframe.Vertical.SprungMass airframe(mass=sprungMass, liftRatio=0, sinkSpeedStart=0,
    s_start=tyreRadius - (sprungMass + unsprungMass)*g/tyreStiffness + strutLength - sprungMass*g/strutStiffness)
    annotation (Placement(transformation(origin={0,70}, extent={{-10,-10},{10,10}}, rotation=-90)));
  LandingGear.Mechanical.Translational.Components.SpringDamper strut(c=strutStiffness, d=strutDamping, s_rel0=strutLength)
    annotation (Placement(transformation(origin={0,30}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Airframe.Vertical.UnsprungMass gear(mass=unsprungMass,
    s_start=tyreRadius - (sprungMass + unsprungMass)*g/tyreStiffness, v_start=0)
    annotation (Placement(transformation(origin={0,-10}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.Vertical.LoadDeflection tyre(radius=tyreRadius, stiffness=tyreStiffness, damping=tyreDamping,
    bottomingDeflection=0.11, rimStiffness=2e7)
    annotation (Placement(transformation(origin={0,-50}, extent={{-10,-10},{10,10}}, rotation=90)));
  LandingGear.Tyres.RunwayProfile.ProfileSource runway(shape=LandingGear.Tyres.RunwayProfile.Shape.oneMinusCosine,
    speed=taxiSpeed, bumpStart=bumpStart, bumpLength=bumpLength, bumpHeight=bumpHeight)
    annotation (Placement(transformation(origin={-20,-82}, extent={{-10,-10},{10,10}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold forcePeak annotation (Placement(transformation(extent={{40,20},{60,40}})));
  LandingGear.ShockAbsorbers.Utilities.PeakHold accelerationPeak annotation (Placement(transformation(extent={{40,60},{60,80}})));
  output LandingGear.Units.Force strutForceMax "maximum strut force (static M g included)";
  output LandingGear.Units.Acceleration accelerationMax "maximum |vertical acceleration| of the sprung mass";
  LandingGear.Units.Force strutForce "strut force, compression positive";
  LandingGear.Units.Position groundHeight "runway height under the tyre";
equation
  connect(airframe.flange, strut.flange_b) annotation (Line(points={{0,60},{0,40}}, color={0,127,0}));
  connect(strut.flange_a, gear.flange_b) annotation (Line(points={{0,20},{0,0}}, color={0,127,0}));
  connect(gear.flange_a, tyre.flange_b) annotation (Line(points={{0,-20},{0,-40}}, color={0,127,0}));
  connect(tyre.flange_a, runway.flange) annotation (Line(points={{0,-60},{0,-82},{-10,-82}}, color={0,127,0}));
  strutForce = -strut.f;
  forcePeak.u = strutForce;
  strutForceMax = forcePeak.y;
  accelerationPeak.u = abs(airframe.a);
  accelerationMax = accelerationPeak.y;
  groundHeight = runway.y;
  annotation (experiment(StopTime=2.0, Interval=1e-3, Tolerance=1e-8),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
    Documentation(info="<html>
<p>The two-mass gear model of seed 003 with its ground input <code>y_g</code>:</p>
<pre>  M y1'' + c1 (y1' - y2') + k1 (y1 - y2) = -M g
  m y2'' + c1 (y2' - y1') + c2 (y2' - y_g') + k1 (y2 - y1) + k2 (y2 - y_g) = -m g</pre>
<p>The sprung mass <code>M</code> on a linear strut (<code>k1</code>, <code>c1</code>), the unsprung mass
<code>m</code> on the tyre (<code>k2</code>, <code>c2</code>, which stays in contact for the default bump),
taxiing at <code>taxiSpeed</code> over a 1-cosine bump
(<a href=\"modelica://LandingGear.Tyres.RunwayProfile.ProfileSource\">RunwayProfile.ProfileSource</a>) of
<code>bumpHeight</code> and <code>bumpLength</code>, starting at rest in static equilibrium. Outputs: the
maximum strut force <code>strutForceMax</code> (with the static <code>M g</code>) and the largest sprung-mass
acceleration <code>accelerationMax</code>. Masses and the tyre are those of
<a href=\"modelica://LandingGear.Examples.DropTest\">DropTest</a>; the strut is its gas spring linearised
at the static stroke (about 1.3e5 N/m), with linear damping. The test suite checks both outputs against the
closed-form response of the linear system (a harmonic particular solution during the bump plus the free
response, by matrix exponential). The bump is crossed in <code>bumpLength/taxiSpeed</code>; the worst
speeds put that time near the sprung-mass period.</p>
</html>"));
end TaxiBump;
