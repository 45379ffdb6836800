"""Runway profiles and Examples.TaxiBump against the closed-form response of seed 003's linear
two-mass model with the ground input y_g (harmonic particular solution during the 1-cosine bump,
matrix exponential for the free response)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

MODEL = "LandingGear.Examples.TaxiBump"
T = "LandingGear.Tests.Shimmy."
G = 9.80665
GEAR = dict(M=4000.0, m=120.0, k1=1.3e5, c1=1e4, k2=1.2e6, c2=1000.0)


def two_mass_response(V, h, L, x0=1.0, t_end=2.0, dt=1e-5, M=4000.0, m=120.0, k1=1.3e5, c1=1e4, k2=1.2e6,
                      c2=1000.0):
    """Times, strut force (compression, with M g) and sprung-mass acceleration of
    M y1'' + c1 (y1' - y2') + k1 (y1 - y2) = 0, m y2'' + c1 (y2' - y1') + c2 (y2' - yg') + k1 (y2 - y1)
    + k2 (y2 - yg) = 0 (about the static equilibrium), at rest until the bump."""
    A = np.array([[0, 1, 0, 0],
                  [-k1 / M, -c1 / M, k1 / M, c1 / M],
                  [0, 0, 0, 1],
                  [k1 / m, c1 / m, -(k1 + k2) / m, -(c1 + c2) / m]])
    by = np.array([0, 0, 0, k2 / m])
    bv = np.array([0, 0, 0, c2 / m])
    t0, t1, w = x0 / V, x0 / V + L / V, 2 * math.pi * V / L
    zc = -np.linalg.solve(A, by) * h / 2  # the constant h/2 of the bump
    Z = np.linalg.solve(1j * w * np.eye(4) - A, (by + 1j * w * bv) * (-h / 2))  # the -h/2 cos part

    lam, Vec = np.linalg.eig(A)
    Vinv = np.linalg.inv(Vec)

    def propagate(z0, tau):
        """expm(A tau) z0 for an array of tau, by the eigen-decomposition of A."""
        return np.real(Vec @ (np.exp(np.outer(lam, tau)) * (Vinv @ z0)[:, None]))

    def z_bump(tau):
        zp = zc[:, None] + np.real(Z[:, None] * np.exp(1j * w * tau)[None, :])
        return zp + propagate(-(zc + np.real(Z)), tau)

    t = np.arange(0.0, t_end + dt / 2, dt)
    z = np.zeros((4, t.size))
    during = (t > t0) & (t <= t1)
    z[:, during] = z_bump(t[during] - t0)
    after = t > t1
    z[:, after] = propagate(z_bump(np.array([t1 - t0]))[:, 0], t[after] - t1)
    spring = k1 * (z[0] - z[2]) + c1 * (z[1] - z[3])
    return t, M * G - spring, -spring / M


@pytest.mark.parametrize("speed, height, length", [(10.0, 0.03, 3.0), (3.0, 0.05, 2.0), (25.0, 0.02, 1.5)])
def test_taxi_bump_matches_closed_form(sim, speed, height, length):
    tr = sim(MODEL, params={"taxiSpeed": speed, "bumpHeight": height, "bumpLength": length}, atol=1e-10)
    t, force, acc = two_mass_response(speed, height, length)
    assert tr.final("strutForceMax") == pytest.approx(force.max(), rel=2e-4)
    assert tr.final("accelerationMax") == pytest.approx(abs(acc).max(), rel=2e-3)
    # and the whole history of the strut force (output grid)
    ts = np.asarray(tr.time)
    assert np.allclose(np.asarray(tr["strutForce"]), np.interp(ts, t, force), rtol=0, atol=2e-4 * force.max())


def test_static_start_and_low_speed_limit(sim):
    """At rest before the bump the strut carries M g; crawling over a long bump the gear follows the
    ground quasi-statically: the strut force peak tends to M g and the acceleration to ~0."""
    tr = sim(MODEL, params={"taxiSpeed": 0.5, "bumpLength": 10.0}, stop_time=4.0)
    assert tr.at("strutForce", 0.5) == pytest.approx(4000 * G, rel=1e-9)
    assert tr.final("strutForceMax") == pytest.approx(4000 * G, rel=2e-3)
    assert tr.final("accelerationMax") < 0.01


def test_runway_profiles(sim):
    tr = sim(T + "RunwayProfiles", atol=1e-12)
    # 1-cosine, h = 0.04, L = 2, from x = 1 at 2 m/s: peak h at the middle (t = 1), h/2 at a quarter (t = 0.75)
    assert tr.at("bump.y", 1.0) == pytest.approx(0.04, rel=1e-6)
    assert tr.at("bump.y", 0.75) == pytest.approx(0.02, rel=1e-5)
    assert tr.at("bump.y", 2.5) == pytest.approx(0, abs=1e-8)
    # step of 0.02 rising over 0.1 m at x = 1: half-way at t = 0.525, h after
    assert tr.at("step.y", 0.525) == pytest.approx(0.01, rel=1e-5)
    assert tr.at("step.y", 2.0) == pytest.approx(0.02, rel=1e-6)
    # table (0, 0), (2, 0.01), (4, -0.01), (6, 0): at x = 3 (t = 1.5) 0, at x = 5 (t = 2.5) -0.005
    assert tr.at("table.y", 1.5) == pytest.approx(0, abs=1e-8)
    assert tr.at("table.y", 2.5) == pytest.approx(-0.005, rel=1e-5)
    assert tr.at("table.yRate", 1.5) == pytest.approx(2 * (-0.02 / 2), rel=1e-9)


def test_bad_bump_length_rejected(sim):
    with pytest.raises(SimulationFailed, match="bumpLength must be > 0, got 0"):
        sim(T + "BadBumpLength")
