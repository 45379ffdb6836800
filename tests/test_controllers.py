"""Seed 002 braking laws and the seed 000 auto-brake (LandingGear.Controllers.BrakingLaws)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Controllers."


def test_deceleration_law_switches_at_thresholds(sim):
    tr = sim(T + "DecelerationLawSwitching")
    # off when a = 3 + t passes 5 + 0.1 (t = 2.1 s); on again when a = 7 - (t - 4) falls below 4.9 (t = 6.1 s)
    assert tr.final("tOff") == pytest.approx(2.1, abs=0.02)
    assert tr.final("tOn") == pytest.approx(6.1, abs=0.02)
    assert tr.at("law.y", 0.3) == 0.0  # before tStart = 0.5 s
    assert tr.at("law.y", 1.0) == pytest.approx(13000.0)  # eq. 13 torque
    assert tr.at("law.y", 3.0) == 0.0
    assert tr.at("law.y", 7.5) == pytest.approx(13000.0)


def test_deceleration_sensor_first_order(sim):
    tr = sim(T + "DecelerationSensorRamp")
    assert tr.at("sensor.y", 0.05) == pytest.approx(4 * (1 - math.exp(-1)), rel=2e-3)
    assert tr.final("sensor.y") == pytest.approx(4.0, rel=1e-4)


def _pbm_value(tr, name, t):
    i = int(np.argmin(np.abs(tr.time - t)))
    return float(tr[name][i])


def test_pbm_integrating_mode(sim):
    tr = sim(T + "PBMSpeedDifference")
    # mode 3 from t = 0.5 s: V_I = 10 - K2 (t - 0.5)^2 / 2 -> 5 V at t = 1.5 s
    assert _pbm_value(tr, "pbm.VI", 1.0) == pytest.approx(10 - 5 * 0.5**2, abs=1e-3)
    assert _pbm_value(tr, "pbm.VI", 1.5) == pytest.approx(5.0, abs=1e-2)
    # e = 1.5 m/s: e1 = 1.5 - 0.5 = 1.0 V (mode 1) -> dV_I/dt = Ki e1 = 5 V/s; V_I(1.9) = 7 V
    assert _pbm_value(tr, "pbm.mode", 1.8) == 1
    assert _pbm_value(tr, "pbm.VI", 1.9) == pytest.approx(7.0, abs=1e-2)
    # V = V_I + Kp dVc = 7 + 0.75; p = pMax (1 - V/Vmax)
    p_hand = 2.0684e7 * (1 - 7.75 / 10)
    assert _pbm_value(tr, "pbm.y", 1.9) == pytest.approx(p_hand, rel=2e-3)


def test_pbm_fast_release_mode(sim):
    tr = sim(T + "PBMSpeedDifference", params={"dv": 3.0})
    # e1 = 3 - 0.5 = 2.5 V > dV_T2 = 2 V: V_I rises at K1 = 40 V/s from 5 V
    assert _pbm_value(tr, "pbm.mode", 1.52) == 2
    assert _pbm_value(tr, "pbm.VI", 1.55) == pytest.approx(5 + 40 * 0.05, abs=2e-2)
    assert _pbm_value(tr, "pbm.VI", 1.8) == pytest.approx(10.0, abs=1e-6)  # held at Vmax
    assert _pbm_value(tr, "pbm.y", 1.8) == 0.0  # brake fully released


RULES = np.array([
    [0, 0, 1, 1, 5, 0, 0],
    [0, 3, 2, 2, 5, 5, 0],
    [2, 2, 3, 3, 4, 6, 6],
    [1, 2, 3, 4, 5, 6, 7],
    [2, 2, 4, 5, 5, 6, 6],
    [0, 3, 3, 6, 6, 5, 0],
    [0, 0, 3, 7, 7, 0, 0],
])  # seed 002 Table 2: rows e', columns e, 1 = NB .. 7 = PB, 0 = no rule


def mamdani(e, de, sigma=0.5, half=1.0, n=61):
    centres = np.arange(-3, 4)
    mu_e = np.exp(-(e - centres) ** 2 / (2 * sigma**2))
    mu_de = np.exp(-(de - centres) ** 2 / (2 * sigma**2))
    x = np.linspace(-3, 3, n)
    agg = np.zeros_like(x)
    for i in range(7):
        for j in range(7):
            r = RULES[i, j]
            if r:
                w = min(mu_de[i], mu_e[j])
                tri = np.maximum(0, 1 - np.abs(x - centres[r - 1]) / half)
                agg = np.maximum(agg, np.minimum(w, tri))
    return float((x * agg).sum() / agg.sum())


def test_fuzzy_centroids_match_numpy(sim):
    tr = sim(T + "FuzzyInference")
    pairs = [(0.0, 0.0), (1.3, -0.4), (-2.2, 2.6)]
    for k, (e, de) in enumerate(pairs, 1):
        ours = tr.final(f"u{k}")
        assert ours == pytest.approx(mamdani(e, de), abs=1e-5), (e, de)
    assert abs(tr.final("u1")) < 1e-9  # symmetric rule base: zero in, zero out
    assert tr.final("u2") > 0.5  # positive speed difference -> release


def test_fuzzy_extra_pair(sim):
    tr = sim(T + "FuzzyInference", params={"e1": 2.7, "de1": 0.2})
    assert tr.final("u1") == pytest.approx(mamdani(2.7, 0.2), abs=1e-5)


@pytest.mark.parametrize("level, a_set", [(2, 3.0), (1, 1.7)])
def test_autobrake_holds_preset(sim, level, a_set):
    tr = sim(T + "AutoBrakeMass", params={"level": level})
    late = tr.time > 6.0
    assert np.mean(tr["deceleration"][late]) == pytest.approx(a_set, rel=0.01)
    assert tr.at("p", 0.9) == 0.0  # armed, not yet active
    assert tr.at("deceleration", 0.9) == pytest.approx(200 * tr.at("v", 0.9) / 20000, rel=1e-3)  # drag only


def test_autobrake_rejects_bad_presets(sim):
    with pytest.raises(SimulationFailed, match="aLow <= aMed"):
        sim(T + "BadAutoBrake")


def rule_strengths(e, de, sigma):
    """Table 2's rules with Gaussian memberships at the set centres -3..3: the strongest rule per
    output set (min implication, max aggregation)."""
    c = np.arange(-3, 4)
    mu_e = np.exp(-(e - c) ** 2 / (2 * sigma**2))
    mu_de = np.exp(-(de - c) ** 2 / (2 * sigma**2))
    s = np.zeros(7)
    for i in range(7):
        for j in range(7):
            if RULES[i, j]:
                s[RULES[i, j] - 1] = max(s[RULES[i, j] - 1], min(mu_de[i], mu_e[j]))
    return c, s


def mamdani_grid(e, de, sigma=0.5, half=1.0, n=61, w_min=1e-6):
    """fuzzyMamdani's definition written out: the strongest rule per output set (max
    aggregation), sets firing at most w_min left out, the 61-point centroid."""
    c, s = rule_strengths(e, de, sigma)
    x = -3 + 6 * np.arange(n) / (n - 1)
    agg = np.zeros(n)
    for k in range(7):
        if s[k] > w_min:
            agg = np.maximum(agg, np.minimum(s[k], np.maximum(0, 1 - np.abs(x - c[k]) / half)))
    return float((x * agg).sum() / agg.sum()) if agg.sum() > 1e-12 else 0.0


def test_fuzzy_inference_in_the_fmu_to_1e9():
    """The generated C of fuzzyMamdani (memberships once, Table 2 unrolled by conclusion, the
    grid min/max as if-expressions) against its definition, to 1e-9 over the universe, edges
    and the set centres included (the former table loop agreed with it to 5e-15 as well)."""
    from landinggear.build import ensure_fmu
    from landinggear.harness.backends import run_fmu

    model = T + "FuzzyInference"
    fmu = ensure_fmu(model)
    pairs = [(0.0, 0.0), (3.0, 3.0), (-3.0, -3.0), (3.0, -3.0), (1.0, 1.0), (-2.0, 0.5),
             (2.7, 0.2), (-0.45, 1.55), (1.3, -0.4), (-2.2, 2.6), (0.05, -2.95), (2.5, 2.5)]
    for k in range(0, len(pairs), 3):
        chunk = pairs[k:k + 3]
        params = {f"{n}{i}": v for i, (e, de) in enumerate(chunk, 1) for n, v in (("e", e), ("de", de))}
        r = run_fmu(fmu, model, params, interface="cs", outputs=["u1", "u2", "u3"])
        for i, (e, de) in enumerate(chunk, 1):
            assert r.final[f"u{i}"] == pytest.approx(mamdani_grid(e, de), abs=1e-9), (e, de)


def mamdani_integral(e, de, sigma=0.5, half=1.0, n=600001):
    """Eq. 26 as an integral: the aggregated set of the Table 2 rules (min implication, max
    aggregation, no set left out) on n points of [-3, 3], centroid by the trapezoid rule (its
    error against the exact integral is below 1e-8 at 600001 points)."""
    c, s = rule_strengths(e, de, sigma)
    x = np.linspace(-3, 3, n)
    agg = np.zeros(n)
    for k in range(7):
        agg = np.maximum(agg, np.minimum(s[k], np.maximum(0, 1 - np.abs(x - c[k]) / half)))
    return float(np.trapezoid(x * agg, x) / np.trapezoid(agg, x))


EXACT_PAIRS = [(0.0, 0.0), (3.0, 3.0), (-3.0, -3.0), (3.0, -3.0), (1.0, 1.0), (-2.0, 0.5),
               (2.7, 0.2), (-0.45, 1.55), (1.3, -0.4), (-2.2, 2.6), (0.05, -2.95), (2.5, 2.5)]


def test_fuzzy_exact_centroid_in_the_fmu_to_1e7():
    """nGrid = 0: the closed-form centroid (clipped-set areas minus the overlaps of neighbours,
    edgeMoment at the ends) against the integral on 600001 points, to 1e-7 over the universe, its
    edges and the set centres; and against the 61-point sums it replaces, which differ from it by
    0.089 at (0.05, -2.95) (the sums weight the ends of the universe, where NB fires, as a whole
    grid interval) and by 2e-4 to 0.04 elsewhere: the grid is not what is computed."""
    from landinggear.build import ensure_fmu
    from landinggear.harness.backends import run_fmu

    model = T + "FuzzyInference"
    fmu = ensure_fmu(model)
    grid_gap = []
    for k in range(0, len(EXACT_PAIRS), 3):
        chunk = EXACT_PAIRS[k:k + 3]
        params = {f"{n}{i}": v for i, (e, de) in enumerate(chunk, 1) for n, v in (("e", e), ("de", de))}
        r = run_fmu(fmu, model, {**params, "nGrid": 0}, interface="cs", outputs=["u1", "u2", "u3"])
        for i, (e, de) in enumerate(chunk, 1):
            assert r.final[f"u{i}"] == pytest.approx(mamdani_integral(e, de), abs=1e-7), (e, de)
            grid_gap.append(abs(r.final[f"u{i}"] - mamdani_grid(e, de)))
    assert 0.05 < max(grid_gap) < 0.1


@pytest.mark.parametrize("sigma", [0.3, 0.1])
def test_fuzzy_memberships_by_neighbour_ratios_in_the_fmu(sigma):
    """fuzzyMamdani computes the Gaussian memberships from the one at the centre 0 by the ratios
    of neighbours (7 exp instead of 14) where exp(-(|x| + 1)^2 / (2 sigma^2)) stays a normal
    double, else each one on its own. sigma = 0.3: the ratios everywhere; sigma = 0.1: the ratios
    for |x| < 2.74, each membership on its own beyond (the pairs at 2.9 and 3). Either way the
    exact centroid against the integral on 600001 points, to 1e-7."""
    from landinggear.build import ensure_fmu
    from landinggear.harness.backends import run_fmu

    model = T + "FuzzyInference"
    fmu = ensure_fmu(model)
    pairs = [(0.3, -0.2), (1.4, 0.6), (-2.6, 2.2), (2.9, -0.1), (-0.1, 3.0), (3.0, 0.0)]
    for k in range(0, len(pairs), 3):
        chunk = pairs[k:k + 3]
        params = {f"{n}{i}": v for i, (e, de) in enumerate(chunk, 1) for n, v in (("e", e), ("de", de))}
        r = run_fmu(fmu, model, {**params, "nGrid": 0, "sigma": sigma}, interface="cs",
                    outputs=["u1", "u2", "u3"])
        for i, (e, de) in enumerate(chunk, 1):
            assert r.final[f"u{i}"] == pytest.approx(mamdani_integral(e, de, sigma=sigma), abs=1e-7), (e, de)


def test_fuzzy_exact_centroid_with_rumoca(sim):
    tr = sim(T + "FuzzyInference", params={"nGrid": 0, "e1": -0.45, "de1": 1.55})
    for k, (e, de) in enumerate([(-0.45, 1.55), (1.3, -0.4), (-2.2, 2.6)], 1):
        assert tr.final(f"u{k}") == pytest.approx(mamdani_integral(e, de), abs=1e-7), (e, de)


def test_fuzzy_exact_centroid_rejects_wide_sets():
    """FuzzyPBM with the exact centroid (nGrid = 0, default) and halfWidth > 1, where three output
    sets overlap and the closed form does not hold: initialisation fails naming the value."""
    from landinggear.build import ensure_fmu
    from landinggear.harness.backends import run_fmu

    model = "LandingGear.Examples.GearWalkBraking"
    r = run_fmu(ensure_fmu(model), model, {"law": 3, "pbmFuzzy.halfWidth": 1.5}, interface="cs",
                stop_time=0.1, outputs=["slip"])
    assert r.status == "failed"
    assert "pbmFuzzy" in r.error and "halfWidth = 1.5" in r.error


@pytest.mark.parametrize("rate, expected", [(50.0, 0.5), (300.0, 3 * (1 - math.exp(-10))), (600.0, 3.0)])
def test_fuzzy_rate_scale_spans_the_cycle_to_a_lock(sim, rate, expected):
    """FuzzyPBM's e' scale Kde = 0.01 s2/m (GearWalkBraking's law): for e = r t the filtered derivative
    (Td = 10 ms) gives deN = Kde r (1 - exp(-t/Td)), 0.5 at t = 0.1 s for the 50 m/s2 of the regulation
    cycle, just inside the universe's edge for 300 m/s2 and held at the edge 3 for the 600 m/s2 of a
    wheel running into a lock at full pressure; eN = min(Ke r t, 3) with Ke = 3 s/m."""
    tr = sim(T + "FuzzyRateScale", params={"r": rate})
    assert _pbm_value(tr, "fuzzy.deN", 0.1) == pytest.approx(expected, rel=1e-4)
    assert _pbm_value(tr, "fuzzy.deN", 0.005) == pytest.approx(min(0.01 * rate * (1 - math.exp(-0.5)), 3.0), rel=1e-3)
    t_e = 0.5 / (3 * rate)  # eN = 0.5 here
    assert _pbm_value(tr, "fuzzy.eN", 0.1) == 3.0
    if t_e >= 0.002:
        assert _pbm_value(tr, "fuzzy.eN", round(t_e, 3)) == pytest.approx(3 * rate * round(t_e, 3), rel=1e-3)
