"""terminateAtStop (issue 15 section 3): the examples that end their run by terminate() below the
stop speed can instead raise the Boolean output `stopped` and run on, for importers that treat
terminate() as an error.  PilotBrakingLanding (one braked wheel, seed 001 stop speed 15 km/h):
the default run terminates at the stop; with terminateAtStop = false the same trajectory runs past
it to the stop time, `stopped` is true, and the summary outputs hold the values of the terminated
run (tRun and sRun integrate `if running`, which is false from the stop on).
"""

from __future__ import annotations

import pytest

from landinggear.run import run

M = "LandingGear.Examples.PilotBrakingLanding"


def test_terminate_at_stop_can_become_a_flag():
    term = run(M, interface="cs")
    assert term.status == "terminated", term.error
    t_stop = term.end_time
    assert term.final["aircraftSpeed"] == pytest.approx(15 / 3.6, rel=1e-3)
    assert term.final["stopped"] in (True, 1, 1.0)
    flag = run(M, {"terminateAtStop": False}, stop_time=t_stop + 1.0, interface="cs")
    assert flag.status == "ok", flag.error
    assert flag.end_time == pytest.approx(t_stop + 1.0, abs=1e-9)
    assert flag.final["stopped"] in (True, 1, 1.0)
    for name in ("stopTime", "stopDistance"):
        assert flag.final[name] == pytest.approx(term.final[name], rel=1e-9), name
    assert flag.final["aircraftSpeed"] < 15 / 3.6     # the aircraft rolled on below the stop speed
    # before the stop the flag run is not stopped
    early = run(M, {"terminateAtStop": False}, stop_time=0.5 * t_stop, interface="cs")
    assert early.status == "ok" and early.final["stopped"] in (False, 0, 0.0)
