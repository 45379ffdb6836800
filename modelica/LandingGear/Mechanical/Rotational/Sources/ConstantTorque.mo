within LandingGear.Mechanical.Rotational.Sources;
model ConstantTorque "Constant torque acting on a flange (reaction into ground)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Torque tau_constant = 0 "torque on the connected component";
equation
  flange.tau = -tau_constant;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-60,-40},{-80,0},{-60,40},{0,60},{60,40},{80,0}}, color={0,0,0}, smooth=Smooth.Bezier),
      Polygon(points={{70,20},{90,-10},{60,0},{70,20}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-50},{150,-80}}, textString="tau=%tau_constant")}),
    Documentation(info="<html><p>Constant torque <code>tau_constant</code> on the connected
component (<code>flange.tau = -tau_constant</code>).</p></html>"));
end ConstantTorque;
