"""rumoca's simulator path (`landinggear simulate`): parameter changes reach time events too."""

from __future__ import annotations

import pytest

from landinggear.simulate import SimulationFailed, simulate

MODEL = "LandingGear.Tests.Hybrid.TimeEventParameters"


def test_changed_time_thresholds_move_the_events():
    # der(x) = 1 from tOn, terminate at tStop: x(end) = tStop - tOn; rumoca folds the thresholds at
    # compile time, so a plain simulation-time override would keep the defaults 0.2 s and 0.9 s
    tr = simulate(MODEL, stop_time=2.0, params={"tStop": 1.0, "tOn": 0.6}, dt=0.01)
    assert tr.time[-1] == pytest.approx(1.0, abs=1e-9)
    assert tr.final("x") == pytest.approx(0.4, abs=1e-6)
    tr = simulate(MODEL, stop_time=2.0, dt=0.01)
    assert tr.time[-1] == pytest.approx(0.9, abs=1e-9)
    assert tr.final("x") == pytest.approx(0.7, abs=1e-6)


def test_unknown_parameter_lists_the_closest():
    from landinggear.library import LibraryError

    with pytest.raises(LibraryError, match="no parameter 'tstop'.*tStop"):
        simulate(MODEL, params={"tstop": 1.0})


def test_assert_failure_is_a_clear_error():
    with pytest.raises(SimulationFailed, match="v0 must be > 0, got v0 = -1"):
        simulate("LandingGear.Tests.Validation.CoastDown", params={"v0": -1.0})
