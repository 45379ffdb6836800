"""Tests.Hydraulic.ReliefHysteresis against its closed form, in Co-Simulation and Model Exchange.

The supply rises at 2e7 Pa/s to 200 bar over the tank (dp = 2e7 t, then 2e7 (2 - t) from 1 s).
The valve (p_crack 100 bar, p_full 150 bar, dp_hys 20 bar, T = 1e-4 s) has no events: with
x_open = clamp(4 t - 2) rising and x_close = clamp(6.4 - 4 t) falling, T x' = clamp(x, x_open,
x_close) - x is linear between the kinks, so (a first-order lag of a ramp of slope 4/s):

- x = 0 up to 0.5 s (cracking at 100 bar);
- x = 4 (t - 0.5) - 4 T (1 - exp(-(t - 0.5)/T)) up to 0.75 s (fully open at 150 bar);
- x = 1 - 4 T exp(-(t - 0.75)/T) until the closing curve comes down to it at 1.35 s (130 bar);
- x = 6.4 - 4 t + 4 T (1 - exp(-(t - 1.35)/T)) to 1.6 s (reseat at 80 bar), then x(1.6) exp(-(t - 1.6)/T).

The Co-Simulation FMU's CVODE, whose steps may run past the communication points, grew its step
tenfold per step while x rested at 0 and stepped from rest over the whole excursion in one step
(x = 0 throughout, conform: relief.x 500 x the tolerance against ME and rumoca).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

MODEL = "LandingGear.Tests.Hydraulic.ReliefHysteresis"
T = 1e-4


def closed_form(t: float) -> float:
    if t <= 0.5:
        return 0.0
    if t <= 0.75:
        return 4 * (t - 0.5) - 4 * T * (1 - math.exp(-(t - 0.5) / T))
    if t <= 1.35:
        return 1 - 4 * T * math.exp(-(t - 0.75) / T)
    if t <= 1.6:
        return 6.4 - 4 * t + 4 * T * (1 - math.exp(-(t - 1.35) / T))
    return (4 * T * (1 - math.exp(-0.25 / T))) * math.exp(-(t - 1.6) / T)


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return fmu_of(MODEL)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_relief_valve_opening_follows_the_closed_form(fmu, fmi_type):
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["relief.x"], output_interval=0.001)
    t, x = r["time"], r["relief.x"]
    ref = np.array([closed_form(ti) for ti in t])
    assert abs(x[np.argmin(abs(t - 0.6))] - 0.3996) < 1e-4  # opening, 4 T behind x_open = 0.4
    assert abs(x[np.argmin(abs(t - 1.5))] - 0.4004) < 1e-4  # closing, 4 T above x_close = 0.4
    assert np.max(np.abs(x - ref)) < 2e-3, float(t[np.argmax(np.abs(x - ref))])
