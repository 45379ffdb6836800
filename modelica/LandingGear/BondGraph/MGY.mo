within LandingGear.BondGraph;
model MGY "Modulated gyrator: e1 = r*f2, e2 = r*f1 with r from a signal"
  extends LandingGear.BondGraph.Interfaces.PartialTwoPort;
  LandingGear.Control.Interfaces.RealInput r "gyrator modulus"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  e1 = r*f2;
  e2 = r*f1;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="MGY", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Gyrator whose modulus is the input <code>r</code>.</p></html>"));
end MGY;
