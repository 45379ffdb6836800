"""State nominals scaled to the size of the states (issue 9): an importer takes its absolute
tolerances from them (fmpy's CVODE and our CS solver: atol = rtol*nominal).

- Fast derivative states with the unit nominal were held w times tighter than their position:
  Control.Components.SecondOrder's yd (the 40 Hz servo valve of TransferFunctionBrakeLine in
  GearWalkBraking: 251 times) and Hydraulic.Components.ServoValve3Way's v_x (80 Hz: 503 times, the
  two steering valves of NoseGearSteering). With the nominal w: GearWalkBraking CS 85525 -> 62518
  steps and ME 146725 -> 114546 derivative calls; NoseGearSteering CS 782 -> 559 steps and ME
  1099 -> 873 derivative calls (fmpy's CVODE, rtol 1e-6, the experiment's stop time).
- States far below their unit nominal were not error-controlled at all: the oil charges of the
  bond-graph brake channel (q = C*p, 4e-7 m3 at 20 MPa, below their absolute tolerance 1e-6) and
  its spool momentum (1/w_n = 3e-3). Their nominals are now C*1e7 Pa and 1/w_n.
"""

from __future__ import annotations

import math

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402

TWO_PI = 2 * 3.14159265358979
BETA = 1.2e9  # AntiSkidData.beta
W_SPOOL = TWO_PI * 50  # AntiSkidData.wn

NOMINALS = [
    ("LandingGear.Examples.GearWalkBraking", "actuator.valve.yd", TWO_PI * 40, "actuator.valve.y", 1.0),
    ("LandingGear.Examples.NoseGearSteering", "valvePush.v_x", TWO_PI * 80, "valvePush.x", 1.0),
    ("LandingGear.Examples.NoseGearSteering", "valvePull.v_x", TWO_PI * 80, "valvePull.x", 1.0),
    # spool of the bond graph: position the displacement of C1 (a full stroke 1), momentum I1*v with
    # I1 = 1/w_n^2 and v a stroke in 1/w_n
    ("LandingGear.Examples.AntiSkidLandingBondGraph", "innerLeft.spoolMass.p", 1 / W_SPOOL,
     "innerLeft.spoolSpring.q", 1.0),
    # oil charges q = V/beta*p at the pressure scale 1e7 Pa
    ("LandingGear.Examples.AntiSkidLandingBondGraph", "innerLeft.lineVolume.q", 5e-5 / BETA * 1e7, None, None),
    ("LandingGear.Examples.AntiSkidLandingBondGraph", "innerLeft.chamber.q", (2e-5 + 6.9e-3 * 1e-3) / BETA * 1e7,
     None, None),
    # the actuator: stroke and patch position on the 1 mm gap, body compression 1e4 N/kContact
    ("LandingGear.Examples.AntiSkidLandingBondGraph", "innerLeft.returnSpring.q", 1e-3, "innerLeft.xPatch", 1e-3),
    ("LandingGear.Examples.AntiSkidLandingBondGraph", "innerLeft.bodyStiffness.q", 1e4 / 5e7, None, None),
    # the inertance flows of a hydraulic line: the flow at 1 m/s mean velocity, pi D^2/4 * 1 m/s (D = 4 mm);
    # with the unit nominal fmpy's CVODE at rtol 1e-6 left the line pressure 0.5 MPa off
    # (tests/test_conform_closed_forms.py::test_servo_actuator_against_an_independent_integration)
    ("LandingGear.Tests.Hydraulic.ServoActuator", "line.q_a", TWO_PI / 8 * 0.004**2, "line.p", 1e5),
    ("LandingGear.Tests.Hydraulic.ServoActuator", "line.q_b", TWO_PI / 8 * 0.004**2, None, None),
]


def _state_nominals(fmu) -> dict:
    md = read_model_description(str(fmu))
    return {d.variable.derivative.name: float(d.variable.derivative.nominal or 1.0) for d in md.derivatives}


@pytest.mark.parametrize("model, state, nominal, companion, companion_nominal", NOMINALS,
                         ids=[f"{m.split('.')[-1]}-{s}" for m, s, *_ in NOMINALS])
def test_state_nominal_in_model_description(fmu_of, model, state, nominal, companion, companion_nominal):
    nominals = _state_nominals(fmu_of(model))
    assert nominals[state] == pytest.approx(nominal, rel=1e-9)
    if companion is not None:
        assert nominals[companion] == pytest.approx(companion_nominal, rel=1e-12)


def test_steering_valves_under_fmpy_cvode_take_fewer_derivative_calls(fmu_of):
    """NoseGearSteering in ME under fmpy's CVODE to its stop time: 1099 derivative calls with the unit
    nominal of the spool velocities, 873 with w_n; the valve position at the end agrees with a run at
    rtol 1e-9."""
    calls = {"n": 0}

    def count(msg):
        if "fmi2GetDerivatives" in msg:
            calls["n"] += 1

    fmu = str(fmu_of("LandingGear.Examples.NoseGearSteering"))
    res = simulate_fmu(fmu, fmi_type="ModelExchange", fmi_call_logger=count, output=["valvePush.x", "valvePush.v_x"])
    assert res["time"][-1] == pytest.approx(8.0)
    assert calls["n"] < 1000
    ref = simulate_fmu(fmu, fmi_type="ModelExchange", relative_tolerance=1e-9, output=["valvePush.x"])
    assert res["valvePush.x"][-1] == pytest.approx(ref["valvePush.x"][-1], abs=1e-5)
    assert math.isfinite(res["valvePush.v_x"][-1])
