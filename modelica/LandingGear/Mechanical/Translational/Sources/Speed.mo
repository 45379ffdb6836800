within LandingGear.Mechanical.Translational.Sources;
model Speed "Prescribed speed from an input signal (first-order filter)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Frequency f_crit = 50 "cut-off frequency of the speed filter";
  parameter LandingGear.Units.Position s_start = 0 "initial flange position";
  LandingGear.Control.Interfaces.RealInput v_ref(unit="m/s") "reference speed of the flange [m/s]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Units.Position s "flange position";
  LandingGear.Units.Velocity v "flange velocity";
  LandingGear.Units.Acceleration a "flange acceleration";
protected
  parameter LandingGear.Units.AngularFrequency w = 2*3.14159265358979*f_crit "filter frequency";
initial equation
  assert(f_crit > 0, getInstanceName() + ": f_crit must be > 0, got " + String(f_crit));
  s = s_start;
  v = v_ref;
equation
  flange.s = s;
  v = der(s);
  a = der(v);
  a = w*(v_ref - v);
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,30},{80,-30}}, lineColor={0,127,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,25},{70,-25}}, textString="v_ref"),
      Line(points={{80,0},{90,0}}, color={0,127,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Drives the flange at the speed <code>v_ref</code> through a
first-order filter <code>der(v) = w*(v_ref - v)</code>, <code>w = 2*pi*f_crit</code>; starts at
<code>s_start</code> with <code>v = v_ref</code>.</p></html>"));
end Speed;
