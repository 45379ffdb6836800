within LandingGear.Mechanical.Translational.Components;
model ElastoGap "Spring-damper contact that acts only when the gap is closed (pushes, never pulls)"
  extends LandingGear.Mechanical.Translational.Interfaces.PartialCompliantWithRelativeStates;
  extends LandingGear.Thermal.Interfaces.PartialConditionalHeatPort;
  parameter LandingGear.Units.TranslationalSpringConstant c(min=0) = 1e6 "contact stiffness";
  parameter LandingGear.Units.TranslationalDampingConstant d(min=0) = 1e3 "contact damping";
  parameter LandingGear.Units.Length s_rel0 = 0 "relative position at which contact begins";
  Boolean contact "= true when s_rel < s_rel0";
  LandingGear.Units.Force f_c "elastic contact force (compression negative)";
  LandingGear.Units.Force f_d "damping force";
initial equation
  assert(c >= 0, getInstanceName() + ": c must be >= 0, got " + String(c));
  assert(d >= 0, getInstanceName() + ": d must be >= 0, got " + String(d));
equation
  contact = s_rel < s_rel0;
  f_c = if contact then c*(s_rel - s_rel0) else 0;
  f_d = if contact then d*v_rel else 0;
  f = if contact then min(0, f_c + f_d) else 0;
  lossPower = (f - f_c)*v_rel;
  annotation (
    Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,0},{-50,0}}, color={0,0,0}),
      Line(points={{-50,40},{-50,-40}}, color={0,0,0}, thickness=0.5),
      Line(points={{-10,0},{0,20},{15,-20},{30,20},{45,-20},{60,0},{100,0}}, color={0,0,0}),
      Line(points={{-10,40},{-10,-40}}, color={0,0,0}, thickness=0.5),
      Text(extent={{-150,90},{150,50}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html><p>One-sided contact (seed: lecture notes, tyre/ground and
stop contacts). With <code>s_rel = flange_b.s - flange_a.s</code> the contact is closed when
<code>s_rel &lt; s_rel0</code>:</p>
<pre>  f = min(0, c*(s_rel - s_rel0) + d*v_rel)   if contact,   f = 0 otherwise</pre>
<p>so the force is compressive only (a contact never pulls, also when it separates faster than the
spring relaxes). The non-conservative part <code>(f - f_c)*v_rel</code> goes to the heat port.</p></html>"));
end ElastoGap;
