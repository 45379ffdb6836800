within LandingGear.Hydraulic.Components;
model GasAccumulator "Gas-charged accumulator with polytropic gas law"
  parameter LandingGear.Hydraulic.OilProperties oil "oil properties";
  parameter LandingGear.Units.AbsolutePressure p_precharge = 5e6 "gas precharge pressure (absolute), empty accumulator";
  parameter LandingGear.Units.Volume V_gas0 = 1e-3 "gas volume at precharge (= shell volume)";
  parameter LandingGear.Units.PolytropicExponent n = 1.4 "polytropic exponent (1 isothermal, 1.4 adiabatic)";
  parameter LandingGear.Units.Volume V_port = 1e-6 "oil volume in the port (stiffness when empty)";
  parameter LandingGear.Units.AbsolutePressure p_start = p_precharge "initial pressure";
  LandingGear.Hydraulic.Interfaces.Port_a port "oil port"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
  LandingGear.Units.Volume V_oil "oil volume stored (< 0: empty, port oil compressed)";
  LandingGear.Units.Volume V_gas "gas volume";
  LandingGear.Units.Pressure p "oil (= gas) pressure";
initial equation
  assert(p_precharge > 0, getInstanceName() + ": p_precharge must be > 0, got " + String(p_precharge));
  assert(V_gas0 > 0, getInstanceName() + ": V_gas0 must be > 0, got " + String(V_gas0));
  V_oil = if p_start >= p_precharge then V_gas0*(1 - (p_precharge/p_start)^(1/n))
          else (p_start - p_precharge)*V_port/oil.beta;
equation
  der(V_oil) = port.q;
  V_gas = noEvent(max(V_gas0 - V_oil, 1e-3*V_gas0));
  p = noEvent(if V_oil > 0 then p_precharge*(V_gas0/V_gas)^n else p_precharge + oil.beta*V_oil/V_port);
  port.p = p;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-50,90},{50,-90}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Polygon(points={{-48,-20},{48,-20},{40,-60},{0,-88},{-40,-60},{-48,-20}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Line(points={{-50,-20},{50,-20}}, color={0,0,0}, thickness=0.5),
      Text(extent={{-40,60},{40,20}}, textString="gas"),
      Text(extent={{-150,130},{150,95}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Bladder/piston accumulator (seed: the oleo-pneumatic gas spring
p*V^n = const). With stored oil <code>V_oil</code> the gas is compressed polytropically:</p>
<pre>  p = p_precharge*(V_gas0/(V_gas0 - V_oil))^n,    der(V_oil) = port.q</pre>
<p>Below the precharge pressure the accumulator is empty and only the port oil
<code>V_port</code> is compressed (<code>p = p_precharge + beta*V_oil/V_port</code>, continuous at
V_oil = 0). Pressures absolute.</p></html>"));
end GasAccumulator;
