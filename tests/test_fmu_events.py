"""Event semantics of the FMUs (Modelica 3 sections 3.7.5, 8.5-8.6, appendix B; FMI 2.0 event mode),
in Model Exchange (fmpy + CVODE, and the literal importer of tests/me_driver.py) and Co-Simulation,
against closed forms (LandingGear.Tests.Events):

- relations on parameters and discrete variables are evaluated at initialization and at events
  (no event indicator, never a stale value); a relation that jumps at another's event is found by
  the event iteration;
- ``when edge(b)``, ``change(b)``, ``initial()`` and a chain of when-clauses that needs three
  rounds of event iteration;
- Integer equations (div, abs, sign, mod, rem) hold at initialization;
- a Zeno model fails with a message naming the relation;
- an event that switches the right-hand side reports valuesOfContinuousStatesChanged, so an
  importer that restarts its integrator only on that flag integrates it right;
- DropTest: no constant indicator, none at exactly zero after its events, and the eq. 5.7 stroke
  estimate (a relation on quantities that settle) is the closed form of its outputs in CS and ME.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402

from me_driver import simulate_literal  # noqa: E402

PKG = "LandingGear.Tests.Events"
BOTH = ["ModelExchange", "CoSimulation"]


@pytest.fixture(scope="module")
def fmus(fmu_of):
    names = ["DiscreteRelations", "EdgeChange", "IntegerEquations", "ZenoBall"]
    return {m: str(fmu_of(f"{PKG}.{m}")) for m in names}


def _at(res, name, t):
    """Value of ``name`` at the last output point at or before t."""
    i = int(np.searchsorted(res["time"], t, side="right")) - 1
    return float(res[name][i])


@pytest.mark.parametrize("fmi_type", BOTH)
def test_relations_on_parameters_and_discrete_values(fmus, fmi_type):
    r = simulate_fmu(fmus["DiscreteRelations"], fmi_type=fmi_type, output_interval=0.01,
                     output=["yParameter", "yDiscrete", "s", "w"])
    # a b - 1/3 = 2/3 > 1e-3: 1/(2/3) from the start on
    assert np.allclose(r["yParameter"], 1.5, rtol=1e-12)
    assert _at(r, "yDiscrete", 0.49) == -10 and _at(r, "yDiscrete", 0.51) == 10
    # e jumps from 0 to 0.5 at x = 0.25: e - 0.4 > 0 becomes true at that event, without a crossing
    assert _at(r, "s", 0.24) == 0 and _at(r, "s", 0.26) == 1 and r["s"][-1] == 1
    assert r["w"][-1] == pytest.approx(2.5, abs=1e-6)


def test_discrete_time_relations_have_no_indicator(fmus):
    # rumoca's relations of DiscreteRelations: x > 0.25 (twice: in e and in der(w)), e - 0.4 > 0,
    # x > 0.5 have indicators; d > 1 (a discrete variable) has none (a*b - 1/3 > 1e-3 is
    # evaluated with the parameters, below)
    assert read_model_description(fmus["DiscreteRelations"]).numberOfEventIndicators == 4


@pytest.mark.parametrize("fmi_type", BOTH)
@pytest.mark.parametrize("a", [0.5, 1.0])
def test_relation_on_parameters_follows_them(fmus, fmi_type, a):
    r = simulate_fmu(fmus["DiscreteRelations"], fmi_type=fmi_type, start_values={"a": a}, output=["yParameter"])
    expected = 1 / (a * 0.5 - 1 / 3) if a * 0.5 - 1 / 3 > 1e-3 else 0.0
    assert np.allclose(r["yParameter"], expected, rtol=1e-12)


@pytest.mark.parametrize("fmi_type", BOTH)
def test_edge_change_initial_and_three_rounds(fmus, fmi_type):
    r = simulate_fmu(fmus["EdgeChange"], fmi_type=fmi_type, output_interval=0.01,
                     output=["nEdge", "nChange", "tEdge", "n1", "n2", "n3", "nInitial"])
    assert _at(r, "nEdge", 0.49) == 0 and r["nEdge"][-1] == 1
    assert r["nChange"][-1] == 1
    # discrete equations at an event see the right limit of time (one ulp after 0.5)
    assert r["tEdge"][-1] == pytest.approx(0.5, abs=1e-15)
    assert (r["n1"][-1], r["n2"][-1], r["n3"][-1]) == (1, 1, 1)
    assert np.all(r["nInitial"] == 7)


@pytest.mark.parametrize("fmi_type", BOTH)
def test_integer_equations_at_initialization(fmus, fmi_type):
    r = simulate_fmu(fmus["IntegerEquations"], fmi_type=fmi_type,
                     output=["iDiv", "iAbs", "iSign", "iMod", "iRem"])
    # Modelica 3.7.1: div truncates, mod(x, y) = x - floor(x/y) y, rem(x, y) = x - div(x, y) y
    assert (r["iDiv"][0], r["iAbs"][0], r["iSign"][0], r["iMod"][0], r["iRem"][0]) == (
        45 // 4, abs(3 - 45), -1, -45 - math.floor(-45 / 7) * 7, -45 - int(-45 / 7) * 7)


@pytest.mark.parametrize("fmi_type", BOTH)
def test_zeno_model_fails_naming_the_relation(fmus, fmi_type):
    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else message)

    from landinggear.harness.backends import restore_fmpy_logger_proxy

    try:
        with pytest.raises(Exception):
            simulate_fmu(fmus["ZenoBall"], fmi_type=fmi_type, logger=logger)
    finally:
        restore_fmpy_logger_proxy()
    text = " ".join(messages)
    assert "Zeno" in text and "'h < 0'" in text and "Events.mo" in text
    # the bounces accumulate at t1 (1 + e)/(1 - e): the failure comes before it
    t1 = math.sqrt(2 * 1 / 9.81)
    t_fail = float(text.split("Zeno")[0].rsplit("t=", 1)[1].split(":")[0])
    assert t1 * 2.9 < t_fail < t1 * 3 + 1e-6


def test_literal_importer_integrates_a_rhs_switch(fmus):
    """An importer that restarts its integrator only when valuesOfContinuousStatesChanged is
    true: the event at x = 0.25 switches der(w) from 1 to 3 and reports the flag."""
    res = simulate_literal(fmus["DiscreteRelations"], outputs=["w", "s", "d"], output_interval=0.01)
    assert [e[2] for e in res.events] == [True, True]
    assert [e[0] for e in res.events] == pytest.approx([0.25, 0.5], abs=1e-9)
    assert res.values["w"][-1] == pytest.approx(2.5, abs=1e-5)
    assert res.values["s"][-1] == 1 and res.values["d"][-1] == 2


@pytest.fixture(scope="module")
def droptest():
    return str(build_fmu("LandingGear.Examples.DropTest"))


def _stroke_estimate(r):
    n, eta = r["loadFactorMax"][-1], r["efficiency"][-1]
    return 3.05 ** 2 / (2 * 9.80665 * (eta * (n - 1) - 1 / 3))


@pytest.mark.parametrize("fmi_type", BOTH)
def test_droptest_stroke_estimate(droptest, fmi_type):
    """seed 000 eq. 5.7 with the simulated n and eta: the CS FMU used to report 0 (stale relation)."""
    r = simulate_fmu(droptest, fmi_type=fmi_type, output=["strokeEstimate", "loadFactorMax", "efficiency"])
    assert r["strokeEstimate"][-1] == pytest.approx(_stroke_estimate(r), rel=1e-9)
    assert r["strokeEstimate"][-1] == pytest.approx(0.384, abs=0.002)


def test_droptest_indicators_not_constant_nor_zero_after_events(droptest):
    """The literal importer fails on an indicator that is exactly zero after an event (CVODE's
    "root functions identically 0"); no indicator is constant (DropTest had two, reliefValveArea > 0
    and emergencyValveArea > 0 with both areas 0: relations on parameters, now without one)."""
    res = simulate_literal(droptest, outputs=["strokeEstimate"])
    assert len(res.events) >= 3
    z = res.indicators
    assert z.shape[1] > 0
    assert np.all(np.ptp(z, axis=0) > 0), "constant event indicator"
    assert res.values["strokeEstimate"][-1] == pytest.approx(0.384, abs=0.002)
