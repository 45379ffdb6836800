"""Steering on the shimmy nose gear (seed 000 fig. 5.8 driving the yaw axis of Airframe.NoseGear, seed 004:
the NFH damps shimmy by its steering): LandingGear.Examples.NoseGearSteeringShimmy against the castoring
gear of NoseGearShimmy and against the closed form of seed 003's matrix (landinggear.shimmy)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear import shimmy

EXAMPLE = "LandingGear.Examples.NoseGearSteeringShimmy"
V = 26.4
ARM = 0.1


def test_without_steering_the_gear_shimmies(sim):
    tr = sim("LandingGear.Examples.NoseGearShimmy")  # the same assembly, nothing on flange_steering
    lam = shimmy.dominant_eigenvalue(shimmy.GearParameters(), V, 0.0)
    assert tr.final("growthRate") == pytest.approx(lam.real, rel=0.01)  # about +32 1/s
    assert tr.final("growthRate") > 25 and not tr.final("stable")


def test_engaged_steering_damps_shimmy(sim):
    tr = sim(EXAMPLE)
    assert tr.final("stable")
    assert tr.final("growthRate") < 0
    assert tr.final("frequency") == 0.0  # held by the position loop: no oscillation left
    assert max(abs(np.asarray(tr["yawAngle"]))) <= 1e-3 + 1e-12  # never beyond the disturbance


def test_switched_off_steering_damps_shimmy_through_the_bypass(sim):
    tr = sim(EXAMPLE, params={"steeringOn": False})
    assert tr.final("stable") and tr.final("growthRate") < -20  # piston friction + bypass flow
    assert abs(tr.final("yawAngle")) < 1e-5


@pytest.mark.parametrize("d_piston", [1e4, 2500.0])
def test_piston_friction_against_closed_form(sim, d_piston):
    """Steering off with the bypass wide open: the yaw axis sees the friction of the two pistons only,
    c = 2*d*r^2 (200 and 50 N.m.s/rad, either side of the critical 84 N.m.s/rad)."""
    c = 2 * d_piston * ARM**2
    # over the first 0.15 s: the amplitude stays small, and the bypass flow laminar (the growing case
    # reaches 0.05 rad by 0.3 s, where the turbulent bypass adds damping)
    tr = sim(EXAMPLE, stop_time=0.15, params={"steeringOn": False, "bypassArea": 1e-4, "dSteering": d_piston})
    lam = shimmy.dominant_eigenvalue(shimmy.GearParameters(), V, c)
    assert tr.final("growthRate") == pytest.approx(lam.real, rel=0.02)  # -26.9 1/s and +13.3 1/s
    assert tr.final("frequency") == pytest.approx(abs(lam.imag) / (2 * math.pi), rel=0.005)
    assert bool(tr.final("stable")) == (c > shimmy.critical_damper(shimmy.GearParameters(), V))
