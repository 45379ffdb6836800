within LandingGear.Mechanical.Translational.Components;
model Mass "Sliding mass with inertia (states s and v)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialRigid;
  parameter LandingGear.Units.Mass m(min=0) = 1 "mass of the body";
  LandingGear.Units.Velocity v(start=0) "absolute velocity of the body";
  LandingGear.Units.Acceleration a "absolute acceleration of the body";
initial equation
  assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
equation
  v = der(s);
  a = der(v);
  m*a = flange_a.f + flange_b.f;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-55,0}}, color={0,127,0}),
      Line(points={{55,0},{100,0}}, color={0,127,0}),
      Rectangle(extent={{-55,40},{55,-40}}, lineColor={0,0,0}, fillColor={160,215,160}, fillPattern=FillPattern.Sphere),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-50},{150,-80}}, textString="m=%m")}),
    Documentation(info="<html>
<p>Rigid body sliding along one axis (Newton's second law, seed: lecture notes, mass of the sprung
and unsprung parts):</p>
<pre>  v = der(s),  a = der(v),  m*a = flange_a.f + flange_b.f</pre>
<p><code>s</code> is the position of the centre; the flanges are at <code>s &plusmn; L/2</code>.
Give <code>s(start=..., fixed=true)</code> and <code>v(start=..., fixed=true)</code> to initialise.
Initialisation fails if <code>m &le; 0</code>.</p></html>"));
end Mass;
