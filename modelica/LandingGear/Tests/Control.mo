within LandingGear.Tests;
package Control "Verification models of LandingGear.Control against closed-form results"
  extends LandingGear.Icons.TestsPackage;

  model FirstOrderStep "Unit step into FirstOrder(k = 2, T = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Step step(height=1, startTime=0) annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Control.Components.FirstOrder lag(k=2, T=0.5) annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Control.Components.TransferFunction tf(b={2}, a={0.5, 1}) annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
  equation
    connect(step.y, lag.u) annotation (Line(points={{-39,0},{-12,0},{-12,20}}));
    connect(step.y, tf.u) annotation (Line(points={{-39,0},{-12,0},{-12,-20}}));
    annotation (experiment(StopTime=3, Interval=0.005),
      Documentation(info="<html><p>Unit step into FirstOrder(k = 2, T = 0.5): y = 2*(1 - exp(-t/T)), 63.2 % of the final value at t = T. TransferFunction(b = {2}, a = {0.5, 1}) must give the same response.</p></html>"));
  end FirstOrderStep;

  model SecondOrderStep "Unit step into SecondOrder(w = 10 rad/s, D = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Step step(height=1, startTime=0) annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Control.Components.SecondOrder pt2(w=10, D=0.3) annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Control.Components.TransferFunction tf(b={100}, a={1, 6, 100}) annotation (Placement(transformation(extent={{-10,-30},{10,-10}})));
  equation
    connect(step.y, pt2.u) annotation (Line(points={{-39,0},{-12,0},{-12,20}}));
    connect(step.y, tf.u) annotation (Line(points={{-39,0},{-12,0},{-12,-20}}));
    annotation (experiment(StopTime=2, Interval=0.001),
      Documentation(info="<html><p>Unit step into SecondOrder(w = 10 rad/s, D = 0.3): overshoot exp(-pi*D/sqrt(1 - D^2)) = 37.2 % at t = pi/(w*sqrt(1 - D^2)) = 0.329 s. TransferFunction(b = {100}, a = {1, 6, 100}) is the same system.</p></html>"));
  end SecondOrderStep;

  model PIDLoops "Four loops on the plant 2/(0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Step up(height=1, startTime=0) annotation (Placement(transformation(origin={-88,28}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Step down(height=-1, startTime=5) annotation (Placement(transformation(origin={-88,-12}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Add setpoint annotation (Placement(transformation(origin={-60,8}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.PID pid_p(kp=4, withI=false) annotation (Placement(transformation(origin={-20,60}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.FirstOrder plant_p(k=2, T=0.5) annotation (Placement(transformation(origin={30,60}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.PID pid_pi(kp=1, Ti=0.2) annotation (Placement(transformation(origin={-20,25}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.FirstOrder plant_pi(k=2, T=0.5) annotation (Placement(transformation(origin={30,25}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.PID pid_aw(kp=1, Ti=0.2, yMax=0.4, Ni=0.9) annotation (Placement(transformation(origin={-20,-10}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.FirstOrder plant_aw(k=2, T=0.5) annotation (Placement(transformation(origin={30,-10}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.PID pid_wind(kp=1, Ti=0.2, yMax=0.4, Ni=1e6) annotation (Placement(transformation(origin={-20,-45}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.FirstOrder plant_wind(k=2, T=0.5) annotation (Placement(transformation(origin={30,-45}, extent={{-10,-10},{10,10}})));
  equation
    connect(up.y, setpoint.u1) annotation (Line(points={{-77,28},{-74,28},{-74,14},{-72,14}}));
    connect(down.y, setpoint.u2) annotation (Line(points={{-77,-12},{-74,-12},{-74,2},{-72,2}}));
    connect(setpoint.y, pid_p.u_s) annotation (Line(points={{-49,8},{-40,8},{-40,60},{-32,60}}));
    connect(pid_p.y, plant_p.u) annotation (Line(points={{-9,60},{18,60}}));
    connect(plant_p.y, pid_p.u_m) annotation (Line(points={{41,60},{48,60},{48,44},{-20,44},{-20,48}}));
    connect(setpoint.y, pid_pi.u_s) annotation (Line(points={{-49,8},{-40,8},{-40,25},{-32,25}}));
    connect(pid_pi.y, plant_pi.u) annotation (Line(points={{-9,25},{18,25}}));
    connect(plant_pi.y, pid_pi.u_m) annotation (Line(points={{41,25},{48,25},{48,9},{-20,9},{-20,13}}));
    connect(setpoint.y, pid_aw.u_s) annotation (Line(points={{-49,8},{-40,8},{-40,-10},{-32,-10}}));
    connect(pid_aw.y, plant_aw.u) annotation (Line(points={{-9,-10},{18,-10}}));
    connect(plant_aw.y, pid_aw.u_m) annotation (Line(points={{41,-10},{48,-10},{48,-26},{-20,-26},{-20,-22}}));
    connect(setpoint.y, pid_wind.u_s) annotation (Line(points={{-49,8},{-40,8},{-40,-45},{-32,-45}}));
    connect(pid_wind.y, plant_wind.u) annotation (Line(points={{-9,-45},{18,-45}}));
    connect(plant_wind.y, pid_wind.u_m) annotation (Line(points={{41,-45},{48,-45},{48,-61},{-20,-61},{-20,-57}}));
    annotation (experiment(StopTime=7, Interval=0.005),
      Documentation(info="<html><p>Four loops on the plant 2/(0.5 s + 1), setpoint 1 from t = 0 to 5 s, then 0: P only (kp = 4, steady-state error 1/(1 + kp*K) = 1/9); PI (kp = 1, Ti = 0.2 s) reaches the setpoint; PI with output limit 0.4 and anti-windup Ni = 0.9 (integral settles at 0.4/kp + 0.2*Ni - 0.2 = 0.38 and leaves the limit at once when the setpoint drops); the same with almost no tracking (Ni = 1e6) winds up.</p></html>"));
  end PIDLoops;

  model PIDDerivative "PID with only derivative action visible: kp = 1, no integral, Td = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Ramp ramp(height=2, duration=1) annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    LandingGear.Control.Sources.Constant zero(k=0) annotation (Placement(transformation(extent={{-60,-50},{-40,-30}})));
    LandingGear.Control.Components.PID pid(kp=1, withI=false, Td=0.1, N=10, wp=0, wd=1, steadyDerivativeInit=true) annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Derivative der1(k=0.1, T=0.01, steadyStateInit=true) annotation (Placement(transformation(extent={{-10,30},{10,50}})));
  equation
    connect(ramp.y, pid.u_s) annotation (Line(points={{-39,0},{-12,0}}));
    connect(zero.y, pid.u_m) annotation (Line(points={{-39,-40},{0,-40},{0,-12}}));
    connect(ramp.y, der1.u) annotation (Line(points={{-39,0},{-12,0},{-12,40}}));
    annotation (experiment(StopTime=0.2, Interval=0.0005),
      Documentation(info="<html><p>PID with only derivative action visible: kp = 1, no integral, Td = 0.1 s, N = 10, wp = 0, wd = 1 on a setpoint ramp of slope 2 (u_m = 0): D = Td*2*(1 - exp(-t*N/Td)) -> 0.2, so y = kp*D = 0.2*(1 - exp(-100 t)). The Derivative block k = 0.1, T = 0.01 gives the same.</p></html>"));
  end PIDDerivative;

  model IntegratorLimitsReset "Integrator k = 2 of a unit input, limited to [-0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Constant one(k=1) annotation (Placement(transformation(extent={{-60,10},{-40,30}})));
    LandingGear.Control.Sources.BooleanStep resetAt1(startTime=1) annotation (Placement(transformation(extent={{-60,-20},{-40,0}})));
    LandingGear.Control.Components.Integrator itg(k=2, useLimits=true, yMax=0.5, useReset=true, y_reset=-0.2) annotation (Placement(transformation(extent={{-10,10},{10,30}})));
    LandingGear.Control.Sources.Sine sine(amplitude=1, f=1) annotation (Placement(transformation(extent={{-60,-50},{-40,-30}})));
    LandingGear.Control.Components.Integrator free annotation (Placement(transformation(extent={{-10,-50},{10,-30}})));
  equation
    connect(one.y, itg.u) annotation (Line(points={{-39,20},{-12,20}}));
    connect(resetAt1.y, itg.reset) annotation (Line(points={{-39,-10},{6,-10},{6,8}}));
    connect(sine.y, free.u) annotation (Line(points={{-39,-40},{-12,-40}}));
    annotation (experiment(StopTime=1.5, Interval=0.001),
      Documentation(info="<html><p>Integrator k = 2 of a unit input, limited to [-0.5, 0.5] (reached at t = 0.25 s, then held), reset to y_reset = -0.2 by a Boolean step at t = 1 s (then y = -0.2 + 2*(t - 1) up to the limit). A second, free integrator of sin(2*pi*t) gives (1 - cos(2*pi*t))/(2*pi).</p></html>"));
  end IntegratorLimitsReset;

  model HysteresisSwitching "Relay uLow = -0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Sine sine(amplitude=1, f=1) annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Control.Components.Hysteresis relay(uLow=-0.5, uHigh=0.5, yLow=-1, yHigh=3) annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(sine.y, relay.u) annotation (Line(points={{-29,0},{-2,0}}));
    annotation (experiment(StopTime=1.5, Interval=0.001),
      Documentation(info="<html><p>Relay uLow = -0.5, uHigh = 0.5 on sin(2*pi*t): switches on at t = 1/12 s (sin = 0.5 rising), off at 7/12 s (sin = -0.5 falling), on again at 13/12 s.</p></html>"));
  end HysteresisSwitching;

  model SampleHoldClock "Sample-and-hold of the clock signal (y = t) with period 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.ContinuousClock clock annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
    LandingGear.Control.Components.SampleHold zoh(samplePeriod=0.1, startTime=0.05, y_start=-1) annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  equation
    connect(clock.y, zoh.u) annotation (Line(points={{-29,0},{-2,0}}));
    annotation (experiment(StopTime=0.5, Interval=0.001),
      Documentation(info="<html><p>Sample-and-hold of the clock signal (y = t) with period 0.1 s from t = 0.05 s: the output is the time of the last sample, y_start = -1 before the first one.</p></html>"));
  end SampleHoldClock;

  model DelayShift "FixedDelay 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Sine sine(amplitude=1, f=0.5) annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
    LandingGear.Control.Components.FixedDelay fixedDelay(delayTime=0.3) annotation (Placement(transformation(extent={{0,30},{20,50}})));
    LandingGear.Control.Components.PadeDelay pade(delayTime=0.3, n=3) annotation (Placement(transformation(extent={{0,-10},{20,10}})));
    LandingGear.Control.Sources.Step step(startTime=0.2) annotation (Placement(transformation(extent={{-50,-50},{-30,-30}})));
    LandingGear.Control.Components.FixedDelay delayStep(delayTime=0.3) annotation (Placement(transformation(extent={{0,-50},{20,-30}})));
  equation
    connect(sine.y, fixedDelay.u) annotation (Line(points={{-29,20},{-2,20},{-2,40}}));
    connect(sine.y, pade.u) annotation (Line(points={{-29,20},{-2,20},{-2,0}}));
    connect(step.y, delayStep.u) annotation (Line(points={{-29,-40},{-2,-40}}));
    annotation (experiment(StopTime=3, Interval=0.001),
      Documentation(info="<html><p>FixedDelay 0.3 s and PadeDelay (order 3) of sin(2*pi*0.5*t) and of a step at t = 0.2 s: the exact delay gives sin(pi*(t - 0.3)) after 0.3 s (0 before) and the step at 0.5 s; the Pade approximation follows the slow sine closely.</p></html>"));
  end DelayShift;

  model StaticBlocks "Sources and static blocks on a ramp r = 2*t (0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.Ramp ramp(height=4, duration=2) annotation (Placement(transformation(origin={-80,20}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Constant one(k=1) annotation (Placement(transformation(origin={-80,-20}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Gain gain(k=3) annotation (Placement(transformation(origin={-20,80}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Add add(k1=1, k2=-2) annotation (Placement(transformation(origin={-20,54}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Sum sum3(nin=3, k={1, 2, 3}) annotation (Placement(transformation(origin={-20,28}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Product prod annotation (Placement(transformation(origin={-20,2}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Feedback fb annotation (Placement(transformation(origin={-20,-24}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Limiter lim(uMax=2, uMin=-1) annotation (Placement(transformation(origin={20,-24}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.DeadZone dz(uMax=0.5) annotation (Placement(transformation(origin={20,-50}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.TimeTable tt(table={{0, 0}, {1, 2}, {3, -2}}) annotation (Placement(transformation(origin={20,80}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Table1D tab(table={{0, 1}, {2, 5}, {4, 5}}) annotation (Placement(transformation(origin={20,54}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.GreaterThreshold above1(threshold=1) annotation (Placement(transformation(origin={20,28}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Gain neg(k=-1) annotation (Placement(transformation(origin={20,2}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Switch sw annotation (Placement(transformation(origin={62,12}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Sine sine(amplitude=2, f=0.25, phase=0.5, offset=1, startTime=0.5) annotation (Placement(transformation(origin={60,-50}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.ContinuousClock clock(offset=10, startTime=1) annotation (Placement(transformation(origin={60,-76}, extent={{-10,-10},{10,10}})));
  equation
    connect(ramp.y, gain.u) annotation (Line(points={{-69,20},{-50,20},{-50,80},{-32,80}}));
    connect(ramp.y, add.u1) annotation (Line(points={{-69,20},{-50,20},{-50,60},{-32,60}}));
    connect(one.y, add.u2) annotation (Line(points={{-69,-20},{-44,-20},{-44,48},{-32,48}}));
    connect(ramp.y, sum3.u[1]) annotation (Line(points={{-69,20},{-50,20},{-50,28},{-32,28}}));
    connect(one.y, sum3.u[2]) annotation (Line(points={{-69,-20},{-44,-20},{-44,20},{-32,28}}));
    connect(ramp.y, sum3.u[3]) annotation (Line(points={{-69,20},{-50,20},{-50,28},{-32,28}}));
    connect(ramp.y, prod.u1) annotation (Line(points={{-69,20},{-50,20},{-50,8},{-32,8}}));
    connect(ramp.y, prod.u2) annotation (Line(points={{-69,20},{-50,20},{-50,-4},{-32,-4}}));
    connect(ramp.y, fb.u1) annotation (Line(points={{-69,20},{-50,20},{-50,-18},{-32,-18}}));
    connect(one.y, fb.u2) annotation (Line(points={{-69,-20},{-56,-20},{-56,-38},{-32,-38},{-32,-30}}));
    connect(fb.y, lim.u) annotation (Line(points={{-9,-24},{8,-24}}));
    connect(fb.y, dz.u) annotation (Line(points={{-9,-24},{-2,-24},{-2,-50},{8,-50}}));
    connect(ramp.y, tab.u) annotation (Line(points={{-69,20},{-50,20},{-50,-40},{4,-40},{4,54},{8,54}}));
    connect(ramp.y, above1.u) annotation (Line(points={{-69,20},{-50,20},{-50,-40},{4,-40},{4,28},{8,28}}));
    connect(ramp.y, neg.u) annotation (Line(points={{-69,20},{-50,20},{-50,-40},{4,-40},{4,2},{8,2}}));
    connect(ramp.y, sw.u1) annotation (Line(points={{-69,20},{-50,20},{-50,97},{44,97},{44,20},{50,20}}));
    connect(above1.y, sw.u2) annotation (Line(points={{31,28},{38,28},{38,12},{50,12}}));
    connect(neg.y, sw.u3) annotation (Line(points={{31,2},{40,2},{40,4},{50,4}}));
    annotation (experiment(StopTime=2, Interval=0.001),
      Documentation(info="<html><p>Sources and static blocks on a ramp r = 2*t (0..4 over 2 s): Gain 3, Add 1*r - 2*1, Sum {1, 2, 3}, Product r*r, Feedback r - 1, Limiter [-1, 2], DeadZone [-0.5, 0.5], TimeTable {{0, 0}, {1, 2}, {3, -2}}, Table1D on r, Switch (r > 1 selects r, else -r), Sine and ContinuousClock.</p></html>"));
  end StaticBlocks;

  model LogicBlocks "Touchdown logic: a Boolean step at t = 0"
    extends LandingGear.Icons.TestCase;
    LandingGear.Control.Sources.BooleanStep touchdown(startTime=0.5) annotation (Placement(transformation(origin={-70,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.OnDelay reaction(delayTime=1) annotation (Placement(transformation(origin={-20,30}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Timer timer annotation (Placement(transformation(origin={-20,0}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Not notTd annotation (Placement(transformation(origin={-20,-30}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.BooleanConstant yes(k=true) annotation (Placement(transformation(origin={-70,-60}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.And and1 annotation (Placement(transformation(origin={30,10}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Or or1 annotation (Placement(transformation(origin={30,-30}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.ContinuousClock clock annotation (Placement(transformation(origin={-70,60}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Sources.Constant two(k=2) annotation (Placement(transformation(origin={-70,88}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.Greater later annotation (Placement(transformation(origin={-20,80}, extent={{-10,-10},{10,10}})));
    LandingGear.Control.Components.LessThreshold early(threshold=1) annotation (Placement(transformation(origin={30,55}, extent={{-10,-10},{10,10}})));
  equation
    connect(touchdown.y, reaction.u) annotation (Line(points={{-59,0},{-40,0},{-40,30},{-32,30}}));
    connect(touchdown.y, timer.u) annotation (Line(points={{-59,0},{-32,0}}));
    connect(touchdown.y, notTd.u) annotation (Line(points={{-59,0},{-40,0},{-40,-30},{-32,-30}}));
    connect(reaction.y, and1.u1) annotation (Line(points={{-9,30},{5,30},{5,16},{18,16}}));
    connect(yes.y, and1.u2) annotation (Line(points={{-59,-60},{10,-60},{10,4},{18,4}}));
    connect(notTd.y, or1.u1) annotation (Line(points={{-9,-30},{-2,-30},{-2,-24},{18,-24}}));
    connect(reaction.y, or1.u2) annotation (Line(points={{-9,30},{5,30},{5,-36},{18,-36}}));
    connect(clock.y, later.u1) annotation (Line(points={{-59,60},{-44,60},{-44,86},{-32,86}}));
    connect(two.y, later.u2) annotation (Line(points={{-59,88},{-50,88},{-50,74},{-32,74}}));
    connect(clock.y, early.u) annotation (Line(points={{-59,60},{-44,60},{-44,55},{18,55}}));
    annotation (experiment(StopTime=3, Interval=0.001),
      Documentation(info="<html><p>Touchdown logic: a Boolean step at t = 0.5 s, on-delayed by 1 s (true from 1.5 s, the seed 001 pilot reaction time), its timer, Not, And, Or, Greater, LessThreshold and BooleanConstant.</p></html>"));
  end LogicBlocks;

  annotation (Documentation(info="<html><p>Verification models of LandingGear.Control against closed-form results</p></html>"));
end Control;
