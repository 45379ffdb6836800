within LandingGear.Thermal.Components;
model HeatCapacitor "Lumped thermal capacitance (heat storage) with one temperature"
  parameter LandingGear.Units.HeatCapacity C = 1000 "heat capacity m*c_p (> 0)";
  parameter LandingGear.Units.Temperature T_start = 293.15 "initial temperature";
  LandingGear.Units.Temperature T(start=T_start, fixed=true) "temperature of the body";
  Real der_T(unit="K/s") "time derivative of the temperature";
  LandingGear.Units.Energy E "stored heat relative to T_start, C*(T - T_start)";
  LandingGear.Thermal.Interfaces.HeatPort_a port "heat port"
    annotation (Placement(transformation(extent={{-10,-110},{10,-90}})));
protected
  parameter LandingGear.Units.HeatCapacity C_checked = if C > 0 then C else 1
    "C, replaced by 1 when invalid so that initialization reaches the assert on C";
initial equation
  assert(C > 0, getInstanceName() + ": C must be > 0, got " + String(C));
equation
  T = port.T;
  der_T = der(T);
  C_checked*der(T) = port.Q_flow;
  E = C_checked*(T - T_start);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Ellipse(extent={{-80,80},{80,-80}}, lineColor={191,0,0}, fillColor={255,170,120},
      fillPattern=FillPattern.Solid), Line(points={{0,-80},{0,-90}}, color={191,0,0}),
      Text(extent={{-60,30},{60,-30}}, textString="C", textColor={0,0,0}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Lumped heat capacity (disc stack, heat sink, oil volume). Energy balance:</p>
<pre>  C*der(T) = port.Q_flow,   C = m*c_p</pre>
<p>so a heat input E raises the temperature by E/C. In the bond graph of seed 001 &sect;4 this is the
capacitance <em>C</em> of the disc body (\"disc body heat capacity\"). Heat entering the port is positive.
Initial temperature <code>T_start</code>; <code>C &le; 0</code> is rejected at initialization.</p>
</html>"));
end HeatCapacitor;
