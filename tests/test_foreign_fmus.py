"""The harness (run, sweep, cosim, plot) on FMUs unlike ours: hand-written C FMUs built here with gcc
(tests/foreign/foreign_fmu.c) - String and Enumeration variables; Co-Simulation only with a fixed
internal Euler step; a model that asks to terminate early; one that crashes or hangs on request;
FMUs without binaries or with another platform's only. Plus the bad-input checks of run, sweep
specs and cosim systems."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from foreign.build import build_fmu, build_fmu3

from landinggear.cli import main
from landinggear.cosim import SystemError_, cosimulate, load_system, prepare
from landinggear.harness.model import HarnessError
from landinggear.run import run
from landinggear.sweep import SpecError, load_spec, parse_spec, sweep


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("foreign")
    out = {k: build_fmu(k, d) for k in ("strings", "fixedstep", "terminator")}
    out["nobin"] = build_fmu("fixedstep", d, binaries=None)
    out["win64"] = build_fmu("fixedstep", d, binaries="win64")
    out["fmi3"] = build_fmu3(d)
    return out


# ---------------------------------------------------------------- String and Enumeration
@pytest.mark.parametrize("interface", ["cs", "me"])
def test_string_and_enumeration_outputs_are_recorded(fmus, interface):
    r = run(None, {"greeting": "bonjour", "gear": "up", "rate": 2.0}, stop_time=1.0, fmu=fmus["strings"],
            interface=interface)
    assert r.model == "Foreign.StringsAndEnums" and r.status == "ok"
    # y' = rate: y(1) = 2 (CS: ten steps of 0.2 exactly; ME: CVODE on a constant derivative)
    assert r.final["y"] == pytest.approx(2.0, abs=1e-9)
    assert r.final["message"] == "bonjour world"  # String output from the String parameter
    assert r.final["phase"] == "coasting" and r.final["mode"] == "locked"  # after t = 0.5
    t = r.time
    phase, mode = r.values["phase"], r.values["mode"]
    assert set(phase[t < 0.45]) == {"accelerating"} and set(phase[t > 0.55]) == {"coasting"}
    assert set(mode[t < 0.45]) == {"up"} and set(mode[t > 0.55]) == {"locked"}  # Enumeration as literal names
    df = r.frame()
    assert df["phase"].iloc[0] == "accelerating" and df["mode"].iloc[-1] == "locked"


def test_cli_run_reports_the_fmus_model_name_and_writes_strings(fmus, tmp_path, capsys):
    js, csv = tmp_path / "r.json", tmp_path / "r.csv"
    rc = main(["run", "Foo", "--fmu", str(fmus["strings"]), "--set", "gear=locked", "--json", str(js),
               "--out", str(csv), "--stop-time", "0.3"])
    cap = capsys.readouterr()
    assert rc == 0
    data = json.loads(js.read_text())
    assert data["model"] == "Foreign.StringsAndEnums"  # not "Foo"
    assert "holds the model Foreign.StringsAndEnums" in cap.err and "Foo" in cap.err
    assert data["final"]["message"] == "hello world" and data["final"]["mode"] == "locked"
    assert data["final"]["phase"] == "accelerating"
    assert "Foreign.StringsAndEnums: ok" in cap.out and "phase   = accelerating" in cap.out
    table = pd.read_csv(csv)
    assert list(table["phase"].unique()) == ["accelerating"]
    # MODEL may be left out with --fmu
    assert main(["run", "--fmu", str(fmus["strings"]), "--stop-time", "0.2"]) == 0


def test_plot_of_text_columns(fmus, tmp_path):
    png = tmp_path / "s.png"
    assert main(["run", "--fmu", str(fmus["strings"]), "--plot", str(png), "--vars", "y", "mode", "phase"]) == 0
    assert png.stat().st_size > 5000
    csv = tmp_path / "s.csv"
    assert main(["run", "--fmu", str(fmus["strings"]), "--out", str(csv)]) == 0
    from landinggear.plot import default_signals

    assert default_signals(pd.read_csv(csv)) == ["y"]  # the numeric output that varies; text only on request
    assert main(["plot", str(csv), "--vars", "phase", "--out", str(tmp_path / "p.png")]) == 0


# ---------------------------------------------------------------- CS only, fixed internal step
def test_fixed_step_cs_only_fmu(fmus, capsys):
    f = fmus["fixedstep"]
    for a in (2.0, 3.0):
        r = run(None, {"a": a}, fmu=f)  # default experiment: 1 s in communication steps of 0.01 s
        assert r.status == "ok" and r.backend == "fmu-cs"  # --interface auto picks the only interface
        # explicit Euler with h = 0.01 on x' = -a x, x0 = 1: x = (1 - a h)^100
        assert r.final["x"] == pytest.approx((1 - a * 0.01) ** 100, rel=1e-12)
        assert r.final["steps"] == 100
    with pytest.raises(HarnessError, match="no Model Exchange interface, only Co-Simulation: use --interface cs"):
        run(None, fmu=f, interface="me")
    bad = run(None, fmu=f, output_interval=0.015)  # not a whole number of internal steps: the FMU refuses
    assert bad.status == "failed" and "not a multiple of the internal step 0.01" in bad.error
    short = run(None, fmu=f, stop_time=0.155)  # no variable communication step: 15 steps, then it must stop
    assert short.status == "failed" and "stopped at t=0.15, short of the stop time 0.155" in short.error
    assert short.final["x"] == pytest.approx(0.98 ** 15, rel=1e-12) and short.final["steps"] == 15


# ---------------------------------------------------------------- terminate early
@pytest.mark.parametrize("interface", ["cs", "me"])
def test_fmu_that_terminates_early(fmus, interface):
    for t_end in (0.3, 0.72):
        r = run(None, {"tEnd": t_end}, stop_time=1.0, fmu=fmus["terminator"], interface=interface)
        assert r.status == "terminated" and r.error is None
        assert r.end_time == pytest.approx(t_end, abs=1e-9)
        assert r.final["x"] == pytest.approx(t_end, abs=1e-9)  # x' = 1 from 0
        assert r.final["done"] is True


# ---------------------------------------------------------------- sweeps
def test_sweep_of_foreign_fmus_with_crashes_and_hangs(fmus, tmp_path):
    """The fixed-step FMU segfaults (misbehave=1), hangs (2) or aborts (3) on request: each such run
    fails with its reason, every other run has its result, and the String FMU's text outputs and
    enumeration literals land in the table."""
    spec = tmp_path / "s.toml"
    spec.write_text(f'fmu = "{fmus["fixedstep"].name}"\n[parameters]\na = [1.0, 2.0]\n'
                    'misbehave = [0, 1, 0, 2, 0, 3, 0]\n[run]\ntimeout_s = 3\n')
    (tmp_path / fmus["fixedstep"].name).write_bytes(fmus["fixedstep"].read_bytes())  # relative to the spec
    df = sweep(spec, tmp_path / "r.parquet", workers=2, progress=False, plot=False).set_index("run_id")
    assert len(df) == 14
    serial = {a: run(None, {"a": a}, fmu=fmus["fixedstep"]).final for a in (1.0, 2.0)}  # one by one, in this process
    for i, r in df.iterrows():
        if r["misbehave"] == 0:
            assert r["status"] == "ok" and r["x"] == pytest.approx((1 - r["a"] * 0.01) ** 100, rel=1e-12), i
            assert (r["x"], r["steps"]) == (serial[r["a"]]["x"], serial[r["a"]]["steps"]), i  # bit for bit
        elif r["misbehave"] == 1:
            assert r["status"] == "failed" and "crashed with signal SIGSEGV" in r["error"]
        elif r["misbehave"] == 2:
            assert r["status"] == "failed" and "timeout" in r["error"] and "3 s" in r["error"]
        else:
            assert r["status"] == "failed" and "crashed with signal SIGABRT" in r["error"]
    spec2 = tmp_path / "s2.toml"
    spec2.write_text(f'fmu = "{fmus["strings"]}"\n[parameters]\ngreeting = ["ciao", "hej"]\n'
                     'gear = ["up", "locked"]\n[run]\nstop_time = 0.3\n')
    df2 = sweep(spec2, tmp_path / "r2.csv", workers=1, progress=False, plot=False)
    assert (df2["status"] == "ok").all() and len(df2) == 4
    assert sorted(df2["message"]) == ["ciao world", "ciao world", "hej world", "hej world"]
    assert set(zip(df2["gear"], df2["mode"])) == {("up", "up"), ("locked", "locked")}  # t = 0.3 < 0.5
    assert set(pd.read_csv(tmp_path / "r2.csv")["phase"]) == {"accelerating"}


def test_run_chunk_isolates_each_run(fmus):
    """One chunk through one worker's run process: a segfault and a hang inside the chunk fail only
    their own runs; the process is replaced and the later runs of the chunk still run."""
    from landinggear.harness.isolate import run_chunk

    base = {"backend": "fmu", "fmu": str(fmus["fixedstep"]), "model": "Foreign.FixedStepEuler",
            "outputs": ["x", "steps"], "timeout_s": 2}
    runs = [(0, {"a": 1.0}), (1, {"misbehave": 1}), (2, {"a": 2.0}), (3, {"misbehave": 2}), (4, {"a": 3.0})]
    out = dict(run_chunk(base, runs))
    assert [out[i]["status"] for i in range(5)] == ["ok", "failed", "ok", "failed", "ok"]
    assert "SIGSEGV" in out[1]["error"] and "timeout" in out[3]["error"]
    for i, a in ((0, 1.0), (2, 2.0), (4, 3.0)):
        assert out[i]["final"]["x"] == pytest.approx((1 - a * 0.01) ** 100, rel=1e-12)
    assert out[3]["wall_seconds"] == pytest.approx(2.0, abs=1.0)


# ---------------------------------------------------------------- FMI 3.0
def test_fmi3_fmu_in_run_and_sweep(fmus, tmp_path):
    f = fmus["fmi3"]
    r = run(None, {"rate": 2.0}, fmu=f)
    assert r.model == "Foreign.Fmi3Ramp" and r.status == "ok" and r.backend == "fmu-cs"
    assert r.final["x"] == pytest.approx(2.0, abs=1e-12)  # x = rate * t at t = 1
    assert (r.final["phase"], r.final["level"]) == ("high", "high")
    low = r.time < 0.2 + 1e-9  # x = 2 t < 0.5 up to t = 0.2
    assert set(r.values["phase"][low]) == {"low"} and set(r.values["level"][~low]) == {"high"}
    t = run(None, {"tEnd": 0.3}, fmu=f)  # the FMU asks to terminate at tEnd
    assert t.status == "terminated" and t.end_time == pytest.approx(0.3) and t.final["x"] == pytest.approx(0.3)
    spec = tmp_path / "s.toml"
    spec.write_text(f'fmu = "{f}"\n[parameters]\nrate = [0.2, 3.0]\n[run]\nstop_time = 0.5\n')
    df = sweep(spec, tmp_path / "r.csv", workers=1, progress=False, plot=False).set_index("rate")
    assert (df["status"] == "ok").all()
    assert df.loc[0.2, "x"] == pytest.approx(0.1) and df.loc[0.2, "phase"] == "low"
    assert df.loc[3.0, "x"] == pytest.approx(1.5) and df.loc[3.0, "level"] == "high"


def test_cosim_takes_fmi3_components(fmus, tmp_path):
    """An FMI 3.0 part next to an FMI 2.0 part (more in test_cosim_fmi3.py)."""
    p = tmp_path / "sys.toml"
    p.write_text(f'stop_time = 1.0\nstep = 0.1\n[components.a]\nfmu = "{fmus["fmi3"]}"\n'
                 f'[components.b]\nfmu = "{fmus["fixedstep"]}"\n[[connections]]\nfrom = "a.x"\nto = "b.u"\n')
    system = load_system(p)
    prepare(system, progress=False)
    res = cosimulate(system)
    assert system.components["a"].model == "Foreign.Fmi3Ramp" and res.status == "ok"
    np.testing.assert_allclose(res.values["a.x"], res.time, atol=1e-12)  # x = rate t, rate = 1
    assert res.values["a.phase"][-1] == "high" and res.values["a.level"][0] == "low"


# ---------------------------------------------------------------- cosim
def _system(tmp_path, fmus, connect_from="src.y", **top):
    extra = "".join(f"{k} = {v}\n" for k, v in top.items())
    p = tmp_path / "sys.toml"
    p.write_text(f'name = "ForeignPair"\n{extra}[components.src]\nfmu = "{fmus["strings"]}"\n'
                 'parameters = { rate = 2.0, greeting = "hi" }\n'
                 f'[components.lag]\nfmu = "{fmus["fixedstep"]}"\nparameters = {{ a = 2.0 }}\n'
                 f'[[connections]]\nfrom = "{connect_from}"\nto = "lag.u"\n')
    return p


def test_cosim_records_uncoupled_text_outputs(fmus, tmp_path):
    system = load_system(_system(tmp_path, fmus, stop_time=1.0, step=0.01))
    prepare(system, progress=False)
    assert system.components["src"].model == "Foreign.StringsAndEnums"
    res = cosimulate(system)
    v = res.values
    assert v["src.message"][-1] == "hi world" and v["src.phase"][0] == "accelerating"
    assert v["src.phase"][-1] == "coasting" and v["src.mode"][-1] == "locked"
    # Jacobi: lag.u holds src.y(t_k) = 2 t_k over each step; Euler at h = 0.01 (one internal step per
    # communication step): x_{k+1} = x_k + h (-2 x_k + 2 t_k), x_0 = 1
    x = 1.0
    for k in range(100):
        x += 0.01 * (-2.0 * x + 2.0 * (k * 0.01))
    assert v["lag.x"][-1] == pytest.approx(x, rel=1e-12)
    assert res.frame()["src.phase"].iloc[-1] == "coasting"


def test_cosim_refuses_a_string_driving_a_real(fmus, tmp_path):
    system = load_system(_system(tmp_path, fmus, connect_from="src.phase"))
    with pytest.raises(HarnessError, match="src.phase -> lag.u: a String cannot drive a Real"):
        prepare(system, progress=False)


# ---------------------------------------------------------------- other platforms, no binaries
def test_fmus_that_cannot_run_here_fail_clearly(fmus, tmp_path, capsys):
    assert main(["run", "--fmu", str(fmus["nobin"])]) == 2
    err = capsys.readouterr().err
    assert "has no binaries: it cannot run here" in err and "sources" in err
    assert main(["run", "X", "--fmu", str(fmus["win64"])]) == 2
    err = capsys.readouterr().err
    assert "has binaries for win64 only, not for this machine (linux64)" in err
    assert main(["run", "--fmu", str(fmus["win64"]), "--list"]) == 0  # its variables can still be listed
    spec = tmp_path / "s.toml"
    spec.write_text(f'fmu = "{fmus["win64"]}"\n[parameters]\na = [1.0]\n')
    with pytest.raises(HarnessError, match="binaries for win64 only"):
        sweep(spec, tmp_path / "r.csv", progress=False, plot=False)
    p = tmp_path / "sys.toml"
    p.write_text(f'[components.a]\nfmu = "{fmus["strings"]}"\n[components.b]\nfmu = "{fmus["nobin"]}"\n'
                 '[[connections]]\nfrom = "a.y"\nto = "b.u"\n')
    with pytest.raises(HarnessError, match="has no binaries"):
        prepare(load_system(p), progress=False)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("args, message", [
    (["--stop-time", "-1"], "--stop-time must be > 0"),
    (["--stop-time", "0"], "--stop-time must be > 0"),
    (["--start-time", "2", "--stop-time", "1"], "--start-time (2.0) must be before --stop-time (1.0)"),
    (["--start-time", "1.5"], "must be before the stop time (1 s, the FMU default)"),
    (["--output-interval", "-0.1"], "--output-interval must be > 0"),
    (["--timeout", "-5"], "--timeout must be > 0"),
])
def test_run_refuses_bad_times(fmus, capsys, args, message):
    assert main(["run", "--fmu", str(fmus["fixedstep"]), *args]) == 2
    assert message in capsys.readouterr().err


def test_run_of_a_library_model_refuses_a_negative_stop_time_before_building(capsys):
    assert main(["run", "LandingGear.Examples.DropTest", "--stop-time", "-1"]) == 2
    assert "--stop-time must be > 0" in capsys.readouterr().err


def test_sweep_specs_refuse_bad_times(fmus, tmp_path):
    base = {"model": "M", "parameters": {"a": [1.0]}}
    for run_table, field in (({"stop_time": -1}, "run.stop_time"), ({"stop_time": 0}, "run.stop_time"),
                             ({"output_interval": -0.01}, "run.output_interval"),
                             ({"timeout_s": -1}, "run.timeout_s"),
                             ({"start_time": 2.0, "stop_time": 1.0}, "run.start_time")):
        with pytest.raises(SpecError, match=f"spec.toml: {field}:"):
            parse_spec({**base, "run": run_table}, "spec.toml")
    spec = tmp_path / "s.toml"  # the start time after the FMU's default stop time (1 s)
    spec.write_text(f'fmu = "{fmus["fixedstep"]}"\n[parameters]\na = [1.0]\n[run]\nstart_time = 2.0\n')
    with pytest.raises(SpecError, match=r"run.start_time \(2.0\) must be before run.stop_time \(1.0\)"):
        sweep(load_spec(spec), tmp_path / "r.csv", progress=False, plot=False)


def test_cosim_systems_refuse_bad_times(fmus, tmp_path):
    for top, field in (({"stop_time": -1}, "stop_time"), ({"stop_time": 0}, "stop_time"),
                       ({"step": -0.01}, "step"), ({"start_time": 2, "stop_time": 1}, "start_time"),
                       ({"stop_time": 0.1, "step": 0.5}, "step")):
        with pytest.raises(SystemError_, match=f"sys.toml: {field}:"):
            load_system(_system(tmp_path, fmus, **top))
    system = load_system(_system(tmp_path, fmus, stop_time=0.1, step=0.01))
    with pytest.raises(HarnessError, match="the step must be > 0"):
        cosimulate(system, step=-0.01)
    with pytest.raises(HarnessError, match="stop_time must be > 0"):
        cosimulate(system, stop_time=-1)
    assert math.isclose(cosimulate(system).time[-1], 0.1)
    np.testing.assert_allclose(cosimulate(system, step=0.02).time, np.linspace(0, 0.1, 6), atol=1e-12)
