"""Hydraulic components against hand-worked numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

H = "LandingGear.Tests.Hydraulic."
RHO, BETA, NU = 850.0, 1.5e9, 1.4e-5


def test_orifice_turbulent(sim):
    tr = sim(H + "OrificeFlow", params={"dp": 1e7})
    q = 0.7 * 1e-6 * math.sqrt(2 * 1e7 / RHO)  # 1.0738e-4 m3/s
    assert tr.final("flowSensor.q_out") == pytest.approx(q, rel=1e-3)
    assert tr.final("orifice.lossPower") == pytest.approx(1e7 * q, rel=1e-3)


def test_orifice_laminar(sim):
    tr = sim(H + "OrificeFlow", params={"dp": 1000.0})
    dh = math.sqrt(4 * 1e-6 / math.pi)
    q = 0.7 * 1e-6 * 2 * dh * 1000.0 / (RHO * 1000 * NU)  # 1.3275e-7 m3/s, linear in dp
    assert tr.final("flowSensor.q_out") == pytest.approx(q, rel=1e-3)
    # and clearly not the turbulent law (would be 1.07e-6)
    assert tr.final("flowSensor.q_out") < 0.2 * 0.7e-6 * math.sqrt(2 * 1000 / RHO)


def test_orifice_reverse_flow(sim):
    tr = sim(H + "OrificeFlow", params={"dp": -1e7})
    assert tr.final("flowSensor.q_out") == pytest.approx(-0.7e-6 * math.sqrt(2e7 / RHO), rel=1e-3)


def test_volume_pressure_rise(sim):
    tr = sim(H + "VolumePressureRise")
    dp = BETA * 1e-6 / 1e-3  # 15 bar
    assert tr.final("pressure.p") - 1e5 == pytest.approx(dp, rel=1e-4)


def test_bad_volume(sim):
    with pytest.raises(SimulationFailed, match=r"volume: V must be > 0, got -0.001"):
        sim(H + "BadVolume")


def test_bad_orifice(sim):
    with pytest.raises(SimulationFailed, match=r"orifice: A must be > 0, got 0"):
        sim(H + "BadOrifice")


def test_accumulator_polytropic_pressure(sim):
    tr = sim(H + "AccumulatorCharge")
    # 0.5 L into 1 L of gas precharged at 50 bar: p = p0*(V0/(V0 - dV))^n
    assert tr.final("accumulator.p") == pytest.approx(5e6 * (1e-3 / 0.5e-3) ** 1.4, rel=1e-4)  # 131.95 bar
    assert tr.final("accumulator.V_oil") == pytest.approx(5e-4, rel=1e-4)


def test_line_time_constant(sim):
    tr = sim(H + "LineFilling")
    r = 128 * RHO * NU * 5 / (math.pi * 0.002**4)
    c = math.pi * 0.002**2 / 4 * 5 / BETA
    tau = r / 2 * c  # T-line: only the inlet half of R fills C: 0.7933 ms
    for t in (0.5 * tau, tau, 2 * tau):
        expected = 1e5 + 1e7 * (1 - math.exp(-t / tau))
        assert tr.at("pressure.p", t) == pytest.approx(expected, rel=5e-3)
    # 63.2 % of the step at t = tau
    assert (tr.at("pressure.p", tau) - 1e5) / 1e7 == pytest.approx(1 - math.exp(-1), abs=3e-3)


def test_relief_valve_cracking_and_hysteresis(sim):
    tr = sim(H + "ReliefHysteresis")
    t, x = tr.time, tr["relief.x"]
    rising, falling = t < 1.0, t >= 1.0
    t_crack = t[rising][np.argmax(x[rising] > 1e-3)]
    t_full = t[rising][np.argmax(x[rising] > 0.999)]
    t_unfull = t[falling][np.argmax(x[falling] < 0.999)]
    t_reseat = t[falling][np.argmax(x[falling] < 1e-3)]
    # dp = 2e7*t rising, 2e7*(2 - t) falling
    assert 2e7 * t_crack == pytest.approx(1e7, rel=5e-3)            # cracks at 100 bar
    assert 2e7 * t_full == pytest.approx(1.5e7, rel=5e-3)           # full open at 150 bar
    assert 2e7 * (2 - t_unfull) == pytest.approx(1.3e7, rel=5e-3)   # starts closing at 130 bar
    assert 2e7 * (2 - t_reseat) == pytest.approx(0.8e7, rel=5e-3)   # reseats at 80 bar
    # full-open flow at dp = 200 bar
    assert tr.at("relief.q", 1.0) == pytest.approx(0.7e-6 * math.sqrt(2 * 2e7 / RHO), rel=5e-3)


def test_check_valve(sim):
    tr = sim(H + "CheckValveFlow")
    assert abs(tr.at("check.q", 0.5)) < 1e-9  # reverse: closed (leakage only)
    assert tr.final("check.q") == pytest.approx(0.7e-6 * math.sqrt(2e6 / RHO), rel=3e-3)


def test_servo_valve_spool_dynamics(sim):
    tr = sim(H + "ServoValveStep")
    zeta, wn = 0.3, 2 * math.pi * 50
    x, t = tr["valve.x"], tr.time
    i = int(np.argmax(x))
    overshoot = math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))  # 37.23 %
    t_peak = math.pi / (wn * math.sqrt(1 - zeta**2))                # 10.48 ms
    assert x[i] == pytest.approx(0.5 * (1 + overshoot), rel=2e-3)
    assert t[i] - 0.01 == pytest.approx(t_peak, abs=2e-4)
    assert tr.final("valve.x") == pytest.approx(0.5, rel=1e-4)
    # P->A at 100 bar through half the land area
    assert tr.final("valve.q_PA") == pytest.approx(0.7 * 1e-6 * math.sqrt(2 * 1e7 / RHO), rel=2e-3)
    assert tr.final("load.q") == pytest.approx(-tr.final("valve.q_PA"), rel=1e-6)


@pytest.mark.parametrize("dp,x,force", [
    (3e5, 0.0, 0.0),                                        # below preload/A = 5 bar: no motion
    (5.25e5, (525 - 500) / 1e4, 0.0),                       # between 5 and 5.5 bar: in the gap
    (1e6, None, (1000 - 500 - 1e4 * 0.005) / (1 + 1e4 / 1e7)),  # beyond the gap: 449.55 N
])
def test_actuator_preload_and_gap(sim, dp, x, force):
    tr = sim(H + "ActuatorStatic", params={"dp": dp})
    if x is not None:
        assert tr.final("actuator.x") == pytest.approx(x, abs=2e-5)
    assert tr.final("forceSensor.f") == pytest.approx(force, abs=0.05, rel=1e-3)
    assert tr.final("actuator.p") == pytest.approx(101325 + dp, rel=1e-4)


def test_laminar_resistance_and_variable_orifice(sim):
    tr = sim(H + "ResistancesInParallel")
    assert tr.final("laminar.q") == pytest.approx(2e6 / 1e10, rel=1e-9)
    q_turb = 0.7e-6 * math.sqrt(2 * 2e6 / RHO)  # 4.802e-5 m3/s
    assert tr.final("orifice.q") == pytest.approx(q_turb, rel=2e-3)
    assert tr.final("variableOrifice.q") == pytest.approx(tr.final("orifice.q"), rel=1e-9)


def test_entrained_air_bulk_modulus(sim):
    tr = sim(H + "AiryVolume")
    p, beta_eff = tr["volume.p"], tr["volume.beta_eff"]
    for k in (0, int(np.argmax(p > 1e6))):
        x = 0.01 / 0.99 * 101325 / p[k]
        assert beta_eff[k] == pytest.approx((1 + x) / (1 / BETA + x / p[k]), rel=1e-6)
    assert beta_eff[0] == pytest.approx(1.0065e7, rel=1e-3)   # 100 times softer at 1 atm
    t10 = tr.time[int(np.argmax(p > 1e6))]
    assert t10 == pytest.approx(9.58, rel=0.015)               # vs 0.6 s without air


def test_line_inertance_ringing(sim):
    tr = sim(H + "LineRinging")
    area = math.pi * 0.002**2 / 4
    r = 128 * RHO * NU * 5 / (math.pi * 0.002**4)
    c = area * 5 / BETA
    i_ = RHO * 5 / area
    # closed end: the inlet half (R/2, I/2) of the T-line drives C
    wn, zeta = 1 / math.sqrt(i_ / 2 * c), r / 4 * math.sqrt(2 * c / i_)  # 375.7 rad/s, 0.1490
    p = tr["pressure.p"]
    k = int(np.argmax(p))
    assert (p[k] - 1e5) / 1e7 - 1 == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2)), rel=2e-3)
    assert tr.time[k] == pytest.approx(math.pi / (wn * math.sqrt(1 - zeta**2)), abs=5e-5)
    assert tr.final("pressure.p") == pytest.approx(1.01e7, rel=1e-3)


def test_orifice_heat_port(sim):
    tr = sim(H + "OrificeHeating")
    q = 0.7e-6 * math.sqrt(2 * 1e7 / RHO)
    assert tr.final("body.T") - 293.15 == pytest.approx(1e7 * q * 1.0 / 1000, rel=1e-3)  # 1.0737 K


def test_line_into_volume_conserves_oil(sim):
    tr = sim(H + "LineIntoVolume")
    assert tr.final("chamber.p") == pytest.approx(1.01e7, rel=1e-4)
    stored = (math.pi * 0.002**2 / 4 * 2 + 1e-5) * 1e7 / BETA  # 1.0855e-7 m3
    assert tr.final("V_in") == pytest.approx(stored, rel=1e-3)


def test_servo_valve_drives_actuator_apply_and_release(sim):
    tr = sim(H + "ServoActuator")
    applied = (3e6 * 1e-3 - 500 - 1e4 * 0.005) / (1 + 1e4 / 1e7)  # 2447.55 N
    assert tr.at("forceSensor.f", 0.19) == pytest.approx(applied, rel=2e-3)
    assert tr.at("actuator.p", 0.19) == pytest.approx(101325 + 3e6, rel=1e-3)
    assert tr.final("forceSensor.f") == pytest.approx(0.0, abs=1e-6)
    assert tr.final("actuator.x") == pytest.approx(-500 / 1e8, abs=2e-6)  # back on its stop


def test_orifice_fixed_transition_rated_land(sim):
    """Hydraulic.orificeFlow with dpTransition (the form of BrakeHydraulics.ServoValve and BondGraphOrifice): a land
    rated 10 l/min at 70 bar with the 1 bar transition gives qNom/sqrt(dpNom)*dp/(dp^2 + dpTurb^2)^(1/4)."""
    tr = sim(H + "RatedOrificeFlow")
    q_nom, dp_nom, dp_t = 10 / 60000, 7e6, 1e5
    area = q_nom / (0.7 * math.sqrt(2 * dp_nom / RHO))
    assert area == pytest.approx(1.8552e-6, rel=1e-4)
    assert tr.final("q") == pytest.approx(q_nom * (1 + (dp_t / dp_nom) ** 2) ** -0.25, rel=1e-12)  # 0.999949 qNom
    assert tr.final("qLaminar") == pytest.approx(q_nom / math.sqrt(dp_nom) * 7000 / (7000**2 + dp_t**2) ** 0.25,
                                                 rel=1e-12)  # 1.3927e-6 m3/s
    # the default transition is the flow number's: 35265 Pa for this area, so more flow at 7000 Pa
    dh = math.sqrt(4 * area / math.pi)
    dp_tr = RHO / 2 * (1000 * NU / dh) ** 2
    assert dp_tr == pytest.approx(35265, rel=1e-4)
    assert tr.final("qFlowNumber") == pytest.approx(0.7 * area * math.sqrt(2 / RHO) * 7000 / (7000**2 + dp_tr**2) ** 0.25,
                                                    rel=1e-12)
