"""Landing-impact FMUs that switch cleanly where a user drives them (issue 9, deliverable 2).

- DropTest with a slow departure from the extension stop chattered in Co-Simulation ("more than
  100000 events in one communication step") and hung in Model Exchange: the stop force of
  OleoPneumaticStrut was switched by the event `stroke < 0`, and the stroke (a difference of flange
  positions of order 1 m) is exactly 0.0 in floating point for many steps as it leaves the stop.
  The stop force is continuous, so the stops are now written without events.
- StrutEfficiency's eta = W/(F_max*s_max) behind an event-switched `if E > 1e-12` could divide by
  zero between events (ME); it is now W*E/(E^2 + E0^2), continuous and without events.
- Setting sinkSpeed on the FMU did not change the touchdown velocity (a state start bound to a
  parameter expression was assigned before that expression was evaluated).
"""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

from landinggear.simulate import simulate  # noqa: E402

MODEL = "LandingGear.Examples.DropTest"
INTERFACES = ("CoSimulation", "ModelExchange")


@pytest.fixture(scope="module")
def drop_fmu(fmu_of):
    return str(fmu_of(MODEL))


@pytest.mark.parametrize("fmi_type", INTERFACES)
@pytest.mark.parametrize("params", [
    {"sinkSpeed": 3.05, "aircraftMass": 6000, "liftRatio": 1.2},  # CS: 100000 events at t = 4.06 ms before
    {"sinkSpeed": 3.05, "aircraftMass": 5000, "liftRatio": 1.2572349405238559},  # the trajectory
    {"sinkSpeed": 2.113938, "aircraftMass": 5000},  # the command of the issue
    # ME: "algebraic system has no finite solution" at 5.5 ms: StrutEfficiency divided by
    # F_max*s_max behind an event-switched guard that a CVODE Jacobian perturbation made 0
    {"sinkSpeed": 1.960626, "aircraftMass": 4307.676179, "liftRatio": 0.80126},
])
def test_drop_test_leaves_extension_stop_without_chattering(drop_fmu, fmi_type, params):
    res = simulate_fmu(drop_fmu, fmi_type=fmi_type, start_values=params, output=["stroke", "strokeMax"],
                       output_interval=5e-3, timeout=30)
    assert res["time"][-1] == pytest.approx(0.6)
    assert 0.2 < res["strokeMax"][-1] < 0.4


def test_extension_stop_force_unchanged_at_touchdown(drop_fmu):
    """On the extension stop at touchdown the stop force k_l*s balances the gas preload A*(P0 - pAtm)."""
    res = simulate_fmu(drop_fmu, output=["stroke", "strut.stopForce", "strutForce"], stop_time=1e-3,
                       output_interval=1e-3)
    A, p0, k = 5e-3, 29e5, 1e8  # DropTestData: pistonArea, gasPressureExtended; strut stopStiffness
    assert res["stroke"][0] == pytest.approx(-(p0 - 101325) * A / k, rel=1e-9)
    assert res["strut.stopForce"][0] == pytest.approx(-(p0 - 101325) * A, rel=1e-9)
    assert abs(res["strutForce"][0]) < 1e-6


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_sink_speed_sets_touchdown_velocity(drop_fmu, fmi_type):
    """airframe.v(start = -sinkSpeedStart), sinkSpeedStart = sinkSpeed: the FMU started at the compiled
    3.05 m/s whatever sinkSpeed was set to, so its results disagreed with rumoca's (strokeMax 0.325 m
    against 0.296 m at 2.2 m/s, 5000 kg)."""
    params = {"sinkSpeed": 2.2, "aircraftMass": 5000}
    res = simulate_fmu(drop_fmu, fmi_type=fmi_type, start_values=params,
                       output=["airframe.v", "gear.v", "strokeMax", "loadFactorMax"], output_interval=5e-3)
    assert res["airframe.v"][0] == -2.2 and res["gear.v"][0] == -2.2
    ref = simulate(MODEL, params=params, dt=5e-3, rtol=1e-8, atol=1e-10)
    assert res["strokeMax"][-1] == pytest.approx(ref.final("strokeMax"), rel=1e-3)
    assert res["loadFactorMax"][-1] == pytest.approx(ref.final("loadFactorMax"), rel=1e-3)


@pytest.fixture(scope="module")
def rest_fmu(fmu_of):
    return str(fmu_of("LandingGear.Tests.TyresVertical.RestOnBottoming"))


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_tyre_resting_on_bottoming_threshold(rest_fmu, fmi_type):
    """Static deflection m g/k = 0.1 m, exactly the bottoming deflection: the deflection settles on the
    threshold of the `bottoming` relation; the run ends with few events and the closed-form force."""
    import numpy as np

    res = simulate_fmu(rest_fmu, fmi_type=fmi_type, output=["tyre.deflection", "tyre.normalForce"],
                       output_interval=1e-3, timeout=30)
    assert res["time"][-1] == pytest.approx(5.0)
    assert res["tyre.deflection"][-1] == pytest.approx(0.1, abs=1e-6)
    assert res["tyre.normalForce"][-1] == pytest.approx(8e5 * 0.1, rel=1e-5)
    assert int(np.sum(np.diff(res["time"]) == 0)) < 100  # events (repeated output instants)


def test_tyre_bottoming_flag_follows_deflection_in_me(rest_fmu):
    res = simulate_fmu(rest_fmu, fmi_type="ModelExchange", output=["tyre.deflection", "tyre.bottoming"],
                       output_interval=0.5)
    for d, b in zip(res["tyre.deflection"], res["tyre.bottoming"]):
        if abs(d - 0.1) > 1e-6:
            assert bool(b) == (d > 0.1), (d, b)
