"""Closed-form checks of LandingGear.ShockAbsorbers and LandingGear.Tyres.Vertical."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from landinggear.simulate import SimulationFailed

P_ATM = 101325.0
RHO = 850.0
CD = 0.7
BETA = 1.5e9
PRESSCU = [(0.0, 0.0), (17e6, 0.0), (19e6, 150e-6), (50e6, 150e-6)]
EMERCU = [(0.0, 0.0), (23e6, 0.0), (28e6, 100e-6), (30e6, 100e-6), (35e6, 499e-6), (50e6, 499e-6)]


def table(tab, x):
    xs, ys = zip(*tab)
    return float(np.interp(x, xs, ys))


def test_gas_spring_polytropic(sim):
    """Gas force at 0.2 m stroke = A*(P0*(V0/(V0 - A*s))^n - pAtm) (seed 002 eq. 10)."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.GasSpring")
    A, p0, V0, n, V1 = 5e-3, 30e5, 2e-3, 1.3, 1e-3
    s = tr.final("strut.stroke")
    assert s == pytest.approx(0.2, abs=1e-3)
    # the oil compressibility takes V1*(P - P0)/beta of the displaced volume: solve for the gas pressure
    p2 = brentq(lambda p: V0 * (1 - (p0 / p) ** (1 / n)) + V1 * (p - p0) / BETA - A * s, p0, 1e8)
    assert tr.final("strut.gasForce") == pytest.approx(A * (p2 - P_ATM), rel=2e-3)
    # and the pure eq. 10 (incompressible oil) within 1 %
    eq10 = A * (p0 * (V0 / (V0 - A * s)) ** n - P_ATM)
    assert tr.final("strut.gasForce") == pytest.approx(eq10, rel=1e-2)
    # at rest the oil pressure equals the gas pressure: no damping force
    assert abs(tr.final("strut.dampingForce")) < 10.0


def test_orifice_damping_both_directions(sim):
    """F_h = rho*A^3*v|v|/(2*Cd^2*Ao^2) (seed 002 eq. 11): compression 2 m/s through 2 cm2, extension 1 m/s through 1 cm2."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.OrificeDamping")
    A = 5e-3

    def fh(v, ao):
        return RHO * A**3 * v * abs(v) / (2 * CD**2 * ao**2)

    assert tr.at("strut.dampingForce", 0.045) == pytest.approx(fh(2.0, 2e-4), rel=0.01)
    assert tr.at("strut.dampingForce", 0.095) == pytest.approx(fh(-1.0, 1e-4), rel=0.01)
    assert fh(2.0, 2e-4) == pytest.approx(10842, rel=1e-3)  # hand value


def _strut_dp(q, ao, dp_laminar=1e5):
    """Pressure drop of Q = Cd*Ao*sqrt(2/rho)*dp/(dp^2 + dpL^2)^(1/4), solved in closed form (quadratic in dp^2)."""
    k = CD * ao * math.sqrt(2 / RHO)
    u = (q**4 + math.sqrt(q**8 + 4 * k**4 * q**4 * dp_laminar**2)) / (2 * k**4)
    return math.copysign(math.sqrt(u), q)


def test_strut_orifice_law_laminar_transition_and_sign(sim):
    """The strut's orifices use Hydraulic.orificeFlow with dpTransition = dpLaminar: at a steady speed the
    flow A*v passes at the pressure drop of the closed form (hand values in Tests.ShockAbsorbers.OrificeLaw)."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.OrificeLaw")
    A = 5e-3
    assert _strut_dp(5e-5, 2e-4) == pytest.approx(2328.6, rel=1e-4)  # laminar region (turbulent: 54.2 Pa)
    assert _strut_dp(2e-3, 2e-4) == pytest.approx(114958, rel=1e-5)  # transition (turbulent: 86735 Pa)
    for t, v, ao in ((0.25, 0.01, 2e-4), (0.39, 0.4, 2e-4), (0.49, -0.2, 1e-4)):
        q = A * v
        assert tr.at("strut.mainFlow", t) == pytest.approx(q, rel=1e-3)
        assert tr.at("strut.dpMain", t) == pytest.approx(_strut_dp(q, ao), rel=1e-3)
        # the law itself at the simulated pressure drop (no compressibility term)
        dp = tr.at("strut.dpMain", t)
        assert tr.at("strut.mainFlow", t) == pytest.approx(
            CD * ao * math.sqrt(2 / RHO) * dp / (dp * dp + 1e10) ** 0.25, rel=1e-6)
    assert tr.at("strut.dpMain", 0.49) < 0 < tr.at("strut.dpMain", 0.25)


def test_metering_pin(sim):
    """Metering pin: the compression orifice area is interpolated in stroke (2 -> 1 cm2 over 0.1 m)."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.MeteringPin")
    A = 5e-3

    def fh(ao):
        return RHO * A**3 * 4.0 / (2 * CD**2 * ao**2)

    t = float(np.interp(0.05, tr["strut.stroke"], tr.time))
    assert tr.at("strut.orificeArea", t) == pytest.approx(1.5e-4, rel=1e-3)
    assert tr.at("strut.dampingForce", t) == pytest.approx(fh(1.5e-4), rel=0.02)
    assert tr.final("strut.dampingForce") == pytest.approx(fh(1e-4), rel=0.01)
    assert fh(1.5e-4) == pytest.approx(19274, rel=1e-3)


def test_recoil_chamber_and_friction(sim):
    """Seed 002 eq. 11 second term: rho*A_hs^3*v|v|/(2*Cd^2*A_n^2), small area in extension; friction opposes v."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.RecoilChamber")
    ahs = 2e-3

    def fr(v, an):
        return RHO * ahs**3 * v * abs(v) / (2 * CD**2 * an**2)

    assert fr(-1.0, 4e-5) == pytest.approx(-4337, rel=1e-3)  # hand value
    assert tr.at("strut.recoilForce", 0.015) == pytest.approx(fr(1.0, 1e-3), rel=0.01)
    assert tr.at("strut.recoilForce", 0.06) == pytest.approx(fr(-1.0, 4e-5), rel=0.01)
    assert tr.at("strut.frictionForceActual", 0.015) == pytest.approx(500.0, rel=1e-3)
    assert tr.at("strut.frictionForceActual", 0.06) == pytest.approx(-500.0, rel=1e-3)
    # total force = gas + damping (main + recoil) + friction
    t = 0.06
    total = tr.at("strut.gasForce", t) + tr.at("strut.dampingForce", t) + tr.at("strut.frictionForceActual", t)
    assert tr.at("strut.force", t) == pytest.approx(total, rel=1e-6, abs=1.0)


def test_static_equilibrium_stroke(sim):
    """5000 kg at rest: s = V0/A*(1 - (P0/P)^(1/n)) + V1*(P - P0)/(beta*A), P = M g/A + pAtm."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.StaticEquilibrium")
    A, p0, V0, n, V1, M = 5e-3, 30e5, 2e-3, 1.3, 1e-3, 5000.0
    p = M * 9.80665 / A + P_ATM
    s_eq = V0 / A * (1 - (p0 / p) ** (1 / n)) + V1 * (p - p0) / (BETA * A)
    assert tr.final("strut.stroke") == pytest.approx(s_eq, abs=5e-4)
    assert tr.final("strut.force") == pytest.approx(M * 9.80665, rel=2e-3)
    assert abs(tr.final("body.v")) < 1e-3


def test_relief_valve_limits_pressure(sim):
    """PRESSCU relief valve in parallel with the main orifice: dp settles where Bernoulli holds with Ao + A_r(dp)."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.ReliefValve")
    A, ao, v = 3e-3, 1e-4, 5.0
    q = A * v
    dp_closed = RHO / 2 * (q / (CD * ao)) ** 2
    assert dp_closed == pytest.approx(195e5, rel=0.01)  # without the valve: 195 bar, above full opening
    dp = brentq(lambda d: RHO / 2 * (q / (CD * (ao + table(PRESSCU, d)))) ** 2 - d, 1e5, 60e6)
    assert 17e6 < dp < 19e6  # partially open
    assert tr.final("strut.dampingForce") == pytest.approx(A * dp, rel=0.01)
    assert tr.final("strut.reliefValveOpened") == 1.0
    assert tr.final("strut.emergencyValveOpened") == 0.0


def test_emergency_valve_flow_split(sim):
    """EMERCU emergency valve: A*v = Q_main(P1 - P2) + Q_em(P1); the discharged oil is stroke without gas compression."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.EmergencyValve")
    A, ao, v = 5e-3, 1e-4, 4.0
    p2 = tr.final("strut.gasPressure")

    def balance(p1):
        qm = CD * ao * math.sqrt(2 * (p1 - p2) / RHO)
        qe = CD * table(EMERCU, p1 - P_ATM) * math.sqrt(2 * (p1 - P_ATM) / RHO)
        return qm + qe - A * v

    p1 = brentq(balance, p2 + 1.0, 50e6)
    assert p1 > 23e6
    assert tr.final("strut.chamberPressure") == pytest.approx(p1, rel=0.01)
    assert tr.final("strut.emergencyValveOpened") == 1.0
    stroke = tr.final("strut.stroke")
    gas_stroke = tr.final("strut.oilTransferred") / A
    oil_compression = 1e-3 * (tr.final("strut.chamberPressure") - 30e5) / BETA / A
    assert tr.final("strut.emergencyStroke") == pytest.approx(stroke - gas_stroke - oil_compression, abs=2e-4)
    assert tr.final("strut.emergencyStroke") > 0.02


def test_crash_tube_plateau_and_irreversibility(sim):
    tr = sim("LandingGear.Tests.ShockAbsorbers.CrashTubeCrush")
    k, fc = 5e7, 130e3
    # elastic start: 1 mm compression -> 50 kN
    assert tr.at("tube.force", 0.001) == pytest.approx(k * 0.001, rel=0.02)
    # plateau at the crush force while crushing at 1 m/s (viscoplastic overstress k*tau*v = 100 N)
    assert tr.at("tube.force", 0.03) == pytest.approx(fc, rel=0.01)
    assert tr.at("tube.force", 0.049) == pytest.approx(fc, rel=0.01)
    crush = tr.at("tube.crush", 0.055)
    assert crush == pytest.approx(0.05 - fc / k, abs=2e-4)
    # unloading: the crush stays, the force follows the elastic line
    assert tr.final("tube.crush") == pytest.approx(crush, abs=1e-6)
    assert tr.final("tube.force") == pytest.approx(k * (0.02 - crush), rel=0.01)
    assert tr.final("tube.energyAbsorbed") == pytest.approx(fc * crush, rel=0.01)


def test_efficiency_rectangle_and_triangle(sim):
    """Seed 000 eq. 5.2: ideal rigid-plastic absorber eta = 1, linear spring 0.5."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.EfficiencyRectangle")
    assert tr.final("eff.efficiency") == pytest.approx(1.0, abs=5e-3)
    assert tr.final("etaTriangle") == pytest.approx(0.5, abs=5e-3)
    assert tr.final("eff.strokeMax") == pytest.approx(0.5, abs=2e-3)
    assert tr.final("eff.energy") == pytest.approx(500.0, rel=5e-3)


def test_bad_gas_volume_rejected(sim):
    with pytest.raises(SimulationFailed, match="gasVolumeExtended must be > 0"):
        sim("LandingGear.Tests.ShockAbsorbers.BadGasVolume")


def test_tyre_linear_bottoming_no_pull(sim):
    """Seed 004 tyre: F = T*d below bottoming, T*dRB + R*(d - dRB) beyond; no force off the ground."""
    tr = sim("LandingGear.Tests.TyresVertical.LinearBottoming")
    assert tr.at("tyre.normalForce", 0.05) == pytest.approx(2 * 8e5 * 0.05, rel=1e-3)
    assert tr.at("tyre.normalForce", 0.12) == pytest.approx(2 * (8e5 * 0.1 + 2e7 * 0.02), rel=2e-3)
    assert tr.at("tyre.tyreBottomed", 0.09) == 0.0
    assert tr.final("tyre.tyreBottomed") == 1.0
    assert tr.final("tyre.deflection") < 0
    assert tr.final("tyre.normalForce") == 0.0
    assert tr.at("tyre.rollingRadius", 0.05) == pytest.approx(0.334 - 0.05 / 3, abs=1e-6)


def test_tyre_esdu(sim):
    """Seed 002 eq. 2: F = 2.4*(p0 + 0.08 pr)*sqrt(W D)*(d - 0.03 W), quadratic start below 0.06 W."""
    tr = sim("LandingGear.Tests.TyresVertical.ESDU")
    W, D, p = 0.2, 0.668, 9e5
    c = (p + 0.08 * p) * W * math.sqrt(W * D)
    assert tr.final("tyre.deflection") == pytest.approx(0.05, abs=1e-6)
    assert tr.final("tyre.normalForce") == pytest.approx(2.4 * (p + 0.08 * p) * math.sqrt(W * D) * (0.05 - 0.03 * W), rel=1e-3)
    assert tr.at("tyre.normalForce", 0.15) == pytest.approx(c * 20 * (0.005 / W) ** 2, rel=1e-3)
    assert tr.final("tyre.tyrePressure") == pytest.approx(p * (1 + 1.5 * 0.05**2 / (W * D)), rel=1e-6)


@pytest.mark.parametrize("extends", [False, True])
def test_emergency_stroke_extends_stop(sim, extends):
    """Seed 004 fig. 3.2: the retract-actuator travel (emergency valve) adds to the strut stroke, so the compression
    stop moves to strokeMax + emergencyStroke; without the option the stop stays at strokeMax."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.EmergencyValve",
             params={"strut.strokeMax": 0.1, "strut.emergencyStrokeExtendsStop": extends})
    em = tr.final("strut.emergencyStroke")
    assert em > 0.02
    limit = 0.1 + em if extends else 0.1
    assert tr.final("strut.strokeLimit") == pytest.approx(limit, abs=1e-9)
    stroke = tr.final("strut.stroke")  # 4 m/s for 0.04 s = 0.16 m
    assert stroke == pytest.approx(0.16, abs=1e-3)
    # seed 002 eq. 12 plus the stop damper d_l*der(penetration), full beyond 10 um of penetration
    # (d_l = 2*0.2*sqrt(1e8*100) = 4e4 N s/m; the stop moves at strokeLimitRate with the emergency stroke)
    pen = max(stroke - limit, 0.0)
    rate = tr.final("strut.strokeRate") - tr.final("strut.strokeLimitRate")
    assert pen > 1e-5
    assert tr.final("strut.stopForce") == pytest.approx(1e8 * pen + 4e4 * rate, rel=1e-6, abs=1.0)


def test_extension_stop_force_and_free_stroke(sim):
    """Seed 002 eq. 12: F_l = k_l*s beyond full extension (s < 0), zero between the stops; the strut
    force there is the oil pressure force plus the stop force, and on the free stroke the gas force."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.ExtensionStop")
    k, A = 1e8, 5e-3
    s_out = tr.at("strut.stroke", 0.15)
    assert s_out == pytest.approx(-1e-3, abs=1e-5)  # plus the 1 ms speed ramp
    assert tr.at("strut.stopForce", 0.15) == pytest.approx(k * s_out, rel=1e-6)
    p1 = tr.at("strut.chamberPressure", 0.15)
    assert tr.at("strut.force", 0.15) == pytest.approx(A * (p1 - P_ATM) + k * s_out, rel=1e-6, abs=1.0)
    s_in = tr.final("strut.stroke")  # 0.101 m/s for 1 s from -1 mm
    assert s_in == pytest.approx(0.1, abs=2e-4)
    assert tr.final("strut.stopForce") == 0.0
    assert tr.final("strut.force") == pytest.approx(tr.final("strut.gasForce"), rel=1e-3)



def test_efficiency_quotient_without_division_by_zero(sim):
    """StrutEfficiency: eta = W*E/(E^2 + E0^2), E = F_max*s_max, E0 = 1 mJ: 0 where nothing has been
    absorbed (E = 0, was W/E behind an event-switched guard), and W/E within (E0/E)^2 once it has."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.EfficiencyRectangle")
    assert tr.at("eff.efficiency", 0.0) == 0.0
    for t in (0.1, 0.3, 0.8):
        w, f, s = tr.at("eff.energy", t), tr.at("eff.forceMax", t), tr.at("eff.strokeMax", t)
        e = f * s
        assert e > 1.0
        # 1/(1 + x) with x = (E0/E)^2, plus the round-off of the quotient
        assert tr.at("eff.efficiency", t) == pytest.approx(w / e, rel=1.01 * (1e-3 / e) ** 2 + 1e-13)


def _peaks(t, x):
    """Times and values of the local maxima of x (parabola through each sampled maximum)."""
    i = np.where((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    out = []
    for j in i:
        y0, y1, y2 = x[j - 1], x[j], x[j + 1]
        den = y0 - 2 * y1 + y2
        d = 0.5 * (y0 - y2) / den if den else 0.0
        out.append((t[j] + d * (t[j + 1] - t[j]), y1 - 0.25 * (y0 - y2) * d))
    return out


def test_stop_damping_log_decrement_and_static_deflection():
    """OleoPneumaticStrut's stop damper: a 100 kg mass released on the extension stop (k_l = 1e7,
    zeta_l = 0.2) 1.5 static deflections deep is m*x'' + d_l*x' + k_l*x = m*g. Static deflection
    m*g/k_l = 98.07 um, damped period 2*pi/(w_n*sqrt(1 - zeta^2)) = 20.31 ms, logarithmic decrement of
    the deviation from the static deflection 2*pi*zeta/sqrt(1 - zeta^2) = 1.2825 (undamped stop: 0)."""
    from landinggear.simulate import simulate

    tr = simulate("LandingGear.Tests.ShockAbsorbers.StopDamping", rtol=1e-9, atol=1e-12, dt=2e-5)
    m, k, zeta, g = 100.0, 1e7, 0.2, 9.80665
    x_static = m * g / k
    pen = tr["strut.extensionPenetration"]
    assert tr.final("strut.extensionPenetration") == pytest.approx(x_static, rel=1e-4)
    assert tr.final("strut.stopForce") == pytest.approx(-m * g, rel=1e-4)
    assert pen.min() > 1e-5  # the linear range of the law (above stopDampingPenetration)
    dev = pen - x_static
    pk = _peaks(tr.time, np.abs(dev))[:4]  # |deviation| peaks: every half period
    assert len(pk) == 4
    half_periods = np.diff([p[0] for p in pk])
    wd = math.sqrt(k / m) * math.sqrt(1 - zeta**2)
    assert half_periods == pytest.approx(math.pi / wd, rel=2e-3)
    delta = math.log(pk[0][1] / pk[2][1])  # one full period apart
    assert delta == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=5e-3)


def test_stop_damping_continuous_at_contact_and_never_pulls():
    """The stop force with its damper is zero at contact and never pulls: a mass thrown up off the
    stop at 0.5 m/s falls back and bounces; the extension-stop force is <= 0 at every sample, 0 off
    the stop, and small just after contact (continuous). The first bounce loses energy: the rebound
    speed is below the impact speed."""
    from landinggear.simulate import simulate

    tr = simulate("LandingGear.Tests.ShockAbsorbers.StopDamping", params={"v_start": 0.5, "release": 0.0},
                  stop_time=0.2, rtol=1e-9, atol=1e-12, dt=1e-5)
    f, s, v = tr["strut.stopForce"], tr["strut.stroke"], tr["body.v"]
    assert f.max() <= 0.0
    assert np.all(f[s > 0] == 0.0)
    touch = np.where((s[:-1] > 0) & (s[1:] <= 0))[0]
    assert len(touch) >= 2  # it bounced
    k_l, d_l, delta_d = 1e7, 2 * 0.2 * math.sqrt(1e7 * 100.0), 1e-5
    for j in touch[:2]:
        assert abs(f[j]) == 0.0
        # one sample into contact the force is at most (k_l + d_l*v/delta_d)*penetration: it rises
        # from zero (a damper without the weight would jump to d_l*v, 6.3 kN at 0.5 m/s)
        pen, v_j = -s[j + 1], abs(v[j])
        assert 0.0 < pen < delta_d
        assert abs(f[j + 1]) <= 1.05 * (k_l + d_l * v_j / delta_d) * pen
        assert abs(f[j + 1]) < 0.6 * d_l * v_j
    v_in = abs(v[touch[0]])
    leave = np.where((s[:-1] <= 0) & (s[1:] > 0))[0]
    leave = leave[leave > touch[0]][0]
    v_out = abs(v[leave])
    assert 0.3 * v_in < v_out < 0.8 * v_in  # restitution near exp(-pi*zeta/sqrt(1 - zeta^2)) = 0.53


@pytest.mark.parametrize("params, message", [
    ({"zeta": -0.1}, r"strut: stopDampingRatio must be in \[0, 1\) .*got -0\.1"),
    ({"zeta": 1.0}, r"strut: stopDampingRatio must be in \[0, 1\) .*got 1"),
    ({"strut.stopMass": 0.0}, r"strut: stopMass must be > 0, got 0"),
])
def test_stop_damping_bad_parameters_rejected(sim, params, message):
    """Invalid stop-damping parameters stop the run at initialisation, naming the strut and the value."""
    with pytest.raises(SimulationFailed, match=message):
        sim("LandingGear.Tests.ShockAbsorbers.StopDamping", params=params, stop_time=0.01)


def test_end_stop_force_at_hand_worked_points(sim):
    """Utilities.endStopForce (both stops of OleoPneumaticStrut): k_l = 1e8, d_l = 4e4, delta_d = 1e-5."""
    tr = sim("LandingGear.Tests.ShockAbsorbers.EndStopForceValues")
    assert tr.final("fClosing") == pytest.approx(1e8 * 5e-6 + 4e4 * 0.5 * 0.1, rel=1e-12)
    assert tr.final("fOpening") == 0.0
    assert tr.final("fDeep") == pytest.approx(6000.0, rel=1e-12)
    assert tr.final("fContact") == 0.0
