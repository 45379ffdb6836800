"""Seed 000 systems (lecture notes 5.13-5.16): sideslip, resultant force, wet runway, braking efficiency.

Every expected number is worked by hand from the seed's equations (see the Documentation of the
verification models in LandingGear.Tests.Seed000).
"""

from __future__ import annotations

import math

import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Seed000."


# --- 1. sideslip, seed 000 eq. 5.24 and fig. 5.19 -----------------------------------------------

def nu_hand(alpha_deg, mu=0.8, alpha_lin_deg=5.0, f=0.5):
    a, a1 = math.radians(abs(alpha_deg)), math.radians(alpha_lin_deg)
    slope = f * mu / a1
    nu = slope * a if a <= a1 else mu * (1 - (1 - f) * math.exp(-slope * (a - a1) / (mu * (1 - f))))
    return math.copysign(nu, alpha_deg)


@pytest.mark.parametrize("alpha_deg", [1.0, 2.0, 4.0])
def test_sideslip_linear_below_5_deg(sim, alpha_deg):
    tr = sim(T + "SideslipLaw", params={"alphaDeg": alpha_deg})
    slope = 0.5 * 0.8 / math.radians(5)  # 4.5837 per rad: nu(5 deg) = mu/2 (fig. 5.19)
    assert tr.final("side.nu") == pytest.approx(slope * math.radians(alpha_deg), rel=1e-9)
    assert tr.final("side.TS") == pytest.approx(1e4 * slope * math.radians(alpha_deg), rel=1e-9)


def test_sideslip_hand_numbers(sim):
    assert sim(T + "SideslipLaw").final("side.TS") == pytest.approx(1600.0, rel=1e-9)  # 0.16*10 kN
    assert sim(T + "SideslipLaw", params={"alphaDeg": 10.0}).final("side.nu") == pytest.approx(
        0.8 * (1 - 0.5 / math.e), rel=1e-9)  # 0.65285
    assert sim(T + "SideslipLaw", params={"alphaDeg": -10.0}).final("side.nu") == pytest.approx(
        -nu_hand(10.0), rel=1e-9)  # odd in alpha


@pytest.mark.parametrize("alpha_deg", [30.0, 45.0, 60.0])
def test_sideslip_saturates_at_friction_factor(sim, alpha_deg):
    nu = sim(T + "SideslipLaw", params={"alphaDeg": alpha_deg}).final("side.nu")
    assert nu == pytest.approx(nu_hand(alpha_deg), rel=1e-9)
    assert 0.8 * 0.99 < nu < 0.8  # tends to mu from below


def test_sideslip_bad_mu_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"side: mu must be > 0, got -0.5"):
        sim(T + "SideslipBad")


def test_resultant_vector_sum(sim):
    tr = sim(T + "ResultantSum")
    a = math.radians(3)
    tx, ty = 3000 + 400 + 1000 * math.cos(a), 4000 + 1000 * math.sin(a)
    assert tr.final("sum.Tx") == pytest.approx(tx, rel=1e-9)  # 4398.63 N
    assert tr.final("sum.Ty") == pytest.approx(ty, rel=1e-9)  # 4052.34 N
    assert tr.final("sum.T") == pytest.approx(5980.7498, rel=1e-6)
