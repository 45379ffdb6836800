"""LandingGear.Thermal against closed forms (models in LandingGear.Tests.Thermal)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

P = "LandingGear.Tests.Thermal."
SIGMA = 5.670374419e-8


def test_capacitor_temperature_rise_equals_energy_over_c(sim):
    tr = sim(P + "CapacitorEnergy")
    # E = 1000 W * 2 s = 2000 J; dT = E/C = 2000/500 = 4 K
    assert tr.final("E_in") == pytest.approx(2000.0, rel=1e-4)
    assert tr.final("cap.T") - 300.0 == pytest.approx(4.0, rel=1e-4)
    assert tr.final("thermometer.T") == pytest.approx(304.0, rel=1e-6)
    assert tr.final("cap.E") == pytest.approx(2000.0, rel=1e-4)
    assert tr.at("cap.T", 0.5) == pytest.approx(301.0, rel=1e-6)


def test_conductor_steady_heat_flow(sim):
    tr = sim(P + "ConductorSteadyState")
    assert tr.final("wall.Q_flow") == pytest.approx(5.0 * (400.0 - 300.0), rel=1e-9)
    # heat leaves the hot reservoir (flow into it negative) and enters the cold one
    assert tr.final("hot.port.Q_flow") == pytest.approx(-500.0, rel=1e-9)
    assert tr.final("cold.port.Q_flow") == pytest.approx(500.0, rel=1e-9)


def test_conductor_between_capacitors_equalises(sim):
    tr = sim(P + "ConductorTransient")
    tau = 100.0 * 300.0 / (2.0 * 400.0)  # C1*C2/(G*(C1+C2)) = 37.5 s
    t_eq = (100.0 * 400.0 + 300.0 * 300.0) / 400.0  # 325 K
    for t in (10.0, 37.5, 100.0):
        dt_closed = 100.0 * math.exp(-t / tau)
        assert tr.at("c1.T", t) - tr.at("c2.T", t) == pytest.approx(dt_closed, rel=2e-3)
        # c1 approaches T_eq from above with C2/(C1+C2) of the initial difference
        assert tr.at("c1.T", t) == pytest.approx(t_eq + 75.0 * math.exp(-t / tau), abs=0.01)
    # energy conserved
    e = 100.0 * tr["c1.T"] + 300.0 * tr["c2.T"]
    assert np.ptp(e) < 1e-3 * e[0]


def test_convection_time_constant(sim):
    tr = sim(P + "ConvectionCooling")
    tau = 1000.0 / (10.0 * 2.0)  # C/(h*A) = 50 s
    for t in (25.0, 50.0, 100.0):
        expected = 300.0 + 100.0 * math.exp(-t / tau)
        assert tr.at("body.T", t) == pytest.approx(expected, abs=0.02)
        assert tr.at("body2.T", t) == pytest.approx(expected, abs=0.02)
        assert tr.at("body3.T", t) == pytest.approx(expected, abs=0.02)
    assert tr.at("body.T", 50.0) == pytest.approx(336.788, abs=0.02)
    assert tr.at("conv.Q_flow", 0.0) == pytest.approx(2000.0, rel=1e-6)
    assert tr.final("conv2.Gc_used") == pytest.approx(20.0)


def test_radiation_heat_flow(sim):
    tr = sim(P + "Radiation")
    expected = 0.8 * SIGMA * 0.5 * (800.0**4 - 300.0**4)
    assert expected == pytest.approx(9106.6, rel=1e-4)
    assert tr.final("rad.Q_flow") == pytest.approx(expected, rel=1e-9)


def test_prescribed_heat_flow_and_temperature(sim):
    tr = sim(P + "PrescribedSources")
    # Q = 100 t -> E = 50 t^2 -> dT = 50 t^2 / C
    for t in (1.0, 2.0):
        assert tr.at("cap.T", t) - 300.0 == pytest.approx(50.0 * t * t / 200.0, rel=1e-3)
    # follower tracks T = 300 + 5 t with lag C/G = 1 ms: error ~ slope*lag = 5e-3 K
    assert tr.at("follower.T", 1.0) == pytest.approx(305.0 - 5e-3, abs=1e-3)


@pytest.mark.parametrize("model, params, needle", [
    ("CapacitorEnergy", {"cap.C": -3.0}, "cap: C must be > 0, got -3"),
    ("CapacitorEnergy", {"cap.C": 0.0}, "cap: C must be > 0, got 0"),
    ("ConductorSteadyState", {"wall.G": -2.0}, "wall: G must be >= 0, got -2"),
    ("ConvectionCooling", {"conv.A": 0.0}, "conv: A must be > 0, got 0"),
    ("Radiation", {"rad.eps": 1.5}, "rad: eps must be in [0, 1], got 1.5"),
])
def test_bad_parameters_fail_at_initialisation(sim, model, params, needle):
    with pytest.raises(SimulationFailed) as err:
        sim(P + model, params=params)
    assert needle in str(err.value)
