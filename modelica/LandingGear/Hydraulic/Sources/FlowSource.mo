within LandingGear.Hydraulic.Sources;
model FlowSource "Ideal volume flow source: constant or from an input signal"
  parameter Boolean useInput = false "= true to take the flow from the input q_in"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.VolumeFlowRate q = 1e-4 "delivered flow if useInput = false";
  LandingGear.Control.Interfaces.RealInput q_in(unit="m3/s") if useInput "delivered flow [m3/s]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Hydraulic.Interfaces.Port_b port "delivery port"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.Pressure p "pressure at the port";
protected
  LandingGear.Control.Interfaces.RealInput q_internal(unit="m3/s") "flow used";
equation
  connect(q_in, q_internal);
  if not useInput then
    q_internal = q;
  end if;
  port.q = -q_internal;
  p = port.p;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Components.Line(points={{-40,0},{40,0}}, color={0,0,255}, thickness=0.5),
      Polygon(points={{40,15},{60,0},{40,-15},{40,15}}, lineColor={0,0,255}, fillColor={0,0,255}, fillPattern=FillPattern.Solid),
      Components.Line(points={{70,0},{90,0}}, color={0,0,255}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Delivers the volume flow <code>q</code> (or <code>q_in</code>) into
the circuit at <code>port</code> (<code>port.q = -q</code>) whatever the pressure (ideal pump).</p></html>"));
end FlowSource;
