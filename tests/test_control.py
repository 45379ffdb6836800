"""LandingGear.Control against closed forms (models in LandingGear.Tests.Control)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

P = "LandingGear.Tests.Control."


def _switch_times(tr, name):
    """Times at which a Boolean (0/1) trajectory changes value."""
    y = tr[name]
    idx = np.nonzero(np.diff(y) != 0)[0]
    return [float(tr.time[i + 1]) for i in idx]


def test_first_order_step_and_transfer_function(sim):
    tr = sim(P + "FirstOrderStep")
    # 63.2 % of the final value k = 2 at t = T = 0.5 s
    assert tr.at("lag.y", 0.5) == pytest.approx(2.0 * (1.0 - math.exp(-1.0)), rel=1e-4)
    assert tr.at("lag.y", 0.5) / 2.0 == pytest.approx(0.632, abs=1e-3)
    for t in (0.1, 0.25, 1.0, 2.0):
        assert tr.at("lag.y", t) == pytest.approx(2.0 * (1.0 - math.exp(-t / 0.5)), rel=1e-4)
    # b = {2}, a = {0.5, 1} is the same first-order system
    assert np.max(np.abs(tr["tf.y"] - tr["lag.y"])) < 1e-6


def test_second_order_overshoot(sim):
    tr = sim(P + "SecondOrderStep")
    D, w = 0.3, 10.0
    overshoot = math.exp(-math.pi * D / math.sqrt(1 - D * D))
    t_peak = math.pi / (w * math.sqrt(1 - D * D))
    y = tr["pt2.y"]
    i = int(np.argmax(y))
    assert y[i] - 1.0 == pytest.approx(overshoot, rel=2e-3)
    assert tr.time[i] == pytest.approx(t_peak, abs=2e-3)
    assert np.max(np.abs(tr["tf.y"] - y)) < 1e-5
    # closed form of the step response at a few points
    wd = w * math.sqrt(1 - D * D)
    for t in (0.1, 0.5, 1.0):
        exact = 1 - math.exp(-D * w * t) * (math.cos(wd * t) + D / math.sqrt(1 - D * D) * math.sin(wd * t))
        assert tr.at("pt2.y", t) == pytest.approx(exact, abs=1e-5)


@pytest.fixture(scope="module")
def loops(sim):
    return sim(P + "PIDLoops")


def test_p_controller_steady_state_error(loops):
    # plant gain K = 2, kp = 4: y = kp*K/(1 + kp*K) = 8/9
    assert loops.at("plant_p.y", 4.99) == pytest.approx(8.0 / 9.0, rel=1e-4)
    assert loops.at("pid_p.e", 4.99) == pytest.approx(1.0 / 9.0, rel=1e-3)


def test_pi_controller_reaches_setpoint(loops):
    assert loops.at("plant_pi.y", 4.99) == pytest.approx(1.0, abs=1e-4)
    assert loops.final("plant_pi.y") == pytest.approx(0.0, abs=5e-3)


def test_anti_windup_keeps_output_in_limits_and_integral_bounded(loops):
    for name in ("pid_aw", "pid_wind"):
        y = loops[name + ".y"]
        assert y.max() <= 0.4 + 1e-9 and y.min() >= -0.4 - 1e-9
    # plant cannot reach 1 with u <= 0.4 (K = 2): y -> 0.8, e -> 0.2
    assert loops.at("plant_aw.y", 4.99) == pytest.approx(0.8, abs=1e-3)
    # back-calculation equilibrium: I = yMax/kp + e*Ni - e = 0.4 + 0.18 - 0.2 = 0.38
    assert loops.at("pid_aw.I", 4.99) == pytest.approx(0.38, abs=1e-3)
    # without tracking the integral winds up (about e*t/Ti = 0.2*5/0.2 = 5 plus the rise)
    assert loops.at("pid_wind.I", 4.99) > 5.0
    # setpoint drops at t = 5: the anti-windup controller leaves the upper limit at once,
    # the wound-up one stays saturated for more than half a second
    assert loops.at("pid_aw.y", 5.02) < 0.0
    assert loops.at("pid_wind.y", 5.5) == pytest.approx(0.4)


def test_pid_filtered_derivative(sim):
    tr = sim(P + "PIDDerivative")
    for t in (0.005, 0.01, 0.05, 0.2):
        exact = 0.2 * (1.0 - math.exp(-100.0 * t))
        assert tr.at("pid.y", t) == pytest.approx(exact, abs=1e-4)
        assert tr.at("der1.y", t) == pytest.approx(exact, abs=1e-4)


def test_integrator_limits_and_reset(sim):
    tr = sim(P + "IntegratorLimitsReset")
    assert tr.at("itg.y", 0.1) == pytest.approx(0.2, abs=1e-6)
    assert tr["itg.y"].max() <= 0.5 + 1e-6
    assert tr.at("itg.y", 0.9) == pytest.approx(0.5, abs=1e-6)
    # reset at t = 1 to -0.2, then 2 per second, limit again at t = 1.35
    assert tr.at("itg.y", 1.05) == pytest.approx(-0.1, abs=1e-4)
    assert tr.at("itg.y", 1.2) == pytest.approx(0.2, abs=1e-4)
    assert tr.final("itg.y") == pytest.approx(0.5, abs=1e-6)
    for t in (0.25, 0.5, 1.0, 1.3):
        assert tr.at("free.y", t) == pytest.approx((1 - math.cos(2 * math.pi * t)) / (2 * math.pi), abs=1e-5)


def test_hysteresis_switching_points(sim):
    tr = sim(P + "HysteresisSwitching")
    times = _switch_times(tr, "relay.y")
    assert len(times) == 3
    for got, exact in zip(times, (1 / 12, 7 / 12, 13 / 12)):
        assert got == pytest.approx(exact, abs=2e-3)
    assert tr.at("relay.y_real", 0.3) == 3.0 and tr.at("relay.y_real", 0.8) == -1.0


def test_sample_and_hold_values(sim):
    tr = sim(P + "SampleHoldClock")
    assert tr.at("zoh.y", 0.04) == -1.0  # y_start before the first sample
    for t, held in ((0.06, 0.05), (0.12, 0.05), (0.16, 0.15), (0.26, 0.25), (0.44, 0.35)):
        assert tr.at("zoh.y", t) == pytest.approx(held, abs=1e-9)


def test_delay_shift(sim):
    tr = sim(P + "DelayShift")
    t = tr.time
    late = t > 0.35
    exact = np.sin(math.pi * (t[late] - 0.3))
    assert np.max(np.abs(tr["fixedDelay.y"][late] - exact)) < 2e-3
    assert np.max(np.abs(tr["fixedDelay.y"][t < 0.29])) < 1e-9  # u(0) = 0 before the delay has elapsed
    assert tr.at("delayStep.y", 0.49) == 0.0 and tr.at("delayStep.y", 0.51) == 1.0
    # third-order Pade: close to the exact delay for this slow sine after the start transient
    assert np.max(np.abs(tr["pade.y"][t > 1.0] - np.sin(math.pi * (t[t > 1.0] - 0.3)))) < 5e-3


@pytest.mark.parametrize("order", [1, 2])
def test_pade_delay_is_the_closed_form_all_pass(sim, order):
    # Pade delay = all-pass Q(-sT)/Q(sT): gain 1, phase -2*arg(Q(j*w*T)); sine w = pi, T = 0.3
    tr = sim(P + "DelayShift", params={"pade.n": order})
    wT = math.pi * 0.3
    q = complex(1.0, wT / 2) if order == 1 else complex(1.0 - wT**2 / 12, wT / 2)
    phase = -2.0 * math.atan2(q.imag, q.real)
    t = tr.time
    late = t > 1.5  # start transient decayed
    exact = np.sin(math.pi * t[late] + phase)
    assert np.max(np.abs(tr["pade.y"][late] - exact)) < 2e-3
    # and the order-1 phase error against the true delay is visible (0.059 rad)
    if order == 1:
        assert np.max(np.abs(tr["pade.y"][late] - np.sin(math.pi * (t[late] - 0.3)))) > 0.05


def test_static_blocks_and_sources(sim):
    tr = sim(P + "StaticBlocks")
    for t in (0.25, 0.75, 1.5):
        r = 2 * t
        assert tr.at("gain.y", t) == pytest.approx(3 * r)
        assert tr.at("add.y", t) == pytest.approx(r - 2)
        assert tr.at("sum3.y", t) == pytest.approx(r + 2 + 3 * r)
        assert tr.at("prod.y", t) == pytest.approx(r * r, rel=1e-3)
        assert tr.at("fb.y", t) == pytest.approx(r - 1)
        assert tr.at("lim.y", t) == pytest.approx(min(max(r - 1, -1), 2))
        e = r - 1
        assert tr.at("dz.y", t) == pytest.approx(e - 0.5 if e > 0.5 else (e + 0.5 if e < -0.5 else 0.0))
        assert tr.at("sw.y", t) == pytest.approx(r if r > 1 else -r)
        assert tr.at("sine.y", t) == pytest.approx(1 + (2 * math.sin(math.pi / 2 * (t - 0.5) + 0.5) if t >= 0.5 else 0),
                                                   abs=1e-6)
        assert tr.at("clock.y", t) == pytest.approx(10 + max(0.0, t - 1))
    # TimeTable {{0,0},{1,2},{3,-2}}; Table1D {{0,1},{2,5},{4,5}} on r
    assert tr.at("tt.y", 0.5) == pytest.approx(1.0)
    assert tr.at("tt.y", 1.5) == pytest.approx(1.0)
    assert tr.at("tt.y", 2.0) == pytest.approx(0.0, abs=1e-9)
    assert tr.at("tab.y", 0.25) == pytest.approx(2.0)
    assert tr.at("tab.y", 1.5) == pytest.approx(5.0)


def test_logic_blocks_touchdown_delay(sim):
    tr = sim(P + "LogicBlocks")
    on = _switch_times(tr, "reaction.y")
    assert len(on) == 1 and on[0] == pytest.approx(1.5, abs=2e-3)
    assert tr.at("timer.y", 0.4) == 0.0
    assert tr.at("timer.y", 2.0) == pytest.approx(1.5, abs=1e-6)
    assert tr.at("notTd.y", 0.4) == 1.0 and tr.at("notTd.y", 0.6) == 0.0
    assert tr.at("and1.y", 1.4) == 0.0 and tr.at("and1.y", 1.6) == 1.0
    assert tr.at("or1.y", 0.4) == 1.0 and tr.at("or1.y", 1.0) == 0.0 and tr.at("or1.y", 2.0) == 1.0
    assert _switch_times(tr, "later.y")[0] == pytest.approx(2.0, abs=2e-3)
    assert _switch_times(tr, "early.y")[0] == pytest.approx(1.0, abs=2e-3)


@pytest.mark.parametrize("model, params, needle", [
    ("PIDLoops", {"pid_pi.Ti": 0.0}, "pid_pi: Ti must be > 0, got 0"),
    ("PIDLoops", {"pid_aw.Ti": -1.0}, "pid_aw: Ti must be > 0, got -1"),
    ("FirstOrderStep", {"lag.T": -0.5}, "lag: T must be > 0, got -0.5"),
    ("PIDDerivative", {"der1.T": 0.0}, "der1: T must be > 0, got 0"),
    ("SecondOrderStep", {"pt2.w": 0.0}, "pt2: w must be > 0, got 0"),
    ("SampleHoldClock", {"zoh.samplePeriod": 0.0}, "zoh: samplePeriod must be > 0, got 0"),
])
def test_bad_parameters_fail_at_initialisation(sim, model, params, needle):
    with pytest.raises(SimulationFailed) as err:
        sim(P + model, params=params)
    assert needle in str(err.value)
