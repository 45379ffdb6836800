"""Landing-impact examples: seed 000 drop test (energy balance, eq. 5.7) and the seed 004 NH90 cases."""

from __future__ import annotations

import numpy as np
import pytest

G = 9.80665


@pytest.fixture(scope="module")
def drop(sim):
    return sim("LandingGear.Examples.DropTest")


@pytest.fixture(scope="module")
def nh90(sim):
    return {
        "hard": sim("LandingGear.Examples.NH90HardLanding"),
        "crash6": sim("LandingGear.Examples.NH90CrashLanding", params={"sinkSpeed": 6.0}),
        "crash11": sim("LandingGear.Examples.NH90CrashLanding"),
    }


def _trapz(y, x):
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def test_drop_energy_balance(drop):
    """Up to the maximum stroke: kinetic + potential energy released + lift work = integral of strut and tyre forces."""
    tr = drop
    i = int(np.argmax(tr["stroke"]))
    t = tr.time[: i + 1]
    M, m, v0 = 4000.0, 120.0, 3.05
    va = tr["airframe.v"][: i + 1]
    vg = tr["gear.v"][: i + 1]
    za = tr["airframe.s"][: i + 1]
    zg = tr["gear.s"][: i + 1]
    released = (0.5 * (M + m) * v0**2 - 0.5 * M * va[-1] ** 2 - 0.5 * m * vg[-1] ** 2
                + M * G * (za[0] - za[-1]) + m * G * (zg[0] - zg[-1]))
    lift = _trapz(tr["airframe.lift"][: i + 1] * va, t)  # negative: lift opposes the descent
    strut = _trapz(tr["strutForce"][: i + 1], tr["stroke"][: i + 1])
    tyre = _trapz(tr["tyreForce"][: i + 1], tr["tyreDeflection"][: i + 1])
    assert released + lift == pytest.approx(strut + tyre, rel=0.02)
    # the integrals the model keeps agree with the trajectory integrals
    assert tr["strutWork"][i] == pytest.approx(strut, rel=0.01)
    # hand check of the order of magnitude: the strut takes most of 1/2 M v^2 = 18.6 kJ plus the net gravity work
    assert 0.5 * M * v0**2 < strut < 0.5 * M * v0**2 + M * G * tr["stroke"][i]


def test_drop_outputs_and_eq_5_7(drop):
    tr = drop
    s_max, n, eta = tr.final("strokeMax"), tr.final("loadFactorMax"), tr.final("efficiency")
    assert s_max == pytest.approx(tr["stroke"].max(), rel=1e-3)
    assert s_max < 0.35  # within the structural stroke
    assert n == pytest.approx(1 + tr["strutForce"].max() / (4000 * G), rel=1e-3)
    assert 0.6 < eta < 0.95
    # eq. 5.7 evaluated with the simulated n and eta
    est = 3.05**2 / (2 * G * (eta * (n - 1) - 1 / 3))
    assert tr.final("strokeEstimate") == pytest.approx(est, rel=1e-3)
    # eq. 5.7 neglects the tyre: it estimates the total travel (strut + tyre) and exceeds the strut stroke
    i = int(np.argmax(tr["stroke"]))
    travel = tr["stroke"][i] + tr["tyreDeflection"][i]
    assert tr.final("strokeEstimate") == pytest.approx(travel, rel=0.1)
    assert tr.final("strokeEstimate") > s_max


def test_drop_lift_from_trajectory(drop):
    """Seed 000 eq. 5.9-5.10: L proportional to alpha = alpha_A + vz/v; with alpha_A = vz0/(2 v) the lift is
    the weight at touchdown and one third of it when the sink speed is zero (eq. 5.6)."""
    tr = drop
    W = 4000 * G
    assert tr["airframe.lift"][0] == pytest.approx(W, rel=1e-6)
    i = int(np.argmax(tr["airframe.sinkSpeed"] < 0))  # first time the sink speed changes sign
    t0 = float(np.interp(0.0, [tr["airframe.sinkSpeed"][i], tr["airframe.sinkSpeed"][i - 1]], [tr.time[i], tr.time[i - 1]]))
    assert tr.at("airframe.lift", t0) == pytest.approx(W / 3, rel=2e-3)


def test_drop_sink_speed_trend(sim, drop):
    slow = sim("LandingGear.Examples.DropTest", params={"sinkSpeed": 2.0})
    assert slow.final("strokeMax") < drop.final("strokeMax")
    assert slow.final("loadFactorMax") < drop.final("loadFactorMax")


def test_nh90_hard_landing_no_valve_no_bottoming(nh90):
    """Seed 004 4.1: hard landing (NFH, 4 m/s, lift 2/3): no valve opens, no tyre bottoming."""
    tr = nh90["hard"]
    assert tr.final("emergencyValveOpened") == 0.0
    assert tr.final("reliefValveOpened") == 0.0
    assert tr.final("tyreBottomed") == 0.0
    assert tr.final("crashTubeCrush") == pytest.approx(0.0, abs=1e-6)
    assert tr.final("mainChamberPressureMax") < 230e5
    assert tr["noseStroke"].max() < 0.40 and tr["mainStroke"].max() < 0.35  # no strut bottoming


def test_nh90_nfh_nose_oleo_on_the_fuselage(nh90):
    """Without the crash tube (NFH, NH90HardLanding) the nose oleo hangs from the fuselage's nose attachment and
    the 1 kg inner cylinder is part of the fuselage: no crash-tube or inner-cylinder variables, the oleo's upper
    flange moves with the attachment, and at touchdown, where every body has the sink speed and the pitch rate is
    0, the kinetic energy is 1/2 M v0^2 with the whole M (nothing lost or counted twice): 1/2 9100 4^2 = 72800 J;
    with the tube (TTH, 8700 kg at 11 m/s, the inner cylinder a body of its own) 1/2 8700 11^2 = 526350 J."""
    hard, crash = nh90["hard"], nh90["crash11"]
    assert not [n for n in hard.names if n.startswith(("crashTube.", "innerCylinder."))]
    assert np.array_equal(hard["noseStrut.flange_b.s"], hard["fuselage.flangeNose.s"])
    assert np.all(hard["crashTubeCrushTotal"] == 0.0)
    bodies = ["fuselage", "noseWheel", "mainWheel"]
    assert sum(hard[f"{b}.kineticEnergy"][0] for b in bodies) == pytest.approx(72800.0, rel=1e-12)
    assert sum(crash[f"{b}.kineticEnergy"][0] for b in bodies + ["innerCylinder"]) == pytest.approx(526350.0, rel=1e-12)
    # both oleos start on their extension stop with the same deflection (the same strut geometry)
    assert hard["noseStroke"][0] == pytest.approx(crash["noseStroke"][0], rel=1e-9)
    assert hard["noseStroke"][0] < 0


def test_nh90_crash_11(nh90):
    """Seed 004 4.2, 11 m/s: emergency valve (230 bar) opens, relief valve opens, tyres bottom, tube crushes."""
    tr = nh90["crash11"]
    assert tr.final("emergencyValveOpened") == 1.0
    assert tr.final("reliefValveOpened") == 1.0
    assert tr.final("mainTyreBottomed") == 1.0
    assert tr.final("noseTyreBottomed") == 1.0
    assert tr.final("mainChamberPressureMax") > 230e5
    t85 = tr.final("timeTo8p5")
    assert 0.03 < t85 < 0.1  # published about 0.064 s
    assert tr.at("fuselageSinkSpeed", t85) == pytest.approx(8.5, abs=0.05)
    assert tr.final("crashTubeCrush") == pytest.approx(0.065, rel=0.1)  # published 65 mm (a prediction, not calibrated)
    assert tr.final("crashTubeCrush") == pytest.approx(tr.at("crashTubeCrushTotal", t85), abs=2e-3)
    # the crash tube limits the nose strut force while it crushes
    crushing = (tr.time < t85) & (np.gradient(tr["crashTubeCrushTotal"], tr.time) > 0.5)
    assert np.all(np.abs(tr["crashTube.force"][crushing] - 130e3) < 0.05 * 130e3)


def _deck_main_unsprung_mass():
    """Seed 004 deck: kinetic energy of the trailing-arm bodies per unit axle vertical speed (arm rate w about
    REV TRAILINGARM; TIRE MAIN has no friction, so the axle moves fore-aft too)."""
    pivot = np.array([7.880, 1.065])
    axle, arm_cg, lower = np.array([8.470, 0.413]), np.array([8.292, 0.565]), np.array([8.242, 0.665])
    upper_pivot, upper_cg = np.array([8.813, 2.600]), np.array([8.501, 1.543])
    lever = (axle - pivot)[0]                       # vertical axle speed per unit w
    r2 = lambda p: float(np.sum((p - pivot) ** 2))  # |velocity|^2 per unit w^2
    # strut swing: transverse speed of the lower attachment / strut length
    u = (upper_pivot - lower) / np.linalg.norm(upper_pivot - lower)
    r = lower - pivot
    v_lower = np.array([-r[1], r[0]])
    v_t = v_lower - np.dot(v_lower, u) * u
    swing = np.linalg.norm(v_t) / np.linalg.norm(upper_pivot - lower)
    m_eff = (60.6 * r2(axle) + 43.2 * r2(arm_cg) + 1.0 + 11.4 * r2(lower)
             + 24.2 * (swing * np.linalg.norm(upper_cg - upper_pivot)) ** 2) / lever**2
    ratio = lever / np.dot(v_lower, u)
    return m_eff, ratio


def test_nh90_deck_trailing_arm(nh90):
    """Main unsprung mass and lever ratio of the model agree with the deck joint coordinates."""
    m_eff, ratio = _deck_main_unsprung_mass()
    assert ratio == pytest.approx(1.282, rel=1e-3)
    assert m_eff == pytest.approx(200.7, rel=0.01)
    tr = nh90["crash6"]
    assert 2 * tr["mainWheel.kineticEnergy"][0] / 6.0**2 == pytest.approx(m_eff, rel=0.01)  # touchdown at 6 m/s
    # lever: strut stroke rate = wheel speed relative to the fuselage / ratio (small angles)
    i = len(tr.time) // 10
    rel = tr["mainWheel.v"][i] - np.gradient(tr["fuselage.flangeMain.s"], tr.time)[i]
    assert np.gradient(tr["mainStroke"], tr.time)[i] == pytest.approx(rel / ratio, rel=0.02)  # closing: wheel rises


def test_nh90_crash_6(nh90):
    """Seed 004 4.2, 6 m/s: emergency valve hardly opens, relief valve closed, main tyres do not bottom, nose tyres
    bottom and the crash tube crushes nearly 10 mm (the nose orifice is calibrated to that number)."""
    tr = nh90["crash6"]
    assert tr.final("emergencyValveOpened") == 1.0
    assert 230e5 < tr.final("mainChamberPressureMax") < 280e5  # below the full first stage of EMERCU
    assert tr.final("reliefValveOpened") == 0.0
    assert (tr["noseChamberPressure"] - tr["noseGasPressure"]).max() < 170e5
    assert tr.final("mainTyreBottomed") == 0.0
    assert tr.final("noseTyreBottomed") == 1.0
    assert tr.final("crashTubeCrush") == pytest.approx(0.010, rel=0.1)
    # the retract-actuator (emergency) travel adds to the main strut stroke: the strut stop is not hit
    assert tr["mainStroke"].max() < 0.35 + tr.final("emergencyStroke")


def test_nh90_crash_6_vs_11(nh90):
    """Seed 004 4.2: at 6 m/s the tube crushes much less than at 11 m/s; the emergency valve opens."""
    c6, c11 = nh90["crash6"], nh90["crash11"]
    assert c6.final("timeTo8p5") == 0.0  # never above 8.5 m/s
    assert 0.0 < c6.final("crashTubeCrush") < c11.final("crashTubeCrushTotal")
    assert c6.final("emergencyValveOpened") == 1.0
    assert c6.final("mainGearForceMax") < c11.final("mainGearForceMax")


def test_nh90_nose_metering_pin_law(nh90):
    """Nose orifice in compression: constant-load metering-pin law a(s) = a0*sqrt((F_L - Fg(0))/(F_L - Fg(s))) with
    F_L = 130 kN, Fg(s) = A*(P0*(V0/(V0 - A*s))^n - pAtm) and a0 from 144.5 bar at a closing speed of 4 m/s."""
    tr = nh90["crash11"]
    p_atm, n, rho, cd, fl = 101325.0, 1.35, 850.0, 0.7, 130e3
    a = tr["noseStrut.gasForce"][0] / (tr["noseGasPressure"][0] - p_atm)  # piston area from the extended state
    p0, v0 = tr["noseGasPressure"][0], tr["noseStrut.gasVolume"][0]
    assert a == pytest.approx(5.139e-3, rel=1e-3)  # 25.2 kN static nose load / (50 bar - pAtm)
    assert v0 / a == pytest.approx(0.5, rel=1e-6)  # compression ratio 5 over 0.40 m
    a0 = a * 4.0 / (cd * np.sqrt(2 * 144.5e5 / rho))

    def fg(s):
        return a * (p0 * (v0 / (v0 - a * s)) ** n - p_atm)

    def law(s):
        return a0 * np.sqrt((fl - fg(0.0)) / (fl - fg(s)))

    # hand values: Fg(0.4) = A*(P0*5^1.35 - pAtm) = 83.2 kN, so the area opens by sqrt(121.0/46.8) = 1.61
    assert fg(0.4) == pytest.approx(83.2e3, rel=2e-3)
    assert law(0.4) / a0 == pytest.approx(1.608, rel=2e-3)
    s, area = tr["noseStroke"], tr["noseStrut.orificeArea"]
    comp = (tr["noseChamberPressure"] >= tr["noseGasPressure"]) & (s > 0.0) & (s < 0.4)
    assert comp.sum() > 100 and s[comp].max() > 0.39
    # 21-point table, linear interpolation: within 1 % of the closed form everywhere on the stroke
    assert np.max(np.abs(area[comp] / law(s[comp]) - 1)) < 0.01
    # the area opens up in the last quarter of the stroke: by 11 % at 0.3 m and 61 % at 0.4 m
    assert law(0.3) / a0 == pytest.approx(1.113, rel=2e-3)


def test_nh90_fixed_orifice_misses_11ms_crush(sim):
    """The former fixed orifice (133 bar at 4 m/s, calibrated on the same 6 m/s crush) gives 75 mm at 11 m/s: outside
    the published 65 mm +-10 %; the metering pin is what brings it in (NH90Data)."""
    tr = sim("LandingGear.Examples.NH90CrashLanding", stop_time=0.1,
             params={"data.noseMeteringPin": False, "data.noseDesignDampingPressure": 133e5})
    assert tr.final("crashTubeCrush") == pytest.approx(0.0755, rel=0.03)
    assert tr.final("crashTubeCrush") > 0.065 * 1.1


def test_nh90_metering_pin_load_below_gas_force_rejected(sim):
    """The pin law needs F_L above the gas force at full stroke (83 kN): 50 kN stops at initialisation."""
    from landinggear.simulate import SimulationFailed

    with pytest.raises(SimulationFailed, match="noseMeteringPinLoad must exceed the nose gas force at full stroke"):
        sim("LandingGear.Examples.NH90CrashLanding", stop_time=0.01, params={"data.noseMeteringPinLoad": 50e3})
