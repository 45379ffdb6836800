within LandingGear.Mechanical.Rotational.Sources;
model Speed "Prescribed angular speed from an input signal (first-order filter)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Frequency f_crit = 50 "cut-off frequency of the speed filter";
  parameter LandingGear.Units.Angle phi_start = 0 "initial flange angle";
  LandingGear.Control.Interfaces.RealInput w_ref(unit="rad/s") "reference angular speed [rad/s]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Units.Angle phi "flange angle";
  LandingGear.Units.AngularVelocity w "flange angular velocity";
  LandingGear.Units.AngularAcceleration a "flange angular acceleration";
protected
  parameter LandingGear.Units.AngularFrequency wf = 2*3.14159265358979*f_crit "filter frequency";
initial equation
  assert(f_crit > 0, getInstanceName() + ": f_crit must be > 0, got " + String(f_crit));
  phi = phi_start;
  w = w_ref;
equation
  flange.phi = phi;
  w = der(phi);
  a = der(w);
  a = wf*(w_ref - w);
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,30},{80,-30}}, lineColor={0,0,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,25},{70,-25}}, textString="w_ref"),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Drives the flange at <code>w_ref</code> through a first-order
filter <code>der(w) = wf*(w_ref - w)</code>; starts at <code>phi_start</code> with <code>w = w_ref</code>.</p></html>"));
end Speed;
