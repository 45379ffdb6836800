within LandingGear.BrakeHydraulics;
model Actuator "Brake piston with return spring, 1 mm running clearance and disc-stack contact (seed 001 §4)"
  parameter LandingGear.Units.Area A = 7.5e-3 "total piston area (> 0)";
  parameter LandingGear.Units.Volume V0 = 2e-5 "chamber volume at x = 0 (dead volume, > 0)";
  parameter LandingGear.Units.BulkModulus beta = 1.2e9 "effective bulk modulus (> 0)";
  parameter LandingGear.Units.Mass m = 1 "moving mass of pistons and pressure plate (> 0)";
  parameter LandingGear.Units.TranslationalDampingConstant d = 2e4 "viscous damping of the piston seals (>= 0)";
  parameter LandingGear.Units.TranslationalSpringConstant kSpring = 2e5 "return-spring rate (>= 0)";
  parameter LandingGear.Units.Force F0 = 2000 "return-spring preload at x = 0 (>= 0)";
  parameter LandingGear.Units.Length gap = 1e-3 "running clearance between pressure plate and disc stack (>= 0)";
  parameter LandingGear.Units.TranslationalSpringConstant kContact = 5e7 "axial stiffness of the disc stack (> 0)";
  parameter Real alphaContact(unit="s/m") = 0.5 "Hunt-Crossley damping factor of the contact (>= 0)";
  parameter LandingGear.Units.Pressure pAmb = 101325 "pressure on the back of the piston";
  parameter LandingGear.Units.Pressure p_start = 101325 "initial chamber pressure";
  LandingGear.Hydraulic.Interfaces.Port_a port "brake pressure port"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  LandingGear.Control.Interfaces.RealOutput fClamp(unit="N") "clamping force on the disc stack, >= 0"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  LandingGear.Control.Interfaces.RealOutput pressure(unit="Pa") "chamber (brake) pressure"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  LandingGear.Units.Pressure p(start=p_start, fixed=true) "chamber pressure";
  LandingGear.Units.Position x(start=0, fixed=true, nominal=1e-3) "piston stroke (0: fully retracted; nominal: the 1 mm clearance)";
  LandingGear.Units.Velocity v(start=0, fixed=true, nominal=1e-2) "piston speed (nominal: the clearance closed in 0.1 s)";
  LandingGear.Units.Length penetration "compression of the disc stack, max(x - gap, 0)";
  LandingGear.Units.Force fSpring "return-spring force";
  LandingGear.Units.Force fStop "force of the retracted end stop (x < 0)";
initial equation
  assert(A > 0, getInstanceName() + ": A must be > 0, got " + String(A));
  assert(V0 > 0, getInstanceName() + ": V0 must be > 0, got " + String(V0));
  assert(beta > 0, getInstanceName() + ": beta must be > 0, got " + String(beta));
  assert(m > 0, getInstanceName() + ": m must be > 0, got " + String(m));
  assert(gap >= 0, getInstanceName() + ": gap must be >= 0, got " + String(gap));
  assert(kContact > 0, getInstanceName() + ": kContact must be > 0, got " + String(kContact));
equation
  port.p = p;
  (V0 + A*x)/beta*der(p) = port.q - A*v;
  der(x) = v;
  fSpring = F0 + kSpring*x;
  penetration = noEvent(max(x - gap, 0));
  fClamp = noEvent(max(0, kContact*penetration*(1 + alphaContact*v)));
  fStop = kContact*noEvent(min(x, 0));
  m*der(v) = (p - pAmb)*A - fSpring - d*v - fClamp - fStop;
  pressure = p;
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Rectangle(extent={{-90,50},{20,-50}}, lineColor={0,0,0}, fillColor={192,192,192}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-40,46},{-20,-46}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-20,10},{40,-10}}, lineColor={0,0,0}, fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Line(points={{-20,30},{-10,40},{0,20},{10,40},{20,20}}),
      Rectangle(extent={{50,70},{70,-70}}, lineColor={0,0,0}, fillColor={255,128,0}, fillPattern=FillPattern.Solid),
      Line(points={{40,-30},{50,-30}}, color={255,0,0}, arrow={Arrow.Filled,Arrow.Filled}),
      Rectangle(extent={{-90,46},{-40,-46}}, lineColor={0,0,255}, fillColor={170,213,255}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textString="%name", textColor={0,0,255}),
      Text(extent={{-20,-60},{100,-90}}, textString="gap %gap", textColor={0,0,0})}),
    Documentation(info="<html>
<p>Brake actuator of seed 001 (Fig. 2 and &sect;4): the pistons of the brake housing (area A) are
pushed by the brake pressure against return springs and, after the running clearance
<code>gap</code> (1&nbsp;mm), against the disc stack:</p>
<pre>  (V0 + A*x)/beta*der(p) = q - A*der(x)                         (chamber compressibility, C)
  m*der(v) = (p - pAmb)*A - (F0 + kSpring*x) - d*v - fClamp - fStop   (I2, R4, C1)
  fClamp = max(0, kContact*max(x - gap, 0)*(1 + alphaContact*v))  (contact after the gap, MSf1)</pre>
<p>The contact is a stiff Hunt-Crossley spring (the disc-stack stiffness, C5/R5 of seed 001 Fig. 6):
the force is continuous at first contact and never pulls. Below the pressure
<code>P0 = pAmb + (F0 + kSpring*gap)/A</code> the pistons do not reach the discs and the clamping force is zero
(the threshold of seed 002 eq. 22). At x = 0 a stiff end stop holds the retracted pistons.</p>
</html>"));
end Actuator;
