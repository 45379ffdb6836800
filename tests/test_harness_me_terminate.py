"""The harness's Model Exchange run records the row after a terminating event.

fmpy's ME loop samples the values before an event and, when the event iteration asks to stop
(terminateSimulation), leaves without the values after it. The Co-Simulation path and the
literal importer (tests/me_driver.py) end with the values after the event iteration; the
harness's ME path (harness/runner.py, _record_after_terminating_event) must do the same, so that
conform compares like with like at the end of a terminated run.

Closed form of the model below: x = t, the relation x >= tEnd fires at t = tEnd = 0.37 s, where
stopped becomes true, n counts that event (0 -> 1) and terminate() ends the run.
"""

from __future__ import annotations

import pytest

from landinggear.harness.backends import run_fmu

SOURCE = """
model TerminateLatch "terminate() at the event where a discrete output changes"
  parameter Real tEnd = 0.37 "the run ends when x reaches tEnd";
  Real x(start=0, fixed=true) "x = time";
  output Boolean stopped "true from the terminating event on";
  discrete output Integer n(start=0, fixed=true) "number of stop events";
equation
  der(x) = 1;
  stopped = x >= tEnd;
  when stopped then
    n = pre(n) + 1;
    terminate("x reached tEnd");
  end when;
  annotation (experiment(StopTime=1, Interval=0.1));
end TerminateLatch;
"""
T_END = 0.37


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return fmu_of("TerminateLatch", source=SOURCE)


@pytest.mark.parametrize("interface", ["me", "cs"])
def test_terminated_run_ends_with_the_values_after_the_event(fmu, interface):
    r = run_fmu(fmu, "TerminateLatch", interface=interface, outputs=["stopped", "n"])
    assert r.status == "terminated", r.error
    assert r.end_time == pytest.approx(T_END, abs=1e-6)
    assert r.time[-1] == pytest.approx(T_END, abs=1e-6)
    assert bool(r.values["stopped"][-1]) and int(r.values["n"][-1]) == 1  # after the event
    assert r.final["n"] == 1 and r.final["stopped"] in (True, 1, 1.0)
    before = r.time < T_END - 1e-6
    assert before.any() and not any(r.values["stopped"][before]) and not any(r.values["n"][before])
