within LandingGear.Mechanical.Rotational.Components;
model Inertia "Rotating body with moment of inertia (states phi and w)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialRigid;
  parameter LandingGear.Units.Inertia J(min=0) = 1 "moment of inertia";
  LandingGear.Units.AngularVelocity w(start=0) "absolute angular velocity";
  LandingGear.Units.AngularAcceleration a "absolute angular acceleration";
initial equation
  assert(J > 0, getInstanceName() + ": J must be > 0, got " + String(J));
equation
  w = der(phi);
  a = der(w);
  J*a = flange_a.tau + flange_b.tau;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,10},{-50,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{50,10},{100,-10}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-50,50},{50,-50}}, lineColor={0,0,0}, fillColor={128,128,128}, fillPattern=FillPattern.HorizontalCylinder),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-60},{150,-90}}, textString="J=%J")}),
    Documentation(info="<html><p>Rigid rotating body: <code>w = der(phi)</code>,
<code>J*der(w) = flange_a.tau + flange_b.tau</code> (seed: wheel spin-up and brake torque balance
J*dw/dt = F_x*R - T_brake). Initialisation fails if <code>J &le; 0</code>.</p></html>"));
end Inertia;
