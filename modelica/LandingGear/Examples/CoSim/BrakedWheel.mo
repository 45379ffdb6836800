within LandingGear.Examples.CoSim;
block BrakedWheel "Aircraft share on one braked main wheel: valve command in, slip out (the plant of the anti-skid split)"
  extends LandingGear.Control.Interfaces.Block;
  parameter LandingGear.Units.Mass aircraftMass = 13500 "aircraft mass (seed 001: 13,500 kg)";
  parameter Integer nWheels = 4 "braked main wheels sharing the aircraft";
  parameter LandingGear.Units.DimensionlessRatio weightShare = 0.85 "share of the weight on the main gear (seed 001 eq. 3)";
  parameter LandingGear.Units.Velocity touchdownSpeed = 61.7 "ground speed at touchdown (seed 001)";
  parameter LandingGear.Units.Length R = 0.3 "rolling radius of the wheel";
  parameter LandingGear.Units.Inertia J = 1.5 "wheel and brake rotor inertia";
  parameter LandingGear.Units.Pressure pSupply = 2.07e7 "hydraulic supply pressure (3000 psi)";
  parameter LandingGear.Units.Pressure pReturn = 5e5 "return pressure";
  parameter LandingGear.Units.Pressure p0 = 1e6 "pressure the return spring holds before the discs touch";
  parameter LandingGear.Units.Time tauValve = 0.05 "servo valve and brake volume time constant at full opening";
  parameter Real kBrake(unit="m3") = 6e-4 "brake torque per pressure above p0 (n faces x mu_disc x piston area x mean radius)";
  parameter Real c1(unit="1") = 1.2801 "Burckhardt constant c1 (dry runway, seed 001 eq. 2)";
  parameter Real c2(unit="1") = 23.99 "Burckhardt constant c2";
  parameter Real c3(unit="1") = 0.52 "Burckhardt constant c3";
  parameter LandingGear.Units.Acceleration g = 9.81 "gravitational acceleration";
  parameter LandingGear.Units.Velocity vEps = 1 "speed below which the slip definition is regularised";
  parameter LandingGear.Units.AngularVelocity wEps = 0.1 "wheel speed below which the brake torque is regularised";
  LandingGear.Control.Interfaces.RealInput u "servo-valve command, -1 (vent) .. 1 (full supply)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealOutput slip "slip ratio (v - omega*R)/v"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  LandingGear.Control.Interfaces.RealOutput aircraftSpeed(unit="m/s") "aircraft ground speed"
    annotation (Placement(transformation(extent={{100,10},{120,30}})));
  LandingGear.Control.Interfaces.RealOutput wheelSpeed(unit="m/s") "circumferential wheel speed omega*R"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}})));
  LandingGear.Control.Interfaces.RealOutput pressure(unit="Pa") "brake pressure"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  LandingGear.Units.Velocity v(start=touchdownSpeed, fixed=true) "aircraft ground speed (state)";
  LandingGear.Units.AngularVelocity w(start=touchdownSpeed/R, fixed=true) "wheel angular velocity (state)";
  LandingGear.Units.Pressure p(start=pReturn, fixed=true) "brake pressure (state)";
  LandingGear.Units.Force N "normal load on the wheel";
  LandingGear.Units.FrictionCoefficient mu "tyre-runway friction coefficient";
  LandingGear.Units.Torque Tb "brake torque";
initial equation
  assert(aircraftMass > 0, getInstanceName() + ": aircraftMass must be > 0, got " + String(aircraftMass));
  assert(J > 0, getInstanceName() + ": J must be > 0, got " + String(J));
  assert(tauValve > 0, getInstanceName() + ": tauValve must be > 0, got " + String(tauValve));
equation
  N = weightShare*aircraftMass*g/nWheels;
  slip = (v - w*R)/noEvent(max(v, vEps));
  mu = LandingGear.Tyres.Friction.burckhardtFriction(slip, c1, c2, c3);
  der(p) = noEvent(if u > 0 then u*(pSupply - p) else u*(p - pReturn))/tauValve;
  Tb = kBrake*noEvent(max(p - p0, 0))*w/(noEvent(abs(w)) + wEps);
  J*der(w) = mu*N*R - Tb;
  aircraftMass/nWheels*der(v) = -mu*N;
  aircraftSpeed = v;
  wheelSpeed = w*R;
  pressure = p;
  annotation (experiment(StopTime=3, Interval=0.001),
    Icon(graphics={
      Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-30,30},{30,-30}}, lineColor={191,0,0}, fillColor={255,170,120}, fillPattern=FillPattern.Solid),
      Line(points={{-90,-70},{90,-70}}, color={0,0,0}),
      Text(extent={{-100,-75},{100,-100}}, textString="braked wheel", textColor={0,0,0})}),
    Documentation(info="<html>
<p>The plant of the anti-skid co-simulation split (seed 001): the share 1/nWheels of the aircraft on
one braked main wheel, with the Burckhardt tyre law (seed 001 eq. 2), a brake pressure that the
servo-valve command <code>u</code> drives towards supply or return, and a brake torque proportional to
the pressure above the return-spring threshold (seed 002 eq. 22 with P0):</p>
<pre>  slip = (v - w R)/max(v, vEps),   mu = c1 (1 - exp(-c2 |slip|)) sign(slip) - c3 slip
  der(p) = u (pSupply - p)/tauValve   (u &gt; 0),   u (p - pReturn)/tauValve   (u &lt; 0)
  Tb = kBrake max(p - p0, 0) w/(|w| + wEps)
  J der(w) = mu N R - Tb,   (M/nWheels) der(v) = -mu N,   N = weightShare M g/nWheels</pre>
<p>Lift, drag and the hydraulic line dynamics of the full model
(<code>LandingGear.Examples.AntiSkidLanding</code>) are left out: this block exists to show the
controller/plant split with causal connectors (input <code>u</code>, output <code>slip</code>; no direct
feedthrough). The controller is <code>LandingGear.Controllers.AntiSkid.SlipController</code>; the
monolithic reference is <code>AntiSkidMonolithic</code>. Values not in the seed (R, J, tauValve, kBrake,
p0) are plausible for a business-jet main wheel (kBrake: about 12 kN m at 3000 psi).</p>
</html>"));
end BrakedWheel;
