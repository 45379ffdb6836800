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


def test_spring_damper_and_motion_sensors(sim):
    tr = sim(T + "SpringDamperSensors")
    wd = math.sqrt(99.0)
    for t in (0.5, 1.0, 1.5):
        expected = 0.1 * math.exp(-t) * (math.cos(wd * t) + math.sin(wd * t) / wd)
        assert tr.at("positionSensor.s", t) == pytest.approx(expected, abs=2e-5)
    # sensors agree with Newton: a = -(c*s + d*v)/m
    s, v = tr.at("mass.s", 1.0), tr.at("mass.v", 1.0)
    assert tr.at("speedSensor.v", 1.0) == pytest.approx(v, rel=1e-9)
    assert tr.at("accelerationSensor.a", 1.0) == pytest.approx(-(100 * s + 2 * v), rel=1e-6)
    assert np.all(tr["springDamper.lossPower"] >= -1e-12)


def test_prescribed_position_and_speed(sim):
    tr = sim(T + "PrescribedMotion")
    w = 2 * math.pi * 10
    assert tr.final("mass.s") == pytest.approx(0.2 - 2 * 0.2 / w, abs=1e-6)  # ramp lag 2*v/w
    assert tr.final("forceSensor.f") == pytest.approx(40 * 0.5, rel=1e-6)  # d*v = 20 N


def test_rotational_spring_damper_equivalence_and_period(sim):
    tr = sim(R + "TorsionOscillators")
    assert np.max(np.abs(tr["inertia1.phi"] - tr["inertia2.phi"])) < 1e-9
    zeta, wn = 0.05, 20.0
    period = _period_from_upcrossings(tr.time, tr["inertia1.phi"])
    assert period == pytest.approx(2 * math.pi / (wn * math.sqrt(1 - zeta**2)), rel=2e-3)
    # envelope exp(-zeta*wn*t): the peak near t = 1 s is about 0.1*exp(-1)
    late = (tr.time > 0.9) & (tr.time < 0.9 + period)
    assert np.max(tr["inertia1.phi"][late]) == pytest.approx(0.1 * math.exp(-zeta * wn * 0.95), rel=0.05)


def test_rack_and_prescribed_angle(sim):
    tr = sim(R + "RackDrive")
    assert tr.final("slider.v") == pytest.approx(0.1 * 100 / 2 * 1.0, rel=1e-6)  # 5 m/s
    assert tr.final("slider.s") == pytest.approx(2.5, rel=1e-6)
    assert tr.final("rack.flangeR.phi") == pytest.approx(100 * 2.5, rel=1e-6)
    assert tr.final("inertia.phi") == pytest.approx(2 - 2 * 2 / (2 * math.pi * 10), abs=1e-6)


def test_friction_rigidly_coupled_stick_slip(sim):
    tr = sim(R + "FrictionRigid")
    stuck = tr["bearing.stuck"] > 0.5
    w, tf = tr["rotor.w"], tr["bearing.tau_fric"]
    assert stuck.any() and (~stuck).any()
    assert np.max(np.abs(w[stuck])) < 1e-6
    assert np.max(np.abs(tf[stuck])) <= 6.0 + 1e-6
    assert np.allclose(np.abs(tf[~stuck & (np.abs(w) > 1e-3)]), 3.0)
    assert np.min(w) < -0.5 and np.max(w) > 0.5  # slips both ways
    # while sliding forward J_total*a = tau - 3
    i = int(np.argmax(w))
    assert tr["bearing.a"][i] == pytest.approx(0.0, abs=1e-3 * 20)


def test_friction_stops_sliding_mass_and_heats(sim):
    tr = sim(T + "FrictionHeating")
    t_stop = tr.time[int(np.argmax(tr["body.stuck"] > 0.5))]
    assert t_stop == pytest.approx(2 * 3 / 10, abs=2e-3)              # m*v0/F = 0.6 s
    assert tr.final("body.s") == pytest.approx(2 * 3**2 / (2 * 10), rel=1e-4)  # 0.9 m
    assert abs(tr.final("body.v")) < 1e-9                               # stays stuck
    assert tr.final("pad.T") - 293.15 == pytest.approx(0.5 * 2 * 3**2 / 9, rel=1e-4)  # 1 K
