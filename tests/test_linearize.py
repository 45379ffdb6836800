"""`landinggear linearize` / `stability`: A from fmi2GetDirectionalDerivative against finite
differences and against closed forms (shimmy: seed 003 matrix; DropTest: the strut-tyre system at
its static equilibrium)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

pytest.importorskip("fmpy")

from landinggear import shimmy  # noqa: E402
from landinggear.cli import main  # noqa: E402
from landinggear.linearize import least_damped, linearize, parse_range, stability_map  # noqa: E402

SHIMMY = "LandingGear.Examples.NoseGearShimmy"
DROP = "LandingGear.Examples.DropTest"
G = 9.80665
STRAIGHT = {"nose.wheel.phi": 0.0}  # the straight run (the example starts from a yaw disturbance)


@pytest.fixture(scope="module")
def fmus(fmu_of):
    return {m: str(fmu_of(m)) for m in (SHIMMY, DROP)}


def _match(closed, fmu_ev, rel):
    """Every closed-form eigenvalue has an FMU eigenvalue within rel of its magnitude."""
    for lam in closed:
        near = min(fmu_ev, key=lambda e: abs(e - lam))
        assert abs(near - lam) <= rel * abs(lam), (lam, near)


# ---------------------------------------------------------------- shimmy

@pytest.mark.parametrize("speed, damper", [(26.4, 0.0), (10.0, 60.0), (40.0, 300.0)])
def test_shimmy_eigenvalues_match_the_seed_003_matrix(fmus, speed, damper):
    res = linearize(SHIMMY, {"forwardSpeed": speed, "damperCoefficient": damper}, fmu=fmus[SHIMMY], states=STRAIGHT)
    assert res.fd_error < 1e-6
    assert res.residual < 1e-9  # straight run, static vertical load: an equilibrium
    g = shimmy.GearParameters()
    _match(shimmy.eigenvalues(g, speed, damper), res.eigenvalues, 1e-7)
    # the yaw block of A is seed 003's matrix: (psi', psi, alpha') = (nose.wheel.w, nose.wheel.phi, v1/sigma)
    i = {n: res.states.index(n) for n in ("nose.wheel.w", "nose.wheel.phi", "nose.tyre.deflection")}
    A = shimmy.system_matrix(g, speed, damper)
    sigma = g.relaxation_length
    assert res.A[i["nose.wheel.w"], i["nose.tyre.deflection"]] * sigma == pytest.approx(A[0, 2], rel=1e-9)
    assert res.A[i["nose.tyre.deflection"], i["nose.wheel.phi"]] / sigma == pytest.approx(A[2, 1], rel=1e-9)
    assert res.A[i["nose.tyre.deflection"], i["nose.wheel.w"]] / sigma == pytest.approx(A[2, 0], rel=1e-9)


def test_fmu_boundary_is_the_closed_form_boundary(fmus):
    g = shimmy.GearParameters()
    c = shimmy.critical_damper(g, 26.4)
    for factor, sign in ((0.98, 1), (1.02, -1)):
        res = linearize(SHIMMY, {"damperCoefficient": factor * c}, fmu=fmus[SHIMMY], check=False, states=STRAIGHT)
        lam = least_damped(res.eigenvalues)
        assert sign * lam.real > 0
        assert abs(lam.imag) == pytest.approx(math.sqrt(shimmy.boundary_frequency_squared(g, 26.4, c)), rel=0.01)


def test_stability_map_crosses_zero_at_the_critical_speed(fmus):
    g = shimmy.GearParameters()
    damper = 60.0
    (vc,) = shimmy.critical_speeds(g, damper)  # 56.0 m/s: unstable below, stable above (free castor)
    res = stability_map(SHIMMY, f"forwardSpeed={vc - 1},{vc + 1},30", series=f"damperCoefficient={damper}",
                        fmu=fmus[SHIMMY], states=STRAIGHT)
    below, above, slow = res["curves"][0]["points"]
    assert below["damping_ratio"] < 0 < above["damping_ratio"]
    lam = shimmy.dominant_eigenvalue(g, 30.0, damper)
    assert slow["damping_ratio"] == pytest.approx(shimmy.damping_ratio(lam), rel=1e-6)
    assert slow["frequency_hz"] == pytest.approx(lam.imag / (2 * math.pi), rel=1e-6)


def test_cli_json_and_chart(fmus, tmp_path, capsys):
    out = tmp_path / "lin.json"
    assert main(["linearize", SHIMMY, "--fmu", fmus[SHIMMY], "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    assert len(data["states"]) == len(data["A"]) == len(data["A"][0]) == 5
    assert all(len(e) == 2 for e in data["eigenvalues"])
    assert "damping" in capsys.readouterr().out
    chart = tmp_path / "chart.png"
    assert main(["stability", SHIMMY, "--fmu", fmus[SHIMMY], "--vary", "forwardSpeed=5:40:3",
                 "--series", "damperCoefficient=0,100", "--plot", str(chart)]) == 0
    assert chart.stat().st_size > 10000


def test_parse_range_and_bad_state(fmus):
    name, xs = parse_range("forwardSpeed=2:6:3")
    assert name == "forwardSpeed" and list(xs) == [2, 4, 6]
    assert list(parse_range("c=0,5")[1]) == [0, 5]
    from landinggear.harness.model import HarnessError

    with pytest.raises(HarnessError, match="NAME=a:b:n"):
        parse_range("forwardSpeed")
    with pytest.raises(HarnessError, match="not a continuous state"):
        linearize(SHIMMY, fmu=fmus[SHIMMY], states={"nose.wheel.nope": 1.0})


# ---------------------------------------------------------------- drop test at its static equilibrium

def _drop_data(orifice):
    return dict(M=4000.0, m=120.0, A=5e-3, p0=29e5, V0=2.1e-3, n=1.3, Ao=orifice, Voil=1.5e-3, B=1.5e9,
                Cd=0.7, rho=850.0, dpL=1e5, R=0.38, kt=1.2e6, L=1.0, patm=101325.0)


def _equilibrium(d):
    """Static equilibrium without lift: the strut carries M g, the tyre (M + m) g (hand-worked)."""
    p1 = d["patm"] + d["M"] * G / d["A"]
    vgas = d["V0"] * (d["p0"] / p1) ** (1 / d["n"])
    oil = d["V0"] - vgas
    stroke = (oil + (p1 - d["p0"]) * d["Voil"] / d["B"]) / d["A"]  # the chamber starts at p0
    x2 = d["R"] - (d["M"] + d["m"]) * G / d["kt"]
    return dict(x1=x2 + d["L"] - stroke, x2=x2, p1=p1, oil=oil, vgas=vgas, stroke=stroke)


def _drop_matrix(d, e):
    """Linear model of the strut (compressible chamber, laminar orifice, polytropic gas) on the tyre:
    x = (x1, v1, x2, v2, p1, oil)."""
    Gc = d["Cd"] * d["Ao"] * math.sqrt(2 / d["rho"]) / math.sqrt(d["dpL"])  # dQ/ddp at dp = 0
    dp2 = d["n"] * e["p1"] / e["vgas"]  # dp2/d(oil)
    M, m, A, kB = d["M"], d["m"], d["A"], d["B"] / d["Voil"]
    return np.array([
        [0, 1, 0, 0, 0, 0],
        [0, 0, 0, 0, A / M, 0],
        [0, 0, 0, 1, 0, 0],
        [0, 0, -d["kt"] / m, 0, -A / m, 0],
        [0, -kB * A, 0, kB * A, -kB * Gc, kB * Gc * dp2],
        [0, 0, 0, 0, Gc, -Gc * dp2],
    ])


def _drop_states(e):
    return {"airframe.s": e["x1"], "airframe.v": 0.0, "gear.s": e["x2"], "gear.v": 0.0,
            "strut.chamberPressure": e["p1"], "strut.oilTransferred": e["oil"],
            "forcePeak.yState": 1e9, "loadFactorPeak.yState": 1e9, "eff.forceHeld": 1e9}  # monitors: held


@pytest.mark.parametrize("orifice", [1.2e-4, 1e-2])
def test_drop_test_linearised_at_static_equilibrium(fmus, orifice):
    d = _drop_data(orifice)
    e = _equilibrium(d)
    params = {"liftRatio": 0.0, "data.liftFromTrajectory": False, "data.mainOrificeArea": orifice,
              "data.mainOrificeAreaExtension": orifice}
    res = linearize(DROP, params, fmu=fmus[DROP], states=_drop_states(e))
    assert res.residual < 1e-6 * d["M"] * G  # the hand-worked state is the equilibrium
    # the FMU's directional derivative (differences extrapolated to step zero) agrees with the
    # careful relative-step differences of linearize; before, a single central difference whose step
    # followed the state nominal (1.0, for a gas volume of 1e-3 m3) gave d der(p1)/d oilTransferred
    # 8 % low, and linearize had to fall back on its own differences
    assert res.fd_error < 1e-4, res.notes
    closed = np.linalg.eigvals(_drop_matrix(d, e))
    _match([lam for lam in closed if abs(lam) > 1e-6], res.eigenvalues, 1e-6)


def test_drop_test_strut_tyre_frequencies(fmus):
    """Open orifice: the strut is the gas spring in series with the oil column, and the two modes
    are those of seed 003's two-mass model: M m w^4 - (K (M + m) + k_t M) w^2 + K k_t = 0."""
    d = _drop_data(1e-2)
    e = _equilibrium(d)
    K_gas = d["n"] * e["p1"] * d["A"] ** 2 / e["vgas"]
    K_oil = d["B"] * d["A"] ** 2 / d["Voil"]
    K = 1 / (1 / K_gas + 1 / K_oil)
    M, m, kt = d["M"], d["m"], d["kt"]
    w2 = np.roots([M * m, -(K * (M + m) + kt * M), K * kt])
    f_closed = sorted(np.sqrt(w2) / (2 * math.pi))  # about 0.86 Hz (sprung) and 16.7 Hz (wheel hop)
    params = {"liftRatio": 0.0, "data.liftFromTrajectory": False, "data.mainOrificeArea": 1e-2,
              "data.mainOrificeAreaExtension": 1e-2}
    res = linearize(DROP, params, fmu=fmus[DROP], states=_drop_states(e))
    osc = sorted(m_["natural_frequency_hz"] for m_ in res.modes() if m_["im"] > 0)
    assert len(osc) == 2
    assert osc == pytest.approx(f_closed, rel=2e-3)


def test_operating_point_from_a_run(fmus):
    """--at T: the state a Co-Simulation run reaches (yaw swinging), the same linear dynamics."""
    res = linearize(SHIMMY, {"damperCoefficient": 100.0}, at=0.05, fmu=fmus[SHIMMY])
    assert res.time == 0.05 and abs(res.x[res.states.index("nose.wheel.phi")]) > 1e-5
    assert res.fd_error < 1e-6
    lam = shimmy.dominant_eigenvalue(shimmy.GearParameters(), 26.4, 100.0)
    _match([lam], res.eigenvalues, 1e-5)  # cos(psi) of a 1e-3 rad swing
