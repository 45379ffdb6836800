"""Every example of LandingGear.Examples builds to an FMI 2.0 ME+CS FMU that fmpy validates, and
whose states follow rumoca's own simulation over the first part of the run (1e-3 relative).

Examples with top-level inputs (the co-simulation parts) are run with their start inputs."""

from __future__ import annotations

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear import library  # noqa: E402
from landinggear.simulate import simulate  # noqa: E402

EXAMPLES = library.example_models()
HORIZON = 0.15  # seconds of each example compared with rumoca (keeps the suite fast)
RTOL = 1e-8  # of both integrators; a state's absolute tolerance is RTOL * its nominal value


@pytest.fixture(scope="session")
def example_fmus(fmu_of):
    built, errors = {}, {}
    for m in EXAMPLES:
        try:
            built[m] = fmu_of(m)
        except Exception as exc:  # noqa: BLE001 -- reported by the test of that model
            errors[m] = str(exc)
    return built, errors


def _standalone(example_fmus, model):
    """(FMU path, model description) of an example that runs on its own; skips the co-simulation
    parts with top-level inputs (rumoca's simulate needs their input values; the co-simulation
    tests cover them)."""
    built, errors = example_fmus
    assert model in built, f"{model} did not build: {errors.get(model)}"
    fmu = str(built[model])
    md = read_model_description(fmu)
    if any(v.causality == "input" for v in md.modelVariables):
        pytest.skip("top-level inputs: a co-simulation part (covered by the co-simulation tests)")
    return fmu, md


@pytest.mark.parametrize("model", EXAMPLES)
def test_example_builds_and_validates(example_fmus, model):
    built, errors = example_fmus
    assert model in built, f"{model} did not build: {errors.get(model)}"
    assert validate_fmu(str(built[model])) == []


@pytest.mark.parametrize("model", EXAMPLES)
def test_example_matches_rumoca(example_fmus, model):
    fmu, md = _standalone(example_fmus, model)
    exp = library.experiment(model)
    stop = min(exp.get("StopTime", 1.0), HORIZON)
    dt = min(exp.get("Interval", stop / 100), stop / 50)
    ref = simulate(model, stop_time=stop, dt=dt, rtol=1e-8, atol=1e-10)
    nominal = {d.variable.derivative.name: float(d.variable.derivative.nominal or 1.0)
               for d in md.derivatives}
    states = [s for s in nominal if s in ref]
    for fmi_type in ("ModelExchange", "CoSimulation"):
        res = simulate_fmu(fmu, fmi_type=fmi_type, stop_time=stop, output_interval=dt,
                           relative_tolerance=RTOL, output=states)
        t = res["time"]
        keep = np.ones(len(t), bool)
        keep[1:] &= np.diff(t) > 0
        rt = np.asarray(ref.time)
        for te in rt[1:][np.diff(rt) == 0]:  # rumoca's event instants
            keep &= np.abs(t - te) > 2.5 * dt
        worst = (0.0, None)
        for name in states:
            r = np.interp(t[keep], rt, ref[name])
            scale = np.maximum(np.abs(r), 1e-3 * np.max(np.abs(ref[name])) + 1e-8)
            # relative error beyond ten times the absolute tolerance the integrators work to (a state
            # that decays to 1e-4 of its peak is only known to that absolute level)
            excess = np.maximum(np.abs(res[name][keep] - r) - 10 * RTOL * nominal[name], 0.0)
            err = float(np.max(excess / scale)) if keep.any() else 0.0
            if err > worst[0]:
                worst = (err, name)
        assert worst[0] < 1e-3, f"{model} {fmi_type}: {worst[1]} differs from rumoca by {worst[0]:.2e}"


# the dry anti-skid landing as documented in AntiSkidData (calibration note): 7.41 s, 282 m
FULL_RUN_VALUES = {
    "LandingGear.Examples.AntiSkidLanding": {"stopTime": 7.41, "stopDistance": 282.0},
    "LandingGear.Examples.AntiSkidLandingBondGraph": {"stopTime": 7.41, "stopDistance": 282.0},
    # seed 000 5.16: the same run braked by a pilot without anti-skid (PilotBraking)
    "LandingGear.Examples.PilotBrakingLanding": {"stopTime": 9.82, "stopDistance": 358.35},
}


@pytest.mark.parametrize("model", EXAMPLES)
def test_example_full_run_model_exchange_fmpy_defaults(example_fmus, model):
    """What a user does first: simulate_fmu(fmu) in ME with fmpy's default CVODE settings
    (500 steps per output interval, tolerance and step of the DefaultExperiment) runs the whole
    experiment (to its StopTime, or to the model's own terminate)."""
    fmu, md = _standalone(example_fmus, model)
    expected = FULL_RUN_VALUES.get(model, {})
    res = simulate_fmu(fmu, fmi_type="ModelExchange", output=list(expected) or None)
    stop = float(md.defaultExperiment.stopTime)
    assert res["time"][-1] > 0
    if model in FULL_RUN_VALUES:  # these end by terminate() once the aircraft is at 15 km/h
        assert res["time"][-1] < stop
    else:
        assert res["time"][-1] == pytest.approx(stop, rel=1e-9)
    for name, value in expected.items():
        assert res[name][-1] == pytest.approx(value, rel=5e-3), name


def test_gearwalk_cs_brake_relation_follows_the_pressure(example_fmus):
    """GearWalkBraking, PBM + fuzzy law, Co-Simulation: the disc brake gives torque when the line
    pressure is at or above P0 = 5e5 Pa (y = if u >= P0 then k*u else 0). The pressure touches P0
    at t = 1.2028 s and rises again at once; the CS FMU used to drop that second crossing as
    numerical jitter and kept the torque off while the pressure climbed to 10 MPa."""
    from landinggear.run import run

    built, errors = example_fmus
    model = "LandingGear.Examples.GearWalkBraking"
    assert model in built, errors.get(model)
    r = run(model, {"law": "pbmFuzzy"}, stop_time=2.2, record=["brakeTorque", "actuator.y"], interface="cs",
            fmu=built[model])
    assert r.status == "ok", r.error
    p, torque = np.asarray(r.values["actuator.y"]), np.asarray(r.values["brakeTorque"])
    on = p > 1.01 * 5e5
    assert on.sum() > 50
    assert np.all(torque[on] > 0)
    k = torque[on] / p[on]  # torque per pascal, constant
    assert np.allclose(k, k[0], rtol=1e-6)
