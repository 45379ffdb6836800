"""Time events whose thresholds are parameters (LandingGear.Tests.Hybrid.TimeEventParameters).

rumoca folds ``time >= p`` and ``sample(start, period)`` with the *default* parameter values;
the FMU must place the events from the values set before initialization.  ME (fmpy + CVODE)
and CS (embedded solver) are checked against the closed form with changed parameters.
"""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402


MODEL = "LandingGear.Tests.Hybrid.TimeEventParameters"
CHANGED = {"tOn": 0.5, "delay": 0.25, "tStop": 1.3, "tStart": 0.33, "period": 0.2}


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return fmu_of(MODEL)


def closed_form(p):
    t_end = p["tStop"]
    n = 0
    while p["tStart"] + n * p["period"] <= t_end + 1e-9:
        n += 1
    return {"time": t_end, "x": max(0.0, t_end - p["tOn"]), "z": max(0.0, t_end - p["tOn"] - p["delay"]),
            "ticks": n, "lastTick": p["tStart"] + (n - 1) * p["period"]}


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("params", [{}, CHANGED], ids=["defaults", "changed"])
def test_parameter_time_events(fmu, fmi_type, params):
    p = {"tOn": 0.2, "delay": 0.1, "tStop": 0.9, "tStart": 0.25, "period": 0.1, **params}
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=2.0, start_values=params, output_interval=0.01,
                     output=["x", "z", "ticks", "lastTick"])
    ref = closed_form(p)
    assert r["time"][-1] == pytest.approx(ref["time"], abs=1e-6), "terminate() at tStop"
    assert r["x"][-1] == pytest.approx(ref["x"], abs=1e-12), "rate of x switches on at tOn"
    assert r["z"][-1] == pytest.approx(ref["z"], abs=1e-12), "rate of z switches on at tOn + delay"
    assert int(r["ticks"][-1]) == ref["ticks"]
    assert r["lastTick"][-1] == pytest.approx(ref["lastTick"], abs=1e-6)


AFFINE = "LandingGear.Tests.Hybrid.AffineTimeThresholds"


@pytest.fixture(scope="module")
def affine_fmu(fmu_of):
    return fmu_of(AFFINE)


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("params", [{}, {"k": 4.0}, {"tp": 0.75, "q": 0.25}], ids=["defaults", "k", "tp-q"])
def test_affine_time_thresholds(affine_fmu, fmi_type, params):
    """k*time >= p and tp - time < q placed from the parameters set (not rumoca's folded
    defaults), and the steps that end or start at the event see the relation's value on their
    side: the ramps start exactly at p/k, q/k and tp - q (values exact in binary)."""
    p = {"k": 2.0, "p": 1.0, "tp": 1.0, "q": 0.5, **params}
    r = simulate_fmu(str(affine_fmu), fmi_type=fmi_type, stop_time=1.0, start_values=params,
                     output_interval=0.01, output=["a", "b", "c"])
    assert r["a"][-1] == pytest.approx(1.0 - p["p"] / p["k"], abs=1e-12)
    assert r["c"][-1] == pytest.approx(1.0 - (p["tp"] - p["q"]), abs=1e-12)
    # the relation on a function call is a state event, located by root finding
    assert r["b"][-1] == pytest.approx(1.0 - p["q"] / p["k"], abs=1e-9)
