within LandingGear.BondGraph;
model MTF "Modulated transformer: e1 = m*e2, f2 = m*f1 with m from a signal"
  extends LandingGear.BondGraph.Interfaces.PartialTwoPort;
  LandingGear.Control.Interfaces.RealInput m "transformer modulus"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  e1 = m*e2;
  f2 = m*f1;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="MTF", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Transformer whose modulus is the input <code>m</code>: <code>e1 = m*e2</code>,
<code>f2 = m*f1</code>. Seed 001 &sect;4: the servo-valve opening modulated by the spool position, the
temperature-dependent friction coefficient.</p></html>"));
end MTF;
