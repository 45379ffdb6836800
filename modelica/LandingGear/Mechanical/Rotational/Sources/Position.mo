within LandingGear.Mechanical.Rotational.Sources;
model Position "Prescribed angle from an input signal (critically damped filter)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Frequency f_crit = 50 "cut-off frequency of the angle filter";
  LandingGear.Control.Interfaces.RealInput phi_ref(unit="rad") "reference angle [rad]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Units.Angle phi "flange angle";
  LandingGear.Units.AngularVelocity w "flange angular velocity";
  LandingGear.Units.AngularAcceleration a "flange angular acceleration";
protected
  parameter LandingGear.Units.AngularFrequency wf = 2*3.14159265358979*f_crit "filter frequency";
initial equation
  assert(f_crit > 0, getInstanceName() + ": f_crit must be > 0, got " + String(f_crit));
  phi = phi_ref;
  w = 0;
equation
  flange.phi = phi;
  w = der(phi);
  a = der(w);
  a = wf*wf*(phi_ref - phi) - 2*wf*w;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,30},{80,-30}}, lineColor={0,0,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Text(extent={{-70,25},{70,-25}}, textString="phi_ref"),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Turns the flange to follow <code>phi_ref</code> through a critically
damped filter <code>der(der(phi)) = wf^2*(phi_ref - phi) - 2*wf*der(phi)</code>, <code>wf = 2*pi*f_crit</code>.</p></html>"));
end Position;
