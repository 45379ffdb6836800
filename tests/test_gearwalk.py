"""Fore-aft gear-leg compliance, the seed 002 plant parts and Examples.GearWalkBraking."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.GearWalk."
K, M = 1.04e6, 200.0
F_N = math.sqrt(K / M) / (2 * math.pi)  # 11.477 Hz


def _tmean(t, y, mask):
    """Time-weighted mean over a window (the output grid also holds the event instants)."""
    tt, yy = t[mask], y[mask]
    return float(np.trapezoid(yy, tt) / (tt[-1] - tt[0]))


def _upward_crossings(t, x):
    i = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def test_leg_natural_frequency(sim):
    tr = sim(T + "LegFreeVibration")
    x = tr["leg.deflection"]
    tc = _upward_crossings(tr.time, x)
    period = np.mean(np.diff(tc))
    assert 1 / period == pytest.approx(F_N, rel=5e-3)
    assert np.max(np.abs(x[tr.time > 0.4])) == pytest.approx(0.01, rel=2e-2)  # undamped: amplitude kept


def test_leg_damping_log_decrement(sim):
    zeta = 0.05
    c = 2 * zeta * math.sqrt(K * M)
    tr = sim(T + "LegFreeVibration", params={"c": c})
    x = tr["leg.deflection"]
    # successive positive peaks shrink by exp(-2 pi zeta / sqrt(1 - zeta^2)) = 0.7301
    peaks = [x[i] for i in range(1, len(x) - 1) if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0]
    ratio = np.mean(np.array(peaks[1:4]) / np.array(peaks[0:3]))
    assert ratio == pytest.approx(math.exp(-2 * math.pi * zeta / math.sqrt(1 - zeta**2)), rel=0.02)


def _g1g2_step(t, height, t0, wn=2 * math.pi * 40, zeta=0.7, tu=0.02):
    """Closed-form step response of G1(s) G2(s) = wn^2/(s^2 + 2 zeta wn s + wn^2) * 1/(tu s + 1) (seed 002
    eq. 19-20) to a step of ``height`` at ``t0``: partial fractions of H(s)/s."""
    from scipy import signal

    sys = signal.lti([wn**2], np.polymul([1, 2 * zeta * wn, wn**2], [tu, 1]))
    tau = np.clip(np.asarray(t, dtype=float) - t0, 0, None)
    _, y = signal.step(sys, T=np.concatenate(([0.0], tau)))
    return height * y[1:]


def test_brake_chain_torque(sim):
    """Tests.GearWalk.BrakeChain: BrakeHydraulics.TransferFunctionBrakeLine into Brakes.ThresholdDiscBrake."""
    tr = sim(T + "BrakeChain")
    k = 0.25 * 6 * 5.77e-3 * (0.19 + 0.12) / 2  # eq. 22: 1.3415e-3 N.m/Pa
    sign = 100 / math.sqrt(100**2 + 0.5**2)  # regularised Coulomb sign at 100 rad/s
    assert k * 9.6899e6 == pytest.approx(13000, rel=1e-3)
    assert tr.final("actuator.y") == pytest.approx(9.6899e6, rel=1e-4)  # Ks*Ku*pStep after 0.5 s
    assert tr.final("brake.tauMax") == pytest.approx(k * 9.6899e6, rel=1e-4)
    # cut torque at flange_b (the stators): the stator.flange receives -tau = +k p, dragged along the rotation
    assert tr.final("brake.tau") == pytest.approx(-k * 9.6899e6 * sign, rel=1e-4)
    assert tr.at("brake.tauMax", 0.09) == 0.0
    # the pressure is the step response of eq. 19-20 (closed form)
    for t in (0.115, 0.13, 0.15, 0.2):
        assert tr.at("actuator.y", t) == pytest.approx(float(_g1g2_step([t], 9.6899e6, 0.1)[0]), rel=2e-3, abs=2e3)
    # below the return-spring pressure P0 = 0.5 MPa the brake gives no torque (eq. 22), above it all of k*p
    p = tr["actuator.y"]
    below = (p > 1e4) & (p < 4.9e5)
    assert below.any() and np.all(tr["brake.tauMax"][below] == 0.0)
    above = p > 5.1e5
    assert np.allclose(tr["brake.tauMax"][above], k * p[above], rtol=1e-9)


def test_friction_curves(sim):
    tr = sim(T + "FrictionCurves")
    s1, s2 = 0.05, 0.15
    assert tr.final("muDry1") == pytest.approx(0.8 * math.sin(1.5344 * math.atan(14.0326 * s1)), rel=1e-9)
    assert tr.final("muDry1") == pytest.approx(0.6455, abs=5e-4)
    assert tr.final("muWet1") == pytest.approx(0.4 * math.sin(2.0192 * math.atan(8.2098 * s1)), rel=1e-9)
    assert tr.final("muIcy1") == pytest.approx(0.2 * math.sin(2.0875 * math.atan(7.201788 * s1)), rel=1e-9)
    assert tr.final("muDry2") == pytest.approx(0.8 * math.sin(1.5344 * math.atan(14.0326 * s2)), rel=1e-9)
    assert tr.final("muIcyNeg") == pytest.approx(-0.2 * math.sin(2.0875 * math.atan(7.201788 * s2)), rel=1e-9)


def test_rolling_radius_eq2(sim):
    """Tyres.Vertical.esduDeflection, the rolling radius of GearWalkBraking (seed 002 eq. 2)."""
    tr = sim(T + "RollingRadius")
    n_static = 0.9 * 5500 * 9.80665
    delta = n_static / (2.4 * (1.0e6 + 0.08 * 1.0e6) * math.sqrt(0.31 * 0.86)) + 0.03 * 0.31
    assert delta == pytest.approx(0.045571, abs=1e-6)
    assert tr.final("delta") == pytest.approx(delta, rel=1e-12)
    assert tr.final("FBack") == pytest.approx(n_static, rel=1e-12)  # the inverse of esduForce
    fhat = 5000 / (1.08e6 * 0.31 * math.sqrt(0.31 * 0.86))
    assert fhat < 0.072  # parabolic branch
    assert tr.final("deltaSmall") == pytest.approx(0.31 * math.sqrt(fhat / 20), rel=1e-12)
    assert tr.final("FSmallBack") == pytest.approx(5000, rel=1e-12)


def test_leg_rejects_negative_stiffness(sim):
    with pytest.raises(SimulationFailed, match="k must be > 0"):
        sim(T + "BadLeg")


def test_touchdown_impact_load(sim):
    tr = sim(T + "TouchdownImpactLoad")
    n_static = 0.9 * 5500 * 9.80665  # 48543 N
    assert tr.at("aircraft.gearLoad", 0.1) == pytest.approx(2.1 * n_static, rel=2e-3)
    assert tr.at("aircraft.gearLoad", 0.05) == pytest.approx((1 + 1.1 * math.sin(math.pi / 4)) * n_static, rel=2e-3)
    assert tr.at("aircraft.gearLoad", 0.3) == pytest.approx(n_static, rel=1e-9)
    assert tr.final("aircraft.v") == pytest.approx(77.0, rel=1e-9)


def test_impact_rejects_factor_below_one(sim):
    with pytest.raises(SimulationFailed, match="impactLoadFactor must be >= 1"):
        sim(T + "BadImpact")


@pytest.fixture(scope="session")
def gearwalk_deceleration(sim):
    # the long run: once per session; 200 Hz output resolves the ~10 Hz torque switching
    return sim("LandingGear.Examples.GearWalkBraking", stop_time=25, dt=0.005)


def test_gearwalk_deceleration_law_stops_in_20s(gearwalk_deceleration):
    tr = gearwalk_deceleration
    assert tr.final("stopTime") == pytest.approx(20.0, rel=0.10)  # seed 002 3.2: "stop completely in 20 s"
    assert tr.final("aircraftSpeed") < 1.0


def test_gearwalk_outputs_physical(gearwalk_deceleration):
    tr = gearwalk_deceleration
    for name in ("stopTime", "axleDisplacement", "axleAcceleration", "brakeTorque", "slip"):
        assert name in tr
    braking = (tr.time > 2) & (tr.time < 15)
    # eq. 13 never gives more than 13000 N.m; with mu_m = 0.25 the torque is the commanded one
    assert tr["brakeTorque"].max() == pytest.approx(13000, rel=2e-3)
    # braking pulls the axle aft: mean deflection = -(mean tyre force)/k, and in the mean (the wheel speed
    # follows the aircraft) the tyre force is the mean brake torque / R
    mean_def = _tmean(tr.time, tr["axleDisplacement"], braking)
    n_static = 0.9 * 5500 * 9.80665  # GearWalkData: 90 % of the 5500 kg share on the wheel
    delta = n_static / (2.4 * (1.0e6 + 0.08 * 1.0e6) * math.sqrt(0.31 * 0.86)) + 0.03 * 0.31  # seed 002 eq. 2
    force = _tmean(tr.time, tr["brakeTorque"], braking) / (0.86 / 2 - delta)
    assert mean_def == pytest.approx(-force / 1.04e6, rel=0.05)
    # slip small and positive while braking (Fig. 6c: around 0.05, well under the 0.15 optimum)
    assert 0.0 < _tmean(tr.time, tr["slip"], braking) < 0.15


def test_gearwalk_deceleration_law_chatters_near_leg_mode(gearwalk_deceleration):
    """Seed 002 Fig. 6(d-f): eq. 13 switches at high frequency and the gear walk grows to about 20 g.

    The sensed airframe deceleration carries the leg force k x / m, so the relay closes a loop around
    the leg mode sqrt(k/m_axle)/(2 pi) = 11.48 Hz; with the valve and line lags the loop oscillates a
    little below it."""
    tr = gearwalk_deceleration
    t, on = tr.time, tr["brakeTorque"] > 6500
    window = (t > 5) & (t < 15)
    cycles = np.sum(on[window][1:] & ~on[window][:-1])  # torque rises
    f_switch = cycles / 10.0
    assert 0.6 * F_N < f_switch < F_N
    # duty cycle near one half: the mean torque is about half of 13000 N.m
    assert 0.4 < _tmean(t, on.astype(float), window) < 0.7
    # the gear walk grows during the stop (Fig. 6f: "increases gradually and ... reaches 20 g")
    early = np.max(np.abs(tr["axleAcceleration"][(t > 2) & (t < 5)]))
    late = np.max(np.abs(tr["axleAcceleration"][(t > 15) & (t < 20)]))
    assert late > 1.2 * early
    assert late == pytest.approx(196.1, rel=0.15)


def test_gearwalk_pbm_wheel_follows_reference(sim):
    """Eq. 14-18 with a_r = 6.3 m/s2 (GearWalkData): the reference falls at a_r, the PBM holds the wheel
    dV_T1/Kc = 0.5 m/s below it, so the wheel decelerates at a_r; a_r is below the peak-friction
    deceleration, so the reference stays under the aircraft speed and the slip rises during the stop
    (Fig. 8c) while staying on the stable side of the dry friction peak (slip 0.117) until 8 s."""
    tr = sim("LandingGear.Examples.GearWalkBraking", stop_time=9, dt=0.01, params={"law": 2})
    t = tr.time
    assert (tr.at("wheelSpeed", 3) - tr.at("wheelSpeed", 8)) / 5 == pytest.approx(6.3, rel=0.02)
    gap = tr["pbm.vRef"] - tr["wheelSpeed"]
    assert _tmean(t, gap, (t > 3) & (t < 8)) == pytest.approx(0.5, abs=0.1)
    track = (t > 2) & (t < 8)
    assert np.all(tr["pbm.vRef"][track] < tr["aircraftSpeed"][track])
    early = _tmean(t, tr["slip"], (t > 2) & (t < 5))
    late = _tmean(t, tr["slip"], (t > 5) & (t < 8))
    assert early < late < 0.117


def test_gearwalk_fuzzy_keeps_wet_wheel_rolling(sim):
    """Seed 002 6.1: the combined law stops on a wet runway. a_r = 6.3 m/s2 (GearWalkData) is far above
    the wet peak-friction deceleration (mu 0.4: about 3.5 m/s2), so the eq. 14 reference runs away from
    the aircraft: with the PBM alone the slip climbs past the wet friction peak (0.12) towards a lock,
    while the fuzzy releases keep pulling the reference back to the wheel (eq. 14) and the slip small.
    This is what bounds the fuzzy gains from below (with Ku = 0.3 V the wet wheel locks, GearWalkData)."""
    model = "LandingGear.Examples.GearWalkBraking"
    fuzzy = sim(model, stop_time=8, dt=0.01, params={"law": 3, "runway": 2})
    pbm = sim(model, stop_time=8, dt=0.01, params={"law": 2, "runway": 2})
    for tr in (fuzzy, pbm):
        assert tr.final("aircraftSpeed") > 50  # neither has stopped: the window is the braked roll
    t = fuzzy.time
    w = (t > 3) & (t < 8)
    assert _tmean(t, fuzzy["slip"], w) < 0.08
    assert np.max(fuzzy["slip"][w]) < 0.1
    gap_fuzzy = _tmean(t, fuzzy["aircraftSpeed"] - fuzzy["pbmFuzzy.vRef"], w)
    assert 0 < gap_fuzzy < 4.0  # the reference stays near the aircraft speed
    tp = pbm.time
    assert pbm.final("slip") > 0.3  # PBM alone: past the peak, on the way to a lock
    assert _tmean(tp, pbm["aircraftSpeed"] - pbm["pbm.vRef"], (tp > 3) & (tp < 8)) > 3 * gap_fuzzy


def _locked_stop_time(mu, aero=True, m_tot=5700.0, v0=77.0, v1=1.0):
    """Closed form of m_tot dv/dt = -(mu*0.9*(m*g - L) + Dr), L, Dr = rho*S*(CL, CD)*v^2/2 (GearWalkData:
    m = 5500 kg, the 200 kg axle in m_tot, S = 17.4 m2, CD 0.08, CL 0.2): a = a0 + k*v^2,
    t = (atan(v0*sqrt(k/a0)) - atan(v1*sqrt(k/a0)))/sqrt(a0*k); (v0 - v1)/a0 without aero."""
    g, m, rho, area, cd, cl, share = 9.80665, 5500.0, 1.225, 17.4, 0.08, 0.2, 0.9
    a0 = mu * share * m * g / m_tot
    if not aero:
        return (v0 - v1) / a0
    k = rho * area * (cd - share * mu * cl) / (2 * m_tot)
    r = math.sqrt(k / a0)
    return (math.atan(v0 * r) - math.atan(v1 * r)) / math.sqrt(a0 * k)


def test_gearwalk_deceleration_law_stops_on_snow(sim):
    """Snow (magic formula 0.19*sin(1.558*atan(26.44*s)), Tyres.Friction): the deceleration law's 13 kN.m
    is more than the tyre can take (0.19*48.5 kN*0.385 m = 3.5 kN.m), the wheel locks and the aircraft is
    braked by the lock friction 0.12995 (Burckhardt snow: 0.1300) from touchdown on (the wheel starts at
    rest). Closed forms: 58.73 s with drag and lift, inside the bracket 41.26 s (peak friction 0.19 from
    t = 0, drag, no axle mass: no tyre force is larger) - 69.67 s (lock friction from the 1 s brake-on,
    no drag). Measured 58.70 s; the former B = 16.67, C = 2 (lock 0.023) left 19 m/s after 120 s
    (closed form 209 s, later than the icy runway's 174 s)."""
    mu_lock = 0.19 * math.sin(1.558 * math.atan(26.44))
    assert mu_lock == pytest.approx(0.12995, abs=1e-5)
    t_lock = _locked_stop_time(mu_lock)
    assert t_lock == pytest.approx(58.73, abs=0.01)
    t_fast = _locked_stop_time(0.19, m_tot=5500.0)
    t_slow = 1.0 + _locked_stop_time(mu_lock, aero=False)
    assert (t_fast, t_slow) == pytest.approx((41.26, 69.67), abs=0.01)
    tr = sim("LandingGear.Examples.GearWalkBraking", stop_time=60, params={"runway": 3})
    assert tr.final("aircraftSpeed") < 1.0
    assert t_fast < tr.final("stopTime") < t_slow
    assert tr.final("slipMean") > 0.99  # locked: the lock friction applies
    # neglected in the closed form: the spin-up of the wheel and the touchdown impact load (first 0.2 s)
    assert tr.final("stopTime") == pytest.approx(t_lock, rel=0.01)


def test_gearwalk_dry_runway_has_no_water(gearwalk_deceleration):
    """waterDepth = 0 (default): Tyres.WetRunway adds no drag and keeps the full grip, exactly."""
    tr = gearwalk_deceleration
    assert np.all(tr["fluidDrag"] == 0.0)
    assert np.all(tr["wheel.gripRatio"] == 1.0)


def test_gearwalk_flooded_runway_drag_and_grip(sim):
    """runway = wet with 12.7 mm of standing water (seed 000 5.14, Tyres.WetRunway): zone-1 drag
    T_F = rho Cd b h v^2/2 on the tyre, and the grip falls towards the aquaplaning speed 9 sqrt(p) kn."""
    h, b, cd, rho = 0.0127, 0.31, 0.75, 1000.0
    tr = sim("LandingGear.Examples.GearWalkBraking", stop_time=3, dt=0.01,
             params={"law": 2, "runway": 2, "waterDepth": h})
    # at touchdown, 77 m/s: 0.5*1000*0.75*0.31*0.0127*77^2 = 8753.4 N
    assert 0.5 * rho * cd * b * h * 77.0**2 == pytest.approx(8753.43, abs=0.01)
    assert tr["fluidDrag"][0] == pytest.approx(8753.43, rel=1e-4)
    v = tr["leg.vAxle"]
    assert np.allclose(tr["fluidDrag"], 0.5 * rho * cd * b * h * v * np.abs(v), rtol=1e-9)
    # the drag acts on the axle with the friction force (eq. 5.25)
    assert np.allclose(tr["wheel.axle.f"], tr["wheel.Fx"] + tr["fluidDrag"], rtol=1e-9, atol=1e-6)
    # aquaplaning speed of a 1.0 MPa (145.04 psi) tyre: 9 sqrt(145.04) kn = 108.39 kn = 55.76 m/s
    v_p = 9 * math.sqrt(1.0e6 / 6894.757293168) * 0.514444444444
    assert v_p == pytest.approx(55.76, abs=0.01)
    x = np.minimum(np.abs(v) / v_p, 1.0)
    assert np.allclose(tr["wheel.gripRatio"], 1 - 0.95 * (1 - (1 - x**2) ** 2), rtol=1e-9)
    assert tr["wheel.gripRatio"][0] == pytest.approx(0.05, rel=1e-9)  # 77 m/s > V_P: residual grip only
    # and spins the wheel up with the friction (seed 000 eq. 5.26): J dw/dt = (Fx + T_F) R + tau_brake
    r = 0.43 - 0.045571106520063  # D/2 - eq. 2 deflection (test_rolling_radius_eq2)
    assert np.allclose(10.0 * tr["wheel.a_w"], (tr["wheel.Fx"] + tr["fluidDrag"]) * r + tr["wheel.flange.tau"],
                       rtol=1e-6, atol=1e-3)


def test_gearwalk_rejects_negative_water_depth(sim):
    with pytest.raises(SimulationFailed, match="waterDepth must be >= 0"):
        sim("LandingGear.Examples.GearWalkBraking", stop_time=0.1, params={"waterDepth": -0.01})


def _brake_loop_phase_crossover(a, kp, kd, td=0.01, wn=2 * math.pi * 40, zeta=0.7, tu=0.02):
    """Lowest frequency [Hz] at which the linearised brake loop reaches -180 degrees: controller
    kp + kd s/(td s + 1) (speed difference -> anti-skid voltage), servo valve (eq. 19), line (eq. 20)
    and the braked wheel, a lag 1/(s + a) in the wheel speed (a = N mu'(s) R^2 / (J v), the tyre's
    slip stiffness); the static gains do not move the phase."""
    f = np.linspace(2.0, 60.0, 58001)
    s = 2j * np.pi * f
    loop = (kp + kd * s / (td * s + 1)) * wn**2 / (s**2 + 2 * zeta * wn * s + wn**2) / (tu * s + 1) / (s + a)
    phase = np.unwrap(np.angle(loop))
    return float(f[np.argmax(phase < -np.pi)])


@pytest.mark.parametrize("kde", [0.01, 0.1])
def test_gearwalk_fuzzy_cycle_at_the_linear_phase_crossover(kde):
    """PBM + fuzzy law, dry runway, Co-Simulation: the brake cycle (the command saturating at zero
    pressure) runs at the frequency where the linearised loop has a phase of -180 degrees (a
    describing-function estimate: saturation adds no phase). Hand estimate at the operating point of
    4-7 s: controller kp = Kc Kp + Ke Ku k = 0.5 + 4.5 k, kd = Kc KD + Kde Ku k = 0.02 + 1.5 Kde k,
    with k = 0.61 the slope of the Table 2 surface at the origin (Gaussian sigma 0.5, exact centroid);
    wheel lag a = N mu'(s) R^2/(J v) with the dry magic formula mu = 0.8 sin(1.5344 atan(14.0326 s))
    (eq. 5a) at the mean slip, load and speed of the run. Kde = 0.01 s2/m (default) against the former
    0.1 s2/m, which saturated e' inside the cycle and ran it faster."""
    from landinggear.run import run

    model = "LandingGear.Examples.GearWalkBraking"
    r = run(model, {"law": "pbmFuzzy", "pbmFuzzy.Kde": kde}, stop_time=7.0, output_interval=5e-4,
            record=["brakePressure", "slip", "wheel.N", "leg.vAxle", "rollingRadius"], interface="cs")
    assert r.status == "ok", r.error
    t = np.asarray(r.time)
    w = (t > 4) & (t < 7)
    p = np.asarray(r.values["brakePressure"])[w]
    spectrum = np.abs(np.fft.rfft((p - p.mean()) * np.hanning(p.size)))
    freqs = np.fft.rfftfreq(p.size, 5e-4)
    f_cycle = float(freqs[1 + np.argmax(spectrum[1:])])
    s0 = float(np.median(np.asarray(r.values["slip"])[w]))
    n_load = float(np.mean(np.asarray(r.values["wheel.N"])[w]))
    v = float(np.mean(np.asarray(r.values["leg.vAxle"])[w]))
    radius = float(np.asarray(r.values["rollingRadius"])[-1])
    b, c, d = 14.0326, 1.5344, 0.8
    mu_slope = d * math.cos(c * math.atan(b * s0)) * c * b / (1 + (b * s0) ** 2)
    a = n_load * mu_slope * radius**2 / (10.0 * v)
    k = 0.61
    f_lin = _brake_loop_phase_crossover(a, 0.5 + 4.5 * k, 0.02 + 1.5 * kde * k)
    assert f_cycle == pytest.approx(f_lin, rel=0.1)
    assert (f_cycle < 27.0) if kde == 0.01 else (f_cycle > 28.0)
