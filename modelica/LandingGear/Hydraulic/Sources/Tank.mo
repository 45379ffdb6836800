within LandingGear.Hydraulic.Sources;
model Tank "Return line / reservoir at constant pressure"
  parameter LandingGear.Units.AbsolutePressure p = 101325 "reservoir (return) pressure, absolute";
  LandingGear.Hydraulic.Interfaces.Port_a port "return port"
    annotation (Placement(transformation(extent={{-10,90},{10,110}})));
  LandingGear.Units.VolumeFlowRate q_return "flow returned into the tank";
equation
  port.p = p;
  q_return = port.q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Components.Line(points={{-80,60},{-80,-60},{80,-60},{80,60}}, color={0,0,255}, thickness=0.5),
      Rectangle(extent={{-78,0},{78,-58}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Components.Line(points={{0,90},{0,0}}, color={0,0,255}),
      Text(extent={{-150,-70},{150,-110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Reservoir: <code>port.p = p</code> (default atmospheric,
absolute). <code>q_return</code> is the flow entering the tank.</p></html>"));
end Tank;
