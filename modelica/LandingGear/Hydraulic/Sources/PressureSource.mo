within LandingGear.Hydraulic.Sources;
model PressureSource "Ideal pressure source: constant or from an input signal"
  parameter Boolean useInput = false "= true to take the pressure from the input p_in"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.AbsolutePressure p = 2.07e7 "source pressure (absolute) if useInput = false";
  LandingGear.Control.Interfaces.RealInput p_in(unit="Pa") if useInput "source pressure [Pa] (absolute)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Hydraulic.Interfaces.Port_b port "delivery port"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.VolumeFlowRate q "flow delivered into the circuit";
protected
  LandingGear.Control.Interfaces.RealInput p_internal(unit="Pa") "pressure used";
equation
  connect(p_in, p_internal);
  if not useInput then
    p_internal = p;
  end if;
  port.p = p_internal;
  q = -port.q;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-60,40},{60,-40}}, textString="P", textColor={0,0,255}),
      Components.Line(points={{70,0},{90,0}}, color={0,0,255}),
      Text(extent={{-150,120},{150,80}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Imposes <code>port.p = p</code> (or the input <code>p_in</code> with
<code>useInput = true</code>) whatever the flow. Pressures in the library are absolute [Pa].
<code>q</code> is the flow delivered into the circuit.</p></html>"));
end PressureSource;
