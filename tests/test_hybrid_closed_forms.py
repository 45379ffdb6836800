"""Closed forms that decide the conformance disagreements of the hybrid test models
(`landinggear conform`, python/landinggear/data/conform_explained.toml).

- Tests.Hybrid.HysteresisRelay: the switch times follow from the two exponentials; 40 switches
  in 2000 s. (Model Exchange gave 41 at fmpy's default tolerance 1e-5: its phase drifts by about
  1 s a cycle, an accuracy matter the experiment's Tolerance=1e-8 settles.)
- Tests.Hybrid.StickSlip: stuck and sliding phases in closed form; while sliding backwards
  (v < vBelt) the friction force is +Fc. The ME FMU keeps the relation ``vrel > 0`` true after a
  break-away (its indicator sat at exactly 0 while stuck), so the mass slides with -Fc until the
  next output point: the result depends on the output interval (final v -0.227 instead of
  -0.1448 with a 0.01 s interval).
- Tests.Hybrid.BouncingBall: ``falling = v < 0`` is true during the first fall; the CS FMU keeps it
  false until the apex after the first bounce (v(0) = 0 puts its indicator at exactly 0 at the
  start, and the CS integrator never re-evaluates it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

from landinggear.simulate import simulate  # noqa: E402

PKG = "LandingGear.Tests.Hybrid"


@pytest.fixture(scope="module")
def fmus(fmu_of):
    return {m: fmu_of(f"{PKG}.{m}") for m in ("HysteresisRelay", "StickSlip", "BouncingBall")}


def _changes(t, v):
    t, v = np.asarray(t, float), np.asarray(v, float)
    return [float(t[i + 1]) for i in np.nonzero(np.diff(v) != 0)[0]]


# ---- HysteresisRelay --------------------------------------------------------------------------
C, G, QHEAT, TAMB, TLOW, THIGH, T0 = 1000.0, 10.0, 500.0, 280.0, 290.0, 300.0, 285.0


def relay_switch_times(stop=2000.0):
    """Heating towards Tss = Tamb + Qheat/G, cooling towards Tamb, both with C/G = 100 s."""
    tau, tss = C / G, TAMB + QHEAT / G
    heat_first = tau * math.log((tss - T0) / (tss - THIGH))  # 285 K -> 300 K: 40.5465 s
    cool = tau * math.log((THIGH - TAMB) / (TLOW - TAMB))  # 300 K -> 290 K: 69.3147 s
    heat = tau * math.log((tss - TLOW) / (tss - THIGH))  # 290 K -> 300 K: 28.7682 s
    times, t, heating = [], heat_first, False
    while t <= stop:
        times.append(t)
        t += heat if heating else cool
        heating = not heating
    return times


def test_relay_closed_form_numbers():
    ts = relay_switch_times()
    assert len(ts) == 40
    assert ts[0] == pytest.approx(100 * math.log(1.5), rel=1e-12)  # 40.5465 s
    assert ts[-1] == pytest.approx(1973.437, abs=1e-3)
    nxt = ts[-1] + 100 * math.log(40 / 30)
    assert nxt > 2000  # the 41st switch would come at 2002.2 s


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_relay_switch_times_fmu(fmus, fmi_type):
    exact = relay_switch_times()
    # the experiment's tolerance (1e-8); CS on a 0.5 s grid: each change lies in the step after it
    r = simulate_fmu(str(fmus["HysteresisRelay"]), fmi_type=fmi_type, output_interval=0.5,
                     output=["T", "switches"])
    got = _changes(r["time"], r["switches"])
    assert int(r["switches"][-1]) == 40
    assert len(got) == 40
    if fmi_type == "ModelExchange":  # (the phase error grows with the cycles: 4e-3 s at the end)
        assert max(abs(a - b) for a, b in zip(got, exact)) < 1e-2
    else:
        assert all(0 <= g - e <= 0.5 + 1e-9 for g, e in zip(got, exact))


def test_relay_switch_times_rumoca():
    tr = simulate(f"{PKG}.HysteresisRelay")
    got = _changes(tr.time, tr["switches"])
    assert tr.final("switches") == 40
    assert max(abs(a - b) for a, b in zip(got, relay_switch_times())) < 1e-3


# ---- StickSlip --------------------------------------------------------------------------------
M, K, VBELT, FS, FC = 1.0, 100.0, 0.2, 10.0, 6.0
W = math.sqrt(K / M)
X_BREAK = FS / K  # 0.1 m
X_EQ = FC / K  # 0.06 m: the centre of the backward slide (friction +Fc)
# sliding from x = 0.1, v = vBelt: v = vBelt cos(wt) - w (X_BREAK - X_EQ) sin(wt) returns to vBelt at
T_SLIDE = (2 * math.pi - 2 * math.atan2(W * (X_BREAK - X_EQ), VBELT)) / W  # 0.40689 s
X_STICK = X_EQ + (X_BREAK - X_EQ) * math.cos(W * T_SLIDE) + VBELT / W * math.sin(W * T_SLIDE)  # 0.02 m
T_STUCK = (X_BREAK - X_STICK) / VBELT  # 0.4 s
T_FIRST = X_BREAK / VBELT  # 0.5 s


def stick_slip(t):
    """(x, v, stuck) of the closed form at time t."""
    if t <= T_FIRST:
        return VBELT * t, VBELT, True
    tau = (t - T_FIRST) % (T_SLIDE + T_STUCK)
    if tau < T_SLIDE:
        x = X_EQ + (X_BREAK - X_EQ) * math.cos(W * tau) + VBELT / W * math.sin(W * tau)
        v = -W * (X_BREAK - X_EQ) * math.sin(W * tau) + VBELT * math.cos(W * tau)
        return x, v, False
    return X_STICK + VBELT * (tau - T_SLIDE), VBELT, True


def stick_slip_mode_times(stop=3.0):
    out, t, stuck = [], T_FIRST, True
    while t <= stop:
        out.append(t)
        t += T_SLIDE if stuck else T_STUCK
        stuck = not stuck
    return out


def test_stick_slip_closed_form_numbers():
    assert X_STICK == pytest.approx(0.02, abs=1e-12)
    assert T_SLIDE == pytest.approx(0.406889, abs=1e-6)
    assert stick_slip_mode_times() == pytest.approx(
        [0.5, 0.906889, 1.306889, 1.713778, 2.113778, 2.520667, 2.920667], abs=1e-6)
    assert stick_slip(3.0)[1] == pytest.approx(-0.144785, abs=1e-6)


def _check_stick_slip(t, x, v, f, stuck, where, t_tol=2e-4, v_tol=1e-3):
    exact = stick_slip_mode_times()
    got = _changes(t, stuck)
    assert len(got) == len(exact), f"{where}: {len(got)} mode changes, closed form {len(exact)}"
    assert max(abs(a - b) for a, b in zip(got, exact)) < t_tol, f"{where}: mode change times {got}"
    # the friction force while sliding backwards (v < vBelt) is +Fc at every output point
    sliding = (~np.asarray(stuck, bool)) & (np.asarray(v) < VBELT - 1e-6)
    assert sliding.sum() > 20
    wrong = np.asarray(t)[sliding & (np.asarray(f) != FC)]
    assert len(wrong) == 0, f"{where}: friction force -Fc while sliding backwards at t = {wrong[:5]}"
    xe, ve, _ = stick_slip(3.0)
    assert v[-1] == pytest.approx(ve, abs=v_tol), f"{where}: v(3) = {v[-1]:.4f}, closed form {ve:.4f}"
    assert x[-1] == pytest.approx(xe, abs=1e-4)


# At fmpy's default tolerance 1e-5 the mode changes follow the closed form up to CVODE's global
# error: x at each re-stick is off by about 2.6e-5 m, which moves the next break-away (k x = Fs at
# belt speed) by 2.6e-5/vBelt = 1.3e-4 s, so by the third cycle the mode times are 3.9e-4 s late
# (measured: 1.30702, 2.11404, 2.92105 s against 1.30689, 2.11378, 2.92067 s). The times are then
# checked to 1e-3 s there; the friction sign while sliding is checked exactly at every tolerance (the
# defect this test was written for gave -Fc after a break-away and v(3) = -0.2007 against -0.1448).
@pytest.mark.parametrize("rtol, interval, t_tol, v_tol", [
    (1e-9, 0.01, 2e-4, 1e-3),
    (1e-5, 0.005, 1e-3, 3e-3),  # fmpy's defaults: was v(3) = -0.2007 (friction -Fc after a break-away)
    (1e-8, 0.01, 2e-4, 1e-3),  # was v(3) = -0.2270 before relations were re-evaluated at events
])
def test_stick_slip_phases_fmu_me(fmus, rtol, interval, t_tol, v_tol):
    """The defect showed when the located stick event left v exactly at vBelt (the indicator sat at
    0 and the relation memory was stale at the next break-away)."""
    r = simulate_fmu(str(fmus["StickSlip"]), fmi_type="ModelExchange", relative_tolerance=rtol,
                     output_interval=interval, output=["x", "v", "f", "stuck"])
    _check_stick_slip(r["time"], r["x"], r["v"], r["f"], r["stuck"], f"ME, rtol {rtol}, interval {interval}",
                      t_tol, v_tol)


@pytest.mark.parametrize("interval", [0.005, 0.01])
def test_stick_slip_phases_fmu_cs(fmus, interval):
    r = simulate_fmu(str(fmus["StickSlip"]), fmi_type="CoSimulation", relative_tolerance=1e-8,
                     output_interval=interval, output=["x", "v", "f", "stuck"])
    exact = stick_slip_mode_times()
    got = _changes(r["time"], r["stuck"])
    # CS shows a mode change at the first output point after it
    assert len(got) == len(exact) and all(0 <= g - e <= interval + 1e-9 for g, e in zip(got, exact))
    sliding = (~np.asarray(r["stuck"], bool)) & (np.asarray(r["v"]) < VBELT - 1e-6)
    assert sliding.sum() > 20 and np.all(np.asarray(r["f"])[sliding] == FC)
    xe, ve, _ = stick_slip(3.0)
    assert r["v"][-1] == pytest.approx(ve, abs=1e-3)
    assert r["x"][-1] == pytest.approx(xe, abs=1e-4)


def test_stick_slip_phases_rumoca():
    tr = simulate(f"{PKG}.StickSlip", rtol=1e-9, atol=1e-10)
    _check_stick_slip(tr.time, tr["x"], tr["v"], tr["f"], tr["stuck"], "rumoca")


# ---- BouncingBall -----------------------------------------------------------------------------
T1 = math.sqrt(2 * 1.0 / 9.81)  # first impact, 0.45152 s
V1 = 9.81 * T1
T_APEX = T1 + 0.8 * V1 / 9.81  # top of the first rebound, 0.81274 s


def _check_falling(t, falling, where):
    t, falling = np.asarray(t), np.asarray(falling, bool)
    fall = (t > 0.01) & (t < T1 - 0.01)
    rise = (t > T1 + 0.01) & (t < T_APEX - 0.01)
    assert fall.sum() > 50 and rise.sum() > 50
    assert falling[fall].all(), f"{where}: falling is false during the first fall at t = {t[fall & ~falling][:3]}"
    assert not falling[rise].any(), f"{where}: falling is true while rising"


@pytest.mark.parametrize("fmi_type", [
    "ModelExchange",
    "CoSimulation",
])
def test_bouncing_ball_falling_flag_fmu(fmus, fmi_type):
    r = simulate_fmu(str(fmus["BouncingBall"]), fmi_type=fmi_type, relative_tolerance=1e-8,
                     output=["v", "falling"])
    _check_falling(r["time"], r["falling"], fmi_type)


def test_bouncing_ball_falling_flag_rumoca():
    tr = simulate(f"{PKG}.BouncingBall", rtol=1e-9, atol=1e-10)
    _check_falling(tr.time, tr["falling"], "rumoca")


# ---- a state that starts on its limit (Controllers.BrakingLaws PBM: VI(0) = Vmax) -------------
LIMIT_MODEL = """
model StartOnLimit "V starts on its upper limit; from tOn the rate pushes it up, the limit holds it"
  parameter Real Vmax = 10;
  parameter Real tOn = 1;
  parameter Real K1 = 40;
  Real V(start = Vmax, fixed = true);
  Boolean active = time >= tOn;
equation
  der(V) = if not active then 0 elseif V >= Vmax and K1 > 0 then 0 else K1;
end StartOnLimit;
"""


@pytest.fixture(scope="module")
def limit_fmu(fmu_of):
    return fmu_of("StartOnLimit", source=LIMIT_MODEL), fmu_of.write("StartOnLimit", LIMIT_MODEL)


@pytest.mark.parametrize("fmi_type", [
    "ModelExchange",
    "CoSimulation",
])
def test_state_starting_on_its_limit_stays_there_fmu(limit_fmu, fmi_type):
    """Closed form: V = Vmax throughout (10 >= 10 holds the limit). GearWalkBraking's PBM
    integrator VI starts at Vmax like this: in CS it ran up to 50 V after the brake-on event and
    held the brake off for 3 s longer than rumoca (law = pbm and pbmFuzzy)."""
    r = simulate_fmu(str(limit_fmu[0]), fmi_type=fmi_type, stop_time=2.0, output_interval=0.01,
                     relative_tolerance=1e-8, output=["V"])
    assert np.max(np.abs(r["V"] - 10.0)) < 1e-9, f"{fmi_type}: V reaches {np.max(r['V']):.4g}"


def test_state_starting_on_its_limit_stays_there_rumoca(limit_fmu):
    tr = simulate("StartOnLimit", file=limit_fmu[1], stop_time=2.0, dt=0.01)
    assert np.max(np.abs(tr["V"] - 10.0)) < 1e-9


# ---- a contact relation on its boundary at the start (Hydraulic.Components.SingleActingActuator F_stop) -----
STOP_MODEL = """
model StopAtStart "A piston pushed by its preload into an elastic stop it touches at t = 0"
  parameter Real m = 0.1;
  parameter Real c = 1e8;
  parameter Real d = 1e3;
  parameter Real F = 500;
  Real x(start = 0, fixed = true);
  Real v(start = 0, fixed = true);
  Real F_stop = if x < 0 then max(0, -c*x - d*v) else 0;
equation
  der(x) = v;
  m*der(v) = -F + F_stop;
end StopAtStart;
"""
ZETA = 1e3 / (2 * math.sqrt(1e8 * 0.1))  # 0.1581
X_MIN = -5e-6 * (1 + math.exp(-ZETA * math.pi / math.sqrt(1 - ZETA**2)))  # -8.023e-6 m, then -F/c


@pytest.fixture(scope="module")
def stop_fmu(fmu_of):
    return fmu_of("StopAtStart", source=STOP_MODEL), fmu_of.write("StopAtStart", STOP_MODEL)


def _check_stop(x, where):
    assert min(x) == pytest.approx(X_MIN, rel=2e-3), f"{where}: lowest x {min(x):.4g} m, closed form {X_MIN:.4g}"
    assert x[-1] == pytest.approx(-5e-6, rel=1e-3)


@pytest.mark.parametrize("fmi_type", [
    "ModelExchange",
    "CoSimulation",
])
def test_stop_touched_at_the_start_fmu(stop_fmu, fmi_type):
    """Closed form: the mass-spring-damper on the stop (omega = 31623 rad/s, zeta = 0.158) dips to
    -5e-6 (1 + exp(-zeta pi / sqrt(1 - zeta^2))) = -8.02e-6 m and settles at -F/c = -5e-6 m.
    Hydraulic.Components.SingleActingActuator's end stop starts like this (x(0) = 0): ServoActuator's piston
    starts 58 us late in both FMUs and meets the wall late (actuator.v 0.064 against 0.037 m/s at
    0.051 s)."""
    r = simulate_fmu(str(stop_fmu[0]), fmi_type=fmi_type, stop_time=0.01, output_interval=1e-4,
                     relative_tolerance=1e-8, output=["x"])
    _check_stop(r["x"], fmi_type)


def test_stop_touched_at_the_start_rumoca(stop_fmu):
    tr = simulate("StopAtStart", file=stop_fmu[1], stop_time=0.01, dt=1e-4, rtol=1e-8, atol=1e-12)
    _check_stop(tr["x"], "rumoca")
