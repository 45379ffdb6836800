within LandingGear.BondGraph;
model GY "Gyrator: e1 = r*f2, e2 = r*f1"
  extends LandingGear.BondGraph.Interfaces.PartialTwoPort;
  parameter Real r = 1 "gyrator modulus";
equation
  e1 = r*f2;
  e2 = r*f1;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="GY", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Power-conserving gyrator: <code>e1 = r*f2</code>, <code>e2 = r*f1</code>, so
<code>e1*f1 = e2*f2</code>. Seed 001 &sect;4: the electric motor turning current into spool force.</p></html>"));
end GY;
