within LandingGear.BrakeHydraulics;
block TransferFunctionBrakeLine "Causal reduced brake hydraulics: servo valve (seed 002 eq. 19) and brake line (eq. 20) as transfer functions from pressure command to brake pressure"
  extends LandingGear.Control.Interfaces.SISO;
  parameter Real Ks(unit="1") = 1 "static gain of the servo valve (eq. 19 K_s)";
  parameter LandingGear.Units.DampingRatio Kv = 0.7 "damping ratio of the servo valve (eq. 19 K_v, >= 0)";
  parameter LandingGear.Units.AngularFrequency wn = 2*3.14159265358979*40 "natural frequency of the servo valve (eq. 19 w_n, > 0)";
  parameter Real Ku(unit="1") = 1 "static gain of the line (eq. 20 K_u)";
  parameter LandingGear.Units.Time Tu = 0.02 "time constant of the line (eq. 20 T_u, > 0)";
  parameter LandingGear.Units.Pressure pNominal = 1e7 "pressure scale of the internal states (numerics only, > 0)";
  LandingGear.Control.Components.SecondOrder valve(final k=Ks, final w=wn, final D=Kv) "G1(s), on pressure / pNominal"
    annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
  LandingGear.Control.Components.FirstOrder line(final k=Ku, final T=Tu) "G2(s), on pressure / pNominal"
    annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  LandingGear.Units.Pressure pValve "valve output pressure";
initial equation
  assert(pNominal > 0, getInstanceName() + ": pNominal must be > 0, got " + String(pNominal));
equation
  // the states are pressures over pNominal (order 1): the event restart of the solver checks states
  // against an absolute tolerance
  valve.u = u/pNominal;
  connect(valve.y, line.u) annotation (Line(points={{-19,0},{18,0}}, color={0,0,127}));
  pValve = pNominal*valve.y;
  y = pNominal*line.y;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-90,70},{90,20}}, textString="G1(s) G2(s)", textColor={0,0,0}),
      Line(points={{-80,-60},{-40,-60},{-30,-20},{-20,-44},{-10,-30},{0,-36},{80,-34}}, color={0,0,127}),
      Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Diagram(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}})),
    Documentation(info="<html>
<p>The brake hydraulics of seed 002 &sect;4.1.2 in the reduced, causal form the paper uses: the
metered pressure command <code>u</code> passes the servo valve, eq. 19, and the brake line, eq. 20,
and gives the brake pressure <code>y</code>:</p>
<pre>  G1(s) = Ks*wn^2/(s^2 + 2*Kv*wn*s + wn^2)     (servo valve, Control.Components.SecondOrder)
  G2(s) = Ku/(Tu*s + 1)                         (line, Control.Components.FirstOrder)
  y = G1(s)*G2(s)*u</pre>
<p>It replaces the acausal chain <a href=\"modelica://LandingGear.BrakeHydraulics.ServoValve\">ServoValve</a>,
<a href=\"modelica://LandingGear.BrakeHydraulics.Line\">Line</a> and
<a href=\"modelica://LandingGear.BrakeHydraulics.Actuator\">Actuator</a> where only the
pressure response matters (braking-law studies; <code>Examples.GearWalkBraking</code>) and feeds a
pressure-driven brake (<code>Brakes.ThresholdDiscBrake</code>, <code>Brakes.MultiDiscBrake</code>).
The acausal line reduces to G2 with <code>Tu = (R/2)*V/beta</code> between a pressure source and a
closed end. Seed 002 does not publish the coefficients; the defaults (40 Hz valve, damping 0.7,
20 ms line, unit gains) are typical of aircraft brake servo valves. The two filters work on
<code>pressure/pNominal</code>, which changes no result. Starts at rest (zero pressure, zero rate).</p>
<p>Worked example (<code>Tests.BrakeHydraulics.TransferFunctionBrakeLineStep</code>): a 10 MPa step has
settled to <code>Ks*Ku*10 MPa</code> after 0.3 s; with a slow line the response is that of G2 alone.</p>
</html>"));
end TransferFunctionBrakeLine;
