within LandingGear.Thermal.Sources;
model PrescribedHeatFlow "Heat flow given by an input signal (e.g. brake friction power)"
  LandingGear.Control.Interfaces.RealInput Q_flow(unit="W") "heat flow into the connected component [W]"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Thermal.Interfaces.HeatPort_b port "heat port" annotation (Placement(transformation(extent={{90,-10},{110,10}})));
equation
  port.Q_flow = -Q_flow;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,0},{80,0}}, color={191,0,0}, thickness=1, arrow={Arrow.None,Arrow.Filled}),
      Text(extent={{-80,60},{80,10}}, textString="Q(t)", textColor={0,0,0}),
      Text(extent={{-150,130},{150,90}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>Heat source driven by a signal: the input <code>Q_flow</code> [W]
flows into the component connected to <code>port</code> (<code>port.Q_flow = -Q_flow</code>). Seed 001
&sect;4: \"heat dissipated from braking\" (friction torque times relative speed) enters the disc
capacitance this way.</p></html>"));
end PrescribedHeatFlow;
