within LandingGear.BondGraph;
model ThermalAdapter "Bond port to heat port: e = T, f = heat flow (pseudo-bond) or entropy flow (true bond)"
  parameter Boolean entropyFlow = false "= false: pseudo-bond f = Q_flow; = true: true bond f = Q_flow/T (entropy flow)"
    annotation (Evaluate=true, choices(checkBox=true));
  LandingGear.BondGraph.Interfaces.BondPort port "bond side" annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Thermal.Interfaces.HeatPort_b port_h "thermal side" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  LandingGear.Units.HeatFlowRate Q_flow "heat flow from the bond graph into the thermal network";
equation
  port.e = port_h.T;
  Q_flow = -port_h.Q_flow;
  if entropyFlow then
    port.f = Q_flow/port_h.T;
  else
    port.f = Q_flow;
  end if;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-80,40},{80,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-90,0},{-20,0},{-40,20}}, color={0,0,0}), Line(points={{20,0},{90,0}}, color={191,0,0}, thickness=1),
      Text(extent={{-150,80},{150,45}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Effort = temperature T [K]. Flow, as chosen by <code>entropyFlow</code>:</p>
<ul><li><code>false</code> (default): the <em>pseudo-bond</em> of thermal bond graphs (20-sim, Amesim),
<code>f = Q_flow</code> [W]. Then e&middot;f = T&middot;Q_flow [W.K] is not a power: the heat flow
itself is the power. A C element on such a bond is a heat capacity (der(q) = Q_flow, T = q/C), an R
element a thermal resistance (T difference = R*Q_flow). This is what seed 001 &sect;4 uses for the disc
(capacitance C, convection resistance R).</li>
<li><code>true</code>: the true bond, <code>f = Q_flow/T</code> (entropy flow [W/K]); e&middot;f = Q_flow
is the power entering the thermal network.</li></ul>
<p>In both cases <code>Q_flow</code> is the heat that leaves the bond graph and enters the thermal
network through <code>port_h</code>.</p></html>"));
end ThermalAdapter;
