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
    # rumoca's state coordinates ($state_coordinates[k]) take the nominal of the variable they stand
    # for: the NH90 chamber pressures (1.5e7 Pa) and oil volumes (2e-3 m3) had nominal 1
    ("LandingGear.Examples.NH90HardLanding", None),
    # HeatSink.E_in (4.9e6 J against nominal 1) and the brake Actuator's x, v (2.7e-3 m, 4.8e-3 m/s)
    ("LandingGear.Examples.PilotBrakingLanding", None),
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


def test_coordinate_rows_pair_each_coordinate_with_its_variable():
    """The identity rows rumoca writes for its state coordinates, as one tensor row
    (coordinates 0..1 against Y[5], Y[7]) and as a scalar row (Y[2] - Y[9]); a row that is not a
    plain difference of a coordinate and a variable (Y[3] - 2*Y[8], Y[5] - Y[6], a coordinate minus
    Y[5]*Y[5] in a register a load had filled) pairs nothing."""
    from landinggear.fmu.modelgen import _coordinate_rows

    tensor = [{"TensorLoad": {"dst_start": 0, "input": "Y", "input_start": 0, "count": 2, "lanes": 1}},
              {"LoadY": {"dst": 2, "index": 5}}, {"LoadY": {"dst": 3, "index": 7}},
              {"TensorBinary": {"dst_start": 4, "op": "Sub", "lhs_start": 0, "rhs_start": 2, "count": 2,
                                "lhs_stride": 1, "rhs_stride": 1, "lanes": 1}},
              {"StoreOutputRange": {"start": 4, "count": 2, "stride": 1}}]
    scalar = [{"LoadY": {"dst": 0, "index": 9}}, {"LoadY": {"dst": 1, "index": 2}},
              {"Binary": {"dst": 2, "op": "Sub", "lhs": 0, "rhs": 1}}, {"StoreOutput": {"src": 2}}]
    scaled = [{"LoadY": {"dst": 0, "index": 3}}, {"LoadY": {"dst": 1, "index": 8}},
              {"LoadP": {"dst": 2, "index": 0}}, {"Binary": {"dst": 3, "op": "Mul", "lhs": 2, "rhs": 1}},
              {"Binary": {"dst": 4, "op": "Sub", "lhs": 0, "rhs": 3}}, {"StoreOutput": {"src": 4}}]
    algebraic = [{"LoadY": {"dst": 0, "index": 5}}, {"LoadY": {"dst": 1, "index": 6}},
                 {"Binary": {"dst": 2, "op": "Sub", "lhs": 0, "rhs": 1}}, {"StoreOutput": {"src": 2}}]
    # registers a load filled and an operation overwrote: coordinates 2..3 against Y[5]*Y[5], Y[6]*Y[6]
    reused = [{"TensorLoad": {"dst_start": 0, "input": "Y", "input_start": 2, "count": 2, "lanes": 1}},
              {"LoadY": {"dst": 2, "index": 5}}, {"LoadY": {"dst": 3, "index": 6}},
              {"TensorBinary": {"dst_start": 2, "op": "Mul", "lhs_start": 2, "rhs_start": 2, "count": 2,
                                "lhs_stride": 1, "rhs_stride": 1, "lanes": 1}},
              {"TensorBinary": {"dst_start": 4, "op": "Sub", "lhs_start": 0, "rhs_start": 2, "count": 2,
                                "lhs_stride": 1, "rhs_stride": 1, "lanes": 1}},
              {"StoreOutputRange": {"start": 4, "count": 2, "stride": 1}}]
    solve = {"continuous": {"residual": {"scalar_programs": {"programs": [tensor, scalar, scaled, algebraic,
                                                                          reused]}}}}
    assert _coordinate_rows(solve, 4) == {0: 5, 1: 7, 2: 9}
