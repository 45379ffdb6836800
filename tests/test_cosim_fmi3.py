"""`landinggear cosim` with FMI 3.0 Co-Simulation parts, alone and mixed with FMI 2.0 parts.

The system: the harmonic oscillator split across two FMUs of Tests.Harness.CoupledLag
(der(x) = a*x + b*u) coupled both ways, pos: der(x) = v (u = vel.x), vel: der(v) = -w^2 x
(u = pos.x), x(0) = 1, v(0) = 0. Closed forms:
- continuous: x = cos(w t);
- the co-simulation itself (inputs held over each communication step h; a part with a = 0
  advances exactly by b*u*h): Jacobi x' = x + h v, v' = v - w^2 h x (explicit Euler);
  Gauss-Seidel v' = v - w^2 h x' (symplectic Euler);
- its coupling error over [0, T]: Jacobi grows the amplitude as (1 + w^2 h^2)^(T/2h), an error
  of w^2 h T / 2 at first order; Gauss-Seidel lags x by half a step, an error of w h / 2.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from foreign.build import build_fmu, build_fmu3

from landinggear.cosim import SystemError_, cosimulate, load_system, prepare

LAG = "LandingGear.Tests.Harness.CoupledLag"
W = 2 * math.pi
H = 1e-3
T = 1.0


def _system(path, text):
    """The co-simulation system of the TOML ``text``, written to ``path``, loaded and prepared."""
    path.write_text(text)
    system = load_system(path)
    prepare(system, progress=False)
    return system


def _oscillator(tmp_path, fmi_pos, fmi_vel, method, h=H):
    system = _system(tmp_path / f"osc-{fmi_pos}{fmi_vel}-{method}.toml",
                     f'name = "SplitOscillator"\nstop_time = {T}\nstep = {h}\nmethod = "{method}"\n'
                     f'[components.pos]\nmodel = "{LAG}"\nfmi = {fmi_pos}\n'
                     'parameters = { a = 0.0, b = 1.0, x0 = 1.0 }\n'
                     f'[components.vel]\nmodel = "{LAG}"\nfmi = {fmi_vel}\n'
                     f'parameters = {{ a = 0.0, b = {-W * W!r}, x0 = 0.0 }}\n'
                     '[[connections]]\nfrom = "pos.x"\nto = "vel.u"\n'
                     '[[connections]]\nfrom = "vel.x"\nto = "pos.u"\n')
    return system


def _recursion(method, h=H):
    """The co-simulation's closed form: x_k, v_k of the discrete coupling."""
    x, v, xs, vs = 1.0, 0.0, [1.0], [0.0]
    for _ in range(int(round(T / h))):
        xn = x + h * v
        v = v - W * W * h * (xn if method == "gauss-seidel" else x)
        x = xn
        xs.append(x)
        vs.append(v)
    return np.array(xs), np.array(vs)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("osc")
    out = {}
    for method in ("jacobi", "gauss-seidel"):
        for pair in ((2, 2), (3, 3), (2, 3), (3, 2)):
            out[pair, method] = cosimulate(_oscillator(d, *pair, method))
    return out


@pytest.mark.parametrize("method", ["jacobi", "gauss-seidel"])
@pytest.mark.parametrize("pair", [(2, 2), (3, 3), (2, 3), (3, 2)])
def test_split_oscillator_matches_the_discrete_closed_form(runs, pair, method):
    res = runs[pair, method]
    assert res.status == "ok" and res.reason == ""
    np.testing.assert_allclose(res.time, np.linspace(0.0, T, int(round(T / H)) + 1), atol=1e-12)
    x, v = _recursion(method)
    np.testing.assert_allclose(res.values["pos.x"], x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.values["vel.x"], v, rtol=0, atol=1e-9 * W)


@pytest.mark.parametrize("method", ["jacobi", "gauss-seidel"])
def test_fmi_versions_give_the_same_coupled_result(runs, method):
    ref = runs[(2, 2), method]
    for pair in ((3, 3), (2, 3), (3, 2)):
        for var in ("pos.x", "vel.x"):
            np.testing.assert_allclose(runs[pair, method].values[var], ref.values[var], rtol=0, atol=1e-9 * W)


@pytest.mark.parametrize("method, bound", [("jacobi", W * W * H * T / 2), ("gauss-seidel", W * H / 2)])
def test_coupling_error_against_the_continuous_closed_form(runs, method, bound):
    for pair in ((2, 2), (3, 3), (2, 3)):
        res = runs[pair, method]
        err = np.max(np.abs(res.values["pos.x"] - np.cos(W * res.time)))
        assert err == pytest.approx(bound, rel=0.05), (pair, err, bound)


def test_fmi_key_of_a_component_is_checked(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text(f'[components.a]\nmodel = "{LAG}"\nfmi = 4\n[components.b]\nmodel = "{LAG}"\n'
                 '[[connections]]\nfrom = "a.x"\nto = "b.u"\n')
    with pytest.raises(SystemError_, match=r"components.a.fmi: must be 2 or 3, got 4"):
        load_system(p)
    p.write_text('[components.a]\nfmu = "x.fmu"\nfmi = 3\n'
                 f'[components.b]\nmodel = "{LAG}"\n[[connections]]\nfrom = "a.x"\nto = "b.u"\n')
    with pytest.raises(SystemError_, match="components.a.fmi: applies to a model"):
        load_system(p)


# ---------------------------------------------------------------- termination, Strings
@pytest.fixture(scope="module")
def foreign(tmp_path_factory):
    d = tmp_path_factory.mktemp("foreign3")
    return {"fmi3": build_fmu3(d), "fixedstep": build_fmu("fixedstep", d)}


def test_fmi3_part_that_terminates_ends_the_system_and_its_strings_are_recorded(foreign, tmp_path):
    """Foreign FMI 3.0 Fmi3Ramp (x = rate t, String phase, Enumeration level, terminates at tEnd)
    drives the FMI 2.0 FixedStepEuler lag (x' = -a x + u, Euler at h = 0.01)."""
    system = _system(tmp_path / "sys.toml",
                     f'stop_time = 1.0\nstep = 0.01\n[components.ramp]\nfmu = "{foreign["fmi3"]}"\n'
                     'parameters = { rate = 2.0, tEnd = 0.3 }\n'
                     f'[components.lag]\nfmu = "{foreign["fixedstep"]}"\nparameters = {{ a = 2.0 }}\n'
                     '[[connections]]\nfrom = "ramp.x"\nto = "lag.u"\n')
    res = cosimulate(system)
    assert res.status == "terminated"
    assert res.end_time == pytest.approx(0.3, abs=1e-12) and len(res.time) == 31
    assert "ramp (Foreign.Fmi3Ramp) asked to terminate at t=0.3" in res.reason
    assert "reached tEnd" in res.reason  # the FMU's own log message
    assert res.values["ramp.x"][-1] == pytest.approx(0.6, abs=1e-12)
    # Jacobi: lag.u holds ramp.x(t_k) = 2 t_k over each step: x_{k+1} = x_k + h (-2 x_k + 2 t_k)
    x = 1.0
    for k in range(30):
        x += 0.01 * (-2.0 * x + 2.0 * (k * 0.01))
    assert res.values["lag.x"][-1] == pytest.approx(x, rel=1e-12)
    phase, level = res.values["ramp.phase"], res.values["ramp.level"]
    below = res.values["ramp.x"] < 0.5  # x = 2 t < 0.5 before t = 0.25
    assert set(phase[below]) == {"low"} and set(phase[~below]) == {"high"}
    assert set(level[below]) == {"low"} and level[-1] == "high"
    assert res.frame()["ramp.phase"].iloc[-1] == "high"


@pytest.mark.parametrize("fmi", [3, 2])
def test_own_part_that_calls_terminate(tmp_path, fmi):
    """Our FMU of Tests.Harness.DampedDrop calls terminate() at tStop (between communication
    points): the system ends there, as FMI 3.0 terminateSimulation or as FMI 2.0 fmi2Discard with
    fmi2Terminated true. (With logging off, as the master instantiates, our FMU does not log the
    message of the terminate().)"""
    system = _system(tmp_path / "sys.toml",
                     'stop_time = 0.2\nstep = 0.01\n[components.drop]\nmodel = "LandingGear.Tests.Harness.DampedDrop"\n'
                     f'fmi = {fmi}\nparameters = {{ tStop = 0.055 }}\n'
                     f'[components.lag]\nmodel = "{LAG}"\nfmi = 2\nparameters = {{ a = 0.0, b = 1.0 }}\n'
                     '[[connections]]\nfrom = "drop.x"\nto = "lag.u"\n')
    res = cosimulate(system)
    assert res.status == "terminated"
    assert res.reason == "drop (LandingGear.Tests.Harness.DampedDrop) asked to terminate at t=0.055"
    assert res.end_time == pytest.approx(0.055, abs=1e-9)
    # the drop's closed form at the terminate (m = 100, k = 1e5, d = 2e3, v0 = 3)
    w0, zeta = math.sqrt(1e5 / 100), 2e3 / (2 * math.sqrt(1e5 * 100))
    wd = w0 * math.sqrt(1 - zeta ** 2)
    assert res.values["drop.x"][-1] == pytest.approx(3 / wd * math.exp(-zeta * w0 * 0.055) * math.sin(wd * 0.055),
                                                     abs=1e-6)


# ---------------------------------------------------------------- arrays
ARRAY_MODEL = """
model ArrayLag "two integrators of array inputs: der(x[i]) = b[i]*u[i]"
  parameter Real b[2] = {1, 1} "gains";
  parameter Real x0[2] = {0, 0} "initial values";
  input Real u[2] "inputs";
  output Real x[2](each start = 0, each fixed = false) "states";
initial equation
  x = x0;
equation
  for i in 1:2 loop
    der(x[i]) = b[i] * u[i];
  end for;
end ArrayLag;
"""


@pytest.fixture(scope="module")
def array_fmu(fmu_of):
    return fmu_of("ArrayLag", source=ARRAY_MODEL, fmi=3)


def _vel_part(array_fmu, kind):
    """The velocity part: element 2 of another ArrayLag (3.0), or the scalar CoupledLag (2.0)."""
    if kind == "array":
        return f'fmu = "{array_fmu}"\nparameters = {{ "b[2]" = {-W * W!r} }}\n', "vel.x[2]", "vel.u[2]"
    return f'model = "{LAG}"\nfmi = 2\nparameters = {{ a = 0.0, b = {-W * W!r} }}\n', "vel.x", "vel.u"


@pytest.mark.parametrize("kind", ["array", "scalar"])
def test_array_elements_connect(array_fmu, tmp_path, kind):
    """The oscillator again, on elements of FMI 3.0 array variables: pos.x[1]' = pos.u[1] = vel's
    x, vel's x' = -w^2 pos.x[1]; element parameters b[1], x0[1]; the other elements (u[2] of pos,
    u[1] of an array vel) stay 0 while their neighbours are set. vel is a 3.0 ArrayLag or the
    2.0 CoupledLag."""
    vel, vel_out, vel_in = _vel_part(array_fmu, kind)
    system = _system(tmp_path / "arr.toml",
                     f'stop_time = {T}\nstep = {H}\nmethod = "gauss-seidel"\n'
                     f'[components.pos]\nfmu = "{array_fmu}"\nparameters = {{ "b[1]" = 1.0, "x0[1]" = 1.0 }}\n'
                     f'[components.vel]\n{vel}'
                     f'[[connections]]\nfrom = "{vel_out}"\nto = "pos.u[1]"\n'
                     f'[[connections]]\nfrom = "pos.x[1]"\nto = "{vel_in}"\n')
    res = cosimulate(system)
    x, v = _recursion("gauss-seidel")
    np.testing.assert_allclose(res.values["pos.x[1]"], x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.values[vel_out], v, rtol=0, atol=1e-9 * W)
    np.testing.assert_allclose(res.values["pos.x[2]"], 0.0, atol=1e-15)  # its input u[2] stays 0
    if kind == "array":
        np.testing.assert_allclose(res.values["vel.x[1]"], 0.0, atol=1e-15)
