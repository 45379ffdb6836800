"""Disc brakes, heat sink and brake hydraulics (servo valve, line, actuator with gap)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

B = "LandingGear.Tests.Brakes."
H = "LandingGear.Tests.BrakeHydraulics."


def test_brake_torque_from_pressure(sim):
    tr = sim(B + "BrakeTorque")
    tau = 0.3 * 4 * 7e-3 * (1e7 - 5e5) * 0.1 * 20 / math.sqrt(20 ** 2 + 0.05 ** 2)  # seed 000 eq. 5.19
    assert tr.final("brake.tau") == pytest.approx(-tau, rel=1e-6)  # 7980 N.m, retarding the wheel
    assert tr.final("brake.lossPower") == pytest.approx(tau * 20, rel=1e-6)


def test_no_torque_below_return_spring_threshold(sim):
    tr = sim(B + "BrakeTorque", params={"pTest": 4e5})  # below P0 = 5e5 Pa (seed 002 eq. 22)
    assert abs(tr.final("brake.tau")) < 1e-9


def test_friction_fade_with_temperature(sim):
    tr = sim(B + "BrakeFade")
    assert tr.final("brake.mu") == pytest.approx(0.3 * (1 - 1e-3 * 300), rel=1e-9)
    assert tr.final("brake.tau") == pytest.approx(-0.21 * 4 * 7e-3 * 1e7 * 0.1, rel=1e-5)


def test_brake_energy_equals_heat(sim):
    tr = sim(B + "BrakeEnergyBalance")
    e_brake = tr.final("E_brake")
    kinetic = 0.5 * 5 * (100 ** 2 - tr.final("wheel.w") ** 2)
    assert e_brake == pytest.approx(kinetic, rel=1e-3)  # 25 kJ
    assert e_brake == pytest.approx(tr.final("sink.E_stored") + tr.final("sink.E_lost"), rel=1e-4)
    assert tr.final("sink.E_stored") == pytest.approx(5 * 460 * (tr.final("sink.T") - 288.15), rel=1e-9)
    assert 0 < tr.final("sink.E_lost") < 0.2 * e_brake
    # the wheel stops at about J*w0/tau = 5*100/420 = 1.19 s
    t_stop = tr.time[np.argmax(tr["wheel.w"] < 1.0)]
    assert t_stop == pytest.approx(5 * 99 / 420, rel=0.05)


def test_bad_brake_rejected(sim):
    with pytest.raises(SimulationFailed, match="nFaces must be >= 1"):
        sim(B + "BadFaces")


def test_actuator_clamp_force_after_gap(sim):
    tr = sim(H + "ActuatorGap")
    f = ((1e7 - 101325) * 7e-3 - 2000 - 2e5 * 1e-3) / (1 + 2e5 / 5e7)
    assert tr.final("actuator.fClamp") == pytest.approx(f, rel=1e-4)  # 66823 N
    assert tr.final("actuator.x") == pytest.approx(1e-3 + f / 5e7, rel=1e-4)


def test_actuator_below_gap_pressure(sim):
    tr = sim(H + "ActuatorGap", params={"pTest": 3e5})  # below P0 = 415611 Pa
    assert tr.final("actuator.fClamp") == 0.0
    assert abs(tr.final("actuator.x")) < 1e-4


def test_valve_centred_divides_pressure(sim):
    tr = sim(H + "ValveDivider")
    assert tr.final("line.pm") == pytest.approx((2.07e7 + 101325) / 2, rel=1e-4)


def test_spool_second_order_step(sim):
    tr = sim(H + "SpoolStep")
    x = tr["valve.x"]
    zeta, wn = 0.5, 100.0
    assert x.max() == pytest.approx(0.5 * (1 + math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))), rel=2e-3)
    assert tr.time[np.argmax(x)] == pytest.approx(math.pi / (wn * math.sqrt(1 - zeta ** 2)), abs=1e-3)
    assert x[-1] == pytest.approx(0.5, rel=1e-3)
    k = (10 / 60000) / math.sqrt(7e6)
    assert tr.final("valve.qPA") == pytest.approx(k * 0.505 * math.sqrt(2.07e7 - 1e7), rel=2e-3)


def test_line_first_order_lag(sim):
    tr = sim(H + "LineLag")
    assert tr.at("line.pm", 5e-4) == pytest.approx(1e7 * (1 - math.exp(-1)), rel=2e-3)


def test_bad_gap_rejected(sim):
    with pytest.raises(SimulationFailed, match="gap must be >= 0"):
        sim(H + "BadGap")


def test_line_with_volume_at_closed_end(sim):
    tr = sim(H + "LineLag", params={"layout": 2})
    assert tr.at("line.pm", 1e-3) == pytest.approx(1e7 * (1 - math.exp(-1)), rel=2e-3)
    assert tr.at("line.port_b.p", 1e-3) == pytest.approx(tr.at("line.pm", 1e-3), rel=1e-9)


# ---- exact Coulomb law with a locked mode (PartialDiscBrake, w_eps = 0) ----------------------

LOCK = B + "BrakeLockBreakaway"
HELD = B + "BrakeHeldAtRest"
TAU_MAX = 0.3 * 4 * 1000 * 0.1  # muDisc*nFaces*fClamp*rMean = 120 N.m


def _lock_time(t, w):
    return t[np.argmax(np.abs(w) < 1e-9)]


@pytest.mark.parametrize("tau0", [0.0, 50.0])
def test_wheel_braked_to_lock(sim, tau0):
    # sliding: J dw/dt = tau0 - tauMax, locks at t = J*w0/(tauMax - tau0) (0.5 s, 0.857 s)
    tr = sim(LOCK, params={"tau0": tau0, "tauRate": 0.0})
    t, w = np.asarray(tr.time), tr["wheel.w"]
    t_lock = 2 * 30 / (TAU_MAX - tau0)
    assert _lock_time(t, w) == pytest.approx(t_lock, abs=0.011)      # output grid 0.01 s
    assert tr.at("wheel.w", 0.3) == pytest.approx(30 - (TAU_MAX - tau0) / 2 * 0.3, rel=1e-6)
    held = t > t_lock + 0.02
    assert np.all(tr["brake.locked"][held] > 0.5)
    assert np.max(np.abs(w[held])) < 1e-9                            # held, no creep
    assert np.allclose(tr["brake.tau"][held], -tau0, atol=1e-6)      # holds the driving torque
    assert tr.final("nModeChanges") == 1                             # one lock, no chattering
    assert tr.final("brake.lossPower") == 0.0


def test_held_then_breakaway(sim):
    # driving torque 50 + 100 (t - 1.5): breaks away at 120 N.m, t = 2.2 s; then
    # J dw/dt = 100 (t - 2.2), w(3) = 25*0.8^2 = 16 rad/s
    tr = sim(LOCK)
    t = np.asarray(tr.time)
    assert tr.at("brake.tau", 2.0) == pytest.approx(-(50 + 100 * 0.5), rel=1e-9)  # held below tauMax
    unlocked = (t > 1.0) & (tr["brake.locked"] < 0.5)
    assert t[np.argmax(unlocked)] == pytest.approx(2.2, abs=0.011)
    assert tr.final("wheel.w") == pytest.approx(16.0, rel=1e-5)
    assert tr.final("brake.tau") == pytest.approx(-TAU_MAX, rel=1e-9)    # sliding: the full Coulomb torque
    assert tr.final("nModeChanges") == 2                                 # lock, break-away
    # energy: heat = kinetic energy lost + work of the drive
    e_kin = 0.5 * 2 * (30**2 - tr.final("wheel.w") ** 2)
    assert tr.final("E_heat") == pytest.approx(e_kin + tr.final("W_drive"), rel=1e-5)


def test_held_at_rest_without_events(sim):
    # 100 sin(20 t) < tauMax = 120: the wheel never turns, the brake torque is the load, no event
    tr = sim(HELD)
    t = np.asarray(tr.time)
    assert np.max(np.abs(tr["wheel.w"])) == 0.0
    assert np.allclose(tr["brake.tau"], -100 * np.sin(20 * t), atol=1e-9)
    assert tr.final("nModeChanges") == 0
    assert np.all(tr["brake.locked"] > 0.5)


def test_breakaway_above_tau_max(sim):
    # 150 sin(20 t) reaches 120 N.m at sin(20 t) = 0.8: t = asin(0.8)/20 = 0.04636 s
    tr = sim(HELD, params={"tauAmp": 150.0})
    t = np.asarray(tr.time)
    t_break = t[np.argmax(tr["brake.locked"] < 0.5)]
    assert t_break == pytest.approx(math.asin(0.8) / 20, abs=0.0051)
    assert tr.at("wheel.w", 0.03) == 0.0
    # each half period of the load at most one break-away and one lock (no chattering)
    assert 1 <= tr.final("nModeChanges") <= 2 * math.ceil(2 * 20 / math.pi) + 1


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_lock_breakaway_fmu(fmu_of, fmi_type):
    # the same closed forms in the FMU, both interfaces
    from fmpy import simulate_fmu
    fmu = fmu_of(LOCK)
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output_interval=0.01,
                     output=["wheel.w", "brake.tau", "brake.locked", "nModeChanges", "E_heat", "W_drive"])
    t, w = r["time"], r["wheel.w"]
    assert _lock_time(t, w) == pytest.approx(2 * 30 / 70, abs=0.011)
    assert np.interp(2.0, t, r["brake.tau"]) == pytest.approx(-100.0, rel=1e-6)
    assert w[-1] == pytest.approx(16.0, rel=1e-4)
    assert r["nModeChanges"][-1] == 2
    assert r["E_heat"][-1] == pytest.approx(0.5 * 2 * (900 - w[-1] ** 2) + r["W_drive"][-1], rel=1e-4)
