within LandingGear.Mechanical.Rotational.Components;
model TorsionFreePlay "Strut torsion: torsional spring and damper with an optional free play (backlash) about the neutral angle"
  extends LandingGear.Mechanical.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.RotationalSpringConstant c(min=0) = 1e5 "torsional stiffness outside the free play";
  parameter LandingGear.Units.RotationalDampingConstant d(min=0) = 0 "torsional (structural) damping";
  parameter LandingGear.Units.Angle freePlay(min=0) = 0 "total free play b: no spring torque within +-b/2";
  parameter LandingGear.Units.Angle phi_rel0 = 0 "neutral relative angle";
  LandingGear.Units.Angle twist "elastic twist outside the free play";
  LandingGear.Units.Torque tau_c "spring torque";
  LandingGear.Units.Torque tau_d "damper torque";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
  assert(freePlay >= 0, getInstanceName() + ": freePlay must be >= 0, got " + String(freePlay));
equation
  twist = noEvent(if phi_rel - phi_rel0 > freePlay/2 then phi_rel - phi_rel0 - freePlay/2
    elseif phi_rel - phi_rel0 < -freePlay/2 then phi_rel - phi_rel0 + freePlay/2 else 0);
  tau_c = c*twist;
  tau_d = d*w_rel;
  tau = tau_c + tau_d;
  lossPower = tau_d*w_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-80,0},{-80,40},{-60,40},{-45,60},{-15,20},{15,60},{45,20},{60,40},{80,40},{80,0},{100,0}}, color={0,0,0}),
      Line(points={{-80,0},{-80,-40},{-40,-40}}, color={0,0,0}),
      Rectangle(extent={{-40,-25},{30,-55}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Line(points={{30,-40},{80,-40},{80,0}}, color={0,0,0}),
      Line(points={{-30,-80},{-10,-80},{-10,-65},{10,-65},{10,-80},{30,-80}}, color={255,0,0}),
      Text(extent={{-150,110},{150,70}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Torsion of a landing-gear strut about its vertical axis (the 'vertical axis with stiffness and
damping' of the seed 003 trailing-wheel model), with the free play of worn torque links or a steering
collar:</p>
<pre>  twist = phi_rel - phi_rel0 - b/2   above +b/2
          phi_rel - phi_rel0 + b/2   below -b/2
          0                          within the free play
  tau   = c twist + d w_rel</pre>
<p>With <code>freePlay = 0</code> it is the linear torsional spring and damper. The spring torque is
continuous in the angle (no events). Damping acts over the whole range (structural damping).</p>
</html>"));
end TorsionFreePlay;
