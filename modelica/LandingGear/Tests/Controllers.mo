within LandingGear.Tests;
package Controllers "Verification models of the seed 002 braking laws and the auto-brake"
  extends LandingGear.Icons.Package;

  model DecelerationLawSwitching "Deceleration ramped up and down through the 5 m/s2 threshold of eq. 13"
    extends LandingGear.Icons.TestCase;
    parameter Real rate(unit="m/s3") = 1 "ramp rate of the deceleration";
    LandingGear.Units.Acceleration a "applied deceleration: rises from 3 to 7 m/s2 over 4 s, then falls";
    LandingGear.Controllers.BrakingLaws.DecelerationLaw law(tStart=0.5, hysteresis=0.2)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    discrete LandingGear.Units.Time tOff(start=-1, fixed=true) "time the torque went off";
    discrete LandingGear.Units.Time tOn(start=-1, fixed=true) "time the torque came back";
  equation
    a = if time < 4 then 3 + rate*time else 7 - rate*(time - 4);
    law.u = a;
    when law.y < 1 and time > 1 then
      tOff = time;
    end when;
    when law.y > 1 and time > 4 then
      tOn = time;
    end when;
    annotation (experiment(StopTime=8, Interval=0.01),
      Documentation(info="<html><p>Hand result: torque 13000 N.m from t = 0.5 s (before that 0, the
start delay) until the deceleration passes 5.1 m/s2 at t = 2.1 s; back on when it falls below
4.9 m/s2 at t = 4 + 2.1 = 6.1 s.</p></html>"));
  end DecelerationLawSwitching;

  model DecelerationSensorRamp "Filtered derivative of a speed falling at 4 m/s2"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.BrakingLaws.DecelerationSensor sensor(Tf=0.05, v_start=60)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    sensor.u = 60 - 4*time;
    annotation (experiment(StopTime=1, Interval=0.001),
      Documentation(info="<html><p>Hand result: y = 4 (1 - exp(-t/Tf)) m/s2, i.e. 2.528 m/s2 at
t = Tf = 0.05 s and 4.000 m/s2 at t = 1 s.</p></html>"));
  end DecelerationSensorRamp;

  model PBMSpeedDifference "Reference-speed PBM law driven by a prescribed wheel speed"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Units.Velocity dv = 1.5 "step in speed difference at t = 1.5 s";
    LandingGear.Units.Velocity vWheel "prescribed wheel speed";
    LandingGear.Controllers.BrakingLaws.ReferenceSpeedPBM pbm(tStart=0.5, v_start=70, aRef=7, Kc=1,
      Kp=0.5, KD=0, dVT1=0.5, dVT2=2, Ki=5, K1=40, K2=10, Vmax=10, kTrack=200)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    // the wheel follows the reference at 7 m/s2 until 1.5 s, then drops 1.5 m/s below it and holds the gap
    vWheel = if time < 1.5 then 70 - 7*time else 70 - 7*time - dv;
    pbm.u = vWheel;
    annotation (experiment(StopTime=2.0, Interval=0.001),
      Documentation(info="<html><p>Hand result. From t = 0.5 s the reference and wheel speeds are equal
(e = 0): PBM mode 3 lowers V_I from 10 V as 10 - K2 (t - 0.5)^2/2, i.e. to 10 - 5 = 5 V at t = 1.5 s.
Then e = 1.5 m/s: dVc = 1.5 V, e1 = dVc - dV_T1 = 1.0 V (mode 1, 0 &lt; e1 &le; dV_T2), so
dV_I/dt = Ki e1 = 5 V/s; at t = 1.9 s V_I = 5 + 0.4*5 = 7 V, dVp = Kp dVc = 0.75 V,
V = 7.75 V and the pressure command is pMax (1 - 0.775).</p></html>"));
  end PBMSpeedDifference;

  model FuzzyInference "Mamdani inference of seed 002 Table 2 evaluated at fixed input pairs"
    extends LandingGear.Icons.TestCase;
    parameter Real e1(unit="1") = 0 "first pair: e";
    parameter Real de1(unit="1") = 0 "first pair: e'";
    parameter Real e2(unit="1") = 1.3 "second pair: e";
    parameter Real de2(unit="1") = -0.4 "second pair: e'";
    parameter Real e3(unit="1") = -2.2 "third pair: e";
    parameter Real de3(unit="1") = 2.6 "third pair: e'";
    parameter Integer nGrid = 61 "0: exact centroid; >= 3: centroid on that many points";
    parameter Real sigma(unit="1") = 0.5 "standard deviation of the Gaussian input sets";
    Real u1 "output for pair 1";
    Real u2 "output for pair 2";
    Real u3 "output for pair 3";
    Real x(start=0, fixed=true) "dummy state";
  equation
    der(x) = 1;
    u1 = LandingGear.Controllers.BrakingLaws.fuzzyMamdani(e1, de1, sigma, 1, nGrid);
    u2 = LandingGear.Controllers.BrakingLaws.fuzzyMamdani(e2, de2, sigma, 1, nGrid);
    u3 = LandingGear.Controllers.BrakingLaws.fuzzyMamdani(e3, de3, sigma, 1, nGrid);
    annotation (experiment(StopTime=0.1, Interval=0.05),
      Documentation(info="<html><p>The centroids are recomputed in the test with numpy from the
Table 2 rules (min implication, max aggregation, 61-point universe; with <code>nGrid = 0</code> the exact
centroid against a trapezoid sum on 600001 points).</p></html>"));
  end FuzzyInference;

  model FuzzyRateScale "Normalised inputs of the PBM + fuzzy law for a wheel falling away from the reference at a constant rate"
    extends LandingGear.Icons.TestCase;
    parameter Real r(unit="m/s2") = 50 "rate at which the speed difference grows";
    LandingGear.Controllers.BrakingLaws.FuzzyPBM fuzzy(tStart=0.5, v_start=70, aRef=7)
      "default scales Ke, Kde (the ones of Examples.GearWalkBraking)"
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    // wheel below the reference from t = 0 on: the reference falls at aRef (eq. 14, no tracking),
    // so the speed difference is e = r*t
    fuzzy.u = 70 - (7 + r)*time;
    annotation (experiment(StopTime=0.2, Interval=0.001),
      Documentation(info="<html><p>Hand result. The wheel stays below the reference, which falls at
a_r = 7 m/s2 (eq. 14), so <code>e = r t</code>; the derivative filter (Td = 10 ms) of the comparator
output Kc e gives <code>e' = r (1 - exp(-t/Td))</code> and
<code>deN = Kde r (1 - exp(-t/Td))</code>, <code>eN = min(Ke r t, 3)</code>. With the default
Kde = 0.01 s2/m: r = 50 m/s2 (the regulation cycle of <code>Examples.GearWalkBraking</code>) gives
deN = 0.5 at t = 0.1 s, r = 300 m/s2 gives 3 (1 - exp(-10)) = 2.99986, just inside the edge of the
universe, and r = 600 m/s2 (a wheel running into a lock) is held at the edge, 3.</p></html>"));
  end FuzzyRateScale;

  model AutoBrakeMass "Auto-brake holding its preset deceleration on a point mass"
    extends LandingGear.Icons.TestCase;
    parameter LandingGear.Controllers.BrakingLaws.AutoBrakeLevel level =
      LandingGear.Controllers.BrakingLaws.AutoBrakeLevel.MED "preset";
    parameter LandingGear.Units.Mass m = 20000 "mass";
    parameter Real forcePerPressure(unit="m2") = 0.01 "brake force per pascal";
    LandingGear.Units.Velocity v(start=70, fixed=true) "speed";
    LandingGear.Units.Pressure p(start=0, fixed=true) "brake pressure (50 ms lag of the command)";
    LandingGear.Units.Acceleration deceleration "deceleration";
    LandingGear.Controllers.BrakingLaws.AutoBrake autoBrake(level=level, tStart=1)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    m*der(v) = -forcePerPressure*p - 200*v;
    deceleration = -der(v);
    0.05*der(p) = autoBrake.y - p;
    autoBrake.u = deceleration;
    annotation (experiment(StopTime=8, Interval=0.01),
      Documentation(info="<html><p>Hand result: in steady state the PI law removes the error, so the
deceleration equals the preset (MED 3.0 m/s2, LOW 1.7 m/s2) whatever the drag.</p></html>"));
  end AutoBrakeMass;

  model BadAutoBrake "Invalid presets (aMed < aLow) rejected at initialization"
    extends LandingGear.Icons.TestCase;
    LandingGear.Controllers.BrakingLaws.AutoBrake autoBrake(aLow=3, aMed=2)
      annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  equation
    autoBrake.u = 0;
    annotation (experiment(StopTime=0.1, Interval=0.01),
      Documentation(info="<html><p>Must fail: aMed = 2 &lt; aLow = 3.</p></html>"));
  end BadAutoBrake;

  annotation (Documentation(info="<html><p>Checks of <code>Controllers.BrakingLaws</code> against hand
results (tests/test_controllers.py).</p></html>"));
end Controllers;
