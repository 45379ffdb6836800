"""Discrete variables whose start value is bound to a parameter (LandingGear.Tests.Hybrid.ParameterStarts).

``Boolean closed(start = startLocked, fixed = true)``: rumoca 0.10.2 gives such a start no initial
assignment, and the FMU used to start a Boolean at false whatever ``startLocked`` was, and an Integer
or Real at the compiled default (the parameter became a constant of the FMU). Retraction.Latch was
written around it with an initial() branch. The value before the first event is the parameter's
value as set before initialisation (fmi2SetBoolean/Integer/Real), in both interfaces and in rumoca's
simulator; the closed form is in the model's documentation."""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

MODEL = "LandingGear.Tests.Hybrid.ParameterStarts"
OUT = ["closed", "count", "twice", "level", "following", "latched", "x"]
DEFAULT = {"startLocked": True, "n0": 3, "r0": 2.5}
CHANGED = {"startLocked": False, "n0": 7, "r0": -1.0}


def closed_form(startLocked, n0, r0, t, tSwitch=0.5):
    """Values at time t (tRelease = 2 is after the stop time)."""
    after = t >= tSwitch
    closed = startLocked != after
    level = 2 * r0 if after else r0
    s = 1 if startLocked else -1
    x = s * r0 * min(t, tSwitch) - s * 2 * r0 * max(0.0, t - tSwitch)
    return {"closed": closed, "count": n0 + after, "twice": 2 * n0 + 5 * after, "level": level,
            "following": n0 + 1, "latched": startLocked, "x": x}


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return fmu_of(MODEL)


def _check(res, values, time=None):
    time = res["time"] if time is None else time
    for i in (0, len(time) // 4, -1):  # t = 0, before the event, the end
        t = float(time[i])
        want = closed_form(t=t, **values)
        for name in OUT:
            assert float(res[name][i]) == pytest.approx(float(want[name]), abs=1e-9), (name, t, values)


def test_parameters_stay_tunable(fmu):
    """The parameters that give the starts are tunable parameters of the FMU, not constants, and
    the discrete variables are calculated from them."""
    md = read_model_description(str(fmu))
    v = {x.name: x for x in md.modelVariables}
    for p in ("startLocked", "n0", "r0", "nNext"):
        assert v[p].causality in ("parameter", "calculatedParameter") and v[p].variability != "constant", p
    for n in OUT[:-1]:
        assert v[n].initial == "calculated" and v[n].start is None, n


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("values", [DEFAULT, CHANGED], ids=["default", "changed"])
def test_discrete_start_follows_the_parameter(fmu, fmi_type, values):
    start = {k: v for k, v in values.items() if values is CHANGED}  # fmpy: fmi2Set* before initialisation
    res = simulate_fmu(str(fmu), fmi_type=fmi_type, output=OUT, start_values=start, output_interval=0.01)
    _check(res, values)


def test_set_before_initialisation_by_hand(fmu):
    """fmi2SetBoolean/Integer/Real on the three parameters between instantiation and
    fmi2EnterInitializationMode: the discrete variables read back the new values at t = 0."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(fmu)),
                  modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate()
    try:
        s.setupExperiment(startTime=0.0, stopTime=1.0)
        s.setBoolean([vr["startLocked"]], [False])
        s.setInteger([vr["n0"]], [7])
        s.setReal([vr["r0"]], [-1.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        assert s.getBoolean([vr["closed"], vr["latched"]]) == [False, False]
        assert s.getInteger([vr["count"], vr["twice"], vr["following"]]) == [7, 14, 8]
        assert s.getReal([vr["level"]]) == [-1.0]
        s.doStep(0.0, 1.0)
        assert s.getBoolean([vr["closed"]]) == [True]
        assert s.getInteger([vr["count"], vr["twice"]]) == [8, 19]
        assert s.getReal([vr["level"], vr["x"]]) == pytest.approx([-2.0, -0.5], abs=1e-9)
        s.terminate()
    finally:
        s.freeInstance()


@pytest.mark.parametrize("values", [DEFAULT, CHANGED], ids=["default", "changed"])
def test_rumoca_agrees(sim, values):
    res = sim(MODEL, params=dict(values))
    _check(res, values, res.time)


LATCH = "LandingGear.Tests.Hybrid.LatchAtStart"


def latch_closed_form(startLocked, t, tRelease=0.5, tCapture=0.75):
    closed = startLocked if t < tRelease else t >= tCapture
    closed_time = (min(t, tRelease) if startLocked else 0.0) + max(0.0, t - tCapture)
    return closed, closed_time


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("locked", [True, False])
def test_when_equation_keeps_pre_while_the_event_settles(fmu_of, fmi_type, locked):
    """``release = not lever`` is true for one sweep of the initial event iteration (lever still at
    its start value); the when-equation's value is pre(closed) unless its condition is true at the
    solution of the event. The FMU read the value of the previous sweep instead and the latch
    opened at t = 0 (GearRetraction's downlock without its initial() branch); the when-equation's
    else now reads pre(closed) (fmu/modelgen.py _hold_from_pre). With startLocked = false the
    latch is open until tCapture either way."""
    fmu = fmu_of(LATCH)
    res = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["closed", "release", "closedTime"],
                       start_values={} if locked else {"startLocked": False}, output_interval=0.01)
    for i in (0, 10, len(res["time"]) - 1):
        t = float(res["time"][i])
        closed, closed_time = latch_closed_form(locked, t)
        assert bool(res["closed"][i]) == closed, (t, locked)
        assert bool(res["release"][i]) == (t >= 0.5)
        assert float(res["closedTime"][i]) == pytest.approx(closed_time, abs=2e-9)

