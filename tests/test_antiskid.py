"""Anti-skid controller and the seed-001 landing example (dry case against the published numbers)."""

from __future__ import annotations

import pytest

from landinggear.simulate import SimulationFailed

H = "LandingGear.Tests.BrakeHydraulics."
EX = "LandingGear.Examples.AntiSkidLanding"


def test_controller_pilot_delay(sim):
    tr = sim(H + "SlipControllerDelay")
    assert tr.at("controller.y", 0.5) == -1.0  # brakes vented before the 1 s pilot reaction
    assert tr.final("controller.y") == pytest.approx(10 * (0.14 - 0.1), rel=1e-9)


@pytest.fixture(scope="module")
def dry(sim):
    return sim(EX, stop_time=20)


@pytest.mark.parametrize("output, published", [
    ("stopTime", 7.6), ("stopDistance", 287.0), ("linePressureMax", 1.24e7), ("discTemperatureMax", 334.0)])
def test_dry_case_against_seed_001(dry, output, published):
    assert dry.final(output) == pytest.approx(published, rel=0.05)


def test_dry_case_consistency(dry):
    assert dry.final("finalSpeed") == pytest.approx(15 / 3.6, rel=1e-3)  # terminated at 15 km/h
    assert dry.time[-1] == pytest.approx(dry.final("stopTime"), abs=1e-6)
    assert 0.10 < dry.final("slipMean") < 0.15
    assert dry.final("linePressureMax") < 2.07e7  # under the 3000 psi supply
    # no braking before the pilot delay: the deceleration is drag + friction + rolling only
    assert dry.at("deceleration", 0.8) < 1.5
    # slip near the set point once settled
    assert dry.at("slip", 4.0) == pytest.approx(0.14, abs=0.02)


def test_failed_system_is_predicted_slower(sim, dry):
    tr = sim(EX, stop_time=30, params={"failedSystem": 1})
    assert tr.final("stopTime") > 1.4 * dry.final("stopTime")


def test_bad_failed_system_rejected(sim):
    with pytest.raises(SimulationFailed, match="failedSystem must be 0, 1 or 2"):
        sim(EX, stop_time=0.1, params={"failedSystem": 3})


def test_bond_graph_drawing_matches_component_model(sim, dry):
    bg = sim("LandingGear.Examples.AntiSkidLandingBondGraph", stop_time=20)
    for out in ("stopTime", "stopDistance", "linePressureMax", "discTemperatureMax", "slipMean"):
        assert bg.final(out) == pytest.approx(dry.final(out), rel=0.03), out
