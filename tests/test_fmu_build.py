"""`landinggear build`: manifest, incremental builds, user files, failures that name the construct,
and the OpenModelica path (skipped when omc is absent)."""

from __future__ import annotations

import json
import math
import shutil
import textwrap

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from landinggear import build as lgbuild  # noqa: E402
from landinggear.cli import main  # noqa: E402
from landinggear.fmu import BuildError  # noqa: E402

MODEL = "LandingGear.Tests.Hybrid.AlgebraicLoop"


def test_cli_build_manifest_and_incremental(tmp_path, capsys):
    out = tmp_path / "fmus"
    assert main(["build", MODEL, "--out", str(out), "--compiler", "rumoca", "--opt=-O1"]) == 0
    fmu = out / f"{MODEL}.fmu"
    assert fmu.exists()
    man = json.loads((out / "manifest.json").read_text())
    e = man["fmus"][MODEL]
    assert e["compiler"] == "rumoca" and e["compiler_version"].startswith("rumoca 0.10")
    assert e["states"] == 1 and e["event_indicators"] == 0 and e["variables"] >= 4
    assert e["fmu"] == str(fmu) and e["build_seconds"] > 0 and len(e["source_hash"]) == 64
    # `build` without --fmi: a 2.0 and a 3.0 FMU, each with its version in the manifest
    assert e["fmi_version"] == "2.0"
    e3 = man["fmus"][f"{MODEL}@fmi3"]
    assert e3["fmi_version"] == "3.0" and e3["fmu"] == str(out / f"{MODEL}.fmi3.fmu")
    assert read_model_description(e3["fmu"]).fmiVersion == "3.0"
    md = read_model_description(str(fmu))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    names = {v.name: v for v in md.modelVariables}
    assert names["a"].causality == "parameter" and names["x"].causality == "output"
    capsys.readouterr()
    mtime = fmu.stat().st_mtime_ns
    assert main(["build", MODEL, "--out", str(out), "--compiler", "rumoca", "--opt=-O1"]) == 0
    assert "up to date" in capsys.readouterr().out
    assert fmu.stat().st_mtime_ns == mtime
    # a change of build options rebuilds
    assert main(["build", MODEL, "--out", str(out), "--compiler", "rumoca", "--opt=-O0"]) == 0
    assert "built" in capsys.readouterr().out


def test_fmu_contains_sources_and_binary(tmp_path):
    import zipfile

    fmu = lgbuild.build_fmu(MODEL, out_dir=tmp_path, compiler="rumoca", opt="-O1")
    names = zipfile.ZipFile(fmu).namelist()
    ident = MODEL.replace(".", "_")
    assert f"binaries/linux64/{ident}.so" in names
    from landinggear.fmu import C_SOURCES, RUNTIME_HEADERS
    for f in (*C_SOURCES, *RUNTIME_HEADERS, "fmi2Functions.h"):
        assert f"sources/{f}" in names
    assert "modelDescription.xml" in names


def test_user_file_with_library_on_path(tmp_path):
    src = tmp_path / "MyGear.mo"
    src.write_text(textwrap.dedent("""
        model MyGear "user model using a library function"
          parameter Real tab[3, 2] = {{0, 0}, {1, 2}, {2, 3}};
          Real x(start = 0, fixed = true);
          output Real y;
        equation
          der(x) = 1;
          y = LandingGear.Control.Internal.interpolate(tab, x);
        end MyGear;
    """))
    fmu = lgbuild.build_fmu("MyGear", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    assert validate_fmu(str(fmu)) == []
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.5, output_interval=0.25, output=["y"])
    # piecewise-linear table: y(0.5) = 1, y(1.5) = 2.5
    assert abs(res["y"][2] - 1.0) < 1e-9 and abs(res["y"][-1] - 2.5) < 1e-9


def test_compile_failure_is_a_build_error_naming_the_model(tmp_path):
    src = tmp_path / "Bad.mo"
    src.write_text("model Bad\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = -x;\nend Bad;\n")
    with pytest.raises(BuildError) as exc:
        lgbuild.build_fmu("Nope", out_dir=tmp_path, file=src, compiler="rumoca")
    assert "Nope" in str(exc.value)


def test_untranslatable_construct_names_model_construct_and_location():
    from landinggear.fmu.cgen import Ctx, ProgEmitter, UnsupportedConstruct

    ctx = Ctx("My.Model", "derivative equations", locate=lambda span: f"Model.mo:{span['line']}")
    em = ProgEmitter(ctx, {"line": 12})
    with pytest.raises(UnsupportedConstruct) as exc:
        em.program([{"LoadP": {"dst": 0, "index": 0}}, {"Random": {"dst": 1}}], lambda k, e: "")
    msg = str(exc.value)
    assert "My.Model" in msg and "operation Random" in msg and "Model.mo:12" in msg


def test_ensure_fmu_rebuilds_only_when_stale(tmp_path):
    p1 = lgbuild.ensure_fmu(MODEL, out_dir=tmp_path, opt="-O1")
    t1 = p1.stat().st_mtime_ns
    p2 = lgbuild.ensure_fmu(MODEL, out_dir=tmp_path, opt="-O1")
    assert p1 == p2 and p2.stat().st_mtime_ns == t1
    assert lgbuild.is_current(MODEL, tmp_path, compiler="rumoca", opt="-O1")


def test_omc_script(tmp_path):
    from landinggear.fmu import omc

    s = omc.mos_script("LandingGear.Examples.DropTest", tmp_path / "package.mo", tmp_path)
    assert 'buildModelFMU(LandingGear.Examples.DropTest, version="2.0", fmuType="me_cs"' in s
    assert "loadFile(" in s


@pytest.mark.omc
@pytest.mark.skipif(shutil.which("omc") is None, reason="OpenModelica's omc is not on PATH")
def test_omc_build(tmp_path):
    fmu = lgbuild.build_fmu("LandingGear.Tests.Hybrid.BouncingBall", out_dir=tmp_path, compiler="omc")
    man = json.loads((tmp_path / "manifest.json").read_text())
    assert man["fmus"]["LandingGear.Tests.Hybrid.BouncingBall"]["compiler"] == "omc"
    res = simulate_fmu(str(fmu), stop_time=1.0, output=["h"])
    assert res["h"][-1] < 1.0


def test_function_reductions_in_standard_c(tmp_path):
    """A user function with reductions (sum/product/max over comprehensions, one nested in another
    loop's body) builds to sources that are standard C99: they compile with -pedantic-errors."""
    import shutil
    import subprocess
    import zipfile

    src = tmp_path / "Reduce.mo"
    src.write_text(textwrap.dedent("""
        function energy "sum of squares, scaled by the largest weight"
          input Real x[4];
          input Real w[4];
          output Real e;
        algorithm
          e := sum(w[i]*x[i]^2 for i in 1:4) / max(w[i] for i in 1:4);
        end energy;
        function nested "sum over i of the product over j <= i of x[j]"
          input Real x[3];
          output Real s;
        algorithm
          s := 0;
          for i in 1:3 loop
            s := s + product(x[j] for j in 1:3) / 3;
          end for;
        end nested;
        model Reduce "user model calling functions with reductions"
          parameter Real a = 2;
          Real x(start = 0, fixed = true);
          output Real e;
          output Real s;
        equation
          der(x) = 1;
          e = energy({x, a, 1, 3}, {1, 2, 4, 0.5});
          s = nested({a, x + 1, 3});
        end Reduce;
    """))
    fmu = lgbuild.build_fmu("Reduce", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.5, output=["e", "s"])
    # by hand at x = 1: (1*1 + 2*4 + 4*1 + 0.5*9)/4 = 17.5/4; s = 3 * (2*2*3)/3 = 12
    assert res["e"][-1] == pytest.approx(17.5 / 4, rel=1e-12)
    assert res["s"][-1] == pytest.approx(12.0, rel=1e-12)
    if shutil.which("gcc") is None:
        pytest.skip("gcc not on PATH")
    d = tmp_path / "src"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    from landinggear.fmu import C_SOURCES
    for c in C_SOURCES:  # the generated model and every runtime file (core and API layer)
        r = subprocess.run(["gcc", "-std=c99", "-pedantic-errors", "-Wall", "-fsyntax-only", "-I",
                            str(d / "sources"), str(d / "sources" / c)], capture_output=True, text=True)
        assert r.returncode == 0, f"{c}: {r.stderr[:2000]}"
    text = (d / "sources" / "model.c").read_text()
    assert "({" not in text  # no GNU statement expressions


LOOP_BOUNDS = """
function sumTo "1 + 2 + ... + n"
  input Integer n = 5;
  output Real s;
algorithm
  s := 0;
  for k in 1:n loop
    s := s + k;
  end for;
end sumTo;
function series "sum over k = 1..n of y_k k/(k + x) with y_k = x (1 + ... + k)"
  input Real x;
  input Integer n = 5;
  output Real s;
protected
  Real y;
algorithm
  s := 0;
  y := 0;
  for k in 2 - 1:n loop
    y := y + x*k;
    s := s + y*k/(k + x);
  end for;
end series;
model LoopBounds "for-loop ranges of functions set by a tunable parameter"
  parameter Integer m = 3;
  Real x(start = 0, fixed = true);
  output Real s1;
  output Real s2;
equation
  der(x) = 1;
  s1 = sumTo(m);
  s2 = series(x, m);
end LoopBounds;
"""


def _series(x, n):
    s = y = 0.0
    for k in range(1, n + 1):
        y += x * k
        s += y * k / (k + x)
    return s


def test_function_loop_range_follows_a_changed_parameter(tmp_path):
    """rumoca 0.10.2 unrolls `for k in 1:n` with n's compile-time value; the FMU evaluates the
    range from the argument, so changing the tunable parameter m changes the loop count.
    (simulate() recompiles with the new value, which rumoca then folds correctly.)"""
    from landinggear.simulate import simulate

    src = tmp_path / "LoopBounds.mo"
    src.write_text(LOOP_BOUNDS)
    fmu = lgbuild.build_fmu("LoopBounds", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    for m in (3, 5, 7):
        for fmi_type in ("ModelExchange", "CoSimulation"):
            r = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=1.0, start_values={"m": m}, output=["s1", "s2"])
            assert r["s1"][-1] == pytest.approx(m * (m + 1) / 2, rel=1e-12), (m, fmi_type)
            assert r["s2"][-1] == pytest.approx(_series(1.0, m), rel=1e-9), (m, fmi_type)
    tr = simulate("LoopBounds", file=src, stop_time=1.0, params={"m": 5})
    assert tr.final("s1") == pytest.approx(15.0) and tr.final("s2") == pytest.approx(_series(1.0, 5), rel=1e-6)


INDEXED = """
function firstN "sum of the first n elements (rumoca makes it a reduction over 1:n)"
  input Real a[5];
  input Integer n;
  output Real s;
algorithm
  s := 0;
  for k in 1:n loop
    s := s + a[k];
  end for;
end firstN;
function firstNw "weighted sum of the first n elements (stays a function of the FMU code)"
  input Real a[5];
  input Real x;
  input Integer n;
  output Real s;
protected
  Real w;
algorithm
  s := 0;
  w := 0;
  for k in 1:n loop
    w := w + x;
    s := s + w*a[k]/(1 + x);
  end for;
end firstNw;
function nestedN "n times the product of x over 3 (rumoca inlines the loop: a FunctionFold in the equations)"
  input Real x[3];
  input Integer n;
  output Real s;
algorithm
  s := 0;
  for i in 1:n loop
    s := s + product(x[j] for j in 1:3) / 3;
  end for;
end nestedN;
function repeatAdd "x added n times (stays a function: the range follows the argument)"
  input Real x;
  input Integer n;
  output Real s;
algorithm
  s := 0;
  for i in 1:n loop
    s := s + x;
  end for;
end repeatAdd;
model Reduced
  parameter Integer m = 3;
  Real x(start = 0, fixed = true);
  output Real s;
equation
  der(x) = 1;
  s = firstN({1, 2, 3, 4, x}, m);
end Reduced;
model Inlined
  parameter Integer m = 3;
  Real x(start = 0, fixed = true);
  output Real s;
equation
  der(x) = 1;
  s = nestedN({2, x + 1, 3}, m);
end Inlined;
model Repeated
  parameter Integer m = 3;
  Real x(start = 0, fixed = true);
  output Real s;
equation
  der(x) = 1;
  s = repeatAdd(2*x, m);
end Repeated;
model Called
  parameter Integer m = 3;
  Real x(start = 0, fixed = true);
  output Real sw;
equation
  der(x) = 1;
  sw = firstNw({1, 2, 3, 4, 5}, x, m);
end Called;
"""


def test_function_loop_range_of_an_input_indexing_an_array(tmp_path):
    """A range set by an input whose iterator indexes an array cannot follow the argument
    safely: a function of the FMU code fails the build naming function, range and line. A loop
    rumoca inlined into the equations makes the parameter a constant of the FMU (setting it is
    an error)."""
    src = tmp_path / "Indexed.mo"
    src.write_text(INDEXED)
    with pytest.raises(BuildError) as exc:
        lgbuild.build_fmu("Called", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    msg = str(exc.value)
    assert "1:n" in msg and "firstNw" in msg and "Indexed.mo:22" in msg
    with pytest.raises(BuildError) as exc:
        lgbuild.build_fmu("Reduced", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    assert "1:n" in str(exc.value) and "firstN" in str(exc.value)
    fmu = lgbuild.build_fmu("Inlined", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    m = next(v for v in md.modelVariables if v.name == "m")
    assert (m.causality, m.variability) == ("local", "constant")
    r = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, output=["s"])
    assert r["s"][-1] == pytest.approx(12.0)  # 3 * (2*2*3)/3 at x = 1
    with pytest.raises(Exception):
        simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, start_values={"m": 5})
    # a scalar loop of a function of the FMU code: m stays tunable and the count follows it
    fmu = lgbuild.build_fmu("Repeated", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    m = next(v for v in read_model_description(str(fmu)).modelVariables if v.name == "m")
    assert m.variability == "tunable"
    r = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, start_values={"m": 5}, output=["s"])
    assert r["s"][-1] == pytest.approx(10.0)  # 5 times 2*x at x = 1


def test_string_parameter(tmp_path):
    """A String parameter is a String of the FMU: its start value in modelDescription.xml,
    readable with fmi2GetString, settable before initialization and refused after."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    src = tmp_path / "Labelled.mo"
    src.write_text(textwrap.dedent("""
        model Labelled "a labelled exponential decay"
          parameter String label = "nose gear";
          parameter Real k = 2;
          Real x(start = 1, fixed = true);
        equation
          der(x) = -k*x;
        end Labelled;
    """))
    fmu = lgbuild.build_fmu("Labelled", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    v = next(v for v in md.modelVariables if v.name == "label")
    assert (v.type, v.start, v.causality, v.variability) == ("String", "nose gear", "parameter", "fixed")
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="s")
    s.instantiate()
    with pytest.raises(Exception):  # FMI 2.0 4.2.4: no fmi2GetXXX in the instantiated state
        s.getString([v.valueReference])
    s.setupExperiment(startTime=0)
    s.enterInitializationMode()
    assert s.getString([v.valueReference]) == [b"nose gear"]
    s.setString([v.valueReference], ["main gear"])
    s.exitInitializationMode()
    assert s.getString([v.valueReference]) == [b"main gear"]
    with pytest.raises(Exception):
        s.setString([v.valueReference], ["too late"])
    s.doStep(0.0, 0.5)
    x = next(w for w in md.modelVariables if w.name == "x")
    assert s.getReal([x.valueReference])[0] == pytest.approx(math.exp(-1.0), rel=1e-5)
    s.terminate()
    s.freeInstance()


def test_pade_delay_and_delay_operator(tmp_path):
    """Control.Components.PadeDelay exports (one call of padePolynomials: rumoca's per-call copies of a
    function with folded constant arguments cannot be told apart at an FMU call site, so such a
    call fails the build instead of calling the wrong copy); its third-order output of sin(pi t)
    follows sin(pi (t - 0.3)) within 5e-3 after the start transient. delay() itself has no
    buffer in the target: the build fails naming it."""
    src = tmp_path / "Delays.mo"
    src.write_text(textwrap.dedent("""
        model PadeOnly
          LandingGear.Control.Sources.Sine sine(amplitude=1, f=0.5);
          LandingGear.Control.Components.PadeDelay pade(delayTime=0.3, n=3);
          output Real y = pade.y;
        equation
          connect(sine.y, pade.u);
        end PadeOnly;
        model ExactDelay
          LandingGear.Control.Sources.Sine sine(amplitude=1, f=0.5);
          LandingGear.Control.Components.FixedDelay fixed(delayTime=0.3);
          output Real y = fixed.y;
        equation
          connect(sine.y, fixed.u);
        end ExactDelay;
    """))
    fmu = lgbuild.build_fmu("PadeOnly", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    for fmi_type in ("ModelExchange", "CoSimulation"):
        r = simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=4, output_interval=0.01, output=["y"])
        late = r["time"] > 1.5
        err = np.max(np.abs(r["y"][late] - np.sin(math.pi * (r["time"][late] - 0.3))))
        assert err < 5e-3, (fmi_type, err)
    with pytest.raises(BuildError) as exc:
        lgbuild.build_fmu("ExactDelay", out_dir=tmp_path / "out", file=src, compiler="rumoca", opt="-O1")
    assert "delay()" in str(exc.value) and "FixedDelay.mo" in str(exc.value)
