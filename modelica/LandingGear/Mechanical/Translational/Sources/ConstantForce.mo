within LandingGear.Mechanical.Translational.Sources;
model ConstantForce "Constant force acting on a flange (reaction into ground)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialOneFlange;
  parameter LandingGear.Units.Force f_constant = 0 "force along +s";
equation
  flange.f = -f_constant;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Polygon(points={{-80,20},{40,20},{40,50},{90,0},{40,-50},{40,-20},{-80,-20},{-80,20}},
        lineColor={0,127,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-60},{150,-90}}, textString="f=%f_constant")}),
    Documentation(info="<html><p>Constant force <code>f_constant</code> along +s on the connected
component (<code>flange.f = -f_constant</code>), e.g. a weight <code>-m*g</code>.</p></html>"));
end ConstantForce;
