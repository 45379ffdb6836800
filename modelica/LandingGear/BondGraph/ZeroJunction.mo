within LandingGear.BondGraph;
model ZeroJunction "0-junction: common effort, flows into the junction sum to zero"
  parameter Integer n(min=1) = 3 "number of bonds";
  LandingGear.BondGraph.Interfaces.BondPort ports[n] "bonds (flow positive into the junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}), iconTransformation(extent={{-5,-5},{5,5}})));
  Real e "common effort";
equation
  for i in 1:n loop
    ports[i].e = e;
  end for;
  sum(ports[i].f for i in 1:n) = 0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-36,58},{36,6}}, textString="0", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>0-junction with <code>n</code> bonds: <code>ports[i].e = e</code> for all i
and <code>sum(ports.f) = 0</code>, so no power is stored or lost (<code>sum(e*f) = 0</code>). Connecting
several bond ports at one point is also a 0-junction; this block makes the junction explicit (and
drawable as in 20-sim). Seed 001 &sect;4: the hydraulic nodes of the supply, return and actuator
lines.</p></html>"));
end ZeroJunction;
