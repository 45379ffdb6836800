"""Massless friction elements (Translational.CoulombFriction, Rotational.BearingFriction,
Rotational.Clutch) against closed-form stick/slip results and the energy balance."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Translational."
R = "LandingGear.Tests.Rotational."


def test_clutch_sticks_below_breakaway(sim):
    # J1 = 0.4, J2 = 0.1, T = 20: transmitted 0.2*T = 4 N.m < tau_static = 8: a = T/(J1+J2) = 40
    tr = sim(R + "ClutchTwoInertias")
    assert tr.final("J1.w") == pytest.approx(40 * 0.5, rel=1e-6)
    assert tr.final("J2.w") == pytest.approx(40 * 0.5, rel=1e-6)
    assert tr.final("clutch.stuck") == 1.0
    assert tr.final("clutch.tau") == pytest.approx(-4.0, rel=1e-6)  # torque on J2 is +4 N.m
    assert tr.final("Q_heat") == pytest.approx(0.0, abs=1e-9)
    assert np.all(tr["clutch.stuck"] > 0.5)


def test_clutch_slips_above_breakaway(sim):
    # T = 60: a1 = (60 - 6)/0.4 = 135, a2 = 6/0.1 = 60, heat = 6*(135-60)*t^2/2
    tr = sim(R + "ClutchTwoInertias", params={"T": 60.0})
    t = 0.5
    assert tr.final("J1.w") == pytest.approx(135 * t, rel=1e-6)
    assert tr.final("J2.w") == pytest.approx(60 * t, rel=1e-6)
    assert tr.final("clutch.tau") == pytest.approx(-6.0, rel=1e-9)
    assert tr.final("Q_heat") == pytest.approx(6 * 75 * t**2 / 2, rel=1e-6)
    # energy balance: drive work = kinetic energy + heat through the heat port
    assert tr.final("W_drive") == pytest.approx(tr.final("E_kin") + tr.final("Q_heat"), rel=1e-6)
    # breaks away at the start (t = 0, or the start-up check at 1e-9 s) and never sticks again
    st = tr["clutch.stuck"] > 0.5
    assert not st[np.asarray(tr.time) > 1e-9].any()
    assert np.count_nonzero(np.diff(st.astype(int))) <= 1


def test_clutch_mu_table(sim):
    # mu = 0.3 - 0.001|w_rel|: du/dt = 75 + 0.25 u, u = w1 - w2 = 300 (exp(t/4) - 1)
    tr = sim(R + "ClutchMuTable")
    u = tr.final("J1.w") - tr.final("J2.w")
    assert u == pytest.approx(300 * (math.exp(0.125) - 1), rel=1e-4)   # 39.944 (37.5 if constant)
    assert tr.final("clutch.mu_used") == pytest.approx(0.3 - 0.001 * u, rel=1e-6)
    assert tr.final("W_drive") == pytest.approx(tr.final("E_kin") + tr.final("Q_heat"), rel=1e-5)


def _mode_intervals(t, stuck):
    ch = np.where(np.diff(stuck.astype(int)) != 0)[0]
    tc = t[ch + 1]
    stuck_d = [b - a for a, b, s in zip(tc[:-1], tc[1:], stuck[ch[:-1] + 1]) if s]
    slip_d = [b - a for a, b, s in zip(tc[:-1], tc[1:], stuck[ch[:-1] + 1]) if not s]
    return np.array(stuck_d), np.array(slip_d)


def test_bearing_stick_slip_cycle(sim):
    tr = sim(R + "BearingStickSlip")
    c, J, w0, tc, ts = 100.0, 0.1, 1.0, 3.0, 5.0
    omega = math.sqrt(c / J)
    t_stuck = 2 * (ts - tc) / (c * w0)                                     # 0.040 s
    t_slip = (2 * math.pi - 2 * math.atan((ts - tc) * omega / (c * w0))) / omega  # 0.163 s
    stuck = tr["bearing.stuck"] > 0.5
    d_stuck, d_slip = _mode_intervals(tr.time, stuck)
    assert len(d_stuck) >= 7 and len(d_slip) >= 7
    assert np.allclose(d_stuck, t_stuck, rtol=0.03)
    assert np.allclose(d_slip, t_slip, rtol=0.01)
    # no chattering: two mode changes per cycle, bounded by the cycle count
    n = tr.final("nModeChanges")
    cycles = 2.0 / (t_stuck + t_slip)
    assert 2 * math.floor(cycles) - 1 <= n <= 2 * math.ceil(cycles) + 1
    # torques: Coulomb while sliding, holding torque within tau_static while stuck
    tau = tr["bearing.tau"]
    assert np.allclose(tau[~stuck], tc, rtol=1e-9)
    assert np.max(np.abs(tau[stuck])) <= ts * (1 + 1e-6)
    # energy: drive work = kinetic + spring energy + heat through the heat port
    assert tr.final("W_drive") == pytest.approx(tr.final("E_stored") + tr.final("Q_heat"), rel=1e-4)
    # heat = friction work: tau_coulomb * sliding angle (the body only turns forward)
    assert np.min(tr["body.w"]) > -1e-9
    assert tr.final("Q_heat") == pytest.approx(tc * tr.final("body.phi"), rel=1e-4)
    assert np.max(np.abs(tr["body.w"][stuck])) < 1e-9   # no creep while stuck


def test_bearing_reversal_matches_body_with_friction(sim):
    tr = sim(R + "BearingReversal")
    w, w_ref = tr["rotor.w"], tr["reference.w"]
    assert np.max(w) > 0.5 and np.min(w) < -0.5                     # slides both ways
    assert np.max(np.abs(w - w_ref)) < 1e-3 * np.max(np.abs(w_ref))  # same motion as the body model
    stuck = tr["bearing.stuck"] > 0.5
    drive = 0.5 + 7 * np.sin(2 * tr.time)
    tau = tr["bearing.tau"]
    assert np.allclose(tau[stuck], drive[stuck], atol=1e-6)          # holds the drive torque ...
    assert np.max(np.abs(tau[stuck])) <= 6 + 1e-6                    # ... within tau_static
    sliding = ~stuck & (np.abs(tr["bearing.w_rel"]) > 1e-6)
    assert np.allclose(np.abs(tau[sliding]), 3.0, rtol=1e-9)
    # no chattering: period pi s, at most 4 changes per period over 6 s (drive period pi)
    n = tr.final("nModeChanges")
    assert 4 <= n <= 4 * math.ceil(6 / math.pi)


@pytest.mark.parametrize("s2_start", [0.0, 0.3])
def test_coulomb_friction_sticks_below_breakaway(sim, s2_start):
    # m1 = 2, m2 = 1, F = 30: transmitted F/3 = 10 N < 12: a = 10 m/s2 (an initial offset of the
    # flanges changes nothing)
    tr = sim(T + "CoulombTwoMasses", params={"s2_start": s2_start})
    assert np.all(tr["friction.stuck"] > 0.5)
    assert tr.final("m1.v") == pytest.approx(10 * 0.5, rel=1e-6)
    assert tr.final("m2.v") == pytest.approx(10 * 0.5, rel=1e-6)
    assert tr.final("friction.f") == pytest.approx(-10.0, rel=1e-6)
    assert np.max(np.abs(tr["friction.v_rel"])) < 1e-9


def test_coulomb_friction_slips_above_breakaway(sim):
    # F = 60: a1 = (60-10)/2 = 25, a2 = 10, heat 10*15*t^2/2
    tr = sim(T + "CoulombTwoMasses", params={"F": 60.0})
    t = 0.5
    assert tr.final("m1.v") == pytest.approx(25 * t, rel=1e-6)
    assert tr.final("m2.v") == pytest.approx(10 * t, rel=1e-6)
    assert tr.final("Q_heat") == pytest.approx(10 * 15 * t**2 / 2, rel=1e-6)
    assert tr.final("W_drive") == pytest.approx(tr.final("E_kin") + tr.final("Q_heat"), rel=1e-6)


def test_coulomb_friction_normal_force_input(sim):
    # fN = 100 N, mu 0.3/0.4: break-away at 10 t = 40 -> t = 4 s; v(6) = 20 m/s, s(6) = 50/3 m
    tr = sim(T + "CoulombNormalForce")
    stuck = tr["friction.stuck"] > 0.5
    t_break = tr.time[np.argmin(stuck)]
    assert t_break == pytest.approx(4.0, abs=0.011)
    assert tr.final("body.v") == pytest.approx(20.0, rel=1e-3)
    assert tr.final("body.s") == pytest.approx(50 / 3, rel=1e-3)
    assert tr.final("friction.f") == pytest.approx(30.0, rel=1e-9)
    assert np.max(np.abs(tr["body.v"][stuck])) < 1e-9   # no creep while stuck


@pytest.mark.parametrize("model, message", [
    (T + "BadCoulombFriction", "friction: F_static must be >= F_coulomb, got F_static=5"),
    (R + "BadClutch", "clutch: mu_static must be >= mu_coulomb"),
])
def test_friction_bad_parameters(sim, model, message):
    with pytest.raises(SimulationFailed, match=message):
        sim(model)


@pytest.mark.parametrize("phi2_start", [0.0, 0.5])
def test_clutch_engagement_locks_at_common_speed(sim, phi2_start):
    # T = 0, J2 starts at 10 rad/s: slides from the start, relative deceleration 6*(1/0.4 + 1/0.1)
    # = 75 rad/s2, locks at t = 10/75 s at 0.1*10/0.5 = 2 rad/s; heat = 5 - 1 = 4 J
    tr = sim(R + "ClutchTwoInertias", params={"T": 0.0, "w2_start": 10.0, "phi2_start": phi2_start})
    stuck = tr["clutch.stuck"] > 0.5
    assert not stuck[0] and stuck[-1]
    assert np.count_nonzero(np.diff(stuck.astype(int))) == 1          # locks once, stays locked
    assert tr.time[np.argmax(stuck)] == pytest.approx(10 / 75, abs=1e-6)
    assert tr.final("J1.w") == pytest.approx(2.0, rel=1e-6)
    assert tr.final("J2.w") == pytest.approx(2.0, rel=1e-6)
    assert tr.final("Q_heat") == pytest.approx(4.0, rel=1e-6)
    assert abs(tr.final("clutch.tau")) < 1e-6                         # nothing to transmit
