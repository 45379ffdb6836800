"""The FMI 2.0 state machine of our FMUs (lg_fmi2.c): calls that the standard does not allow in the
instance's state, or for its interface, return fmi2Error with a message naming the function and the
state, and leave the instance usable; after the model's terminate() every call that would advance
the simulation is refused, values stay readable and fmi2Terminate works.

TerminateOnGround: h(0) = 0.5 m, v(0) = 10 m/s, g = 9.81: terminate() when h = 0, at
t = (v0 + sqrt(v0^2 + 2 g h0)) / g = 2.0860 s.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmu_instance import FMUInstance  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402

MODEL = "LandingGear.Tests.Hybrid.TerminateOnGround"
T_HIT = (10 + math.sqrt(100 + 2 * 9.81 * 0.5)) / 9.81


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    return build_fmu(MODEL, out_dir=tmp_path_factory.mktemp("sm_fmus"), compiler="rumoca", opt="-O1")


class Inst(FMUInstance):
    def __init__(self, fmu, kind):
        super().__init__(fmu, kind, "sm")

    def refused(self, call, *args, words=()):
        """call(*args) returns fmi2Error (3) and the last message names the function and words"""
        n = len(self.log)
        with pytest.raises(FMICallException) as exc:
            call(*args)
        assert exc.value.status == 3
        msg = " ".join(self.log[n:])
        for w in words:
            assert w in msg, (w, msg)
        return msg


def test_cs_calls_out_of_order_are_refused_and_the_instance_stays_usable(fmu):
    a = Inst(fmu, "CS")
    a.refused(a.f.doStep, 0.0, 0.1, words=("fmi2DoStep", "not allowed in Instantiated (FMI 2.0 state machine)"))
    a.refused(a.f.exitInitializationMode, words=("fmi2ExitInitializationMode", "Instantiated"))
    a.f.setupExperiment(startTime=0.0)
    a.f.enterInitializationMode()
    a.refused(a.f.setupExperiment, words=("fmi2SetupExperiment", "Initialization Mode"))
    a.refused(a.f.enterInitializationMode, words=("Initialization Mode",))
    a.f.exitInitializationMode()
    # a Model Exchange function on a Co-Simulation instance
    n = len(a.log)
    assert a.f.dll.fmi2GetDerivatives(ctypes.c_void_p(a.f.component), None, ctypes.c_size_t(0)) == 3
    assert "fmi2GetDerivatives: a Model Exchange function, this instance is Co-Simulation" in a.log[n]
    # the refused calls changed nothing: the run reaches 0.5 s as a fresh one does
    t = 0.0
    for _ in range(50):
        a.f.doStep(t, 0.01)
        t += 0.01
    h = a.f.getReal([a.vr["h"]])[0]
    assert h == pytest.approx(0.5 + 10 * t - 9.81 / 2 * t * t, rel=1e-5)
    a.f.terminate()
    a.refused(a.f.doStep, t, 0.01, words=("fmi2DoStep", "Terminated"))
    assert a.f.getReal([a.vr["h"]])[0] == h   # still readable after fmi2Terminate
    a.close()


def test_cs_after_terminate_every_step_is_refused_values_kept(fmu):
    a = Inst(fmu, "CS")
    a.f.setupExperiment(startTime=0.0)
    a.f.enterInitializationMode()
    a.f.exitInitializationMode()
    t, status = 0.0, None
    while t < 3.0:
        try:
            a.f.doStep(t, 0.01)
            t += 0.01
        except FMICallException as exc:
            status = exc.status
            break
    assert status == 2                       # fmi2Discard on the step of terminate()
    assert a.f.getBooleanStatus(3)           # fmi2Terminated
    t_end = a.f.getRealStatus(2)             # fmi2LastSuccessfulTime
    assert abs(t_end - T_HIT) < 1e-6
    h = a.f.getReal([a.vr["h"]])[0]
    for _ in range(3):                       # a master that keeps stepping gets fmi2Error each time
        msg = a.refused(a.f.doStep, t_end, 0.01, words=("fmi2DoStep", "terminate()", "(fmi2Terminated is true)", "fmi2Terminate"))
        assert f"t={t_end:.17g}" in msg
    assert a.f.getBooleanStatus(3) and a.f.getRealStatus(2) == t_end
    assert a.f.getReal([a.vr["h"]])[0] == h
    a.f.terminate()                          # allowed (stepFailed -> terminated)
    a.f.reset()                              # and the instance runs again
    a.f.setupExperiment(startTime=0.0)
    a.f.enterInitializationMode()
    a.f.exitInitializationMode()
    a.f.doStep(0.0, 0.5)
    assert a.f.getReal([a.vr["h"]])[0] == pytest.approx(0.5 + 5 - 9.81 / 8, rel=1e-5)
    a.close()


def test_me_calls_out_of_order_and_after_terminate(fmu):
    a = Inst(fmu, "ME")
    a.f.setupExperiment(startTime=0.0)
    a.f.enterInitializationMode()
    a.refused(a.f.enterContinuousTimeMode, words=("fmi2EnterContinuousTimeMode", "Initialization Mode"))
    a.f.exitInitializationMode()
    a.refused(a.f.completedIntegratorStep, words=("fmi2CompletedIntegratorStep", "Event Mode"))
    n = len(a.log)
    assert a.f.dll.fmi2DoStep(ctypes.c_void_p(a.f.component), ctypes.c_double(0.0), ctypes.c_double(0.1), 1) == 3
    assert "fmi2DoStep: a Co-Simulation function, this instance is Model Exchange" in a.log[n]
    a.f.newDiscreteStates()
    a.f.enterContinuousTimeMode()
    a.refused(a.f.newDiscreteStates, words=("fmi2NewDiscreteStates", "Continuous-Time Mode"))
    # explicit Euler to the ground, then the event: terminateSimulation
    nx, nz = a.md.numberOfContinuousStates, a.md.numberOfEventIndicators
    x, dx, z = np.zeros(nx), np.zeros(nx), np.zeros(nz)

    def ptr(v):
        return v.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    t, dt = 0.0, 1e-4
    while t < 3.0:
        a.f.getContinuousStates(ptr(x), nx)
        a.f.getDerivatives(ptr(dx), nx)
        t += dt
        a.f.setTime(t)
        x += dt * dx
        a.f.setContinuousStates(ptr(x), nx)
        a.f.getEventIndicators(ptr(z), nz)
        if (z <= 0).any():
            break
        a.f.completedIntegratorStep()
    a.f.enterEventMode()
    info = a.f.newDiscreteStates()
    assert info[1]                           # terminateSimulation
    assert abs(t - T_HIT) < 2e-3
    a.refused(a.f.enterContinuousTimeMode, words=("fmi2EnterContinuousTimeMode", "terminate()"))
    a.refused(a.f.newDiscreteStates, words=("terminate()",))
    assert a.f.getReal([a.vr["h"]])[0] == pytest.approx(0.0, abs=1e-2)
    a.f.terminate()
    a.close()
