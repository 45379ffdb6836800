within LandingGear.Tests;
package Switching "Components resting on a switching boundary or driven slowly across it: one event per physical switch"
  extends LandingGear.Icons.TestsPackage;

  model PadContactAtRest "Bond-graph brake channel held at a constant brake pressure: the pad at rest on the disc stack (seed 001 section 4, MSf1)"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pTest = 520165.58 "brake pressure (supply = return), 0.1 MPa above the contact pressure";
    final parameter LandingGear.Units.Pressure pContact = ch.pReturn + (ch.F0 + ch.kSpring*ch.gap)/ch.APiston
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.BrakeHydraulics.BondGraphBrakeChannel ch(pilotDelay=100, RLine=2e8, qNom=2e-3) "one channel: vented valve with wide lands, short line"
      annotation (Placement(transformation(origin={0,0}, extent={{-20,-20},{20,20}})));
    LandingGear.BondGraph.Se supply(e0=pTest) "supply at the test pressure"
      annotation (Placement(transformation(origin={-60,10}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Se ret(e0=pTest) "return at the test pressure"
      annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Sf ground(f0=0) "aircraft at rest (axle speed 0)"
      annotation (Placement(transformation(origin={60,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Units.Force fClampExpected "closed form: ((p - pReturn)*A - F0 - kSpring*gap)/(1 + kSpring/kContact), 0 below pContact";
    discrete Integer nSwitch(start=0, fixed=true) "changes of ch.inContact";
  equation
    ch.N = 1e4;
    ch.v = 0;
    fClampExpected = max(0, ((pTest - ch.pReturn)*ch.APiston - ch.F0 - ch.kSpring*ch.gap)/(1 + ch.kSpring/ch.kContact));
    when change(ch.inContact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, ch.supply) annotation (Line(points={{-50,10},{-20,10}}, color={255,170,0}));
    connect(ret.port, ch.ret) annotation (Line(points={{-50,-30},{-30,-30},{-30,-10},{-20,-10}}, color={255,170,0}));
    connect(ground.port, ch.axle) annotation (Line(points={{50,0},{20,0}}, color={255,170,0}));
    annotation (experiment(StopTime=3, Interval=0.01), Documentation(info="<html>
<p>The supply and the return of the channel are held at the same pressure <code>pTest</code>, so the
valve passes it to the piston whatever the spool does; the aircraft stands still. With the line
resistance 2e8 Pa.s/m3 the free piston settles with the time constant R*A^2/kSpring = 48 ms.
Static equilibrium (pReturn = 101325 Pa, A = 6.9e-3 m2, F0 = 2000 N, kSpring = 2e5 N/m, gap = 1 mm,
kContact = 5e7 N/m): contact pressure <code>pContact = pReturn + (F0 + kSpring*gap)/A</code> =
420165.58 Pa; above it the pad rests on the discs with</p>
<pre>  fClamp = ((p - pReturn)*A - F0 - kSpring*gap)/(1 + kSpring/kContact),  stroke = gap + fClamp/kContact</pre>
<p>at the default p = pContact + 0.1 MPa: 690/1.004 = 687.25 N, stroke 1.0000137 mm. Below it the pad
stays off the discs, stroke = ((p - pReturn)*A - F0)/kSpring. At p = pContact the pad comes to rest on
the discs with zero force: the boundary of the MSf1 switch. In every case the pad switches at most
once (<code>nSwitch</code> &le; 1).</p></html>"));
  end PadContactAtRest;

  model PadContactDriven "Bond-graph brake channel driven by a brake pressure oscillating about the contact pressure: two switches of MSf1 per period"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Pressure pAmplitude = 2e4 "amplitude of the pressure about pContact";
    parameter LandingGear.Units.Frequency f = 1 "frequency of the pressure";
    final parameter LandingGear.Units.Pressure pContact = ch.pReturn + (ch.F0 + ch.kSpring*ch.gap)/ch.APiston
      "pressure at which the return spring holds the piston exactly at the gap";
    LandingGear.BrakeHydraulics.BondGraphBrakeChannel ch(pilotDelay=100, RLine=2e8, qNom=2e-3) "one channel: vented valve with wide lands, short line"
      annotation (Placement(transformation(origin={0,0}, extent={{-20,-20},{20,20}})));
    LandingGear.BondGraph.MSe supply "supply at the test pressure"
      annotation (Placement(transformation(origin={-60,10}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.MSe ret "return at the test pressure"
      annotation (Placement(transformation(origin={-60,-30}, extent={{10,-10},{-10,10}})));
    LandingGear.BondGraph.Sf ground(f0=0) "aircraft at rest (axle speed 0)"
      annotation (Placement(transformation(origin={60,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Units.Pressure p "brake pressure applied (supply = return)";
    discrete Integer nSwitch(start=0, fixed=true) "changes of ch.inContact";
  equation
    p = pContact + pAmplitude*sin(2*3.14159265358979*f*time);
    supply.u = p;
    ret.u = p;
    ch.N = 1e4;
    ch.v = 0;
    when change(ch.inContact) then
      nSwitch = pre(nSwitch) + 1;
    end when;
    connect(supply.port, ch.supply) annotation (Line(points={{-50,10},{-20,10}}, color={255,170,0}));
    connect(ret.port, ch.ret) annotation (Line(points={{-50,-30},{-30,-30},{-30,-10},{-20,-10}}, color={255,170,0}));
    connect(ground.port, ch.axle) annotation (Line(points={{50,0},{20,0}}, color={255,170,0}));
    annotation (experiment(StopTime=5, Interval=0.01), Documentation(info="<html>
<p>As <a href=\"modelica://LandingGear.Tests.Switching.PadContactAtRest\">PadContactAtRest</a>, with
the pressure <code>p = pContact + pAmplitude*sin(2 pi f t)</code>: the free equilibrium of the piston
moves &plusmn;pAmplitude*A/kSpring = &plusmn;0.69 mm about the gap, slowly against the piston's time
constant of 48 ms, and the body force at the contact passes zero at pAmplitude*A*2 pi f = 867 N/s. The
pad closes once and opens once in every period: <code>nSwitch</code> = 2*f*StopTime = 10 after 5 s
(the clamp force amplitude pAmplitude*A = 138 N exceeds the release band fRelease = 10 N).</p></html>"));
  end PadContactDriven;

  annotation (Documentation(info="<html><p>Components at rest on a switching boundary, or driven
slowly across it, must switch once per physical switch and not at every integrator step (issue 9);
checked by <code>tests/test_switching.py</code>.</p></html>"));
end Switching;
