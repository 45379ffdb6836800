within LandingGear.Control.Components;
block PID "PID controller: filtered derivative, setpoint weights, output limits and tracking anti-windup"
  extends LandingGear.Control.Interfaces.Block;
  parameter Real kp = 1 "proportional gain (> 0)";
  parameter Boolean withI = true "= true: integral action (Ti used)" annotation (Evaluate=true, choices(checkBox=true));
  parameter LandingGear.Units.Time Ti = 1 "integral time (> 0 when withI)" annotation (Dialog(enable=withI));
  parameter LandingGear.Units.Time Td = 0 "derivative time (> 0 gives derivative action)";
  parameter Boolean withD = Td > 0 "= true: derivative action (default: Td > 0)" annotation (Evaluate=true, choices(checkBox=true));
  parameter Real N = 10 "derivative filter: time constant Td/N (> 0)" annotation (Dialog(enable=withD));
  parameter Real yMax = 1e30 "upper output limit";
  parameter Real yMin = -yMax "lower output limit";
  parameter Real Ni = 0.9 "anti-windup tracking: time constant Ni*Ti, the integrator follows the limit (> 0)";
  parameter Real wp = 1 "setpoint weight of the proportional part";
  parameter Real wd = 0 "setpoint weight of the derivative part";
  parameter Real xi_start = 0 "initial value of the integral part (in units of the error)";
  parameter Boolean steadyDerivativeInit = false
    "= true: the derivative filter starts at its input (no derivative kick at t = 0); false: xD = xd_start"
    annotation (Dialog(enable=withD));
  parameter Real xd_start = 0 "initial state of the derivative filter (steadyDerivativeInit = false)"
    annotation (Dialog(enable=withD and not steadyDerivativeInit));
  LandingGear.Control.Interfaces.RealInput u_s "setpoint (reference)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  LandingGear.Control.Interfaces.RealInput u_m "measured value"
    annotation (Placement(transformation(extent={{20,-20},{-20,20}}, rotation=-90, origin={0,-120})));
  LandingGear.Control.Interfaces.RealOutput y "controller output (limited)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  Real e "control error u_s - u_m";
  Real P "proportional part wp*u_s - u_m";
  Real I(start=xi_start) "integral part (error units)";
  Real D "derivative part (error units)";
  Real y_unlim "output before the limiter kp*(P + I + D)";
protected
  Real xD "state of the derivative filter";
  Real e_d "error seen by the derivative wd*u_s - u_m";
initial equation
  assert(kp > 0, getInstanceName() + ": kp must be > 0, got " + String(kp));
  assert(not withI or Ti > 0, getInstanceName() + ": Ti must be > 0, got " + String(Ti));
  assert(not withD or Td > 0, getInstanceName() + ": Td must be > 0 when withD, got " + String(Td));
  assert(not withD or N > 0, getInstanceName() + ": N must be > 0, got " + String(N));
  assert(Ni > 0, getInstanceName() + ": Ni must be > 0, got " + String(Ni));
  assert(yMax >= yMin, getInstanceName() + ": yMax must be >= yMin, got yMax = " + String(yMax)
    + ", yMin = " + String(yMin));
  I = xi_start;
  if withD and steadyDerivativeInit then
    xD = e_d;
  elseif withD then
    xD = xd_start;
  else
    xD = 0;
  end if;
equation
  e = u_s - u_m;
  P = wp*u_s - u_m;
  e_d = wd*u_s - u_m;
  if withI then
    der(I) = (e + (y - y_unlim)/(kp*Ni))/Ti;
  else
    der(I) = 0;
  end if;
  if withD then
    der(xD) = (e_d - xD)*N/Td;
    D = N*(e_d - xD);
  else
    der(xD) = 0;
    D = 0;
  end if;
  y_unlim = kp*(P + I + D);
  y = min(max(y_unlim, yMin), yMax);
  annotation (Icon(coordinateSystem(preserveAspectRatio=true, extent={{-100,-100},{100,100}}),
    graphics={Line(points={{-80,-70},{-80,20},{-40,30},{60,70},{80,70}}, color={0,0,127}, thickness=1),
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}), Text(extent={{-20,-10},{80,-60}}, textString="PID", textColor={0,0,0}), Text(extent={{-150,150},{150,110}}, textString="%name", textColor={0,0,255})}),
    Documentation(info="<html>
<p>Parallel (ISA) PID controller, in units of the error, then scaled by <code>kp</code>:</p>
<pre>  y_unlim = kp*( (wp*u_s - u_m) + I + D )
  der(I)  = ( (u_s - u_m) + (y - y_unlim)/(kp*Ni) ) / Ti          (withI)
  D       = Td*s/(1 + s*Td/N) * (wd*u_s - u_m)                     (withD)
  y       = min(max(y_unlim, yMin), yMax)</pre>
<p>Anti-windup by back-calculation: while the output is limited, the integral part is pulled
back with the time constant <code>Ni*Ti</code> so that it does not wind up and the controller
leaves the limit without delay. The derivative filter state starts at <code>xd_start</code> (default 0;
a non-zero <code>wd*u_s(0) - u_m(0)</code> then gives a short derivative kick that decays with Td/N).
<code>steadyDerivativeInit = true</code> starts the filter at its input instead (no kick); this couples
the initialization to the measured value, which rumoca 0.10.2 cannot always initialise inside a
nonlinear loop (e.g. the slip of a braked wheel), hence the default.
<code>withI = false</code> gives a P (or PD) controller with the classical steady-state error
1/(1 + kp*K) on a plant of static gain K. Seed 001: the anti-skid servo-valve current is set by a
proportional (&sect;2) or PID (&sect;4) controller on the slip error.</p>
<p>Checks: kp &gt; 0, Ti &gt; 0 (withI), Td &gt; 0 and N &gt; 0 (withD), Ni &gt; 0, yMax &ge; yMin.</p>
</html>"));
end PID;
