within LandingGear.Airframe;
package Vertical "Vertical landing-impact pieces: sprung airframe with lift, unsprung mass, planar fuselage, trailing arm, runway"
  extends LandingGear.Icons.Package;

  model SprungMass "Sprung mass (airframe less landing gear) with gravity and lift: constant fraction of weight or from the trajectory"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
    parameter LandingGear.Units.Mass mass = 5000 "sprung mass M (aircraft less landing gear)";
    parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
    parameter LandingGear.Units.DimensionlessRatio liftRatio = 1 "lift at touchdown / weight of the lifted mass";
    parameter LandingGear.Units.Mass liftedMass = mass "mass whose weight the lift ratio refers to (e.g. whole aircraft)";
    parameter Boolean liftFromTrajectory = false
      "= true: lift proportional to the angle of attack alpha = pitchAngle + sinkSpeed/forwardSpeed (seed 000 eq. 5.9-5.10)";
    parameter LandingGear.Units.Angle pitchAngle = 0.0254 "aircraft pitch attitude alpha_A (lift from trajectory)";
    parameter LandingGear.Units.Velocity forwardSpeed = 60 "forward speed v (lift from trajectory)";
    parameter LandingGear.Units.Velocity sinkSpeedStart = 3.05 "sink speed at touchdown, where lift = liftRatio*liftedMass*g";
    parameter LandingGear.Units.Position s_start = 0 "initial position (up positive)";
    LandingGear.Units.Position s(start=s_start, fixed=true) "position, up positive";
    LandingGear.Units.Velocity v(start=-sinkSpeedStart, fixed=true) "vertical velocity, up positive";
    LandingGear.Units.Acceleration a "vertical acceleration";
    LandingGear.Units.Velocity sinkSpeed "sink speed -v";
    LandingGear.Units.Force lift "lift force";
    LandingGear.Units.Angle alpha "angle of attack (lift from trajectory)";
    LandingGear.Units.Energy kineticEnergy "kinetic energy";
    LandingGear.Units.Energy potentialEnergy "potential energy relative to s = 0";
  initial equation
    assert(mass > 0, getInstanceName() + ": mass must be > 0, got " + String(mass));
    assert(liftRatio >= 0, getInstanceName() + ": liftRatio must be >= 0, got " + String(liftRatio));
    assert(not liftFromTrajectory or forwardSpeed > 0, getInstanceName() + ": forwardSpeed must be > 0, got "
      + String(forwardSpeed));
    assert(not liftFromTrajectory or pitchAngle + sinkSpeedStart/forwardSpeed > 0, getInstanceName()
      + ": angle of attack at touchdown must be > 0, got " + String(pitchAngle + sinkSpeedStart/max(forwardSpeed, 1e-9)));
  equation
    flange.s = s;
    v = der(s);
    a = der(v);
    sinkSpeed = -v;
    alpha = pitchAngle + sinkSpeed/forwardSpeed;
    lift = if liftFromTrajectory then liftRatio*liftedMass*g*alpha/(pitchAngle + sinkSpeedStart/forwardSpeed)
      else liftRatio*liftedMass*g;
    mass*a = flange.f + lift - mass*g;
    kineticEnergy = 0.5*mass*v^2;
    potentialEnergy = mass*g*s;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={200,220,255}, fillPattern=FillPattern.Solid),
        Line(points={{0,40},{0,90}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
        Text(extent={{6,90},{60,60}}, textString="L", textColor={0,0,255}),
        Line(points={{80,0},{90,0}}, color={0,127,0}),
        Text(extent={{-150,-50},{150,-90}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>Sprung mass of the two-body landing model (seed 000 eq. 5.8a, fig. 5.11; seed 003 'upper mass'):</p>
<pre>  M*der(v) = F_flange + L - M*g</pre>
<p>with <code>s</code> up positive. The lift is either a constant fraction of the weight of
<code>liftedMass</code> (rotor lift to weight ratio of seed 004 table 4.1, drop-test lift simulation),
or, with <code>liftFromTrajectory</code>, proportional to the angle of attack of seed 000 eq. 5.10,
<code>alpha = alpha_A + sinkSpeed/v</code>, in the linear-lift form of eq. 5.9
<code>L = 1/2 rho v^2 S C_La alpha</code>, scaled so that <code>L = liftRatio*liftedMass*g</code> at
touchdown. With <code>pitchAngle = sinkSpeedStart/(2*forwardSpeed)</code> the lift falls from the
weight to one third of it when the sink speed is zero, the assumption behind seed 000 eq. 5.6.</p>
</html>"));
  end SprungMass;

  model UnsprungMass "Point mass moving vertically under gravity (landing gear: wheel, axle, piston)"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialTwoFlanges;
    parameter LandingGear.Units.Mass mass = 100 "unsprung mass m";
    parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
    parameter LandingGear.Units.Position s_start = 0 "initial position (up positive)";
    parameter LandingGear.Units.Velocity v_start = 0 "initial vertical velocity (up positive)";
    LandingGear.Units.Position s(start=s_start, fixed=true) "position, up positive";
    LandingGear.Units.Velocity v(start=v_start, fixed=true) "vertical velocity, up positive";
    LandingGear.Units.Acceleration a "vertical acceleration";
    LandingGear.Units.Energy kineticEnergy "kinetic energy";
    LandingGear.Units.Energy potentialEnergy "potential energy relative to s = 0";
  initial equation
    assert(mass > 0, getInstanceName() + ": mass must be > 0, got " + String(mass));
  equation
    flange_a.s = s;
    flange_b.s = s;
    v = der(s);
    a = der(v);
    mass*a = flange_a.f + flange_b.f - mass*g;
    kineticEnergy = 0.5*mass*v^2;
    potentialEnergy = mass*g*s;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
        Ellipse(extent={{-20,20},{20,-20}}, lineColor={0,0,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
        Line(points={{-90,0},{-50,0}}, color={0,127,0}), Line(points={{50,0},{90,0}}, color={0,127,0}),
        Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>Unsprung mass of the two-body model (seed 000 eq. 5.8b, seed 003
'lower mass'): <code>m*der(v) = flange_a.f + flange_b.f - m*g</code>, position up positive, both
flanges at the mass. Connect the tyre to one flange and the shock absorber to the other.</p></html>"));
  end UnsprungMass;

  model PlanarFuselage "Rigid fuselage in heave and pitch with nose- and main-gear attachment points (small angles)"
    parameter LandingGear.Units.Mass mass = 8500 "fuselage mass (sprung)";
    parameter LandingGear.Units.Inertia pitchInertia = 50000 "pitch moment of inertia about the centre of gravity";
    parameter LandingGear.Units.Length xNose = 4.163 "nose-gear attachment ahead of the centre of gravity";
    parameter LandingGear.Units.Length xMain = -1.670 "main-gear attachment ahead of the centre of gravity (< 0: behind)";
    parameter LandingGear.Units.Acceleration g = 9.80665 "gravity";
    parameter LandingGear.Units.Force lift = 0 "rotor/wing lift acting at the centre of gravity";
    parameter LandingGear.Units.Position z_start = 0 "initial height of the centre of gravity";
    parameter LandingGear.Units.Velocity sinkSpeedStart = 4 "initial sink speed";
    LandingGear.Mechanical.Translational.Interfaces.Flange_a flangeNose "nose-gear attachment point"
      annotation (Placement(transformation(extent={{-110,-110},{-90,-90}})));
    LandingGear.Mechanical.Translational.Interfaces.Flange_b flangeMain "main-gear attachment point"
      annotation (Placement(transformation(extent={{90,-110},{110,-90}})));
    LandingGear.Units.Position z(start=z_start, fixed=true) "height of the centre of gravity";
    LandingGear.Units.Velocity vz(start=-sinkSpeedStart, fixed=true) "vertical velocity of the centre of gravity";
    LandingGear.Units.Angle theta(start=0, fixed=true, nominal=0.1) "pitch angle, nose up positive (nominal: 6 degrees)";
    LandingGear.Units.AngularVelocity omega(start=0, fixed=true) "pitch rate";
    LandingGear.Units.Velocity sinkSpeed "sink speed of the centre of gravity, -vz";
    LandingGear.Units.Acceleration az "vertical acceleration of the centre of gravity";
    LandingGear.Units.Energy kineticEnergy "kinetic energy (heave and pitch)";
  initial equation
    assert(mass > 0, getInstanceName() + ": mass must be > 0, got " + String(mass));
    assert(pitchInertia > 0, getInstanceName() + ": pitchInertia must be > 0, got " + String(pitchInertia));
  equation
    flangeNose.s = z + xNose*theta;
    flangeMain.s = z + xMain*theta;
    vz = der(z);
    az = der(vz);
    omega = der(theta);
    mass*az = flangeNose.f + flangeMain.f + lift - mass*g;
    pitchInertia*der(omega) = xNose*flangeNose.f + xMain*flangeMain.f;
    sinkSpeed = -vz;
    kineticEnergy = 0.5*mass*vz^2 + 0.5*pitchInertia*omega^2;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Polygon(points={{-100,-20},{-80,30},{60,40},{100,10},{90,-30},{-90,-40},{-100,-20}}, lineColor={0,0,0},
          fillColor={200,220,255}, fillPattern=FillPattern.Solid),
        Ellipse(extent={{-8,8},{8,-8}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
        Line(points={{-100,-40},{-100,-90}}, color={0,127,0}), Line(points={{100,-30},{100,-90}}, color={0,127,0}),
        Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html>
<p>Planar (heave + pitch) rigid fuselage for a level landing of a tricycle gear, the reduction of the
2-D DADS model of seed 004 &sect;3.1 to small pitch angles:</p>
<pre>  m*der(vz) = F_nose + F_main + L - m*g
  J*der(omega) = xNose*F_nose + xMain*F_main
  z_nose = z + xNose*theta,   z_main = z + xMain*theta</pre>
<p>Positions up positive, <code>x</code> forward of the centre of gravity. The defaults are the
seed 004 input deck: CG at y = 6.800 m, nose wheel at 2.637 m, main wheel at 8.470 m,
fuselage mass 8500 kg, pitch inertia 50000 kg m<sup>2</sup>.</p>
</html>"));
  end PlanarFuselage;

  model TrailingArm "Massless trailing arm: wheel travel = leverRatio x shock-absorber travel"
    parameter LandingGear.Units.DimensionlessRatio leverRatio = 1.282 "wheel vertical travel / strut attachment travel";
    LandingGear.Mechanical.Translational.Interfaces.Flange_a flangeFuselage "pivot on the fuselage"
      annotation (Placement(transformation(extent={{-10,90},{10,110}})));
    LandingGear.Mechanical.Translational.Interfaces.Flange_b flangeStrut "attachment of the shock absorber"
      annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    LandingGear.Mechanical.Translational.Interfaces.Flange_b flangeWheel "wheel axle"
      annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
    LandingGear.Units.Length wheelTravel "wheel position relative to the pivot";
  initial equation
    assert(leverRatio > 0, getInstanceName() + ": leverRatio must be > 0, got " + String(leverRatio));
  equation
    wheelTravel = flangeWheel.s - flangeFuselage.s;
    flangeStrut.s - flangeFuselage.s = wheelTravel/leverRatio;
    flangeWheel.f + flangeStrut.f/leverRatio = 0;
    flangeFuselage.f + flangeWheel.f + flangeStrut.f = 0;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Ellipse(extent={{-10,90},{10,70}}, lineColor={0,0,0}),
        Line(points={{0,80},{0,-80}}, color={0,0,0}, thickness=1),
        Line(points={{0,0},{90,0}}, color={0,127,0}),
        Ellipse(extent={{-30,-60},{30,-100}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
        Text(extent={{-150,-100},{150,-140}}, textString="%name", textColor={0,0,255}),
        Text(extent={{20,60},{100,20}}, textString="1:%leverRatio", textColor={0,0,0})}),
      Documentation(info="<html>
<p>Ideal (massless, small-angle) trailing arm of the NH90 main gear (seed 004 &sect;2.1): the arm
pivots on the fuselage, the shock absorber is attached between the pivot and the wheel. Travel
relative to the pivot and forces follow from the lever ratio <code>r</code> (virtual work):</p>
<pre>  s_strut - s_pivot = (s_wheel - s_pivot)/r,   F_wheel = -F_strut/r</pre>
<p>From the seed 004 deck: pivot (7.880, 1.065), wheel axle (8.470, 0.413), shock lower attachment
(8.242, 0.665), shock axis towards (8.813, 2.600). A rotation w of the arm moves the axle vertically by
0.590 w and closes the shock by 0.460 w, so r = 1.282.</p>
</html>"));
  end TrailingArm;

  model Ground "Runway surface: fixed flange at a given height"
    extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
    parameter LandingGear.Units.Position height = 0 "runway height";
  equation
    flange.s = height;
    annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
        Line(points={{-90,0},{90,0}}, color={0,0,0}, thickness=1),
        Line(points={{-80,0},{-100,-20}}), Line(points={{-40,0},{-60,-20}}), Line(points={{0,0},{-20,-20}}),
        Line(points={{40,0},{20,-20}}), Line(points={{80,0},{60,-20}}),
        Text(extent={{-150,60},{150,20}}, textString="%name", textColor={0,0,255})}),
      Documentation(info="<html><p>The runway: <code>flange.s = height</code>; it takes any force.</p></html>"));
  end Ground;

  annotation (Documentation(info="<html><p>Pieces of the vertical landing-impact models: the two-body
drop model of seed 000 &sect;5.7 (<code>Vertical.SprungMass</code> on top of the shock absorber,
<code>UnsprungMass</code> between shock absorber and tyre, <code>Ground</code>), and the planar
tricycle model of seed 004 (<code>PlanarFuselage</code>, <code>TrailingArm</code>).</p></html>"));
end Vertical;
