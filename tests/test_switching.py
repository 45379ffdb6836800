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

import math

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


def cvode_state_events(monkeypatch) -> list:
    """Patch fmpy's CVODE driver to count the state events it finds (roots of the event indicators):
    a one-element list, its count so far."""
    import fmpy.sundials as sundials

    count = [0]
    step = sundials.CVodeSolver.step

    def counting_step(self, t, t_next):
        state_event, roots, t_ret = step(self, t, t_next)
        count[0] += bool(state_event)
        return state_event, roots, t_ret

    monkeypatch.setattr(sundials.CVodeSolver, "step", counting_step)
    return count


@pytest.mark.parametrize("p, n_switch", [(P_RETURN, 0), (P_CONTACT - 2e4, 0), (P_CONTACT + 1e5, 1)],
                         ids=["vented-on-stop", "below", "above"])
def test_pad_off_the_discs_fires_no_events(rest_fmu, monkeypatch, p, n_switch):
    """Off the discs fHeld = dBody*vPatch rests near 0 (vented: the piston on its retracted stop, as
    before the anti-skid starts in AntiSkidLandingBondGraph). With fHeld >= 0 as a relation of its own
    it crossed zero at every sign change of the integration error: vented for 3 s, fmpy's CVODE found
    1922 state events (rtol 1e-4; 489 at 1e-6) and the Co-Simulation FMU logged 285 events; in the
    sweep's wet run 712 events in the first second, 19 x the median CPU time. Written as one relation
    min(kContact*(xPatch - gap), fHeld) >= 0 the switch function stays near -5e4 N there: 0 state
    events, and the closing above the contact pressure is its one event."""
    count = cvode_state_events(monkeypatch)
    res = simulate_fmu(rest_fmu, fmi_type="ModelExchange", start_values={"pTest": p}, timeout=60,
                       output=["nSwitch", "ch.stroke"])
    assert res["time"][-1] == pytest.approx(3.0)
    assert res["nSwitch"][-1] == n_switch
    assert count[0] == n_switch  # old: 1922, 4, 5
    if p == P_RETURN:  # on the retracted stop: the preload F0 against the stop stiffness kContact
        assert res["ch.stroke"][-1] == pytest.approx(-F0 / (K_SPRING + K_CONTACT), rel=1e-6)
    res, n_events = events_logged(rest_fmu, "CoSimulation", start_values={"pTest": p}, output=["nSwitch"])
    assert res["nSwitch"][-1] == n_switch
    assert n_events <= 1 + n_switch  # the initial event and the closing (old: 285, 5, 6)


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




@pytest.mark.parametrize("fmi_type, settings", [
    ("CoSimulation", {"relative_tolerance": 1e-4, "output_interval": 0.01}),
    ("CoSimulation", {"relative_tolerance": 1e-7, "output_interval": 1e-3}),
    ("ModelExchange", {"relative_tolerance": 1e-4, "output_interval": 0.0037}),
    ("ModelExchange", {"relative_tolerance": 1e-7, "output_interval": 0.01}),
], ids=["cs-rtol1e-4", "cs-rtol1e-7-dt1ms", "me-rtol1e-4-dt3.7ms", "me-rtol1e-7"])
def test_pad_driven_one_root_per_switch_under_perturbed_step_sequences(driven_fmu, monkeypatch, fmi_type, settings):
    """The closings and the releases (through the band fRelease) of the driven pad under other step
    sequences: 5 + 5 switches, and in ME one CVODE root per switch (measured 10 and 10 at each setting)."""
    count = cvode_state_events(monkeypatch)
    res = simulate_fmu(driven_fmu, fmi_type=fmi_type, timeout=60, output=["nSwitch"], **settings)
    assert res["time"][-1] == pytest.approx(5.0)
    assert res["nSwitch"][-1] == 10
    if fmi_type == "ModelExchange":
        assert count[0] == 10

# ---- Examples.AntiSkidLandingBondGraph: roots of the pad contacts under perturbed step sequences -------------
# The landing has four physical pad events, one closing per wheel (t = 1.226 s dry; the pads never open again:
# the clamp force stays above 11 kN dry, 1.1 kN on ice once closed), and the stop relation (terminate() at
# 15 km/h), so at most 4 + 1 roots, however the solver groups the four closings, which fall within 1e-9 s of
# each other. With the former pair of relations `xPatch >= gap and fHeld >= 0` the free pads on their
# retracted stops crossed fHeld = 0 on integration noise before the control starts: the CS run of the bench
# (output interval 0.01 s) made 4 roots, and 53 with a small change of CVODE's step sequence (at most 3x growth
# of the third step after a restart, fc94eaf); fmpy's CVODE at rtol 1e-4 54; the 60 s ice run 2730 (CS) and
# 3904 (ME, rtol 1e-4). The one switch function min(kContact*(xPatch - gap), fHeld) stays near -5e4 N there.
BG_LANDING = "LandingGear.Examples.AntiSkidLandingBondGraph"
BG_WHEELS = ("innerLeft", "innerRight", "outerLeft", "outerRight")
ICE_RUN = {"aircraftMass": 17364.1, "slipSetpoint": 0.0769, "touchdownSpeed": 67.58, "runway": 4}  # robust sweep


def solver_roots_logged(fmu: str, **kwargs):
    """(result, roots) of a CS run: the count of the FMU's 'solver: ... N roots' line at fmi2Terminate."""
    import re

    lines: list[str] = []

    def logger(component, instance, status, category, message):
        lines.append(message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message))

    res = simulate_fmu(fmu, fmi_type="CoSimulation", debug_logging=True, logger=logger, timeout=60, **kwargs)
    found = [re.search(r"solver: \d+ steps.* (\d+) roots", m) for m in lines]
    return res, int([m for m in found if m][-1].group(1))


@pytest.mark.parametrize("fmi_type, settings, stops", [
    ("CoSimulation", {}, True),                                              # the experiment: rtol 1e-6, 0.01 s
    ("CoSimulation", {"relative_tolerance": 1e-4}, True),
    ("CoSimulation", {"relative_tolerance": 5e-5, "output_interval": 1.3e-3}, True),
    ("ModelExchange", {"relative_tolerance": 1e-4}, True),                   # former relation: 54 roots
    ("ModelExchange", {"output_interval": 1e-3}, True),
    ("CoSimulation", {"start_values": ICE_RUN}, False),                      # former: 2730 roots
    ("ModelExchange", {"start_values": ICE_RUN, "relative_tolerance": 1e-4}, False),  # former: 3904
], ids=["cs", "cs-rtol1e-4", "cs-rtol5e-5-dt1.3ms", "me-rtol1e-4", "me-dt1ms", "cs-ice", "me-ice-rtol1e-4"])
def test_bond_graph_landing_pads_close_once_under_perturbed_step_sequences(fmu_of, monkeypatch, fmi_type,
                                                                          settings, stops):
    """Each pad closes once and stays closed, and the solver finds at most one root per physical event:
    the four closings and, when the aircraft stops within the 60 s, the stop."""
    fmu = str(fmu_of(BG_LANDING, opt="-O2"))
    output = [f"{w}.inContact" for w in BG_WHEELS]
    if fmi_type == "CoSimulation":
        res, roots = solver_roots_logged(fmu, output=output, **settings)
    else:
        count = cvode_state_events(monkeypatch)
        res = simulate_fmu(fmu, fmi_type=fmi_type, timeout=60, output=output, **settings)
        roots = count[0]
    assert (res["time"][-1] < 59.0) == stops  # terminate() at 15 km/h (dry 7.41 s), else the 60 s horizon
    for w in BG_WHEELS:
        closed = res[f"{w}.inContact"].astype(bool)
        assert closed[-1] and int(abs(closed[1:].astype(int) - closed[:-1].astype(int)).sum()) == 1, w
    assert 1 <= roots <= len(BG_WHEELS) + int(stops)  # measured 1-5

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
# The tolerances an importer uses when it is given none (fmpy's CVODE in ME, the FMU's own solver in CS): the
# switch counts are measured there, not at the tighter Tolerance of the models' experiments (set so that the
# three simulators of `landinggear conform` resolve the instant the contact closes or opens).
IMPORTER_RTOL = {"ModelExchange": 1e-5, "CoSimulation": 1e-6}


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
                       output_interval=1e-3, relative_tolerance=IMPORTER_RTOL[fmi_type],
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
                       relative_tolerance=IMPORTER_RTOL[fmi_type], output=["nSwitch", "forceSensor.f", "p"])
    assert res["time"][-1] == pytest.approx(5.0)
    assert res["nSwitch"][-1] == 10
    peak = 2e4 * A_P / (1 + K_RET / C_CONTACT)
    for k in range(5):
        i = int(abs(res["time"] - (k + 0.25)).argmin())
        assert res["forceSensor.f"][i] == pytest.approx(peak, rel=0.02)


# ---- ShockAbsorbers.StrutEfficiency: the end of the first compression, latched ---------------------------
# `when stroke > strokeThreshold and strokeRate < 0` fired again at every later reversal, so strokeMax took
# the stroke of the last one (EfficiencyLatch: 0.2008 m instead of 0.32285 m, efficiency 0.804 instead of
# 0.5), and a strut at rest fired an event on every sign change of the integration error of strokeRate
# (DropTest sinkSpeed 0.1 m/s, liftRatio 0.67, 10 s: 182 events in CS and 40 in ME, efficiency 2.58 > 1).


def events_logged(fmu: str, fmi_type: str, **kwargs):
    """(result, number of 'event at' messages) of one run with the FMU's debug log."""
    lines: list[str] = []

    def logger(component, instance, status, category, message):
        lines.append(message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message))

    res = simulate_fmu(fmu, fmi_type=fmi_type, debug_logging=True, logger=logger, timeout=60, **kwargs)
    return res, sum(1 for m in lines if m.startswith("event at"))


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_efficiency_latched_at_the_first_reversal(fmu_of, fmi_type):
    """s = 0.2*(1 - exp(-t/0.5)*cos(4 pi t)), F = 1e5*s: the first reversal at tan(w t) = -1/(w tau),
    t1 = 0.23744 s, s1 = 0.32285 m; a linear spring has efficiency 0.5, the work k*s1^2/2. Six reversals
    in 3 s, after which strokeMax was the stroke of the last one (0.2008 m, efficiency 0.804)."""
    s0, tau, w, k = 0.2, 0.5, 2 * math.pi * 2, 1e5
    t1 = (math.pi - math.atan(1 / (w * tau))) / w
    s1 = s0 * (1 - math.exp(-t1 / tau) * math.cos(w * t1))
    assert (t1, s1) == pytest.approx((0.2374402, 0.3228458), rel=1e-6)
    res = simulate_fmu(str(fmu_of(P + "EfficiencyLatch")), fmi_type=fmi_type, output_interval=1e-3, timeout=60,
                       output=["nReversal", "eff.strokeMax", "eff.forceMax", "eff.energy", "eff.efficiency"])
    final = res[-1]
    assert final["nReversal"] == 6
    assert final["eff.strokeMax"] == pytest.approx(s1, rel=1e-9)
    # ME: fmpy's CVODE at its default rtol 1e-5 (work 6e-5 low, the force tracker over its kink 1e-5 high)
    rel = 1e-6 if fmi_type == "CoSimulation" else 1e-4
    assert final["eff.forceMax"] == pytest.approx(k * s1, rel=rel)
    assert final["eff.energy"] == pytest.approx(k * s1 ** 2 / 2, rel=rel)
    assert final["eff.efficiency"] == pytest.approx(0.5, rel=rel)


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_droptest_at_rest_fires_no_events_after_the_first_compression(fmu_of, fmi_type):
    """DropTest at 0.1 m/s with lift 0.67 of the weight, 10 s: the strut compresses once (to about
    0.032 m), rebounds and settles on its static stroke 0.0121 m. The efficiency of that first
    compression is at most 1 and strokeMax is the maximum of the history; the run has the
    latch and the strokeEstimate relation as events (was 182 in CS, 40 in ME)."""
    fmu = str(fmu_of("LandingGear.Examples.DropTest"))
    res, n_events = events_logged(fmu, fmi_type, stop_time=10, output_interval=1e-3,
                                  start_values={"sinkSpeed": 0.1, "liftRatio": 0.67},
                                  output=["stroke", "strokeMax", "efficiency"])
    assert res["time"][-1] == pytest.approx(10.0)
    assert n_events <= (4 if fmi_type == "CoSimulation" else 5)  # measured 4 and 5
    assert res["strokeMax"][-1] == pytest.approx(max(res["stroke"]), rel=1e-4)
    assert 0.5 < res["efficiency"][-1] < 1.0
    assert res["stroke"][-1] < 0.5 * res["strokeMax"][-1]  # at rest well below the first peak
