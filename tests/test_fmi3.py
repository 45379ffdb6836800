"""FMI 3.0 export (lg_fmi3.c over the same runtime core and model.c as the FMI 2.0 FMU).

- fmpy.validation finds nothing in the 3.0 FMUs (schema and rules of the FMI 3.0 XSDs);
- Co-Simulation 3.0 equals 2.0 within 1e-9 (the same solver: bit for bit here), Model Exchange
  (fmpy's CVODE on both) within its tolerance; the terminated run ends at the same time;
- earlyReturnAllowed: a step across the first bounce of BouncingBall (h0 = 1 m, g = 9.81) returns
  at t1 = sqrt(2 h0 / g) = 0.451524 s (and at the apex t1 (1 + e)); with eventModeUsed the
  importer handles the event in Event Mode and v jumps from -g t1 to +e g t1 (e = 0.8);
- FMU state serialise -> deserialise -> set continues bit for bit;
- fmi3GetAdjointDerivative is the transpose of the closed-form Jacobian of DirectionalDerivatives;
- the project's C importer (tests/c/fmu_loader3.c) runs the 3.0 FMUs in CS and ME;
- after terminate(): fmi3DoStep returns terminateSimulation at t = (v0 + sqrt(v0^2 + 2 g h0))/g,
  further steps are refused with fmi3Error, values stay readable.
The examples (every model of LandingGear.Examples) are compared by tests/test_fmi3_examples.py
(`make fmi3`).
"""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402
from fmu_instance import FMUInstance  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402
from landinggear.harness import arrays  # noqa: E402
from landinggear.run import run  # noqa: E402

HERE = Path(__file__).resolve().parent
MODELS = {
    "BouncingBall": "LandingGear.Tests.Hybrid.BouncingBall",
    "Terminate": "LandingGear.Tests.Hybrid.TerminateOnGround",
    "SampledPI": "LandingGear.Tests.Hybrid.SampledPI",
    "DD": "LandingGear.Tests.FMUState.DirectionalDerivatives",
    "DropTest": "LandingGear.Examples.DropTest",
}
T1 = math.sqrt(2 * 1.0 / 9.81)
T_HIT = (10 + math.sqrt(100 + 2 * 9.81 * 0.5)) / 9.81


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("fmi3_fmus")
    return {(k, v): build_fmu(m, out_dir=out, compiler="rumoca", opt="-O1", fmi=v)
            for k, m in MODELS.items() for v in (2, 3)}


def Slave(fmu, event_mode=False, early_return=False, kind="CS") -> FMUInstance:
    """An instance of a 3.0 FMU (fmpy FMU3Slave, or FMU3Model for kind "ME") that keeps its log."""
    flags = {"eventModeUsed": event_mode, "earlyReturnAllowed": early_return} if kind == "CS" else {}
    return FMUInstance(fmu, kind, "t3", **flags)


def test_fmi3_fmus_validate_and_carry_build_description(fmus):
    for k in MODELS:
        path = fmus[(k, 3)]
        assert validate_fmu(str(path)) == [], k
        md = read_model_description(str(path))
        assert md.fmiVersion == "3.0"
        assert [v.name for v in md.modelVariables if v.causality == "independent"] == ["time"]
        vrs = [v.valueReference for v in md.modelVariables]
        assert len(vrs) == len(set(vrs))                       # unique across types
        assert md.coSimulation.hasEventMode and md.coSimulation.mightReturnEarlyFromDoStep
        assert md.modelExchange.providesAdjointDerivatives
        names = zipfile.ZipFile(path).namelist()
        assert "sources/buildDescription.xml" in names and "sources/lg_fmi3.c" in names
        assert "sources/lg_fmi2.c" not in names                # one API layer per FMU
        assert any(n.startswith("binaries/x86_64-linux/") for n in names)
    # the same variables (names, types, value references) as the 2.0 FMU, plus time and indicators
    md2 = read_model_description(str(fmus[("DropTest", 2)]))
    md3 = read_model_description(str(fmus[("DropTest", 3)]))
    v2 = {v.name: v.valueReference for v in md2.modelVariables}
    v3 = {v.name: v.valueReference for v in md3.modelVariables}
    # an array of the 3.0 FMU has the value reference of its first element, its elements follow
    v3.update({n: var.valueReference + k for n, (var, k) in arrays.elements(md3).items()})
    assert all(v3[n] == vr for n, vr in v2.items())
    assert len(md3.eventIndicators) == md2.numberOfEventIndicators


@pytest.mark.parametrize("key", ["BouncingBall", "Terminate", "SampledPI", "DropTest"])
def test_fmi3_equals_fmi2(fmus, key):
    for interface, tol in (("cs", 1e-9), ("me", 1e-6)):
        r2 = run(MODELS[key], fmu=fmus[(key, 2)], interface=interface)
        r3 = run(MODELS[key], fmu=fmus[(key, 3)], interface=interface)
        assert r2.status == r3.status and r2.status in ("ok", "terminated"), (r2.error, r3.error)
        assert r3.end_time == pytest.approx(r2.end_time, abs=1e-9 if interface == "cs" else 1e-3)
        assert len(r2.time) == len(r3.time)
        for n, a in r2.values.items():
            a, b = np.asarray(a, float), np.asarray(r3.values[n], float)
            scale = max(1.0, float(np.max(np.abs(a))))
            assert np.max(np.abs(a - b)) <= tol * scale, (interface, n)


def test_early_return_lands_on_the_bounce(fmus):
    # (the relation falling = v < 0 switches at t = 0+ and at the apex too: those events also end a step)
    s = Slave(fmus[("BouncingBall", 3)], early_return=True)
    s.f.enterInitializationMode(startTime=0.0)
    s.f.exitInitializationMode()
    t, returns = 0.0, []
    while t < 1.0 - 1e-12:
        event, terminate, early, t_new = s.f.doStep(t, 1.0 - t)
        assert not event and not terminate and t_new > t
        if early:
            returns.append(t_new)
            if abs(t_new - T1) < 1e-5:
                h, v = s.get(["h", "v"])      # the step ends on the bounce, handled inside the step
                assert abs(h) < 1e-9 and v == pytest.approx(0.8 * 9.81 * T1, rel=1e-6)
        t = t_new
    assert t == pytest.approx(1.0, abs=1e-12)
    late = [x for x in returns if x > 1e-6]
    # the bounce at t1 (and, 1e-12 s later, the relation h < 0 turning false again as the ball
    # rises through the indicator's hysteresis band), the apex (falling turns true) at
    # t1 (1 + e) = 0.8127 s; the next bounce is at 1.17 s.  Closed-form times within the solver's
    # tolerance (rtol 1e-6: 7e-8 s here).
    assert abs(late[0] - T1) < 1e-6 and abs(late[-1] - 1.8 * T1) < 1e-6
    assert all(abs(x - late[0]) < 1e-9 for x in late[:-1])
    s.f.terminate()
    s.close()


def _event_mode(s):
    s.f.enterEventMode()
    out = s.f.updateDiscreteStates()
    s.f.enterStepMode()
    return out


def test_event_mode_at_the_bounce(fmus):
    s = Slave(fmus[("BouncingBall", 3)], event_mode=True, early_return=True)
    s.f.enterInitializationMode(startTime=0.0)
    s.f.exitInitializationMode()
    s.f.updateDiscreteStates()                 # initial event (Event Mode after initialization)
    s.f.enterStepMode()
    t = 0.0
    while True:
        event, terminate, early, t = s.f.doStep(t, 1.0 - t)
        assert event and early and not terminate
        if t > 1e-6:
            break
        _event_mode(s)                         # falling = v < 0 at t = 0+
    assert abs(t - T1) < 1e-6 and abs(s.get(["h"])[0]) < 1e-9                # on the bounce
    assert s.get(["v"])[0] == pytest.approx(-9.81 * T1, rel=1e-6)           # not yet handled
    v_before = s.get(["v"])[0]
    n = len(s.log)
    with pytest.raises(Exception):
        s.f.doStep(t, 0.1)                     # the event waits for Event Mode
    assert "waits for Event Mode" in " ".join(s.log[n:])
    s.f.enterEventMode()
    need, term, _, values_changed, _, _ = s.f.updateDiscreteStates()
    assert not need and not term and values_changed
    assert s.get(["v"])[0] == pytest.approx(-0.8 * v_before, rel=1e-12)     # reinit in Event Mode
    s.f.enterStepMode()
    t2, t_end = t, t + 0.2
    while t2 < t_end - 1e-12:                  # (the relation h < 0 turns false 1e-12 s later)
        event, terminate, early, t2 = s.f.doStep(t2, t_end - t2)
        if event:
            assert t2 - t < 1e-9
            _event_mode(s)
    assert t2 == pytest.approx(t_end, abs=1e-12)
    assert s.get(["h"])[0] == pytest.approx(-0.8 * v_before * 0.2 - 9.81 / 2 * 0.04, rel=1e-5)
    s.f.terminate()
    s.close()


def test_serialized_state_round_trip_continues_bit_for_bit(fmus):
    s = Slave(fmus[("BouncingBall", 3)])
    s.f.enterInitializationMode(startTime=0.0)
    s.f.exitInitializationMode()
    t = 0.0
    for _ in range(30):
        s.f.doStep(t, 0.01)
        t += 0.01
    blob = s.f.serializeFMUState(s.f.getFMUState())
    rows = []
    for k in range(60):                        # across the bounce at 0.4515 s
        s.f.doStep(t + 0.01 * k, 0.01)
        rows.append(s.get(["h", "v"]))
    st = s.f.deserializeFMUState(blob)
    s.f.setFMUState(st)
    again = []
    for k in range(60):
        s.f.doStep(t + 0.01 * k, 0.01)
        again.append(s.get(["h", "v"]))
    assert np.array_equal(np.array(rows), np.array(again))
    s.f.freeFMUState(st)
    # a state of another model is refused with the reason
    other = Slave(fmus[("Terminate", 3)])
    with pytest.raises(Exception):
        other.f.deserializeFMUState(blob)
    assert any("another model" in m for m in other.log)
    other.close()
    s.close()


def test_adjoint_is_the_transpose_of_the_closed_form_jacobian(fmus):
    P = dict(m=2.0, c=50.0, d=3.0, kq=1.5)
    x, v, q, F = 0.3, -0.7, 0.8, 3.0
    s = Slave(fmus[("DD", 3)], kind="ME")
    s.f.enterInitializationMode(startTime=0.0)
    s.f.exitInitializationMode()
    s.f.updateDiscreteStates()
    s.f.enterContinuousTimeMode()
    s.f.setFloat64([s.vr["F"]], [F])
    order = [s.md.modelVariables[[mv.valueReference for mv in s.md.modelVariables].index(d.variable.derivative.valueReference)].name
             for d in s.md.derivatives]
    assert order == ["x", "v", "q"]
    xs = np.array([x, v, q])
    s.f.setContinuousStates(xs.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), 3)
    w = s.get(["w"])[0]
    den = 1 + 0.5 * math.cos(w)
    dw = {"x": v / den, "v": x / den, "q": 0.0, "F": 1 / (P["c"] * den)}
    J = {"der(x)": {"x": 0.0, "v": 1.0, "q": 0.0, "F": 0.0},
         "der(v)": {"x": -P["c"] / P["m"], "v": -P["d"] / P["m"], "q": 0.0, "F": 1 / P["m"]},
         "der(q)": {k: P["kq"] * dw[k] for k in dw}, "w": dw}
    J["der(q)"]["q"] = -3 * P["kq"] * q ** 2
    unknowns, knowns = list(J), ["x", "v", "q", "F"]
    seed = [1.0, -2.0, 0.5, 3.0]
    adj = s.f.getAdjointDerivative([s.vr[n] for n in unknowns], [s.vr[k] for k in knowns], seed,
                                   nSensitivity=len(knowns))
    for j, k in enumerate(knowns):
        exp = sum(seed[i] * J[u][k] for i, u in enumerate(unknowns))
        assert abs(adj[j] - exp) <= 1e-7 * max(1.0, abs(exp)), (k, adj[j], exp)
    dirn = s.f.getDirectionalDerivative([s.vr[n] for n in unknowns], [s.vr[k] for k in knowns], seed[:4])
    for i, u in enumerate(unknowns):
        exp = sum(seed[j] * J[u][k] for j, k in enumerate(knowns))
        assert abs(dirn[i] - exp) <= 1e-7 * max(1.0, abs(exp))
    s.f.terminate()
    s.close()


def test_terminate_in_fmi3_cs(fmus):
    for early_ok in (False, True):
        s = Slave(fmus[("Terminate", 3)], early_return=early_ok)
        s.f.enterInitializationMode(startTime=0.0)
        s.f.exitInitializationMode()
        t = 0.0
        while t < 3.0:
            event, terminate, early, last = s.f.doStep(t, 0.01)
            if terminate:
                break
            t += 0.01
        assert terminate and abs(last - T_HIT) < 1e-6 and early == early_ok
        h = s.get(["h"])[0]
        n = len(s.log)
        with pytest.raises(Exception):
            s.f.doStep(last, 0.01)
        assert "fmi3DoStep: the model called terminate()" in " ".join(s.log[n:])
        assert "(terminateSimulation was returned)" in " ".join(s.log[n:]) and "call fmi3Terminate" in s.log[-1]
        assert s.get(["h"])[0] == h
        s.f.terminate()
        s.close()


def test_calls_out_of_order_fmi3(fmus):
    s = Slave(fmus[("BouncingBall", 3)])
    with pytest.raises(Exception):
        s.f.doStep(0.0, 0.1)
    assert "fmi3DoStep: not allowed in Instantiated (FMI 3.0 state machine)" in s.log[-1]
    s.f.enterInitializationMode(startTime=0.0)
    with pytest.raises(Exception):
        s.f.enterStepMode()
    assert "Initialization Mode" in s.log[-1]
    s.f.exitInitializationMode()
    with pytest.raises(Exception):
        s.f.enterEventMode()                   # eventModeUsed = false
    assert "eventModeUsed" in s.log[-1]
    with pytest.raises(Exception):
        s.f.getFloat32([s.vr["h"]])            # h is a Float64
    s.f.doStep(0.0, 0.1)
    assert s.get(["h"])[0] == pytest.approx(1 - 9.81 / 2 * 0.01, rel=1e-5)   # (solver rtol 1e-6)
    s.f.terminate()
    s.close()


@pytest.fixture(scope="module")
def loader3(tmp_path_factory):
    if shutil.which("gcc") is None:
        pytest.skip("gcc not on PATH")
    exe = tmp_path_factory.mktemp("loader3") / "fmu_loader3"
    hdr = Path(__file__).resolve().parents[1] / "python" / "landinggear" / "target" / "runtime"
    r = subprocess.run(["gcc", "-std=c99", "-Wall", "-O1", "-I", str(hdr), str(HERE / "c" / "fmu_loader3.c"),
                        "-ldl", "-o", str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def test_c_importer_loads_fmi3(fmus, loader3, tmp_path):
    fmu = fmus[("Terminate", 3)]
    d = tmp_path / "x"
    zipfile.ZipFile(fmu).extractall(d)
    md = read_model_description(str(fmu))
    so = d / "binaries" / "x86_64-linux" / f"{md.coSimulation.modelIdentifier}.so"
    vr = {v.name: v.valueReference for v in md.modelVariables}
    r = subprocess.run([str(loader3), str(so), md.guid, "3.0", str(vr["h"]), str(vr["v"])],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    out = {ln.split()[0]: float(ln.split()[1]) for ln in r.stdout.splitlines() if len(ln.split()) == 2}
    assert out["version"] == 3.0
    assert abs(out["CS-terminated"] - T_HIT) < 1e-6
    assert abs(out["ME-terminated"] - T_HIT) < 2e-3


def test_own_fmi3_headers_match_the_standard(tmp_path):
    """Our fmi3*.h (written from the specification) declare every function type of the standard's
    headers (fmpy ships them), and lg_fmi3.c compiles against the standard's headers too: each of its
    definitions then meets the standard's prototype, so a signature of ours that differed would fail."""
    import re

    if shutil.which("gcc") is None:
        pytest.skip("gcc not on PATH")
    rt = Path(__file__).resolve().parents[1] / "python" / "landinggear" / "target" / "runtime"
    std = Path(fmpy.__file__).resolve().parent / "c-code"
    names = lambda p: set(re.findall(r"\b(fmi3\w+)TYPE\b", p.read_text()))  # noqa: E731
    assert names(rt / "fmi3FunctionTypes.h") == names(std / "fmi3FunctionTypes.h")
    for f in ("lg_fmi3.c", "lg_runtime.h", "lg_model.h", "lg_solver.h"):
        shutil.copy2(rt / f, tmp_path / f)
    for f in ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"):
        shutil.copy2(std / f, tmp_path / f)
    r = subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-fsyntax-only", "-I", str(tmp_path),
                        str(tmp_path / "lg_fmi3.c")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
