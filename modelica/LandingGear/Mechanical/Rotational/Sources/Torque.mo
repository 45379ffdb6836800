within LandingGear.Mechanical.Rotational.Sources;
model Torque "Torque from an input signal acting on a flange (reaction into ground)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialOneFlange;
  LandingGear.Control.Interfaces.RealInput tau(unit="N.m") "driving torque [N.m]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
equation
  flange.tau = -tau;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-60,-40},{-80,0},{-60,40},{0,60},{60,40},{80,0}}, color={0,0,0}, smooth=Smooth.Bezier, thickness=0.5),
      Polygon(points={{70,20},{90,-10},{60,0},{70,20}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Line(points={{80,0},{90,0}}, color={0,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal torque source: the connected component receives the torque
<code>tau</code> (<code>flange.tau = -tau</code>); the reaction goes to ground.</p></html>"));
end Torque;
