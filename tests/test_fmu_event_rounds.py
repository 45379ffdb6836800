"""Event iteration in one fmi2NewDiscreteStates call, and relations that hold with equality.

The runtime iterates an event to its fixed point inside fmi2NewDiscreteStates and reports
``newDiscreteStatesNeeded = false`` (README, ME flags). That answer is only right if the internal
iteration really reaches the fixed point: a when-clause whose condition becomes true because of
the clause's own change in the same instant must fire again before the call returns.

``Cascade``: ``when {time >= 0.5, pre(n) >= 1, pre(n) >= 2} then n = pre(n) + 1;`` -- at t = 0.5
the first condition fires (n = 1), then ``pre(n) >= 1`` becomes true in the next round (n = 2),
then ``pre(n) >= 2`` (n = 3); Modelica appendix B: n = 3 after the event (rumoca's simulator: 3).
Before, the FMU gave n = 1: rumoca's zero domain ``NonPositive`` (the relation holds at z = 0,
``>=``/``<=``) was read as strict, so ``pre(n) >= 1`` was false at pre(n) = 1.
"""

from __future__ import annotations

import textwrap

import pytest

SOURCE = """
model Cascade "a when-clause that fires again in the same instant: n jumps from 0 to 3 at t = 0.5"
  discrete Integer n(start = 0, fixed = true);
  Boolean go = time >= 0.5;
  Boolean geq = pre(n) >= 1 "holds with equality";
  Boolean gt = pre(n) > 1 "strict";
  Boolean leq = pre(n) <= 1;
  Boolean lt = pre(n) < 1;
equation
  when {go, pre(n) >= 1, pre(n) >= 2} then
    n = pre(n) + 1;
  end when;
  annotation (experiment(StopTime=1, Interval=0.01));
end Cascade;
"""


@pytest.fixture(scope="module")
def cascade(tmp_path_factory):
    from landinggear.build import build_fmu

    d = tmp_path_factory.mktemp("cascade")
    src = d / "Cascade.mo"
    src.write_text(textwrap.dedent(SOURCE))
    return src, build_fmu("Cascade", out_dir=d / "fmus", file=src)


def _me(fmu):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model

    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    m = FMU2Model(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="cascade")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    return m, vr


def test_one_new_discrete_states_call_reaches_the_fixed_point(cascade):
    _, fmu = cascade
    m, vr = _me(fmu)
    needed, terminate, nominals, values, time_defined, t_next = m.newDiscreteStates()
    assert not needed and time_defined and t_next == pytest.approx(0.5)
    # pre(n) = 0 at the start: the relations on it, with and without equality
    assert m.getInteger([vr["n"]]) == [0]
    assert m.getBoolean([vr["geq"], vr["gt"], vr["leq"], vr["lt"]]) == [False, False, True, True]
    m.enterContinuousTimeMode()
    m.setTime(t_next)
    m.enterEventMode()
    needed = m.newDiscreteStates()[0]
    assert not needed
    assert m.getInteger([vr["n"]]) == [3]
    # a second call changes nothing: newDiscreteStatesNeeded = false was the truth
    assert not m.newDiscreteStates()[0]
    assert m.getInteger([vr["n"]]) == [3]
    m.terminate()
    m.freeInstance()


def test_equality_relations_on_integers(cascade):
    """pre(n) = 1 exactly: >= and <= hold, > and < do not (CS run, compared after the event)."""
    from landinggear.run import run

    src, fmu = cascade
    res = run("Cascade", {}, stop_time=1.0, fmu=fmu, record=["n", "geq", "gt", "leq", "lt"], interface="cs")
    assert res.status == "ok", res.error
    assert res.values["n"][-1] == 3
    # after the event pre(n) = n = 3: >= 1 true, > 1 true, <= 1 false, < 1 false
    assert [bool(res.values[k][-1]) for k in ("geq", "gt", "leq", "lt")] == [True, True, False, False]


def test_event_iterations_allocate_nothing_after_the_first(cascade):
    """The event iteration of a model with when-equations keeps a copy of P per round (to solve a
    round again holding the branches that fire, lg_events.c). It was allocated and freed on every
    fmi2NewDiscreteStates call (one importer allocation per event iteration); now once per
    instance, at the first event iteration, and freed with the instance."""
    import shutil

    from fmpy import calloc, extract, free, read_model_description
    from fmpy.fmi2 import (FMU2Model, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

    _, fmu = cascade
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    allocs = []

    def allocate(n, size):
        allocs.append(n * size)
        return calloc(n, size)

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, inst, status, cat, msg: None)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(allocate)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    unz = extract(str(fmu))
    try:
        m = FMU2Model(guid=md.guid, unzipDirectory=unz, modelIdentifier=md.modelExchange.modelIdentifier,
                      instanceName="cascade")
        m.instantiate(callbacks=cb)
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.exitInitializationMode()
        m.newDiscreteStates()
        m.enterContinuousTimeMode()
        after_first = len(allocs)
        for k in range(20):  # the event at t = 0.5 (n: 0 -> 3), then 19 event iterations that change nothing
            m.setTime(0.5 + 0.01 * k)
            m.enterEventMode()
            assert not m.newDiscreteStates()[0]
            m.enterContinuousTimeMode()
        assert m.getInteger([vr["n"]]) == [3]
        assert len(allocs) == after_first  # was after_first + 20: one (np + 1 doubles) per call
        m.terminate()
        m.freeInstance()
    finally:
        shutil.rmtree(unz, ignore_errors=True)
