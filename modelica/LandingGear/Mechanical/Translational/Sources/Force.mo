within LandingGear.Mechanical.Translational.Sources;
model Force "Force from an input signal acting on a flange (reaction into ground)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  LandingGear.Control.Interfaces.RealInput f(unit="N") "driving force along +s [N]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
equation
  flange.f = -f;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Polygon(points={{-80,20},{40,20},{40,50},{90,0},{40,-50},{40,-20},{-80,-20},{-80,20}},
        lineColor={0,127,0}, fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Ideal force source: the component connected to <code>flange</code>
receives the force <code>f</code> in the +s direction (<code>flange.f = -f</code>); the reaction goes
to ground.</p></html>"));
end Force;
