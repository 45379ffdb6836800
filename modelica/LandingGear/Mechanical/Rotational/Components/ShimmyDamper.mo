within LandingGear.Mechanical.Rotational.Components;
model ShimmyDamper "Shimmy damper: linear torsional damping up to a blow-off torque, a reduced slope beyond (relief valve)"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 1e4 "damping coefficient below blow-off";
  parameter Boolean useBlowOff = false "= true: relief valve opens at the blow-off torque";
  parameter LandingGear.Units.Torque tau_blowOff = 2000 "blow-off torque (relief-valve opening)";
  parameter LandingGear.Units.DimensionlessRatio blowOffSlopeRatio = 0.05 "slope beyond blow-off / d";
  final parameter LandingGear.Units.AngularVelocity w_blowOff = tau_blowOff/max(d, 1e-12)
    "relative speed at which the valve opens";
initial equation
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
  assert(not useBlowOff or tau_blowOff > 0, getInstanceName() + ": tau_blowOff must be > 0, got " + String(tau_blowOff));
  assert(not useBlowOff or (blowOffSlopeRatio >= 0 and blowOffSlopeRatio <= 1), getInstanceName()
    + ": blowOffSlopeRatio must be in [0, 1], got " + String(blowOffSlopeRatio));
equation
  if useBlowOff then
    tau = noEvent(if abs(w_rel) <= w_blowOff then d*w_rel
      else sign(w_rel)*(tau_blowOff + blowOffSlopeRatio*d*(abs(w_rel) - w_blowOff)));
  else
    tau = d*w_rel;
  end if;
  lossPower = tau*w_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-60,0}}, color={0,0,0}),
      Line(points={{-60,-30},{-60,30}}, color={0,0,0}),
      Line(points={{-60,30},{60,30}}, color={0,0,0}),
      Line(points={{-60,-30},{60,-30}}, color={0,0,0}),
      Rectangle(extent={{-60,30},{30,-30}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,0},{100,0}}, color={0,0,0}),
      Line(points={{-40,-60},{0,-60},{40,-45}}, color={255,0,0}),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-150,-65},{150,-95}}, textString="d=%d")}),
    Documentation(info="<html>
<p>Shimmy damper between the swivelling part of a nose gear and the strut (seed 004 &sect;2.4: the
NH90 TTH nose gear is kept free of shimmy by a shimmy damper). Hydraulic rotary or piston dampers are
linear at small rates and have a relief (blow-off) valve that limits the torque:</p>
<pre>  tau = d w_rel                                               |w_rel| &le; w_b = tau_b/d
  tau = sign(w_rel) (tau_b + r d (|w_rel| - w_b))            beyond (useBlowOff)</pre>
<p>continuous at the blow-off rate, slope <code>r d</code> beyond it. Without blow-off it is the linear
damper <code>tau = d w_rel</code> of the seed 003 trailing-wheel model. The dissipated power goes to the
optional heat port.</p>
</html>"));
end ShimmyDamper;
