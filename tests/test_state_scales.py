"""Every state of the strut and hydraulic line models within a bounded ratio of its nominal
(landinggear.state_scales, issue 9): an importer's absolute tolerance is rtol*nominal, so a state at
1e-3 of its nominal (OleoPneumaticStrut.oilTransferred with nominal 1 m3 against 1.55e-3 m3 in
DropTest, Line.q_a/q_b with 1 m3/s against 6e-5 m3/s) is held 1000 times looser than rtol."""

from __future__ import annotations

import pytest

pytest.importorskip("fmpy")
from landinggear.state_scales import HIGH, LOW, flagged, state_table  # noqa: E402

MODELS = [
    ("LandingGear.Examples.DropTest", None),
    ("LandingGear.Tests.Hydraulic.ServoActuator", None),
    ("LandingGear.Tests.ShockAbsorbers.EmergencyValve", None),
]


@pytest.mark.parametrize("model, stop", MODELS, ids=[m.split(".")[-1] for m, _ in MODELS])
def test_states_within_bounds_of_their_nominals(fmu_of, model, stop):
    table = state_table(str(fmu_of(model)), stop)
    assert table
    assert flagged(table, LOW, HIGH) == []


def test_flagged_finds_a_unit_nominal_volume():
    """The survey's rule: 1.55e-3 m3 with nominal 1 is flagged, with nominal A*s_max it is not; a
    state zero to rounding is not flagged."""
    assert [r[0] for r in flagged([("v", 1.0, 1.55e-3)])] == ["v"]
    assert flagged([("v", 5e-3 * 0.35, 1.55e-3), ("w", 1.0, 4e-16)]) == []
