"""Translational and rotational components against closed-form results (hand-worked numbers)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Translational."
R = "LandingGear.Tests.Rotational."


def _period_from_upcrossings(t, x):
    idx = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
    tc = [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in idx]
    return float(np.mean(np.diff(tc)))


def test_mass_spring_period(sim):
    tr = sim(T + "MassSpring")
    period = _period_from_upcrossings(tr.time, tr["mass.s"])
    expected = 2 * math.pi * math.sqrt(10 / 1e4)  # 0.19869 s
    assert period == pytest.approx(expected, rel=2e-3)
    # energy is conserved: amplitude stays 10 mm
    assert np.max(np.abs(tr["mass.s"])) == pytest.approx(0.01, rel=1e-3)


def test_damper_dissipates_initial_kinetic_energy(sim):
    tr = sim(T + "DamperEnergy")
    assert tr.final("E_diss") == pytest.approx(0.5 * 5 * 2**2, rel=1e-3)  # 10 J
    assert tr.final("mass.s") == pytest.approx(5 * 2 / 50, rel=1e-3)  # m*v0/d = 0.2 m
    assert np.all(tr["damper.lossPower"] >= -1e-9)


def test_friction_stays_stuck_below_static_threshold(sim):
    tr = sim(T + "Friction", params={"F": 11.0})
    assert np.max(np.abs(tr["body.v"])) < 1e-9
    assert tr.final("body.f_fric") == pytest.approx(-11.0, rel=1e-6)


def test_friction_breaks_away_above_static_threshold(sim):
    tr = sim(T + "Friction", params={"F": 20.0})
    # a = (F - F_coulomb)/m = (20 - 10)/2 = 5 m/s2, from t = 0
    assert tr.final("body.a") == pytest.approx(5.0, rel=1e-6)
    assert tr.final("body.v") == pytest.approx(5.0, rel=1e-3)
    assert tr.final("body.f_fric") == pytest.approx(-10.0, rel=1e-6)


def test_friction_stick_slip_cycle(sim):
    tr = sim(T + "FrictionStickSlip")
    stuck = tr["body.stuck"] > 0.5
    v, ff = tr["body.v"], tr["body.f_fric"]
    assert stuck.any() and (~stuck).any()
    assert np.max(np.abs(v[stuck])) < 1e-6               # no creep while stuck
    assert np.max(np.abs(ff[stuck])) <= 10.0 + 1e-6      # holding force below F_static
    assert np.allclose(np.abs(ff[~stuck & (np.abs(v) > 1e-3)]), 8.0)  # Coulomb while sliding
    assert np.min(v) > -1e-6                             # force 4 + 11 sin: never slides backward
    # the mass sticks at least twice after sliding (three slip phases in 8 s)
    starts = np.sum(np.diff(stuck.astype(int)) == -1)
    assert starts >= 3
    assert tr.final("E_fric") > 0


def test_elastogap_carries_weight(sim):
    tr = sim(T + "Gap")
    assert tr.final("gap.f") == pytest.approx(-98.1, rel=1e-4)
    assert tr.final("mass.s") == pytest.approx(0.1 - 98.1 / 1e5, abs=1e-6)
    open_gap = tr["gap.s_rel"] > 0.1
    assert np.all(tr["gap.f"][open_gap] == 0.0)
    assert np.max(tr["gap.f"]) <= 0.0  # never pulls


def test_mass_with_stops(sim):
    tr = sim(T + "Stops")
    assert tr.final("body.s") == pytest.approx(0.1 + 1000 / 1e6, abs=1e-6)


def test_bad_mass_fails_with_name_and_value(sim):
    with pytest.raises(SimulationFailed, match=r"mass: m must be > 0, got -1"):
        sim(T + "BadMass")


def test_inertia_spin_down(sim):
    tr = sim(R + "SpinDown")
    assert tr.final("speed.w") == pytest.approx(10 - 4 / 2 * 2, rel=1e-6)  # 6 rad/s
    assert tr.final("angle.phi") == pytest.approx(10 * 2 - 0.5 * 2 * 2**2, rel=1e-6)  # 16 rad


def test_gear_ratio_torque_and_speed(sim):
    tr = sim(R + "Gear")
    assert tr.final("load.w") == pytest.approx(100 / 4, rel=1e-4)
    assert tr.final("torqueIn.tau") == pytest.approx(8 / 4, rel=1e-4)
    assert tr.final("powerOut.power") == pytest.approx(8 * 25, rel=1e-4)


@pytest.mark.parametrize("tau,accel", [(5.0, 0.0), (7.0, (7 - 3) / 0.5)])
def test_bearing_friction_threshold(sim, tau, accel):
    tr = sim(R + "Friction", params={"tau": tau})
    assert tr.final("body.w") == pytest.approx(accel * 1.0, abs=1e-6, rel=1e-3)


def test_rolling_wheel(sim):
    tr = sim(R + "RollingWheel")
    # a = tau*R/(J + m*R^2)... on the mass: (30/2.5)*0.5 = 6 m/s2
    assert tr.final("body.v") == pytest.approx(6.0, rel=1e-4)
    assert tr.final("wheel.w") == pytest.approx(12.0, rel=1e-4)


def test_bad_inertia_fails_with_name_and_value(sim):
    with pytest.raises(SimulationFailed, match=r"inertia: J must be > 0, got -0.5"):
        sim(R + "BadInertia")
