within LandingGear.Mechanical.Translational.Components;
model MassWithStops "Sliding mass with elastic end stops at s_min and s_max"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialRigid;
  parameter LandingGear.Units.Mass m(min=0) = 1 "mass of the body";
  parameter LandingGear.Units.Position s_min = -1 "lower limit of the position s";
  parameter LandingGear.Units.Position s_max = 1 "upper limit of the position s";
  parameter LandingGear.Units.TranslationalSpringConstant c_stop(min=0) = 1e7 "stiffness of the stops";
  parameter LandingGear.Units.TranslationalDampingConstant d_stop(min=0) = 1e4 "damping of the stops";
  LandingGear.Units.Velocity v(start=0) "absolute velocity";
  LandingGear.Units.Acceleration a "absolute acceleration";
  LandingGear.Units.Force f_stop "force of the stops on the body";
initial equation
  assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
  assert(s_max > s_min, getInstanceName() + ": s_max must be > s_min, got s_max=" + String(s_max) + ", s_min=" + String(s_min));
equation
  v = der(s);
  a = der(v);
  f_stop = if s > s_max then min(0, -c_stop*(s - s_max) - d_stop*v)
           elseif s < s_min then max(0, c_stop*(s_min - s) - d_stop*v) else 0;
  m*a = flange_a.f + flange_b.f + f_stop;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-40,0}}, color={0,127,0}),
      Line(points={{40,0},{100,0}}, color={0,127,0}),
      Rectangle(extent={{-40,30},{40,-30}}, lineColor={0,0,0}, fillColor={160,215,160}, fillPattern=FillPattern.Sphere),
      Rectangle(extent={{-80,50},{-70,-50}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{70,50},{80,-50}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Mass whose travel is limited by elastic stops (seed: shock
absorber end of stroke). Beyond a limit the stop pushes back with a one-sided spring-damper:</p>
<pre>  s &gt; s_max:  f_stop = min(0, -c_stop*(s - s_max) - d_stop*v)
  s &lt; s_min:  f_stop = max(0,  c_stop*(s_min - s) - d_stop*v)
  m*a = flange_a.f + flange_b.f + f_stop</pre></html>"));
end MassWithStops;
