"""Algorithm sections of models through the FMU build (landinggear.fmu.algorithms), checked
against closed forms in ME and CS and, where rumoca compiles the model, against rumoca's
simulator.  Models: LandingGear.Tests.Algorithms."""

from __future__ import annotations

import math
import textwrap

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

from landinggear import build as lgbuild  # noqa: E402
from landinggear.fmu import BuildError  # noqa: E402

PKG = "LandingGear.Tests.Algorithms."
BOTH = ("ModelExchange", "CoSimulation")


@pytest.fixture(scope="module")
def fmus(fmu_of):
    return lambda name: fmu_of(PKG + name)


def run(fmu, fmi_type, outs, stop, interval=0.01, **kw):
    return simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=stop, output=outs, output_interval=interval, **kw)


def at(res, name, t):
    i = int(np.argmin(abs(res["time"] - t)))
    assert abs(res["time"][i] - t) < 1e-9
    return float(res[name][i])


@pytest.mark.parametrize("fmi_type", BOTH)
def test_when_statement_with_pre_and_reassignment(fmus, fmi_type):
    """y := pre(y) + 0.5; y := 2 y at each sample: y = 2^n - 1 (rumoca's Solve IR kept only the
    first assignment: the FMU gave y = n/2)."""
    r = run(fmus("WhenCounter"), fmi_type, ["n", "y", "x"], 0.95)
    for t, n in ((0.05, 1), (0.45, 5), (0.95, 10)):
        assert at(r, "n", t) == n
        assert at(r, "y", t) == 2 ** n - 1
    # x = integral of y: 0.1 (1 + 3 + ... + 511) + 0.05 * 1023
    assert r["x"][-1] == pytest.approx(0.1 * (2 ** 10 - 11) + 0.05 * 1023, rel=1e-9)


def test_when_statement_matches_rumoca(fmus):
    from landinggear.simulate import simulate

    tr = simulate(PKG + "WhenCounter", stop_time=0.95)
    r = run(fmus("WhenCounter"), "CoSimulation", ["y"], 0.95)
    assert tr.final("y") == r["y"][-1] == 1023


@pytest.mark.parametrize("fmi_type", BOTH)
def test_elsewhen_first_firing_branch_wins(fmus, fmi_type):
    r = run(fmus("Elsewhen"), fmi_type, ["k", "tHit"], 1.0)
    for t, k in ((0.2, 0), (0.3, 1), (0.6, 2), (0.8, 12), (1.0, 12)):
        assert at(r, "k", t) == k, (t, fmi_type)
    assert r["tHit"][-1] == pytest.approx(0.25, abs=1e-6)


@pytest.mark.parametrize("fmi_type", BOTH)
def test_for_loop_sums_follow_the_tunable_range(fmus, fmi_type):
    fmu = fmus("ForSum")
    for n in (5, 8):
        r = run(fmu, fmi_type, ["s", "q", "x"], 1.0, start_values={"n": n})
        assert at(r, "s", 0.5) == pytest.approx(n * (n + 1) / 2 * 0.5, rel=1e-12)
        assert r["q"][-1] == n * (n + 1) * (2 * n + 1) / 6
        assert r["x"][-1] == pytest.approx(n * (n + 1) / 4, rel=1e-5)  # the integrator's tolerance


@pytest.mark.parametrize("fmi_type", BOTH)
def test_while_loops(fmus, fmi_type):
    fmu = fmus("WhileLoops")
    r = run(fmu, fmi_type, ["r", "z", "c"], 1.0)
    assert r["r"][-1] == math.isqrt(2026) == 45
    for t in (0.0, 0.25, 1.0):
        assert at(r, "z", t) == pytest.approx(math.sqrt(1 + t), abs=1e-10)
    for t in (0.05, 0.2, 0.5, 0.9):
        assert at(r, "c", t) == math.ceil(math.log2(1 + 10 * t)), (t, fmi_type)
    r = run(fmu, fmi_type, ["r"], 0.1, start_values={"m": 99})
    assert r["r"][-1] == 9


@pytest.mark.parametrize("fmi_type", BOTH)
def test_if_elseif_in_an_algorithm(fmus, fmi_type):
    r = run(fmus("IfElseif"), fmi_type, ["y", "x", "high"], 1.0)
    for t, y in ((0.1, 1), (0.29, 1), (0.31, 2), (0.59, 2), (0.61, 3), (1.0, 3)):
        assert at(r, "y", t) == y
    for t in (0.2, 0.45, 0.7, 1.0):
        assert at(r, "x", t) == pytest.approx(min(t, 0.5), abs=1e-6)
        assert at(r, "high", t) == (t > 0.5)


@pytest.mark.parametrize("fmi_type", BOTH)
def test_algorithm_outputs_used_by_equations(fmus, fmi_type):
    r = run(fmus("Oscillator"), fmi_type, ["x", "v", "energy"], 1.0, relative_tolerance=1e-8)
    t = r["time"]
    assert np.max(abs(r["x"] - np.cos(6 * t))) < 1e-4
    assert np.max(abs(r["v"] + 6 * np.sin(6 * t))) < 1e-3
    assert np.max(abs(r["energy"] - 1)) < 1e-4


@pytest.mark.parametrize("fmi_type", BOTH)
def test_two_instances_of_a_block_with_an_algorithm(fmus, fmi_type):
    r = run(fmus("TwoBlocks"), fmi_type, ["y3", "y5"], 1.0)
    for t in (0.3, 1.0):
        u = t / 2
        assert at(r, "y3", t) == pytest.approx(sum(u ** k for k in range(1, 4)), rel=1e-12)
        assert at(r, "y5", t) == pytest.approx(sum(u ** k for k in range(1, 6)), rel=1e-12)


def test_unsupported_construct_names_model_construct_and_line(tmp_path):
    src = tmp_path / "UserAlg.mo"
    src.write_text(textwrap.dedent("""
        function twice
          input Real x;
          output Real y;
        algorithm
          y := 2*x;
        end twice;
        model UserAlg
          Real y;
        algorithm
          y := 1 + time;
          y := twice(y);
        end UserAlg;
        model UserCall
          Real y;
        algorithm
          y := 1;
          for k in 1:3 loop
            y := y + twice(time);
          end for;
        end UserCall;
    """))
    with pytest.raises(BuildError) as exc:
        lgbuild.build_fmu("UserAlg", out_dir=tmp_path / "out", file=src, compiler="rumoca")
    msg = str(exc.value)
    assert "UserAlg" in msg and "`twice`" in msg and "UserAlg.mo:12" in msg  # the line of the call
    assert "ToDae" not in msg and "SSA" not in msg
    # a call on values the section does not compute is evaluated by rumoca in the call's arguments
    fmu = lgbuild.build_fmu("UserCall", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    r = run(fmu, "CoSimulation", ["y"], 1.0)
    assert at(r, "y", 0.5) == pytest.approx(1 + 3 * 2 * 0.5, rel=1e-12)


SPLIT = """
model Split "two algorithm sections in one class, each with one variable (rumoca compiles it too)"
  parameter Real t1 = 0.3;
  Real x(start = 0, fixed = true);
  Real y;
  Real g;
algorithm
  if time < t1 then
    y := 1;
  elseif time < 0.6 then
    y := 2;
  else
    y := 3;
  end if;
algorithm
  if x < 0.5 then
    g := 1 + y;
  else
    g := 0;
  end if;
equation
  der(x) = g;
end Split;
"""


@pytest.mark.parametrize("fmi_type", BOTH)
def test_two_sections_of_a_user_model_match_rumoca(tmp_path, fmi_type):
    """Two algorithm sections in one class of a user's file; rumoca's simulator runs the same
    model (each section sets one variable), and both follow the closed form: y = 1, 2, 3 and
    x = 2t up to x = 0.5 (t = 0.25), then held."""
    from landinggear.simulate import simulate

    src = tmp_path / "Split.mo"
    src.write_text(SPLIT)
    fmu = lgbuild.build_fmu("Split", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    r = run(fmu, fmi_type, ["x", "y", "g"], 1.0)
    tr = simulate("Split", file=src, stop_time=1.0)
    for t, y, x in ((0.1, 1, 0.2), (0.2, 1, 0.4), (0.4, 2, 0.5), (0.8, 3, 0.5)):
        assert at(r, "y", t) == y and tr.at("y", t) == y
        assert at(r, "x", t) == pytest.approx(x, abs=1e-6)
        assert tr.at("x", t) == pytest.approx(x, abs=1e-3)


def test_elsewhen_matches_rumoca(fmus):
    from landinggear.simulate import simulate

    tr = simulate(PKG + "Elsewhen", stop_time=1.0)
    r = run(fmus("Elsewhen"), "CoSimulation", ["k", "tHit"], 1.0)
    for t in (0.2, 0.3, 0.6, 0.8, 1.0):
        assert tr.at("k", t) == at(r, "k", t)
    assert tr.final("tHit") == pytest.approx(r["tHit"][-1], abs=1e-6)


INHERITED = """
model Base "an algorithm in a base class, reading an array parameter by index"
  parameter Real w[4] = {1, 2, 3, 4};
  parameter Integer i0 = 2;
  Real y;
  discrete Real z(start = 1, fixed = true);
algorithm
  y := 0;
  for k in i0:size(w, 1) loop
    y := y + w[k]*time;
  end for;
  when time >= 0.5 then
    z := pre(z) + sum(w);
  end when;
end Base;
model Derived
  extends Base(i0 = 3);
end Derived;
model BadIndex
  parameter Real w[2] = {1, 2};
  parameter Integer j = 3;
  Real y;
algorithm
  y := w[j]*time;
end BadIndex;
"""


def test_inherited_algorithm_array_reads_and_standard_c(tmp_path):
    """An algorithm section inherited with a modified parameter, reading an array by a loop index
    (y = (3 + 4) t for i0 = 3) and its sum (z = 1 + 10 from t = 0.5); an index out of range stops
    the FMU with the model's message; the generated model.c is standard C99."""
    import shutil
    import subprocess
    import zipfile

    src = tmp_path / "Inherited.mo"
    src.write_text(INHERITED)
    fmu = lgbuild.build_fmu("Derived", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    for fmi_type in BOTH:
        r = run(fmu, fmi_type, ["y", "z"], 1.0)
        assert at(r, "y", 0.4) == pytest.approx(7 * 0.4, rel=1e-12)
        assert at(r, "z", 0.4) == 1 and at(r, "z", 0.6) == 11
    bad = lgbuild.build_fmu("BadIndex", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    messages = []

    def logger(component, instance, status, category, message):  # the FMU formats its messages itself
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(Exception, match="status 3"):
        run(bad, "CoSimulation", ["y"], 1.0, logger=logger)
    assert any("BadIndex (" in m for m in messages), messages  # "... an array index ... is out of range"
    if shutil.which("gcc") is None:
        pytest.skip("gcc not on PATH")
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp_path / "x")
    d = tmp_path / "x" / "sources"
    r = subprocess.run(["gcc", "-std=c99", "-pedantic-errors", "-Wall", "-fsyntax-only", "-I", str(d),
                        str(d / "model.c")], capture_output=True, text=True)
    assert r.returncode == 0 and "lgAlgorithm" not in r.stderr, r.stderr[:2000]


def test_scan_records_an_unsupported_section_and_goes_on(tmp_path):
    """A section the build cannot translate is recorded with its message (raised only when a
    model uses the class); the classes after it are still found."""
    from landinggear.fmu import algorithms

    f = tmp_path / "P.mo"
    f.write_text(textwrap.dedent("""
        package P
        model A
          Real y;
        algorithm
          y := if time > 1 then 1 else 2;
          (y) := f(time);
        equation
        end A;
        model B "description"
          Real z;
        algorithm
          z := time;
        end B;
        end P;
    """))
    secs = algorithms.scan_file(f)
    assert [(s.cls, s.line) for s in secs] == [("P.A", 5), ("P.B", 12)]
    assert "P.A" in secs[0].error and "P.mo:7" in secs[0].error and "(a, b) := f(...)" in secs[0].error
    assert secs[1].error is None and [st.kind for st in secs[1].statements] == ["assign"]
