within LandingGear.Thermal.Components;
model Convection "Convective heat transfer Q_flow = Gc*(T_solid - T_fluid), Gc = h*A"
  extends LandingGear.Thermal.Interfaces.PartialElement1D;
  parameter Boolean useGcInput = false "= true: Gc is given by the input Gc_in (e.g. speed-dependent h*A)"
    annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.CoefficientOfHeatTransfer h = 10 "heat transfer coefficient (useGcInput = false)"
    annotation (Dialog(enable=not useGcInput));
  parameter LandingGear.Units.Area A = 1 "exchange area (useGcInput = false)"
    annotation (Dialog(enable=not useGcInput));
  parameter LandingGear.Units.ThermalConductance Gc = h*A "convective conductance (default h*A; useGcInput = false)"
    annotation (Dialog(enable=not useGcInput));
  LandingGear.Control.Interfaces.RealInput Gc_in(unit="W/K") if useGcInput "convective conductance h*A [W/K]"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,120})));
  LandingGear.Units.ThermalConductance Gc_used "convective conductance in use (Gc or Gc_in)";
protected
  LandingGear.Control.Interfaces.RealInput Gc_internal(unit="W/K") "Gc_in or h*A";
initial equation
  assert(useGcInput or h >= 0, getInstanceName() + ": h must be >= 0, got " + String(h));
  assert(useGcInput or A > 0, getInstanceName() + ": A must be > 0, got " + String(A));
  assert(useGcInput or Gc >= 0, getInstanceName() + ": Gc must be >= 0, got " + String(Gc));
equation
  connect(Gc_in, Gc_internal);
  if not useGcInput then
    Gc_internal = Gc;
  end if;
  Gc_used = Gc_internal;
  Q_flow = Gc_used*dT;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,80},{-60,-80}}, lineColor={0,0,0}, fillColor={192,192,192},
      fillPattern=FillPattern.Backward),
      Line(points={{-40,60},{80,60}}, color={0,127,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{-40,0},{80,0}}, color={0,127,255}, arrow={Arrow.None,Arrow.Filled}),
      Line(points={{-40,-60},{80,-60}}, color={0,127,255}, arrow={Arrow.None,Arrow.Filled}),
      Text(extent={{-150,-90},{150,-130}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Convection between a solid (<code>port_a</code>) and a fluid (<code>port_b</code>, e.g. ambient air):</p>
<pre>  Q_flow = Gc*(port_a.T - port_b.T),   Gc = h*A</pre>
<p>Give either <code>h</code> and <code>A</code> or the conductance <code>Gc</code> directly. With <code>useGcInput = true</code> the conductance comes from the input <code>Gc_in</code> [W/K]
(speed-dependent film coefficient); <code>Gc_used</code> is the conductance in use. A heat capacity C cooling through it has the time constant
C/(h*A). In seed 001 &sect;4 this is the resistance <em>R</em> \"convection with air\" on the disc
temperature. <code>h &lt; 0</code> or <code>A &le; 0</code> are rejected.</p>
</html>"));
end Convection;
