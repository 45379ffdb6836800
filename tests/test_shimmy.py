"""Lateral tyre, shimmy damper, strut torsion and the castoring nose gear (seed 003 trailing-wheel
model, seed 004 NH90 nose gear): hand-worked numbers and the Routh-Hurwitz closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear import shimmy
from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Shimmy."
EXAMPLE = "LandingGear.Examples.NoseGearShimmy"


# ---------------------------------------------------------------- lateral tyre

def test_relaxation_time_constant_and_steady_force(sim):
    tr = sim(T + "LateralStepResponse")
    psi, V, sigma = 0.01, 20.0, 0.25
    tau = sigma / V  # 12.5 ms (cos(psi) = 0.99995)
    # at t = sigma/V the slip angle has covered 1 - exp(-cos psi) = 63.2 % of its way to tan(psi)
    assert tr.at("tyre.alpha", tau) == pytest.approx(0.0063213, rel=2e-4)
    assert tr.at("tyre.alpha", 3 * tau) / math.tan(psi) == pytest.approx(1 - math.exp(-3 * math.cos(psi)), rel=5e-4)
    assert tr.final("tyre.sideForce") == pytest.approx(1500.05, rel=1e-4)  # C_f tan(psi)
    assert tr.final("tyre.aligningMoment") == pytest.approx(45.0, rel=1e-4)  # C_m tan(psi)
    assert tr.final("tyre.swivelTorque") == pytest.approx(-165.0, rel=1e-4)  # -(e + t_p) Fy
    # the kinematic slip angle of a wheel held at psi is psi itself
    assert tr.final("tyre.alphaKinematic") == pytest.approx(psi, rel=1e-9)


def test_magic_formula_peak_slope_and_load_law(sim):
    tr = sim(T + "LateralMagicFormula")
    assert tr.final("mu") == 0.4  # wet runway
    assert tr.final("CF") == pytest.approx(1.69e5 * 1.2 / 1.36, rel=1e-12)  # sin(2 atan x) = 2x/(1+x^2), x = 0.6
    assert tr.final("CFmax") == pytest.approx(1.69e5, rel=1e-12)  # largest at Fz = c2
    assert tr.final("alphaPeak") == pytest.approx(0.22068, rel=1e-4)
    assert tr.final("FyPeak") == pytest.approx(9600, rel=1e-12)  # D = mu Fz
    assert tr.final("slope") == pytest.approx(149117.65, rel=1e-6)  # B C D = C_F, whatever E
    assert tr.final("FyBeyond") == pytest.approx(9148.9, rel=1e-4)
    assert tr.final("FyNoLoad") == 0
    # wheel held at 0.08 rad: alpha' = tan(0.08), Fy from the magic formula, below the peak
    assert tr.final("tyre.alpha") == pytest.approx(math.tan(0.08), rel=1e-6)
    assert tr.final("tyre.sideForce") == pytest.approx(8042.1, rel=1e-4)


# ---------------------------------------------------------------- torsion parts

def test_shimmy_damper_blow_off(sim):
    tr = sim(T + "DamperBlowOff")
    w, tau = np.asarray(tr["damper.w_rel"]), np.asarray(tr["damper.tau"])
    below = w <= 0.2
    assert np.allclose(tau[below], 1000 * w[below], rtol=1e-9, atol=1e-9)
    assert np.allclose(tau[~below], 200 + 100 * (w[~below] - 0.2), rtol=1e-9)
    i = int(np.argmin(abs(w - 0.5)))
    assert tau[i] + 100 * (0.5 - w[i]) == pytest.approx(230, rel=1e-9)  # hand number at 0.5 rad/s


def test_torsion_free_play(sim):
    tr = sim(T + "TorsionPlay")
    assert tr.at("torsion.phi_rel", 0.05) == pytest.approx(0.005, rel=1e-6)
    assert tr.at("torsion.tau", 0.05) == pytest.approx(1.0, rel=1e-6)  # damping only, in the play
    assert tr.at("torsion.tau", 0.3) == pytest.approx(201.0, rel=1e-6)  # 1e4 (0.03 - 0.01) + 10 * 0.1


@pytest.mark.parametrize("model, message", [
    ("BadRelaxationLength", "relaxationLength must be > 0, got 0"),
    ("BadDamper", "d must be >= 0, got -5"),
    ("BadFreePlay", "freePlay must be >= 0, got -0.01"),
    ("BadYawInertia", "nose: yawInertia must be > 0, got 0"),
])
def test_bad_parameters_rejected(sim, model, message):
    with pytest.raises(SimulationFailed, match=message):
        sim(T + model)


# ---------------------------------------------------------------- closed form

def test_routh_boundary_hand_numbers():
    g = shimmy.GearParameters()
    # undamped: H = r V (e - a - sigma)/sigma^2 < 0 at every speed
    assert shimmy.hurwitz(g, 26.4, 0.0) == pytest.approx(
        g.r * 26.4 * (0.0762 - 0.09 - 0.25) / 0.25 ** 2, rel=1e-12)
    c = shimmy.critical_damper(g, 26.4)
    assert shimmy.hurwitz(g, 26.4, c) == pytest.approx(0, abs=1e-6 * abs(shimmy.hurwitz(g, 26.4, 0.0)))
    # on the boundary the matrix has a pair of eigenvalues on the imaginary axis
    ev = np.linalg.eigvals(shimmy.system_matrix(g, 26.4, c))
    assert max(ev.real) == pytest.approx(0, abs=1e-6)
    w = max(ev.imag)
    assert w ** 2 == pytest.approx(shimmy.boundary_frequency_squared(g, 26.4, c), rel=1e-9)
    # critical speeds for a damper: H changes sign there
    for v in shimmy.critical_speeds(g, 60.0):
        assert shimmy.hurwitz(g, v, 60.0) == pytest.approx(0, abs=1e-6 * g.r * v / 0.25)


def test_characteristic_polynomial_matches_matrix():
    g = shimmy.GearParameters(torsional_stiffness=2e4)
    for V, c in [(5, 0), (26.4, 50), (40, 300)]:
        a2, a1, a0 = shimmy.characteristic(g, V, c)
        assert np.poly(shimmy.system_matrix(g, V, c)) == pytest.approx([1, a2, a1, a0], rel=1e-9)
        stable = max(np.linalg.eigvals(shimmy.system_matrix(g, V, c)).real) < 0
        assert stable == (shimmy.hurwitz(g, V, c) > 0 and a0 > 0 and a2 > 0)


# ---------------------------------------------------------------- time simulation vs closed form

@pytest.mark.parametrize("damper", [0.0, 100.0, 1e4])
def test_time_simulation_growth_rate(sim, damper):
    tr = sim(EXAMPLE, params={"damperCoefficient": damper})
    g = shimmy.GearParameters()
    lam = shimmy.dominant_eigenvalue(g, 26.4, damper)
    assert tr.final("growthRate") == pytest.approx(lam.real, rel=0.01)
    assert tr.final("frequency") == pytest.approx(abs(lam.imag) / (2 * math.pi), rel=0.005)
    assert bool(tr.final("stable")) == (damper > 0)
    assert tr.final("criticalDamperCoefficient") == pytest.approx(shimmy.critical_damper(g, 26.4), rel=1e-9)


def test_undamped_gear_shimmies_and_strong_damper_stabilises(sim):
    """Seed 004: the NH90 nose gear is shimmy-sensitive; the TTH needs a shimmy damper."""
    undamped = sim(EXAMPLE)
    damped = sim(EXAMPLE, params={"damperCoefficient": 1e4})
    assert undamped.final("growthRate") > 25 and not undamped.final("stable")
    assert 14 < undamped.final("frequency") < 16
    assert damped.final("growthRate") < 0 and damped.final("stable")
    assert max(abs(np.asarray(damped["yawAngle"]))) <= 1e-3 + 1e-12


def test_growth_rate_changes_sign_at_the_closed_form_boundary(sim):
    g = shimmy.GearParameters()
    c = shimmy.critical_damper(g, 26.4)  # 89.8 N m s/rad
    below = sim(EXAMPLE, params={"damperCoefficient": 0.9 * c}).final("growthRate")
    above = sim(EXAMPLE, params={"damperCoefficient": 1.1 * c}).final("growthRate")
    assert below > 0 > above
