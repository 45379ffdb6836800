"""Parameters whose value rumoca builds into the FMU's code (structural parameters).

rumoca evaluates a parameter at compile time where it decides the structure of the equations (an
if-equation whose branches involve different variables, a Boolean that selects a branch, an
Evaluate=true parameter). Before, such an FMU took ``--set``/``fmi2SetReal`` on it and ignored the
value: a silent wrong answer. Now the FMU exports them as constants, ``fmi2Set*`` fails naming
the variable, and ``landinggear run`` / sweeps build a variant FMU with the new value.

Closed forms: ``der(x) = -x/T`` (x(0) = 1) gives ``x(t) = exp(-t/T)``, ``der(z) = -a z`` gives
``exp(-a t)``.
"""

from __future__ import annotations

import json
import math
import textwrap
import zipfile

import pytest

from landinggear.harness.model import HarnessError
from landinggear.run import run

SOURCE = """
model StructuralProbe "structural and tunable parameters, closed-form responses"
  parameter Boolean fast = false "a Boolean selecting the branch of an if-equation";
  parameter Real T = 0 "time constant, 0: no decay (the branches involve different variables)";
  parameter Real k = 0.5 "gain: the if-expression on it keeps the same variables (tunable)";
  parameter Real a = 2 "decay rate (tunable)";
  parameter Real aw = a "decay rate of w, bound to a (computed at initialisation)";
  Real x(start = 1, fixed = true);
  Real z(start = 1, fixed = true);
  Real w(start = 1, fixed = true);
  output Real xOut = x;
  output Real zOut = z;
  output Real wOut = w;
  output Real y;
equation
  if T > 0 then
    der(x) = -x/T;
  else
    der(x) = 0;
  end if;
  if fast then
    der(z) = -a*z;
  else
    der(z) = 0;
  end if;
  der(w) = -aw*w;
  y = if k > 1 then 10*w else w;
  annotation (experiment(StopTime=1, Interval=0.01));
end StructuralProbe;
"""

MODEL = "StructuralProbe"


@pytest.fixture(scope="module")
def probe(tmp_path_factory):
    d = tmp_path_factory.mktemp("structural")
    src = d / "StructuralProbe.mo"
    src.write_text(textwrap.dedent(SOURCE))
    from landinggear.build import build_fmu

    fmu = build_fmu(MODEL, out_dir=d / "fmus", file=src)
    return src, fmu


def _table(fmu):
    with zipfile.ZipFile(fmu) as z:
        return json.loads(z.read("resources/landinggear-structural.json"))


def test_folded_parameters_are_constants_of_the_fmu(probe):
    from fmpy import read_model_description

    _, fmu = probe
    table = _table(fmu)["parameters"]
    assert set(table) == {"fast", "T"}, table
    md = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    for n in ("fast", "T"):
        assert (md[n].causality, md[n].variability, md[n].initial) == ("local", "constant", "exact")
    for n in ("k", "a"):  # read at run time: tunable as before
        assert (md[n].causality, md[n].variability) == ("parameter", "tunable")


def test_fmi_set_on_a_structural_parameter_fails_naming_it(probe):
    """fmpy straight: fmi2SetBoolean/fmi2SetReal on a built-in value is fmi2Error with its name."""
    from fmpy import calloc, extract, free, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave, fmi2CallbackAllocateMemoryTYPE, \
        fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

    _, fmu = probe
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    msgs = []

    def log(env, name, status, category, message):
        msgs.append(message.decode())

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="p")
    s.instantiate(loggingOn=False, callbacks=cb)
    s.setupExperiment(startTime=0.0)
    with pytest.raises(FMICallException):
        s.setBoolean([vr["fast"]], [True])
    assert any("'fast'" in m and "cannot be set" in m for m in msgs), msgs
    with pytest.raises(FMICallException):
        s.setReal([vr["T"]], [0.5])
    assert any("'T'" in m for m in msgs), msgs
    s.setReal([vr["a"]], [3.0])  # tunable: accepted
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1.0)
    assert s.getReal([vr["w"]])[0] == pytest.approx(math.exp(-3.0), rel=1e-4)
    s.terminate()
    s.freeInstance()


def test_run_set_structural_values_builds_a_variant(probe):
    src, fmu = probe
    t_end = 1.0
    res = run(MODEL, {"T": 0.5, "fast": True, "a": 3.0}, stop_time=t_end, file=src, interface="cs")
    assert res.status == "ok", res.error
    assert res.final["xOut"] == pytest.approx(math.exp(-t_end / 0.5), rel=1e-4)
    assert res.final["zOut"] == pytest.approx(math.exp(-3.0 * t_end), rel=1e-4)
    assert res.final["wOut"] == pytest.approx(math.exp(-3.0 * t_end), rel=1e-4)
    # the defaults: no decay of x and z
    res0 = run(MODEL, {}, stop_time=t_end, file=src, interface="me")
    assert res0.final["xOut"] == pytest.approx(1.0) and res0.final["zOut"] == pytest.approx(1.0)
    # the tunable if-expression parameter works without a rebuild
    res1 = run(MODEL, {"k": 2.0}, stop_time=t_end, file=src, interface="me")
    assert res1.final["y"] == pytest.approx(10 * math.exp(-2.0 * t_end), rel=1e-4)


def test_foreign_or_enumeration_structural_value_fails_loudly(probe, tmp_path):
    """An FMU that cannot be rebuilt here (its structural table without a model) fails naming the
    parameter instead of running with the built-in value."""
    import shutil

    from landinggear.harness import structural
    from landinggear.harness.model import from_fmu

    _, fmu = probe
    copy = tmp_path / "copy.fmu"
    shutil.copy(fmu, copy)
    with zipfile.ZipFile(fmu) as zin, zipfile.ZipFile(tmp_path / "foreign.fmu", "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == structural.RESOURCE:
                t = json.loads(data)
                t["model"] = None
                data = json.dumps(t).encode()
            zout.writestr(item, data)
    info = from_fmu(tmp_path / "foreign.fmu", MODEL)
    with pytest.raises(HarnessError, match=r"T = 2\.0.*built into this FMU"):
        structural.apply(info, tmp_path / "foreign.fmu", info.resolve({"T": 2.0}), quiet=True)
    # the built-in value itself needs no rebuild
    path, vals = structural.apply(info, tmp_path / "foreign.fmu", info.resolve({"T": 0.0, "a": 1.0}), quiet=True)
    assert path == tmp_path / "foreign.fmu" and vals == {"a": 1.0}


def test_sweep_over_a_structural_parameter_runs_each_value(probe, tmp_path):
    """A sweep over a Boolean and a time constant that are built into the code: one variant FMU per
    combination, each run compared with its closed form."""
    from landinggear.sweep import parse_spec, sweep

    src, fmu = probe
    spec = parse_spec({"model": MODEL, "file": str(src), "design": "grid",
                       "parameters": {"fast": [False, True], "T": [0.0, 0.25], "a": [1.0, 3.0]},
                       "run": {"stop_time": 0.5, "timeout_s": 60}}, str(tmp_path / "s.toml"))
    df = sweep(spec, out=tmp_path / "s.parquet", workers=1, progress=False, plot=False)
    assert len(df) == 8 and (df["status"] == "ok").all(), df[["status", "error"]]
    for _, r in df.iterrows():
        x = math.exp(-0.5 / r["T"]) if r["T"] > 0 else 1.0
        z = math.exp(-r["a"] * 0.5) if r["fast"] else 1.0
        assert r["xOut"] == pytest.approx(x, rel=1e-4), r
        assert r["zOut"] == pytest.approx(z, rel=1e-4), r
        assert r["wOut"] == pytest.approx(math.exp(-r["a"] * 0.5), rel=1e-4), r


def test_nose_gear_shimmy_magic_formula_switch_gives_the_limit_cycle_example():
    """useMagicFormula selects a branch of an if-equation (structural): set on NoseGearShimmy it
    used to be ignored (linear tyre, growth without bound); now the variant FMU gives exactly the
    run of NoseGearShimmyLimitCycle, which extends NoseGearShimmy with these two values."""
    import numpy as np

    from landinggear.harness.model import from_fmu
    from landinggear.harness import fmus

    base = "LandingGear.Examples.NoseGearShimmy"
    info = from_fmu(fmus.ensure(base), base)
    assert "useMagicFormula" in info.structural and "damperCoefficient" not in info.structural
    a = run(base, {"useMagicFormula": True, "damperCoefficient": 60.0}, stop_time=1.5, interface="cs",
            record=["yawAngle"])
    b = run("LandingGear.Examples.NoseGearShimmyLimitCycle", {}, stop_time=1.5, interface="cs", record=["yawAngle"])
    assert a.status == b.status == "ok", (a.error, b.error)
    ya, yb = np.max(np.abs(a.values["yawAngle"])), np.max(np.abs(b.values["yawAngle"]))
    assert ya == pytest.approx(yb, rel=1e-4)  # 4e-6: the damper set through FMI instead of a modifier
    assert 0.2 < yb < 0.5  # the limit cycle of the example's documentation (about 0.32 rad)
