"""Tyre friction laws, wheel contact (slip, rolling resistance, spin-up) and the longitudinal aircraft."""

from __future__ import annotations

import math

import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Tyres."


def burckhardt(s, c1, c2, c3):
    return c1 * (1 - math.exp(-c2 * s)) - c3 * s


BURCKHARDT = {1: (1.2801, 23.99, 0.52), 2: (0.857, 33.822, 0.347), 3: (0.1946, 94.129, 0.0646),
              4: (0.05, 306.39, 0.0), 5: (0.05, 306.39, 0.0)}
MAGIC = {1: (14.0326, 1.5344, 0.8), 2: (8.2098, 2.0192, 0.4), 3: (26.44, 1.558, 0.19), 4: (7.201788, 2.0875, 0.2),
         5: (7.201788, 2.0875, 0.2)}


@pytest.mark.parametrize("runway", [1, 2, 3, 4, 5])
def test_burckhardt_and_magic_formula(sim, runway):
    s = 0.14
    tr = sim(T + "FrictionLaws", params={"runway": runway, "slipTest": s})
    c1, c2, c3 = BURCKHARDT[runway]
    assert tr.final("c1") == pytest.approx(c1) and tr.final("c3") == pytest.approx(c3)
    assert tr.final("muBurckhardt") == pytest.approx(burckhardt(s, c1, c2, c3), rel=1e-9)
    assert tr.final("muBurckhardtNegative") == pytest.approx(-burckhardt(s, c1, c2, c3), rel=1e-9)
    if c3 > 0:
        peak = math.log(c1 * c2 / c3) / c2
        assert tr.final("slipPeak") == pytest.approx(peak, rel=1e-9)
        assert tr.final("muPeak") == pytest.approx(burckhardt(peak, c1, c2, c3), rel=1e-9)
    if runway in MAGIC:
        B, C, D = MAGIC[runway]
        assert tr.final("muMagic") == pytest.approx(D * math.sin(C * math.atan(B * s)), rel=1e-9)


SNOW, ICE = 3, 4


def test_magic_formula_snow_matches_burckhardt_peak_and_lock(sim):
    """magicFormulaConstants(snow) = (26.44, 1.558, 0.19, 0) is fitted in closed form to the Burckhardt
    snow curve (0.1946, 94.129, 0.0646): peak C*atan(B*s*) = pi/2 with D = mu*, lock D*sin(C*atan(B)) =
    c1*(1 - exp(-c2)) - c3 on the falling side. Rounding B, C to four digits leaves the three figures
    within 1e-3 (relative) of the Burckhardt ones: 0.05998 / 0.05999, 0.1900 / 0.19004, 0.12995 / 0.1300."""
    c1, c2, c3 = BURCKHARDT[SNOW]
    s_peak = math.log(c1 * c2 / c3) / c2
    assert s_peak == pytest.approx(0.05999, abs=1e-5)
    assert burckhardt(s_peak, c1, c2, c3) == pytest.approx(0.19004, abs=1e-5)
    assert burckhardt(1.0, c1, c2, c3) == pytest.approx(0.1300, abs=1e-6)  # exp(-94.129) = 1e-41
    tr = sim(T + "FrictionLaws", params={"runway": SNOW})
    B, C, D = MAGIC[SNOW]
    assert (tr.final("B"), tr.final("C"), tr.final("D"), tr.final("E")) == (B, C, D, 0.0)
    assert tr.final("slipPeakMagic") == pytest.approx(math.tan(math.pi / (2 * C)) / B, rel=1e-12)
    assert tr.final("muPeakMagic") == pytest.approx(D, rel=1e-12)  # sin(pi/2)
    assert tr.final("muLockMagic") == pytest.approx(D * math.sin(C * math.atan(B)), rel=1e-12)
    assert tr.final("muLockBurckhardt") == pytest.approx(burckhardt(1.0, c1, c2, c3), rel=1e-12)
    assert tr.final("slipPeakMagic") == pytest.approx(tr.final("slipPeak"), rel=1e-3)
    assert tr.final("muPeakMagic") == pytest.approx(tr.final("muPeak"), rel=1e-3)
    assert tr.final("muLockMagic") == pytest.approx(tr.final("muLockBurckhardt"), rel=1e-3)
    # the locked wheel grips more on snow than on ice (the former B = 16.67, C = 2 gave 0.023 < 0.030)
    ice = sim(T + "FrictionLaws", params={"runway": ICE})
    assert ice.final("muLockMagic") == pytest.approx(0.2 * math.sin(2.0875 * math.atan(7.201788)), rel=1e-12)
    assert ice.final("muLockMagic") == pytest.approx(0.0300, abs=1e-5)
    assert tr.final("muLockMagic") > 4 * ice.final("muLockMagic")


def test_published_dry_numbers(sim):
    tr = sim(T + "FrictionLaws")
    assert tr.final("muBurckhardt") == pytest.approx(1.16277, abs=1e-5)
    assert tr.final("slipPeak") == pytest.approx(0.17001, abs=1e-5)
    assert tr.final("muPeak") == pytest.approx(1.17002, abs=1e-5)
    assert tr.final("muMagic") == pytest.approx(0.79453, abs=1e-5)


def test_slip_regularised_at_low_speed(sim):
    tr = sim(T + "SlipDefinition")
    assert tr["wheel.slip"][0] == pytest.approx((0.5 - 1 * 0.3) / 1.0, rel=1e-9)  # 0.2, not 0.4


def test_slip_at_high_speed(sim):
    tr = sim(T + "SlipDefinition", params={"v0": 60.0, "w0": 150.0})
    assert tr["wheel.slip"][0] == pytest.approx((60 - 150 * 0.3) / 60, rel=1e-9)  # 0.25


def test_rolling_resistance(sim):
    tr = sim(T + "RollingResistance")
    assert tr.final("wheel.Fx") == pytest.approx(0.02 * 2e4, rel=1e-3)  # seed 000 eq. 5.13: 400 N
    assert 0 < tr.final("wheel.slip") < 2e-3


def test_spin_up_at_touchdown(sim):
    tr = sim(T + "SpinUp")
    mu1 = burckhardt(1.0, *BURCKHARDT[1])
    assert tr["wheel.slip"][0] == pytest.approx(1.0)
    assert tr["wheel.a_w"][0] == pytest.approx(mu1 * 2e4 * 0.3 / 1.2, rel=1e-6)  # 3800.5 rad/s2
    assert abs(tr.at("wheel.slip", 0.2)) < 2e-3
    assert tr.final("wheel.wheelSpeed") == pytest.approx(60, rel=2e-3)


def test_bad_radius_rejected(sim):
    with pytest.raises(SimulationFailed, match="R must be > 0"):
        sim(T + "BadRadius")


def _drag_friction(v, M=13500, S=45, CD=0.1, rho=1.225):
    return 0.5 * rho * CD * S * v * v + 0.015 * M * 9.81


def _normal(v, M=13500, S=45, CL=1.0, rho=1.225):
    return (9.81 * 0.85 * M - 0.2 * 0.5 * rho * CL * S * v * v) / 4


def test_coast_down_closed_form(sim):
    tr = sim(T + "CoastDown")
    assert tr["aircraft.a"][0] == pytest.approx(-_drag_friction(61.7) / 13500, rel=1e-6)  # -0.92439 m/s2
    assert tr["aircraft.normalForce"][0] == pytest.approx(_normal(61.7), rel=1e-6)  # 22896.1 N


def test_coast_down_with_rolling_wheels(sim):
    tr = sim(T + "CoastDownWheels")
    v = tr.at("aircraft.v", 1.0)
    expected = -(_drag_friction(v) + 4 * 0.02 * _normal(v)) / 13500
    expected /= 1 + 4 * 1.2 / (0.3 ** 2 * 13500)  # the wheels' inertia adds to the mass
    assert tr.at("aircraft.a", 1.0) == pytest.approx(expected, rel=5e-3)


@pytest.mark.parametrize("law", [1, 2])
@pytest.mark.parametrize("runway", [1, 2, 3, 4, 5])
def test_friction_curve_block_matches_functions(sim, law, runway):
    tr = sim(T + "FrictionCurveConsistency", params={"law": law, "runway": runway})
    assert abs(tr["difference"]).max() < 1e-12
    assert abs(tr["muFunction"]).max() > 0.04  # not trivially zero
