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
