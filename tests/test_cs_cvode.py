"""The Co-Simulation solver of our FMUs: SUNDIALS CVODE linked statically (issue 10).

- The FMU's binary links libsundials_cvode.a: it needs only libc and libm, exports no SUNDIALS
  symbol (none can clash with another SUNDIALS in the importer, fmpy's), and its build note names
  the dependency and the rebuild without it.
- LG_CS_METHOD chooses the method (the log says which) and every method meets the closed form of
  the bouncing ball (first impact at sqrt(2 h0 / g), rebound at e g t1).
- A master that sets an input at every communication step: the instance changes from CVODE to
  the Rosenbrock method at the third restart, and the state is the exact integral of the
  piecewise-constant input (tyre deflection der(delta) = -vAxle).
"""

from __future__ import annotations

import math
import shutil
import subprocess
import zipfile

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402


BALL = "LandingGear.Tests.Hybrid.BouncingBall"
TYRE = "LandingGear.Examples.CoSim.Tyre"


@pytest.fixture(scope="module")
def fmus(fmu_of):
    return {m: fmu_of(m) for m in (BALL, TYRE)}


def _binary(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        so = next(n for n in z.namelist() if n.startswith("binaries/linux64/") and n.endswith(".so"))
        z.extract(so, tmp_path)
        note = z.read("sources/buildDescription.txt").decode()
    return tmp_path / so, note


def test_binary_links_cvode_statically(fmus, tmp_path):
    so, note = _binary(fmus[BALL], tmp_path)
    if shutil.which("readelf"):
        dyn = subprocess.run(["readelf", "-d", str(so)], capture_output=True, text=True, check=True).stdout
        needed = sorted(line.split("[")[1].split("]")[0] for line in dyn.splitlines() if "(NEEDED)" in line)
        assert needed == ["libc.so.6", "libm.so.6"], needed
    if shutil.which("nm"):
        syms = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True,
                              check=True).stdout
        exported = [ln.split()[-1] for ln in syms.splitlines() if ln.split()]
        assert any(s == "fmi2DoStep" for s in exported)
        assert not [s for s in exported if s.startswith(("CVode", "N_V", "SUN"))]
        allsyms = subprocess.run(["nm", str(so)], capture_output=True, text=True).stdout
        assert " CVode" in allsyms or "CVodeCreate" in allsyms  # linked in, kept local
    assert "SUNDIALS CVODE" in note and "libsundials_cvode.a" in note and "-DLG_USE_CVODE" in note
    assert "Without CVODE" in note  # the plain C99 rebuild


def _cs_log(fmu, method, monkeypatch, **kw):
    monkeypatch.setenv("LG_CS_METHOD", method)
    lines = []
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", debug_logging=True,
                       logger=lambda c, i, s, cat, msg: lines.append(
                           msg.decode() if isinstance(msg, bytes) else str(msg)), **kw)
    return res, [m for m in lines if m.startswith("solver:")]


@pytest.mark.parametrize("method,label", [("cvode", "CVODE"), ("rosenbrock", "RODAS4"),
                                          ("ros34pw2", "ROS34PW2"), ("rodas4", "RODAS4")])
def test_method_override_and_closed_form(fmus, monkeypatch, method, label):
    res, log = _cs_log(fmus[BALL], method, monkeypatch, stop_time=1.0, output_interval=1e-3,
                       relative_tolerance=1e-8, output=["h", "v", "bounces"])
    assert any(m.startswith(f"solver: {label}") for m in log), log
    t1 = math.sqrt(2 * 1.0 / 9.81)
    i = int((res["bounces"] >= 1).argmax())
    assert abs(res["time"][i] - t1) < 1.5e-3
    j = i + 5
    assert abs(res["v"][j] - (0.8 * 9.81 * t1 - 9.81 * (res["time"][j] - t1))) < 1e-5


def test_inputs_every_step_change_to_rosenbrock(fmus, monkeypatch):
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)

    monkeypatch.delenv("LG_CS_METHOD", raising=False)
    fmu = fmus[TYRE]
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unz = extract(str(fmu))
    log = []
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, inst, status, cat, msg: log.append(
        msg.decode() if isinstance(msg, bytes) else str(msg)))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    try:
        f = FMU2Slave(guid=md.guid, unzipDirectory=unz, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="tyre")
        f.instantiate(callbacks=cb, loggingOn=True)
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.exitInitializationMode()
        h, t, exact = 1e-3, 0.0, 0.0
        for k in range(40):
            v = -(1.0 + 0.1 * k)  # axle moving down, faster each step: delta grows by -v h
            f.setReal([vr["vAxle"]], [v])
            f.doStep(t, h)
            t += h
            exact += -v * h
        delta = f.getReal([vr["deflection"]])[0]
        f.terminate()
        f.freeInstance()
    finally:
        shutil.rmtree(unz, ignore_errors=True)
    solver = [m for m in log if m.startswith("solver:")]
    assert any(m.startswith("solver: CVODE") for m in solver), solver
    switch = [m for m in solver if "inputs set at every communication step" in m]
    assert len(switch) == 1 and "from t=0.002" in switch[0], solver  # the third restart: t = 2 h
    assert delta == pytest.approx(exact, rel=1e-9)


def test_own_vector_operations_are_sundials_to_the_bit(fmus, monkeypatch):
    """lg_solver.c runs CVODE on its own serial vector operations (Debian's archive is unoptimised);
    they keep SUNDIALS' arithmetic and special cases, so a run gives the same numbers to the bit as
    with SUNDIALS' own operations (LG_CVODE_SERIAL_OPS=1): the bouncing ball (impacts, restarts after
    each event) and the tyre with its input set at every step (CVODE until the third restart)."""
    monkeypatch.delenv("LG_CS_METHOD", raising=False)
    for model, kw in ((BALL, dict(stop_time=1.0, output_interval=1e-3)),
                      (TYRE, dict(stop_time=0.05, output_interval=1e-3))):
        runs = []
        for serial in (False, True):
            if serial:
                monkeypatch.setenv("LG_CVODE_SERIAL_OPS", "1")
            else:
                monkeypatch.delenv("LG_CVODE_SERIAL_OPS", raising=False)
            runs.append(simulate_fmu(str(fmus[model]), fmi_type="CoSimulation", **kw))
        own, serial = runs
        assert own.dtype.names == serial.dtype.names
        for name in own.dtype.names:
            assert (own[name] == serial[name]).all(), (model, name)
        assert len(own) > 40
