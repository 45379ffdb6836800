within LandingGear.Thermal.Components;
model BodyRadiation "Grey-body radiation Q_flow = eps*sigma*A*(T_a^4 - T_b^4)"
  extends LandingGear.Thermal.Interfaces.PartialElement1D;
  parameter LandingGear.Units.Emissivity eps = 0.8 "emissivity of the surface (0..1)";
  parameter LandingGear.Units.Area A = 1 "radiating area";
  constant Real sigma(unit="W/(m2.K4)") = 5.670374419e-8 "Stefan-Boltzmann constant";
initial equation
  assert(eps >= 0 and eps <= 1, getInstanceName() + ": eps must be in [0, 1], got " + String(eps));
  assert(A > 0, getInstanceName() + ": A must be > 0, got " + String(A));
equation
  Q_flow = eps*sigma*A*(port_a.T^4 - port_b.T^4);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,80},{-60,-80}}, lineColor={0,0,0}, fillColor={192,192,192},
      fillPattern=FillPattern.Backward),
      Line(points={{-50,50},{-30,60},{-10,40},{10,60},{30,40},{50,60},{80,50}}, color={191,0,0}),
      Line(points={{-50,0},{-30,10},{-10,-10},{10,10},{30,-10},{50,10},{80,0}}, color={191,0,0}),
      Line(points={{-50,-50},{-30,-40},{-10,-60},{10,-40},{30,-60},{50,-40},{80,-50}}, color={191,0,0}),
      Text(extent={{-150,-90},{150,-130}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Radiation exchange of a grey surface with large surroundings at <code>port_b.T</code>:</p>
<pre>  Q_flow = eps*sigma*A*(port_a.T^4 - port_b.T^4),  sigma = 5.670374419e-8 W/(m2.K4)</pre>
<p>Hot brake discs (several hundred &deg;C after a rejected take-off) lose a significant part of
their heat this way. <code>eps</code> outside [0, 1] or <code>A &le; 0</code> are rejected.</p>
</html>"));
end BodyRadiation;
