"""FMUs of library verification models that need the code generator's transpose() and calls of
functions with several (or array) outputs inside functions.

- Tests.Rotational.ClutchMuTable: the clutch's mu table is interpolated in
  ``transpose({w_table, mu_table})`` (register op TensorTranspose);
- Tests.Tyres.FrictionLaws / FrictionCurveConsistency: ``frictionCoefficient`` calls
  ``(B, C, D, E) := magicFormulaConstants(runway)`` (a function with four outputs);
- a user model with a non-square transpose (a square one cannot tell rows from columns), a
  tuple assignment with an array output, an array-output function and ``(, r) := f(x)``.

Each FMU is built once per module (rumoca target, gcc -O1) and checked against the closed forms
the models document and against rumoca's own simulation (1e-3 relative, ME and CS).
"""

from __future__ import annotations

import math
import textwrap

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear.simulate import simulate  # noqa: E402

CLUTCH = "LandingGear.Tests.Rotational.ClutchMuTable"
LAWS = "LandingGear.Tests.Tyres.FrictionLaws"
CURVE = "LandingGear.Tests.Tyres.FrictionCurveConsistency"
FMI_TYPES = ["ModelExchange", "CoSimulation"]

USER_MODEL = textwrap.dedent("""
    package CG
      function stats "several outputs, one of them an array"
        input Real x[3];
        output Real s;
        output Real v[2];
        output Real p;
      algorithm
        s := x[1] + x[2] + x[3];
        v := {2*x[1], 2*x[3]};
        p := x[1]*x[2]*x[3];
      end stats;
      function useStats
        input Real a;
        output Real y;
      protected
        Real s, v[2], p;
      algorithm
        (s, v, p) := stats({a, 2*a, 3});
        y := s + 10*v[2] + 100*p + 1000*v[1];
      end useStats;
      function twice "one array output"
        input Real a;
        output Real v[2];
      algorithm
        v := {a, 2*a};
      end twice;
      function divmod
        input Real a;
        input Real b;
        output Real q;
        output Real r;
      algorithm
        q := floor(a/b);
        r := a - b*floor(a/b);
      end divmod;
      function useTwice
        input Real a;
        input Real b;
        output Real y;
      protected
        Real v[2];
        Real w;
      algorithm
        v := twice(a);
        (, w) := divmod(a, b);
        y := v[2] + 3*(v[1] + v[2]) + 100*w;
      end useTwice;
      model Cases
        parameter Real a[3] = {1, 2, 3};
        parameter Real b[3] = {10, 20, 30};
        parameter Real c = 2;
        Real m[3, 2];
        Real x(start = 0, fixed = true);
        Real y1, y2;
      equation
        m = transpose({a, b*time});
        der(x) = m[1, 2] + 2*m[3, 1] + 5*m[2, 2];
        y1 = useStats(c*time);
        y2 = useTwice(c + 5*time, 3);
      end Cases;
    end CG;
""")


@pytest.fixture(scope="module")
def fmus(fmu_of):
    res = {m: fmu_of(m) for m in (CLUTCH, LAWS, CURVE)}
    res["CG.Cases"] = fmu_of("CG.Cases", source=USER_MODEL)
    res["CG.Cases.src"] = fmu_of.write("CG", USER_MODEL)
    return res


def _final(fmu, fmi_type, stop, dt, names, **start):
    res = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=stop, output_interval=dt,
                       start_values=start, output=names)
    return res, {n: float(res[n][-1]) for n in names}


@pytest.mark.parametrize("model", [CLUTCH, LAWS, CURVE, "CG.Cases"])
def test_validate(fmus, model):
    assert validate_fmu(str(fmus[model])) == []


# ---- transpose(): ClutchMuTable --------------------------------------------------------------

@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_clutch_mu_table_closed_form(fmus, fmi_type):
    # mu = 0.3 - 0.001 |u|, tau_coulomb = 6 - 0.02 u: du/dt = 75 + 0.25 u, u = 300 (exp(t/4) - 1)
    _, f = _final(fmus[CLUTCH], fmi_type, 0.5, 0.001,
                  ["J1.w", "J2.w", "clutch.mu_used", "W_drive", "E_kin", "Q_heat"])
    u = f["J1.w"] - f["J2.w"]
    assert u == pytest.approx(300 * (math.exp(0.125) - 1), rel=1e-4)  # 39.944 (37.5 with a constant mu)
    assert f["clutch.mu_used"] == pytest.approx(0.3 - 0.001 * u, rel=1e-6)  # 0.26006
    assert f["W_drive"] == pytest.approx(f["E_kin"] + f["Q_heat"], rel=1e-5)


@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_clutch_mu_table_is_tunable(fmus, fmi_type):
    # mu_table = {0.3, 0.1}: mu = 0.3 - 0.002 u, tau = 6 - 0.04 u, du/dt = 75 + 0.5 u,
    # u = 150 (exp(t/2) - 1) = 42.604 at t = 0.5 (a transposed table fixed at build time: 39.944)
    _, f = _final(fmus[CLUTCH], fmi_type, 0.5, 0.001, ["J1.w", "J2.w", "clutch.mu_used"],
                  **{"clutch.mu_table[2]": 0.1})
    u = f["J1.w"] - f["J2.w"]
    assert u == pytest.approx(150 * (math.exp(0.25) - 1), rel=1e-4)
    assert f["clutch.mu_used"] == pytest.approx(0.3 - 0.002 * u, rel=1e-6)


@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_clutch_mu_table_against_rumoca(fmus, references, fmi_type):
    fmu = fmus[CLUTCH]
    ref = references(CLUTCH)
    states = [d.variable.derivative.name for d in read_model_description(str(fmu)).derivatives]
    assert {"J1.w", "J2.w", "Q_heat"} <= set(states)
    res = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=0.5, output_interval=0.001,
                       relative_tolerance=1e-9 if fmi_type == "ModelExchange" else 1e-6,
                       output=states + ["clutch.mu_used"])
    t = res["time"]
    keep = t > 0.005  # away from the break-away event at t = 0
    assert keep.sum() > 400
    for name in states + ["clutch.mu_used"]:
        r = np.interp(t[keep], ref.time, ref[name])
        scale = np.maximum(np.abs(r), 1e-3 * np.max(np.abs(ref[name])) + 1e-12)
        err = np.max(np.abs(res[name][keep] - r) / scale)
        assert err < 1e-3, f"{fmi_type}: {name} differs from rumoca by {err:.2e}"


@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_clutch_mu_table_initial_assert(fmus, fmi_type):
    # the initial check interpolates the transposed table at zero speed: mu_static 0.25 < 0.3
    from landinggear.harness.backends import restore_fmpy_logger_proxy

    messages = []

    def logger(component, instance, status, category, message):
        messages.append((status, message.decode() if isinstance(message, bytes) else message))

    try:
        with pytest.raises(Exception):
            simulate_fmu(str(fmus[CLUTCH]), fmi_type=fmi_type, stop_time=0.1,
                         start_values={"clutch.mu_static": 0.25}, logger=logger)
    finally:
        restore_fmpy_logger_proxy()
    text = " ".join(m for _, m in messages)
    assert "mu_static must be >= mu_table at zero speed" in text
    assert any(s == 3 for s, _ in messages)  # fmi2Error


# ---- several outputs: FrictionLaws, FrictionCurveConsistency ---------------------------------

def burckhardt(s, c1, c2, c3):
    return c1 * (1 - math.exp(-c2 * s)) - c3 * s


BURCKHARDT = {1: (1.2801, 23.99, 0.52), 2: (0.857, 33.822, 0.347), 3: (0.1946, 94.129, 0.0646),
              4: (0.05, 306.39, 0.0), 5: (0.05, 306.39, 0.0)}
# magicFormulaConstants (snow: fitted to the Burckhardt snow curve's peak and lock, see its documentation)
MAGIC = {1: (14.0326, 1.5344, 0.8), 2: (8.2098, 2.0192, 0.4), 3: (26.44, 1.558, 0.19),
         4: (7.201788, 2.0875, 0.2), 5: (7.201788, 2.0875, 0.2)}
LAW_OUTS = ["c1", "c2", "c3", "muBurckhardt", "muBurckhardtNegative", "muMagic", "slipPeak", "muPeak"]


@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_friction_laws_published_dry_numbers(fmus, fmi_type):
    _, f = _final(fmus[LAWS], fmi_type, 0.01, 0.01, LAW_OUTS)
    assert f["muBurckhardt"] == pytest.approx(1.16277, abs=1e-5)
    assert f["slipPeak"] == pytest.approx(0.17001, abs=1e-5)
    assert f["muPeak"] == pytest.approx(1.17002, abs=1e-5)
    assert f["muMagic"] == pytest.approx(0.79453, abs=1e-5)  # 0.8 sin(1.5344 atan(14.0326*0.14))


@pytest.mark.parametrize("runway", [1, 2, 3, 4, 5])
def test_friction_laws_every_runway(fmus, references, runway):
    s = 0.2
    _, f = _final(fmus[LAWS], "CoSimulation", 0.01, 0.01, LAW_OUTS, runway=runway, slipTest=s)
    c1, c2, c3 = BURCKHARDT[runway]
    B, C, D = MAGIC[runway]
    assert (f["c1"], f["c2"], f["c3"]) == pytest.approx((c1, c2, c3), rel=1e-12)
    assert f["muBurckhardt"] == pytest.approx(burckhardt(s, c1, c2, c3), rel=1e-9)
    assert f["muBurckhardtNegative"] == pytest.approx(-burckhardt(s, c1, c2, c3), rel=1e-9)
    # the magic formula goes through (B, C, D, E) := magicFormulaConstants(runway)
    assert f["muMagic"] == pytest.approx(D * math.sin(C * math.atan(B * s)), rel=1e-9)
    ref = references(LAWS, runway=runway, slipTest=s)
    for n in LAW_OUTS:
        assert f[n] == pytest.approx(ref.final(n), rel=1e-9, abs=1e-12), n


@pytest.mark.parametrize("law", [1, 2])
@pytest.mark.parametrize("runway", [1, 3, 5])
def test_friction_curve_block_matches_function(fmus, law, runway):
    res, _ = _final(fmus[CURVE], "CoSimulation", 1.0, 0.01, ["slip", "muFunction", "difference"],
                    runway=runway, law=law)
    assert np.max(np.abs(res["difference"])) < 1e-12
    # slip 0.2 at t = 0.6
    i = int(np.argmin(np.abs(res["time"] - 0.6)))
    assert res["slip"][i] == pytest.approx(0.2, abs=1e-12)
    if law == 1:
        expected = burckhardt(0.2, *BURCKHARDT[runway])
    else:
        B, C, D = MAGIC[runway]
        expected = D * math.sin(C * math.atan(B * 0.2))
    assert res["muFunction"][i] == pytest.approx(expected, rel=1e-9)
    # odd in the slip: mu(-0.2) at t = 0.4
    j = int(np.argmin(np.abs(res["time"] - 0.4)))
    assert res["muFunction"][j] == pytest.approx(-expected, rel=1e-9)


@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_friction_curve_against_rumoca(fmus, references, fmi_type):
    ref = references(CURVE, law=2, runway=2)
    res, _ = _final(fmus[CURVE], fmi_type, 1.0, 0.01, ["muFunction", "curve.y"], law=2, runway=2)
    for n in ("muFunction", "curve.y"):
        r = np.interp(res["time"], ref.time, ref[n])
        assert np.max(np.abs(res[n] - r)) < 1e-9 * 0.4, n
    assert np.max(np.abs(res["muFunction"])) == pytest.approx(0.4, rel=1e-3)  # the peak D of wet


# ---- a user model: non-square transpose, tuple assignments, array outputs --------------------

@pytest.mark.parametrize("fmi_type", FMI_TYPES)
def test_user_model_transpose_and_multi_output_calls(fmus, fmi_type):
    res, f = _final(fmus["CG.Cases"], fmi_type, 1.0, 0.1, ["x", "y1", "y2", "m[1,2]", "m[3,1]", "m[2,1]"])
    # m = transpose({a, b t}) is 3 x 2: m[i, 1] = a[i], m[i, 2] = b[i] t
    assert (f["m[1,2]"], f["m[3,1]"], f["m[2,1]"]) == pytest.approx((10.0, 3.0, 2.0), rel=1e-12)
    # der(x) = b1 t + 2 a3 + 5 b2 t = 110 t + 6: x(1) = 61
    assert f["x"] == pytest.approx(61.0, rel=1e-6)
    # useStats(a), x = {a, 2a, 3}: s = 3a + 3, v = {2a, 6}, p = 6a^2; y = s + 10*6 + 100 p + 1000*2a
    a = 2.0
    assert f["y1"] == pytest.approx(3 * a + 3 + 60 + 600 * a * a + 2000 * a, rel=1e-12)  # 6469
    # useTwice(a, 3) = 2a + 3*3a + 100*(a mod 3): a = 7 at t = 1 -> 177, a = 2 at t = 0 -> 222
    assert f["y2"] == pytest.approx(177.0, rel=1e-12)
    assert res["y2"][0] == pytest.approx(222.0, rel=1e-12)


def test_user_model_against_rumoca(fmus):
    ref = simulate("CG.Cases", file=fmus["CG.Cases.src"], stop_time=1.0, rtol=1e-9, atol=1e-10)
    res = simulate_fmu(str(fmus["CG.Cases"]), fmi_type="ModelExchange", stop_time=1.0,
                       output_interval=0.05, relative_tolerance=1e-9, output=["x", "y1", "y2"])
    t = res["time"]
    # y2 steps where a = 2 + 5 t crosses 3 and 6 (a mod 3): compared away from t = 0.2, 0.8
    away = (np.abs(t - 0.2) > 0.03) & (np.abs(t - 0.8) > 0.03)
    for n in ("x", "y1", "y2"):
        r = np.interp(t[away], ref.time, ref[n])
        scale = np.maximum(np.abs(r), 1e-3)
        assert np.max(np.abs(res[n][away] - r) / scale) < 1e-6, n


@pytest.mark.parametrize("model", [CLUTCH, LAWS, "CG.Cases"])
def test_generated_c_is_standard_c99(fmus, model, tmp_path):
    import shutil
    import subprocess
    import zipfile

    if shutil.which("gcc") is None:
        pytest.skip("gcc not on PATH")
    with zipfile.ZipFile(fmus[model]) as z:
        for n in z.namelist():
            if n.startswith("sources/"):
                z.extract(n, tmp_path)
    src = tmp_path / "sources"
    r = subprocess.run(["gcc", "-std=c99", "-pedantic-errors", "-fsyntax-only", "-I", str(src),
                        str(src / "model.c")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
