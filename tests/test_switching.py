"""Components resting on a switching boundary, or driven slowly across it (issue 9, deliverable 2):
one event per physical switch (LandingGear.Tests.Switching).

BondGraphBrakeChannel's pad contact (seed 001 section 4, the modulated flow source MSf1) was
`inContact = xPatch >= gap and fHeld >= 0`, with fHeld = kContact*q5 + dBody*vPiston the body force
if the patch stands still. Driven by a brake pressure that passes the contact pressure slowly, the
body force crosses zero at 867 N/s; fmpy's CVODE (ME) then switched the contact on every sign change
of its own integration error: 47419 switches in the first 0.50 s (854050 derivative calls) and the
run hit its timeout. With the release band fRelease = 10 N the pad closes and opens once per period.
"""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

P = "LandingGear.Tests.Switching."
INTERFACES = ("CoSimulation", "ModelExchange")

# BondGraphBrakeChannel defaults: pReturn, A, F0, kSpring, gap, kContact
P_RETURN, AREA, F0, K_SPRING, GAP, K_CONTACT = 101325.0, 6.9e-3, 2000.0, 2e5, 1e-3, 5e7
P_CONTACT = P_RETURN + (F0 + K_SPRING * GAP) / AREA  # 420165.58 Pa: the piston held exactly at the gap


def clamp_force(p: float) -> float:
    """Static clamp force at the brake pressure p: the piston force beyond the gap shared by the
    return spring and the body stiffness in series."""
    return max(0.0, ((p - P_RETURN) * AREA - F0 - K_SPRING * GAP) / (1 + K_SPRING / K_CONTACT))


@pytest.fixture(scope="module")
def rest_fmu(fmu_of):
    return str(fmu_of(P + "PadContactAtRest"))


@pytest.fixture(scope="module")
def driven_fmu(fmu_of):
    return str(fmu_of(P + "PadContactDriven"))


def test_contact_pressure_closed_form():
    assert P_CONTACT == pytest.approx(420165.58, abs=0.01)
    assert clamp_force(P_CONTACT + 1e5) == pytest.approx(690.0 / 1.004, rel=1e-12)  # 687.25 N


@pytest.mark.parametrize("fmi_type", INTERFACES)
@pytest.mark.parametrize("dp, in_contact", [(1e5, True), (0.0, None), (-2e4, False)],
                         ids=["above", "at-contact-pressure", "below"])
def test_pad_at_rest_clamp_force_and_one_switch(rest_fmu, fmi_type, dp, in_contact):
    """Held at a constant pressure the pad comes to rest with the closed-form clamp force and stroke,
    switching at most once; at exactly the contact pressure it rests on the boundary of MSf1."""
    p = P_CONTACT + dp
    res = simulate_fmu(rest_fmu, fmi_type=fmi_type, start_values={"pTest": p}, timeout=60,
                       output=["nSwitch", "ch.fClamp", "ch.stroke", "ch.xPatch", "ch.inContact", "fClampExpected"])
    assert res["time"][-1] == pytest.approx(3.0)
    f, stroke, n = res["ch.fClamp"][-1], res["ch.stroke"][-1], res["nSwitch"][-1]
    assert res["fClampExpected"][-1] == pytest.approx(clamp_force(p), rel=1e-9, abs=1e-9)
    assert n <= 1
    if in_contact is True:
        assert n == 1 and bool(res["ch.inContact"][-1])
        assert f == pytest.approx(clamp_force(p), rel=1e-6)
        assert stroke == pytest.approx(GAP + f / K_CONTACT, rel=1e-9)
        assert res["ch.xPatch"][-1] == pytest.approx(GAP, rel=1e-9)  # the patch stops on the discs
    elif in_contact is False:
        assert n == 0 and f == 0.0
        # settling through the valve lands (turbulent near zero flow): within 1e-4 after 3 s
        assert stroke == pytest.approx(((p - P_RETURN) * AREA - F0) / K_SPRING, rel=1e-4)
    else:  # on the boundary: no force, the piston creeps up to the gap (5e-9 m short after 3 s)
        assert f == pytest.approx(0.0, abs=10.0)
        assert stroke == pytest.approx(GAP, abs=1e-7)


@pytest.mark.timeout(300)
@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_pad_driven_across_contact_switches_twice_per_period(driven_fmu, fmi_type):
    """p = pContact + 2e4*sin(2 pi t) for 5 s: 5 closings and 5 openings. ME under fmpy's CVODE made
    47419 switches in the first 0.5 s before the release band (and did not end in 300 s)."""
    res = simulate_fmu(driven_fmu, fmi_type=fmi_type, timeout=60, output=["nSwitch", "ch.fClamp", "p"],
                       output_interval=0.01)
    assert res["time"][-1] == pytest.approx(5.0)
    assert res["nSwitch"][-1] == 10
    # clamped around each pressure peak: the force follows the static law within the line lag
    peak = max(res["ch.fClamp"])
    assert peak == pytest.approx(clamp_force(P_CONTACT + 2e4), rel=0.05)  # 137.5 N


# ---- Hydraulic.Components.SingleActingActuator: the piston at rest on its load -------------------------
# Tests.Switching.ActuatorContactAtRest / ActuatorContactDriven: A_p = 10 cm2, preload 500 N, spring 1e4 N/m,
# gap 5 mm, contact stiffness 1e7 N/m. The contact was `contact = delta > 0`: at 0.1 Pa above the touching
# pressure (contact force 1e-4 N) it switched 7 times in CS and 2727 times in ME (fmpy CVODE, 1 ms output)
# in 10 s; driven across the touching pressure 10 (CS) and 426 (ME) times in 5 s instead of 10. With the
# release band deltaRelease = 1 um: at most once in CS; ME's free piston drifts within the band by its
# absolute tolerance (1e-5 x nominal) a few times, and does not chatter.
A_P, F_PRE, K_RET, GAP_ACT, C_CONTACT = 1e-3, 500.0, 1e4, 5e-3, 1e7
P_TOUCH = 101325.0 + (F_PRE + K_RET * GAP_ACT) / A_P  # 651325 Pa: the spring holds the piston at the load
ME_SWITCHES_MAX = 5  # measured at most 5 (dp = 0.1 Pa), 2727 before the band


def actuator_rest(dp: float) -> tuple[float, float]:
    """Rest position and force on the load at the chamber pressure P_TOUCH + dp, from
    (p - p_ambient)*A_p = F_preload + k_spring*x + F_contact, F_contact = c_contact*(x - gap) >= 0."""
    force = max(0.0, dp * A_P) / (1 + K_RET / C_CONTACT)
    x = GAP_ACT + force / C_CONTACT if dp > 0 else GAP_ACT + dp * A_P / K_RET
    return x, force


@pytest.fixture(scope="module")
def actuator_rest_fmu(fmu_of):
    return str(fmu_of(P + "ActuatorContactAtRest"))


@pytest.fixture(scope="module")
def actuator_driven_fmu(fmu_of):
    return str(fmu_of(P + "ActuatorContactDriven"))


def test_actuator_touch_pressure_closed_form():
    assert P_TOUCH == pytest.approx(651325.0, abs=1e-9)
    assert actuator_rest(1e4) == pytest.approx((GAP_ACT + 10 / 1.001 / C_CONTACT, 10 / 1.001), rel=1e-12)
    assert actuator_rest(-100.0) == pytest.approx((GAP_ACT - 1e-5, 0.0), rel=1e-12)


@pytest.mark.parametrize("fmi_type", INTERFACES)
@pytest.mark.parametrize("dp", [-1.0, -0.1, 0.0, 0.1, 1.0, 1e4])
def test_actuator_at_rest_on_its_load_switches_a_bounded_number_of_times(actuator_rest_fmu, fmi_type, dp):
    """Held for 10 s at pressures within 1e-4 N of touching the load (and 10 N above): the closed-form rest
    position and force, the contact switched once in CS and a bounded number of times in ME."""
    res = simulate_fmu(actuator_rest_fmu, fmi_type=fmi_type, start_values={"dpTest": dp}, timeout=60,
                       output_interval=1e-3,
                       output=["nSwitch", "actuator.x", "forceSensor.f", "xExpected", "forceExpected"])
    assert res["time"][-1] == pytest.approx(10.0)
    x, force = actuator_rest(dp)
    assert (res["xExpected"][-1], res["forceExpected"][-1]) == pytest.approx((x, force), rel=1e-12, abs=1e-15)
    n = res["nSwitch"][-1]
    # ME: the free piston (dp <= 0) rests within fmpy's absolute tolerance of x, 1e-5 x nominal 0.02 m
    assert res["actuator.x"][-1] == pytest.approx(x, abs=1e-8 if fmi_type == "CoSimulation" else 1e-6)
    assert res["forceSensor.f"][-1] == pytest.approx(force, rel=1e-4, abs=1e-8)
    assert n <= (1 if fmi_type == "CoSimulation" else ME_SWITCHES_MAX)
    if dp > 0:
        assert n % 2 == 1  # ends in contact


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_actuator_driven_across_its_load_switches_twice_per_period(actuator_driven_fmu, fmi_type):
    """p = pTouch + 2e4*sin(2 pi t) through the restrictor for 5 s: 5 closings and 5 openings (ME made 426
    switches without the band). At the pressure peaks the piston presses the load with the static
    force 2e4*A_p/(1 + k_spring/c_contact) = 19.98 N, within the lag of the restrictor."""
    res = simulate_fmu(actuator_driven_fmu, fmi_type=fmi_type, timeout=60, output_interval=1e-3,
                       output=["nSwitch", "forceSensor.f", "p"])
    assert res["time"][-1] == pytest.approx(5.0)
    assert res["nSwitch"][-1] == 10
    peak = 2e4 * A_P / (1 + K_RET / C_CONTACT)
    for k in range(5):
        i = int(abs(res["time"] - (k + 0.25)).argmin())
        assert res["forceSensor.f"][i] == pytest.approx(peak, rel=0.02)
