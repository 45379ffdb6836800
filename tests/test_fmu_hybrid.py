"""FMUs of the hybrid test models (LandingGear.Tests.Hybrid) against rumoca's own simulation.

Each FMU is built once per session (rumoca target, gcc -O1).  For every model: fmpy's validator
reports nothing; Model Exchange (fmpy + CVODE) and Co-Simulation (embedded solver) agree with
rumoca at the output points away from events (1e-3 relative); the event times of ME agree
within 1e-4 s; terminate() ends both at the same time; a bad parameter gives fmi2Error with
the model's own assertion message.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear import library  # noqa: E402

PKG = "LandingGear.Tests.Hybrid"
# model -> (discrete variable whose changes mark events, or None)
MODELS = {
    "BouncingBall": "bounces",
    "SampledPI": "ticks",
    "HysteresisRelay": "switches",
    "StickSlip": "stuck",
    "ReliefVolume": "open",
    "TerminateOnGround": None,
    "AlgebraicLoop": None,
    "LargeEffortDifference": None,
}


@pytest.fixture(scope="session")
def hybrid_fmus(fmu_of):
    return {m: fmu_of(f"{PKG}.{m}") for m in MODELS}


def _states(fmu):
    md = read_model_description(str(fmu))
    return [d.variable.derivative.name for d in md.derivatives]


def _event_times(time, values=None):
    """Times that appear twice in a result (pre/post event values), plus jumps of ``values``."""
    t = np.asarray(time)
    ev = set(t[1:][np.diff(t) == 0].tolist())
    if values is not None:
        v = np.asarray(values, dtype=float)
        idx = np.nonzero(np.diff(v) != 0)[0]
        ev |= {float(t[i + 1]) for i in idx if t[i + 1] == t[i]} | set()
    return sorted(ev)


def _discrete_change_times(time, values):
    t = np.asarray(time)
    v = np.asarray(values, dtype=float)
    return [float(t[i + 1]) for i in np.nonzero(np.diff(v) != 0)[0]]


def _compare_states(model, ref, res, states, dt, what):
    ev = _event_times(ref.time)
    ev += _discrete_change_times(ref.time, ref[MODELS[model]]) if MODELS[model] else []
    t = res["time"]
    keep = np.ones(len(t), bool)
    keep[1:] &= np.diff(t) > 0
    keep[:-1] &= np.diff(t) > 0
    ev = sorted(set(ev))
    spacing = np.min(np.diff(ev)) if len(ev) > 1 else np.inf
    window = min(2.5 * dt, 0.2 * spacing)
    for te in ev:
        keep &= np.abs(t - te) > window
    keep &= t <= ref.time[-1]
    assert keep.sum() > 10, f"{model}: too few points away from events"
    for name in states:
        r = np.interp(t[keep], ref.time, ref[name])
        f = res[name][keep]
        scale = np.maximum(np.abs(r), 1e-3 * np.max(np.abs(ref[name])) + 1e-12)
        err = np.max(np.abs(f - r) / scale)
        assert err < 1e-3, f"{model} {what}: {name} differs from rumoca by {err:.2e} (relative)"


@pytest.mark.parametrize("model", list(MODELS))
def test_validate(hybrid_fmus, model):
    assert validate_fmu(str(hybrid_fmus[model])) == []


@pytest.mark.parametrize("model", list(MODELS))
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_against_rumoca(hybrid_fmus, references, model, fmi_type):
    fmu = hybrid_fmus[model]
    exp = library.experiment(f"{PKG}.{model}")
    stop, dt = exp["StopTime"], exp["Interval"]
    ref = references(f"{PKG}.{model}")
    states = _states(fmu)
    outs = states + ([MODELS[model]] if MODELS[model] else [])
    # (rtol 1e-9 for both: states that pass through zero are compared at 1e-3 of their largest
    # value, about 5e-7 absolute for StickSlip's v; CVODE in CS controls its local error, and
    # at rtol 1e-8 its global error there was 9e-7)
    res = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=stop, output_interval=dt,
                       relative_tolerance=1e-9, output=outs)
    _compare_states(model, ref, res, states, dt, fmi_type)
    if MODELS[model] and fmi_type == "ModelExchange":
        # event times: every change of the discrete variable, within 1e-4 s
        rt = _discrete_change_times(ref.time, ref[MODELS[model]])
        ft = _discrete_change_times(res["time"], res[MODELS[model]])
        assert len(rt) > 0
        assert len(ft) == len(rt), f"{model}: {len(ft)} events in the FMU, {len(rt)} in rumoca"
        # (the first events: later ones carry the accumulated integration error of both tools)
        worst = max(abs(a - b) for a, b in list(zip(rt, ft))[:10])
        assert worst < 1e-4, f"{model}: event times differ by up to {worst:.2e} s"
    if MODELS[model] and fmi_type == "CoSimulation":
        # the discrete variable on the output grid (outside events) matches rumoca
        rv = np.asarray(ref[MODELS[model]], float)
        t = res["time"]
        ev = _discrete_change_times(ref.time, rv)
        ok = [i for i in range(len(t)) if all(abs(t[i] - e) > 1.5 * dt for e in ev)]
        fv = np.asarray(res[MODELS[model]], float)[ok]
        idx = np.searchsorted(ref.time, t[ok], side="right") - 1
        assert np.array_equal(fv, rv[idx])


def test_bouncing_ball_closed_form(hybrid_fmus):
    res = simulate_fmu(str(hybrid_fmus["BouncingBall"]), fmi_type="CoSimulation", stop_time=1.0,
                       output_interval=0.001, output=["h", "v", "bounces"])
    t1 = math.sqrt(2 * 1.0 / 9.81)
    i = int(np.argmax(res["bounces"] >= 1))
    assert abs(res["time"][i] - t1) < 1.5e-3  # first bounce within one output interval
    # just after the bounce: v = e * g * t1 (up), energy lost by e^2
    j = i + 5
    v_expected = 0.8 * 9.81 * t1 - 9.81 * (res["time"][j] - t1)
    assert abs(res["v"][j] - v_expected) < 1e-6 * 10


def test_terminate(hybrid_fmus, references):
    ref = references(f"{PKG}.TerminateOnGround")
    t_hit = (10 + math.sqrt(100 + 2 * 9.81 * 0.5)) / 9.81
    assert ref.termination and abs(ref.time[-1] - t_hit) < 1e-4
    for fmi_type in ("ModelExchange", "CoSimulation"):
        res = simulate_fmu(str(hybrid_fmus["TerminateOnGround"]), fmi_type=fmi_type, stop_time=5,
                           output_interval=0.01, output=["h", "v"])
        assert abs(res["time"][-1] - t_hit) < 1e-4, f"{fmi_type} stopped at {res['time'][-1]}"


def test_algebraic_loop_residuals(hybrid_fmus):
    res = simulate_fmu(str(hybrid_fmus["AlgebraicLoop"]), fmi_type="CoSimulation", stop_time=3,
                       output_interval=0.05, output=["x", "y", "z"])
    x, y, z = res["x"], res["y"], res["z"]
    assert np.max(np.abs(y + 2 * np.sin(z) - x)) < 1e-8
    assert np.max(np.abs(z - 0.3 * y ** 3 - 0.2 * x)) < 1e-8


def test_relief_valve_equilibrium(hybrid_fmus):
    res = simulate_fmu(str(hybrid_fmus["ReliefVolume"]), fmi_type="CoSimulation", stop_time=0.5,
                       output_interval=0.01, output=["p", "open"])
    p_eq = (1e-4 + 1e-10 * 2e7) / (1e-10 + 1e-13)
    assert abs(res["p"][-1] - p_eq) / p_eq < 1e-4
    assert res["open"][-1]


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_bad_parameter_gives_assert_message(hybrid_fmus, fmi_type):
    messages = []

    def logger(component, instance, status, category, message):
        messages.append((status, message.decode() if isinstance(message, bytes) else message))

    from landinggear.harness.backends import restore_fmpy_logger_proxy

    try:
        with pytest.raises(Exception) as exc:
            simulate_fmu(str(hybrid_fmus["BouncingBall"]), fmi_type=fmi_type, stop_time=1,
                         start_values={"e": -0.5}, logger=logger)
    finally:
        restore_fmpy_logger_proxy()  # fmpy's proxy would keep pointing at the freed logger
    assert "status 3" in str(exc.value) or "error" in str(exc.value).lower()
    text = " ".join(m for _, m in messages)
    assert "e must be in (0, 1], got -0.5" in text
    assert any(s == 3 for s, _ in messages)  # fmi2Error


def test_parameter_change_recomputes(hybrid_fmus):
    # h0 is the start of h (a dependent start value): setting h0 moves the first bounce
    res = simulate_fmu(str(hybrid_fmus["BouncingBall"]), fmi_type="CoSimulation", stop_time=1.0,
                       output_interval=0.001, start_values={"h0": 2.0}, output=["h", "bounces"])
    assert abs(res["h"][0] - 2.0) < 1e-12
    i = int(np.argmax(res["bounces"] >= 1))
    assert abs(res["time"][i] - math.sqrt(4 / 9.81)) < 1.5e-3


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_small_difference_of_large_efforts(hybrid_fmus, fmi_type):
    """ps = p + dp is solved exactly (affine in dp); ps = pn + dn + dn^3/c^2 by Newton, whose
    difference step must see a 1e3 Pa unknown crossing zero next to 2e7 Pa terms."""
    res = simulate_fmu(str(hybrid_fmus["LargeEffortDifference"]), fmi_type=fmi_type,
                       relative_tolerance=1e-9, output=["ps", "p", "dp", "pn", "dn"])
    t = res["time"]
    assert t[-1] == pytest.approx(2.0)
    P0, A, k, w, c = 2e7, 1e3, 10.0, 2 * math.pi, 1e3
    p = P0 + A * k / (k * k + w * w) * (k * np.sin(w * t) - w * np.cos(w * t) + w * np.exp(-k * t))
    # p to the integrator's tolerance (1e-9 of 2e7 Pa, with some global error growth)
    assert np.max(np.abs(res["p"] - p)) < 0.2
    # both algebraic equations hold to the rounding of their 2e7 Pa terms (4e-9 Pa per ulp)
    assert np.max(np.abs(res["ps"] - res["p"] - res["dp"])) < 1e-7
    assert np.max(np.abs(res["ps"] - res["pn"] - res["dn"] - res["dn"] ** 3 / c**2)) < 1e-7
    # dn crosses zero (amplitude several hundred pascals both ways)
    assert res["dn"].min() < -400 and res["dn"].max() > 400


def test_logging_after_a_harness_run_does_not_crash(hybrid_fmus, tmp_path):
    """fmpy.simulate_fmu(logger=...) leaves fmpy's process-wide logger proxy pointing at a freed
    callback; the harness points it back at a permanent one, so an FMU that logs later through
    fmpy's default callbacks works (run in a child process: the failure is a segfault)."""
    import subprocess
    import sys

    script = tmp_path / "after_run.py"
    script.write_text(f"""
import gc
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
from landinggear.harness.backends import run_fmu
fmu = {str(hybrid_fmus["BouncingBall"])!r}
for _ in range(3):
    r = run_fmu(fmu, "BouncingBall", parameters={{"e": -0.5}}, stop_time=0.1)
    assert r.error and "e must be in (0, 1]" in r.error, r.error
gc.collect()
md = read_model_description(fmu)
s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier,
              instanceName="later")
s.instantiate()
e = next(v for v in md.modelVariables if v.name == "e")
s.setReal([e.valueReference], [-0.5])
s.setupExperiment(startTime=0)
s.enterInitializationMode()
try:
    s.exitInitializationMode()   # the assert logs through fmpy's default callbacks
except Exception:
    pass
print("survived")
""")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "survived" in r.stdout, r.stderr[-2000:]


@pytest.fixture(scope="module")
def friction_fmu(fmu_of):
    return fmu_of("LandingGear.Tests.Rotational.FrictionRigid")


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_stick_slip_with_pre_in_the_root_function(friction_fmu, fmi_type):
    """InertiaWithFriction sticks again when `pre(dir)*w < 0`: a root function with pre() in it,
    which must see the direction set at the break-away event (pre(v) = v between events). The
    drive 0.5 + 7 sin(2t) breaks away at 6 N.m both ways: stuck -> |w| = 0 and |friction| <= 6,
    sliding -> friction 3 N.m, slipping forward and backward; w(6 s) = -3.659 rad/s (rumoca)."""
    r = simulate_fmu(str(friction_fmu), fmi_type=fmi_type, output_interval=0.005,
                     output=["rotor.w", "bearing.stuck", "bearing.tau_fric"])
    stuck = r["bearing.stuck"] > 0.5
    w, tf = r["rotor.w"], r["bearing.tau_fric"]
    assert stuck.any() and (~stuck).any()
    assert np.max(np.abs(w[stuck])) < 1e-6
    assert np.max(np.abs(tf[stuck])) <= 6.0 + 1e-6
    assert np.allclose(np.abs(tf[~stuck & (np.abs(w) > 1e-3)]), 3.0)
    assert np.min(w) < -0.5 and np.max(w) > 0.5
    # it sticks at least three times (forward slip, backward slip, forward again)
    assert int(np.sum(np.diff(stuck.astype(int)) == 1)) >= 2
    assert w[-1] == pytest.approx(-3.6587, abs=2e-3)


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_torn_algebraic_block(fmu_of, fmi_type):
    """BrakeHydraulics.ValveDivider has a 7-unknown algebraic block (valve land flows and
    pressures) that rumoca tears to one unknown: the FMU solves Newton on the tear unknown with
    the six causal steps exact (a Newton on all seven, pressures of 1e7 Pa next to flows of
    1e-9 m3/s, did not converge). Closed form: the centred valve divides the pressure,
    p = (pS + pT)/2 = 10400662.5 Pa."""
    fmu = fmu_of("LandingGear.Tests.BrakeHydraulics.ValveDivider")
    # (1 Pa of 1e7 Pa is 1e-7: rtol 1e-8; with 1e-6 CVODE in CS ended 5 Pa short of it)
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["line.pm"],
                     relative_tolerance=1e-8 if fmi_type == "CoSimulation" else None)
    assert r["time"][-1] == pytest.approx(10.0)
    assert r["line.pm"][-1] == pytest.approx((2.07e7 + 101325) / 2, abs=1.0)


def test_break_away_located_exactly_on_the_limit(fmu_of):
    """Rotational.BearingStickSlip: the spring load reaches tau_static linearly in time, so
    CVODE (fmpy, Model Exchange) locates the break-away root exactly on |tau| = tau_static. The
    friction's mode equations read the Boolean conditions that fired the event (not a comparison
    evaluated again on the boundary, which kept the bearing stuck for ever). Checked: the body
    breaks away and stick-slips (19 mode changes), the drive's work equals heat plus stored
    energy, and ME follows CS."""
    fmu = fmu_of("LandingGear.Tests.Rotational.BearingStickSlip")
    out = ["body.w", "W_drive", "Q_heat", "E_stored", "nModeChanges"]
    me = simulate_fmu(str(fmu), fmi_type="ModelExchange", relative_tolerance=1e-9, output=out)
    cs = simulate_fmu(str(fmu), fmi_type="CoSimulation", relative_tolerance=1e-9, output=out)
    for r in (me, cs):
        assert int(r["nModeChanges"][-1]) == 19
        assert r["W_drive"][-1] == pytest.approx(r["Q_heat"][-1] + r["E_stored"][-1], rel=1e-6)
    assert me["body.w"][-1] == pytest.approx(cs["body.w"][-1], rel=1e-5)
    default = simulate_fmu(str(fmu), fmi_type="ModelExchange", output=["nModeChanges"])
    assert default["nModeChanges"][-1] > 10  # with fmpy's defaults too: it does not stay stuck


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_second_crossing_right_after_an_event(fmu_of, fmi_type):
    """The indicator is next to zero after the first event and crosses back 20 us later: a real
    crossing, not the numerical jitter of the event that put it there (the CS FMU used to drop
    it and kept y >= 1 false: GearWalkBraking's brake torque stayed off for 0.7 s)."""
    # (rumoca 0.10.2's own simulator misses both events of this model: compared with the closed form)
    fmu = fmu_of(f"{PKG}.TouchAndReturn")
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["above", "changes"])
    assert int(r["changes"][-1]) == 2
    assert r["above"][-1] == pytest.approx(1 - 2 * math.sqrt(1e-4 / 1e6), abs=1e-7)
