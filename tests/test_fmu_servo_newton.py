"""Tests.Hydraulic.ServoActuator as an FMU: the servo valve's port pressure after the spool crosses
its centre (the command goes from +1 to -1 at t = 0.2 s).

The port pressure is the unknown of an algebraic block whose residual is the flow balance of two
turbulent orifices, a square-root law in the pressure. From the previous solution (the supply
pressure, 3.1e6 Pa) Newton's full step overshoots to the mirror point and back; each full step
lowered the residual a little, so the damped Newton of the runtime accepted it and cycled between
+-2e9 Pa until it gave up. The CS FMU with CVODE stopped at t = 0.2027 s with "repeated
recoverable right-hand side errors" (Rosenbrock's trial states happened to avoid it). Closed form
(the model's documentation): the piston presses the wall with
(3e6*1e-3 - 500 - 1e4*0.005)/(1 + 1e4/1e7) = 2447.55 N, then the chamber vents and the spring pulls
the piston back onto its stop (x = -F_preload/c_stop = -5e-6 m), force 0."""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

MODEL = "LandingGear.Tests.Hydraulic.ServoActuator"
APPLIED = (3e6 * 1e-3 - 500 - 1e4 * 0.005) / (1 + 1e4 / 1e7)  # 2447.55 N


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_servo_actuator_apply_and_release(fmu_of, fmi_type):
    fmu = fmu_of(MODEL)
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["forceSensor.f", "actuator.p", "actuator.x"],
                     output_interval=1e-3)
    t = r["time"]
    assert t[-1] == pytest.approx(0.4)
    i = int(abs(t - 0.19).argmin())
    assert r["forceSensor.f"][i] == pytest.approx(APPLIED, rel=2e-3)
    assert r["actuator.p"][i] == pytest.approx(101325 + 3e6, rel=1e-3)
    assert r["forceSensor.f"][-1] == pytest.approx(0.0, abs=1e-6)
    assert r["actuator.x"][-1] == pytest.approx(-500 / 1e8, abs=2e-6)
