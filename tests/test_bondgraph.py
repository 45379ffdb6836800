"""LandingGear.BondGraph against closed forms and against the domain libraries (LandingGear.Tests.BondGraph)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.simulate import SimulationFailed

P = "LandingGear.Tests.BondGraph."

# series RLC of the verification models: E = 1, R = 0.5, L = 1, C = 0.25, from rest
E, RES, L, CAP = 1.0, 0.5, 1.0, 0.25
ALPHA = RES / (2 * L)
WD = math.sqrt(1 / (L * CAP) - ALPHA**2)


def current(t):
    return E / (L * WD) * np.exp(-ALPHA * t) * np.sin(WD * t)


def charge(t):
    return CAP * E * (1 - np.exp(-ALPHA * t) * (np.cos(WD * t) + ALPHA / WD * np.sin(WD * t)))


@pytest.fixture(scope="module")
def rlc(sim):
    return sim(P + "SeriesRLC")


def test_bond_graph_rlc_equals_closed_form(rlc):
    t = rlc.time
    assert np.max(np.abs(rlc["i"] - current(t))) < 1e-4
    assert np.max(np.abs(rlc["capacitor.q"] - charge(t))) < 1e-4
    assert rlc.at("i", 1.0) == pytest.approx(0.35940, abs=1e-4)
    # final charge C*E, energy: source = stored + dissipated
    assert rlc.final("capacitor.q") == pytest.approx(CAP * E, abs=0.02)
    stored = rlc["capacitor.E"] + rlc["inductor.E"]
    assert np.max(np.abs(rlc["W_source"] - stored - rlc["W_R"])) < 1e-4


def test_bond_graph_rlc_equals_translational_mass_spring_damper(sim, rlc):
    mech = sim(P + "MassSpringDamper")
    t = mech.time
    assert np.max(np.abs(mech["mass.v"] - current(t))) < 1e-4
    assert np.max(np.abs(mech["x"] - charge(t))) < 1e-4
    # and point by point against the bond graph
    for tt in (0.5, 1.7, 4.0, 9.0):
        assert mech.at("mass.v", tt) == pytest.approx(rlc.at("i", tt), abs=1e-5)
        assert mech.at("x", tt) == pytest.approx(rlc.at("capacitor.q", tt), abs=1e-5)


def test_mixed_bond_graph_and_domain_components(sim):
    tr = sim(P + "MixedRLC")
    t = tr.time
    # a wrong adapter sign would turn the mass into a negative inertance: unstable or mirrored
    assert np.max(np.abs(tr["mass.v"] - current(t))) < 1e-4
    assert np.max(np.abs(tr["inertia.w"] - current(t))) < 1e-4
    assert np.max(np.abs(tr["capacitor.q"] - charge(t))) < 1e-4
    assert np.max(np.abs(tr["capacitor2.q"] - charge(t))) < 1e-4
    assert tr.final("mass.s") == pytest.approx(float(np.trapezoid(tr["mass.v"], t)), abs=1e-3)


def test_energy_balance_across_translational_adapter(sim):
    tr = sim(P + "AdapterEnergy")
    # the power leaving the bond graph is the power entering the flange
    assert np.max(np.abs(tr["adapter.P"] - tr["P_flange"])) < 1e-9
    assert np.max(np.abs(tr["W_adapter"] - tr["W_mech"])) < 1e-4
    assert np.max(np.abs(tr["W_source"] - tr["W_loss"] - tr["W_adapter"])) < 1e-4
    # steady state: spring deflection e0/c = 0.25 m, stored 0.25 J, source 0.5 J, loss 0.25 J
    assert tr.final("W_mech") == pytest.approx(0.25, abs=2e-3)
    assert tr.final("W_source") == pytest.approx(0.5, abs=2e-3)
    assert tr.final("W_loss") == pytest.approx(0.25, abs=2e-3)
    assert tr.final("mass.s") == pytest.approx(0.25, abs=2e-3)


def test_hydraulic_adapter_rc_charge_and_energy(sim):
    tr = sim(P + "HydraulicRC")
    ps, p0, V, beta, R = 1e7, 1e5, 1e-3, 1.5e9, 1e11
    tau = R * V / beta
    for t in (0.02, 0.0667, 0.2):
        p = ps - (ps - p0) * math.exp(-t / tau)
        assert tr.at("chamber.e", t) == pytest.approx(p, rel=1e-4)
        assert tr.at("volume.p", t) == pytest.approx(p, rel=1e-4)
    p = tr["volume.p"]
    assert np.max(np.abs(tr["W_adapter"] - V / beta * (p**2 - p0**2) / 2)) < 1e-4 * tr.final("W_adapter")


def test_thermal_adapter_pseudo_and_true_bond(sim):
    tr = sim(P + "ThermalPseudoBond")
    for t in (2.0, 10.0):
        assert tr.at("body.T", t) == pytest.approx(300.0 + 2.0 * t, rel=1e-9)
        assert tr.at("body2.T", t) == pytest.approx(300.0 * math.exp(0.005 * t), rel=1e-5)
    # on the true bond e*f is the heat power: its integral is C*dT
    assert tr.final("W_bond") == pytest.approx(100.0 * (tr.final("body2.T") - 300.0), rel=1e-4)


def test_transformer_gyrator_zero_junction_and_modulated_elements(sim):
    tr = sim(P + "TwoPortsAndJunctions")
    # TF m = 2 on R = 3 from Se 6: e1 = m*e2 -> e2 = 3, f2 = 1, f2 = m*f1 -> f1 = 0.5 (power 3 W both sides)
    assert tr.final("e2.e") == pytest.approx(3.0)
    assert tr.final("tf.f2") == pytest.approx(1.0)
    assert tr.final("f1.f") == pytest.approx(0.5)
    assert tr.final("tf.e1") * tr.final("tf.f1") == pytest.approx(tr.final("tf.e2") * tr.final("tf.f2"))
    # GY r = 2: e1 = r*f2 -> f2 = 3, e2 = R*f2 = 9 = r*f1 -> f1 = 4.5
    assert tr.final("gy.f2") == pytest.approx(3.0)
    assert tr.final("gy.e2") == pytest.approx(9.0)
    assert tr.final("gy.f1") == pytest.approx(4.5)
    # Sf 3 into a 0-junction with R 1 and 2: e = 3*(2/3) = 2, flows 2 and 1
    assert tr.final("node.e") == pytest.approx(2.0)
    assert tr.final("ra.f") == pytest.approx(2.0)
    assert tr.final("rb.f") == pytest.approx(1.0)
    # modulated versions
    assert tr.final("mtf.f1") == pytest.approx(0.5)
    assert tr.final("mr1.e") == pytest.approx(3.0)
    assert tr.final("mgy.f1") == pytest.approx(4.5)
    assert tr.final("mgy.e2") == pytest.approx(9.0)
    assert tr.final("rc.e") == pytest.approx(6.0)  # MSf 3 into R 2
    # 1-junction orientation: two sources in series (s = +1, +1) drive R 3 (s = -1): e_R = 2 + 1
    assert tr.final("rs.e") == pytest.approx(3.0)
    assert tr.final("rs.f") == pytest.approx(1.0)
    assert tr.final("seA.f") == pytest.approx(-1.0)  # the flow leaves both sources
    assert tr.final("seB.f") == pytest.approx(-1.0)


def test_one_junction_strong_bond_forms(sim):
    """strongBond = 2, 1, 3 write the effort balance for a different bond: same RC charge."""
    tr = sim(P + "StrongBond")
    ps, p0, tau = 2e7, 1e5, 1e11 * 1e-3 / 1.5e9
    for t in (0.02, 0.0667, 0.2):
        p = ps - (ps - p0) * math.exp(-t / tau)
        # rumoca's absolute tolerance on the tiny charges q = C*p (1e-8 m3) costs ~0.2 %
        assert tr.at("chamberA.e", t) == pytest.approx(p, rel=3e-3), t
        for x in "BC":  # the three forms are the same equation
            assert tr.at(f"chamber{x}.e", t) == pytest.approx(tr.at("chamberA.e", t), rel=1e-9), (x, t)
        assert tr.at("chamberE.e", t) == pytest.approx(ps, rel=1e-9)
    # the strong bond of jB is bond 1 (the loss, s = -1): it carries the junction flow out
    assert tr.at("lossB.f", 0.05) == pytest.approx(tr.at("jB.f", 0.05), rel=1e-9)
    assert tr.at("lossB.f", 0.05) == pytest.approx((ps - tr.at("chamberB.e", 0.05)) / 1e11, rel=1e-6)


@pytest.mark.parametrize("model, params, needle", [
    ("SeriesRLC", {"capacitor.C": -1.0}, "capacitor: C must be > 0, got -1"),
    ("SeriesRLC", {"inductor.I": 0.0}, "inductor: I must be > 0, got 0"),
    ("SeriesRLC", {"resistor.R": -0.5}, "resistor: R must be >= 0, got -0.5"),
])
def test_bad_parameters_fail_at_initialisation(sim, model, params, needle):
    with pytest.raises(SimulationFailed) as err:
        sim(P + model, params=params)
    assert needle in str(err.value)


# ---- FMU of the bond-graph landing (rumoca target): same outputs as rumoca's own simulation ----

BG = "LandingGear.Examples.AntiSkidLandingBondGraph"
BG_OUTPUTS = ("stopTime", "stopDistance", "finalSpeed", "linePressureMax", "discTemperatureMax", "slipMean")


@pytest.fixture(scope="module")
def bg_fmus(fmu_of):
    pytest.importorskip("fmpy")
    return {m: fmu_of(m, opt="-O2") for m in (BG, P + "StrongBond")}


@pytest.mark.slow
def test_bond_graph_landing_fmu_matches_rumoca(sim, bg_fmus):
    from fmpy import simulate_fmu

    # (rtol 1e-5: at 1e-4 CVODE, the CS solver, overshoots the line-pressure peak by 1.4 %;
    # at 1e-5 it is within 1e-6 of rumoca's)
    res = simulate_fmu(str(bg_fmus[BG]), fmi_type="CoSimulation", stop_time=20, output_interval=0.05,
                       relative_tolerance=1e-5, output=list(BG_OUTPUTS))
    ref = sim(BG, stop_time=20)
    for out in BG_OUTPUTS:
        assert float(res[out][-1]) == pytest.approx(ref.final(out), rel=0.01), out
    # terminated at 15 km/h like the rumoca run
    assert float(res["time"][-1]) == pytest.approx(ref.final("stopTime"), rel=1e-3)


@pytest.mark.slow
def test_strong_bond_junction_fmu_at_zero_pressure_drop(bg_fmus):
    """The FMU's Newton iteration failed on a zero drop between 200 bar efforts (strongBond = 0)."""
    from fmpy import simulate_fmu

    res = simulate_fmu(str(bg_fmus[P + "StrongBond"]), fmi_type="CoSimulation", stop_time=0.2,
                       output_interval=0.01, output=["chamberA.e", "chamberB.e", "chamberC.e", "chamberE.e"])
    p = 2e7 - (2e7 - 1e5) * math.exp(-0.2 / (1e11 * 1e-3 / 1.5e9))
    for x in "ABC":
        assert float(res[f"chamber{x}.e"][-1]) == pytest.approx(p, rel=3e-3), x
    assert float(res["chamberE.e"][-1]) == pytest.approx(2e7, rel=1e-9)
