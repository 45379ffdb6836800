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


@pytest.fixture(scope="module")
def bg(sim):
    return sim("LandingGear.Examples.AntiSkidLandingBondGraph", stop_time=20)


def test_bond_graph_drawing_matches_component_model(bg, dry):
    for out in ("stopTime", "stopDistance", "linePressureMax", "discTemperatureMax", "slipMean"):
        assert bg.final(out) == pytest.approx(dry.final(out), rel=0.03), out


def test_bond_graph_actuator_gap_msf1_and_body_stiffness(bg):
    """Seed 001 Fig. 6: the contact patch (MSf1) stops 1 mm out; the clamp force is the C5/R5 body force."""
    import numpy as np

    gap, k = 1e-3, 5e7
    x, fc, stroke = bg["innerLeft.xPatch"], bg["innerLeft.fClamp"], bg["innerLeft.stroke"]
    assert x.max() == pytest.approx(gap, rel=1e-6)  # the patch never passes the disc stack
    assert np.all(fc[x < 0.999 * gap] == 0.0)  # no clamp force while the gap is open
    assert bg.at("innerLeft.fClamp", 0.8) == 0.0  # brakes vented before the pilot delay
    f4 = bg.at("innerLeft.fClamp", 4.0)
    assert f4 > 5e4
    # clamped: stroke = gap + body compression, the body force ~ kContact*compression (R5 small when steady)
    q5 = bg.at("innerLeft.bodyStiffness.q", 4.0)
    assert bg.at("innerLeft.stroke", 4.0) == pytest.approx(gap + q5, rel=1e-3)
    assert f4 == pytest.approx(k * q5, rel=0.05)
    assert stroke.max() < gap + 2.07e7 * 6.9e-3 / k  # never beyond the full-supply compression


def test_bond_graph_disc_radiation(bg):
    """Radiation MR: Q = eps*sigma*A*(T^4 - T_amb^4) with eps 0.6, A 0.3 m2 (seed 000 eq. 5.17b)."""
    T, Ta = bg.final("innerLeft.discHeat.e"), 288.15
    q = 0.6 * 5.670374419e-8 * 0.3 * (T**4 - Ta**4)
    assert bg.final("innerLeft.jRad.f") == pytest.approx(q, rel=1e-4)
    assert bg.final("innerLeft.jConv.f") == pytest.approx(50 * 0.3 * (T - Ta), rel=1e-4)
