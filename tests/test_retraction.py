"""Extension and retraction (seed 000 5.3, figs. 5.6-5.7): the double-acting actuator, the selector
valve and LandingGear.Examples.GearRetraction (retraction, powered and free-fall extension).

Every expected number is worked by hand (see the Documentation of the verification models in
LandingGear.Tests.Seed000 and of the example)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Seed000."
EXAMPLE = "LandingGear.Examples.GearRetraction"
A_CAP, A_ROD = 1.9635e-3, 1.2566e-3  # 50 mm bore, 30 mm rod


# --- the actuator ----------------------------------------------------------------------------------

def test_actuator_force_from_chamber_pressures(sim):
    tr = sim(T + "ActuatorForceAndCompliance")
    force = 20.7e6 * A_CAP - 0.3e6 * A_ROD - 101325 * (A_CAP - A_ROD)  # 40195.8 N
    assert force == pytest.approx(40195.8, abs=0.1)
    assert tr.final("actuator.x") == pytest.approx(0.1, abs=1e-12)
    assert tr.final("actuator.F") == pytest.approx(force, rel=1e-9)
    assert tr.final("rodEnd.flange.f") == pytest.approx(force, rel=1e-9)  # pushes the rod end along +s
    assert tr.final("actuator.V_a") == pytest.approx(5e-5 + A_CAP * 0.1, rel=1e-12)
    assert tr.final("actuator.V_b") == pytest.approx(5e-5 + A_ROD * 0.2, rel=1e-12)


def test_actuator_chamber_compliance(sim):
    tr = sim(T + "ActuatorForceAndCompliance", params={"pressurised": False})
    rate = 1.5e9 * 1e-6 / (5e-5 + A_CAP * 0.1)  # beta*q/V_a = 6.0889e6 Pa/s
    assert tr.final("actuator.p_a") == pytest.approx(101325 + rate * 0.1, rel=1e-6)


def test_actuator_bad_area_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"actuator: A_a must be > 0, got -0.001"):
        sim(T + "ActuatorBad")


# --- the selector valve ----------------------------------------------------------------------------

def _orifice(dp, area, cd=0.7, rho=850, nu=1.4e-5, lam=1000):
    """orificeFlow of the library: turbulent with its laminar transition."""
    dh = math.sqrt(4 * area / math.pi)
    dp_tr = rho / 2 * (lam * nu / dh) ** 2
    return cd * area * math.sqrt(2 / rho) * dp / (dp * dp + dp_tr * dp_tr) ** 0.25


@pytest.mark.parametrize("command, flows", [
    (1.0, {"q_PA": (10.7e6, 1e-6), "q_BT": (0.7e6, 1e-6)}),      # up: P->A, B->T
    (0.0, {"q_AT": (9.7e6, 1e-5), "q_BT": (0.7e6, 1e-5)}),       # neutral: float, A and B to return
    (-1.0, {"q_PB": (19.7e6, 1e-6), "q_AT": (9.7e6, 1e-6)}),     # down: P->B, A->T
])
def test_selector_valve_positions(sim, command, flows):
    tr = sim(T + "SelectorValveFlows", params={"command": command})
    for name, (dp, area) in flows.items():
        q = tr.final("valve." + name)
        assert q == pytest.approx(_orifice(dp, area + 1e-12), rel=1e-6), name
        assert q == pytest.approx(0.7 * area * math.sqrt(2 * dp / 850), rel=3e-3)  # the turbulent law
    closed = {"q_PA", "q_PB", "q_AT", "q_BT"} - set(flows)
    for name in closed:  # leakage only
        assert abs(tr.final("valve." + name)) < 1e-9, name
    # continuity: what enters at P and the service ports leaves at T
    net = tr.final("valve.port_P.q") + tr.final("valve.port_T.q") + tr.final("valve.port_A.q") + tr.final("valve.port_B.q")
    assert abs(net) < 1e-15


def test_selector_valve_up_hand_number(sim):
    q = sim(T + "SelectorValveFlows").final("valve.q_PA")
    assert q == pytest.approx(1.1107e-4, rel=1e-3)  # 0.7*1e-6*sqrt(2*10.7e6/850), 6.66 L/min


def test_selector_valve_bad_time_constant_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"valve: T must be > 0, got 0"):
        sim(T + "SelectorValveBad")


# --- the example ---------------------------------------------------------------------------------

AX, AY, B, GAMMA = -0.8, -0.4, 0.2, math.radians(-30)
M, G, LCG, CDA, LCP, RHO = 150.0, 9.81, 1.0, 0.4, 1.2, 1.225


def _linkage(phi):
    bx, by = B * np.sin(phi + GAMMA), -B * np.cos(phi + GAMMA)
    length = np.hypot(bx - AX, by - AY)
    return length, B * (-AX * np.cos(phi + GAMMA) - AY * np.sin(phi + GAMMA)) / length


def _load_torque(phi, v):
    return M * G * LCG * np.sin(phi) + 0.5 * RHO * v * v * CDA * LCP * np.cos(phi) ** 2


def _efficiency_hand(phi_end, v):
    """Fig. 5.7: area under the load-stroke line (closed form of the virtual work) over max load x stroke."""
    q = 0.5 * RHO * v * v
    work = M * G * LCG * (1 - math.cos(phi_end)) + q * CDA * LCP * (phi_end / 2 + math.sin(2 * phi_end) / 4)
    phi = np.linspace(0, phi_end, 20001)
    length, arm = _linkage(phi)
    return work / (np.max(_load_torque(phi, v) / arm) * (length[-1] - length[0])), np.max(_load_torque(phi, v) / arm)


@pytest.fixture(scope="module")
def cycle(sim):
    return sim(EXAMPLE, dt=0.005)


def test_gear_cycle_locks(cycle):
    tr = cycle
    assert tr.at("uplocked", 8.9) == 1 and tr.at("downlocked", 8.9) == 0  # retracted and held
    assert tr.at("legAngle", 8.9) == pytest.approx(math.pi / 2, abs=2e-3)
    assert tr.at("downlocked", 14.9) == 1  # powered extension
    assert tr.at("uplocked", 22.9) == 1  # retracted again
    assert tr.final("downlocked") == 1 and tr.final("uplocked") == 0  # free fall, captured
    assert abs(tr.final("legAngle")) < 1e-3
    assert 2.0 < tr.final("retractionTime") < 8.0
    assert 2.0 < tr.final("extensionTime") < 6.0
    assert 0.5 < tr.final("freeFallExtensionTime") < 6.0


def test_free_fall_has_no_supply(cycle):
    tr = cycle
    assert tr.at("supply.port.p", 24.0) == pytest.approx(3e5, rel=1e-9)  # supply lost
    t = np.asarray(tr.time)
    ff = t > 23.05
    assert np.all(np.asarray(tr["valve.x"])[ff] == pytest.approx(0.0, abs=1e-6))  # neutral (float)
    # the gear falls faster than the undamped pendulum would only if drag helps; it is throttled:
    # slower than the free pendulum from 88 deg (0.58 s for the point mass at 1 m, J/(m lcg^2) = 1.2)
    assert tr.final("freeFallExtensionTime") > 0.58 * math.sqrt(180 / 150)


def test_kinematic_efficiency_hand_worked(cycle):
    tr = cycle
    phi_capture = math.pi / 2 - math.radians(2)  # the uplock captures 2 deg before its lock angle
    eta, fmax = _efficiency_hand(phi_capture, 80.0)
    assert fmax == pytest.approx(14049, rel=1e-3)  # at the extended end: drag q*CdA*lcp / h(0)
    assert tr.final("kinematicEfficiency") == pytest.approx(eta, rel=0.01)
    assert 0.70 < tr.final("kinematicEfficiency") < 0.80  # seed 000 5.3: 70-80 % usual


def test_energy_balance_of_the_retraction(cycle):
    """actuator work = potential energy + drag work + latch work (+ kinetic energy), and the hydraulic
    work into the actuator = actuator work + seal friction + the compression energy of the oil (1 %)."""
    tr = cycle
    for t in (3.0, 8.9, 14.9, 24.0):
        lhs = tr.at("actuatorWork", t)
        rhs = tr.at("potentialEnergy", t) + tr.at("dragWork", t) + tr.at("latchWork", t) + tr.at("kineticEnergy", t)
        assert lhs == pytest.approx(rhs, abs=1e-3 * 3000), t
    up = 8.9  # retracted and locked, at rest, lines back at return pressure
    assert tr.at("potentialEnergy", up) == pytest.approx(M * G * LCG, rel=1e-3)  # 1471.5 J
    drag_hand = 0.5 * RHO * 80**2 * CDA * LCP * math.pi / 4  # 1477.8 J: integral of q CdA lcp cos^2
    assert tr.at("dragWork", up) == pytest.approx(drag_hand, rel=0.01)
    hyd = tr.at("hydraulicWork", up)
    assert hyd == pytest.approx(tr.at("actuatorWork", up) + tr.at("frictionWork", up), rel=0.01)
    assert tr.at("frictionWork", up) > 0


def test_actuator_force_max_exceeds_static_load(cycle):
    tr = cycle
    _, fmax = _efficiency_hand(math.pi / 2 - math.radians(2), 80.0)
    stall = 20.7e6 * A_CAP - 3e5 * A_ROD - 101325 * (A_CAP - A_ROD)
    assert fmax < tr.final("actuatorForceMax") < stall  # start transient above the load line, below stall


def test_weak_supply_cannot_retract_against_drag(sim):
    """10 MPa at 100 m/s: the drag moment at the extended end, q*CdA*lcp = 2940 N.m,
    asks 21.95 kN of the actuator (h(0) = 0.1340 m); the stall force is 1e7*A_a - 3e5*A_b - p_amb*(A_a - A_b) = 19.19 kN.
    The gear stays down (on the actuator stop, 1 deg past the downlock, which captures it again)."""
    q = 0.5 * RHO * 100.0**2
    _, h0 = _linkage(np.array([0.0]))
    load = q * CDA * LCP / h0[0]
    stall = 1e7 * A_CAP - 3e5 * A_ROD - 101325 * (A_CAP - A_ROD)
    assert load == pytest.approx(21948, rel=1e-3) and stall == pytest.approx(19186, rel=1e-3)
    tr = sim(EXAMPLE, params={"supplyPressure": 1e7, "airspeed": 100.0})
    assert tr.final("retractionTime") == 0.0  # never uplocked
    assert max(np.asarray(tr["legAngle"])) < math.radians(1)
    assert tr.final("downlocked") == 1
