within LandingGear.BondGraph;
model Se "Effort source e = e0"
  extends LandingGear.BondGraph.Interfaces.PartialOnePort;
  parameter Real e0 = 1 "imposed effort";
equation
  e = e0;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,60},{90,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid, radius=20),
      Text(extent={{-80,50},{80,-50}}, textString="Se", textColor={0,0,0}), Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Effort source: <code>port.e = e0</code> for any flow (pressure supply, constant force,
voltage). Seed 001 &sect;4: \"Se - supply\" and \"Se - return\" impose the hydraulic supply and return
pressures. Power delivered to the graph: <code>-e0*port.f</code>.</p></html>"));
end Se;
