within LandingGear.BrakeHydraulics;
model ServoValve "3-way pressure-control servo valve with second-order spool dynamics (seed 001 §4, seed 002 eq. 19)"
  parameter LandingGear.Units.AngularFrequency w_n = 2*3.14159265358979*50 "spool natural frequency (> 0)";
  parameter LandingGear.Units.DampingRatio zeta = 0.7 "spool damping ratio (> 0)";
  parameter Real Ks(unit="1") = 1 "static gain from command to spool position (seed 002 eq. 19 K_s)";
  parameter LandingGear.Units.VolumeFlowRate qNom = 10/60000 "flow of a fully open land at dpNom (> 0)";
  parameter LandingGear.Units.PressureDifference dpNom = 7e6 "pressure drop at which qNom is rated (> 0)";
  parameter Real xLeak(unit="1") = 0.005 "underlap/leakage opening of each land, fraction of full opening (>= 0)";
  parameter LandingGear.Units.PressureDifference dpTurb = 1e5 "laminar-turbulent transition pressure drop (> 0)";
  parameter LandingGear.Hydraulic.OilProperties oil "oil (its density turns the rating into a land area)";
  parameter Real Cd(unit="1") = 0.7 "discharge coefficient of a land (turns the rating into a land area), > 0";
  final parameter LandingGear.Units.Area AFull = qNom/(Cd*sqrt(2*dpNom/oil.rho))
    "area of a fully open land: Cd*AFull*sqrt(2*dpNom/rho) = qNom";
  LandingGear.Hydraulic.Interfaces.Port_a port_P "supply port (pressure line)"
    annotation (Placement(transformation(extent={{-70,-110},{-50,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_a port_T "return port (tank line)"
    annotation (Placement(transformation(extent={{50,-110},{70,-90}})));
  LandingGear.Hydraulic.Interfaces.Port_b port_A "control port (to the brake actuator)"
    annotation (Placement(transformation(extent={{-10,90},{10,110}})));
  LandingGear.Control.Interfaces.RealInput u "valve command, -1 (vent to return) .. +1 (full supply)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput spool "spool position, -1 .. 1"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  Real x(start=0, fixed=true) "spool position (fraction of full stroke), unlimited";
  Real vx(start=0, fixed=true, unit="1/s", nominal=w_n) "spool velocity (nominal w_n: a full stroke in 1/w_n, the scale of x times w_n)";
  Real xs "spool position limited to the stroke -1..1";
  LandingGear.Units.VolumeFlowRate qPA "flow supply -> control port";
  LandingGear.Units.VolumeFlowRate qAT "flow control port -> return";
  LandingGear.Units.PressureDifference dpPA "pressure drop supply -> control port";
  LandingGear.Units.PressureDifference dpAT "pressure drop control port -> return";
  LandingGear.Units.Area APA "open area supply -> control port";
  LandingGear.Units.Area AAT "open area control port -> return";
initial equation
  assert(w_n > 0, getInstanceName() + ": w_n must be > 0, got " + String(w_n));
  assert(zeta > 0, getInstanceName() + ": zeta must be > 0, got " + String(zeta));
  assert(qNom > 0, getInstanceName() + ": qNom must be > 0, got " + String(qNom));
  assert(dpNom > 0, getInstanceName() + ": dpNom must be > 0, got " + String(dpNom));
  assert(xLeak >= 0, getInstanceName() + ": xLeak must be >= 0, got " + String(xLeak));
  assert(dpTurb > 0, getInstanceName() + ": dpTurb must be > 0, got " + String(dpTurb));
  assert(Cd > 0, getInstanceName() + ": Cd must be > 0, got " + String(Cd));
equation
  der(x) = vx;
  der(vx) = w_n*w_n*(Ks*u - x) - 2*zeta*w_n*vx;
  xs = noEvent(min(max(x, -1), 1));
  spool = xs;
  dpPA = port_P.p - port_A.p;
  dpAT = port_A.p - port_T.p;
  APA = AFull*(noEvent(max(xs, 0)) + xLeak);
  AAT = AFull*(noEvent(max(-xs, 0)) + xLeak);
  // the library's orifice law with the fixed transition dpTurb (Hydraulic.orificeFlow; nu, lambda_crit unused)
  qPA = LandingGear.Hydraulic.orificeFlow(dpPA, APA, Cd, oil.rho, oil.nu, 1000, dpTurb);
  qAT = LandingGear.Hydraulic.orificeFlow(dpAT, AAT, Cd, oil.rho, oil.nu, 1000, dpTurb);
  port_P.q = qPA;
  port_T.q = -qAT;
  port_A.q = qAT - qPA;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,40},{90,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Line(points={{-30,40},{-30,-40}}), Line(points={{30,40},{30,-40}}),
      Line(points={{-60,-40},{-60,-100}}, color={0,0,255}), Line(points={{60,-40},{60,-100}}, color={0,0,255}),
      Line(points={{0,40},{0,90}}, color={0,0,255}),
      Line(points={{-20,-30},{20,30}}, color={0,0,255}, arrow={Arrow.None,Arrow.Filled}),
      Rectangle(extent={{-100,10},{-90,-10}}, lineColor={0,0,127}, fillColor={0,0,127}, fillPattern=FillPattern.Solid),
      Text(extent={{-90,-40},{-30,-70}}, textString="P"), Text(extent={{30,-40},{90,-70}}, textString="T"),
      Text(extent={{-150,90},{-10,60}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Three-way servo valve of the brake (seed 001 &sect;4: \"for positive spool positioning, supply and
actuator lines are connected ... when spool positioning is negative, actuator line is connected to
return line\"). The spool follows the command through the second-order dynamics of seed 002 eq. 19
(seed 001 &sect;4: spool mass I1, damping R1, spring C1, driven by the torque motor GY):</p>
<pre>  x'' = w_n^2*(Ks*u - x) - 2*zeta*w_n*x'          G1(s) = Ks*w_n^2/(s^2 + 2*zeta*w_n*s + w_n^2)
  xs  = min(max(x, -1), 1)
  qPA = k*(max(xs, 0) + xLeak)*sqrt(|pP - pA|)*sign(pP - pA)
  qAT = k*(max(-xs, 0) + xLeak)*sqrt(|pA - pT|)*sign(pA - pT),   k = qNom/sqrt(dpNom)</pre>
<p>(the orifice law of <a href=\"modelica://LandingGear.Hydraulic.orificeFlow\">Hydraulic.orificeFlow</a>
with the fixed transition <code>dpTurb</code>: the square roots are regularised below it; the land area
<code>AFull = qNom/(Cd*sqrt(2*dpNom/rho))</code> passes the rated flow, so <code>Cd</code> and the oil
density only convert the rating and do not change the flow).
The small underlap <code>xLeak</code> of both lands makes the centred valve a pressure divider, so the
control pressure is always defined. Commands beyond &plusmn;1 saturate the spool.</p>
<p><b>Scaling of the spool states.</b> The spool velocity <code>vx</code> has the nominal value
<code>w_n</code>: a full stroke in 1/w_n, the scale of the position <code>x</code> (nominal 1) times the
spool frequency. An importer that sets its absolute tolerances from the state nominals (fmpy's CVODE:
atol = rtol*nominal) then asks the same relative accuracy of the spool position and velocity. With the
unit nominal the velocity tolerance was w_n (314) times tighter than that of the position: in a slip
control loop the wheel speed's own tolerance, through the command gain, moves the spool by more than
that, the spool velocity alone decided the error test of most steps and, after a rejected long step,
failed it repeatedly (CVODE &quot;error test failed repeatedly or with |h| = hmin&quot; in AntiSkidLanding, ME).
The equations are unchanged.</p>
</html>"));
end ServoValve;
