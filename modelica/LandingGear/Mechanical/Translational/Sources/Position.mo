within LandingGear.Mechanical.Translational.Sources;
model Position "Prescribed position from an input signal (critically damped filter)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Frequency f_crit = 50 "cut-off frequency of the position filter";
  LandingGear.Control.Interfaces.RealInput s_ref(unit="m") "reference position of the flange [m]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Units.Position s "flange position";
  LandingGear.Units.Velocity v "flange velocity";
  LandingGear.Units.Acceleration a "flange acceleration";
protected
  parameter LandingGear.Units.AngularFrequency w = 2*3.14159265358979*f_crit "filter frequency";
initial equation
  assert(f_crit > 0, getInstanceName() + ": f_crit must be > 0, got " + String(f_crit));
  s = s_ref;
  v = 0;
equation
  flange.s = s;
  v = der(s);
  a = der(v);
  a = w*w*(s_ref - s) - 2*w*v;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,30},{80,-30}}, lineColor={0,127,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,25},{70,-25}}, textString="s_ref"),
      Line(points={{80,0},{90,0}}, color={0,127,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Moves the flange to follow <code>s_ref</code> through a critically
damped second-order filter (so the acceleration is defined and no derivative of the input is needed):</p>
<pre>  der(der(s)) = w^2*(s_ref - s) - 2*w*der(s),   w = 2*pi*f_crit</pre>
<p>The flange starts at <code>s_ref</code> at rest. The reaction force goes to ground.</p></html>"));
end Position;
