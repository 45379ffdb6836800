"""An FMU instantiated once and reset between runs (harness.runner.FMUSession, what a sweep's run
process keeps): every run gives what a fresh instance gives, and our Co-Simulation loop makes the
same calls as fmpy.simulate_fmu (the same numbers, bit for bit)."""

from __future__ import annotations

import fmpy
import numpy as np
import pytest
from foreign.build import build_fmu

from landinggear.harness.backends import run_fmu
from landinggear.harness.runner import FMUSession
from landinggear.sweep import chunk_size, parse_spec, sweep

M = "LandingGear.Tests.Harness.DampedDrop"


@pytest.fixture(scope="module")
def fmu():
    from landinggear.build import ensure_fmu

    return ensure_fmu(M)


@pytest.fixture(scope="module")
def strings_fmu(tmp_path_factory):
    return build_fmu("strings", tmp_path_factory.mktemp("foreign"))


def test_cs_loop_matches_fmpy_call_for_call(fmu):
    params = {"k": 7e4, "d": 900.0, "runway": 3}
    r = run_fmu(fmu, M, params, stop_time=0.15, output_interval=0.004)  # 0.15/0.004 is not whole: a last short step
    ref = fmpy.simulate_fmu(str(fmu), validate=False, stop_time=0.15, start_values=params, output=list(r.values),
                            output_interval=0.004)
    assert np.array_equal(r.time, ref["time"])
    for n, v in r.values.items():
        assert np.array_equal(np.asarray(v, float), ref[n].astype(float)), n


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_reset_between_runs_gives_fresh_results(fmu, interface):
    s = FMUSession(fmu, interface)
    try:
        seq = [{"k": 5e4, "runway": 3, "flag": True}, {}, {"d": 3000.0}, {"m": -1.0}, {}, {"v0": 1.0}]
        got = [s.run(M, p, stop_time=0.1, trajectories=False) for p in seq]
        assert s.instantiations == 2  # once, and once more after the failed run (an instance in error)
        assert got[3].status == "failed" and "m must be > 0, got -1" in got[3].error
        for p, g in zip(seq, got):
            if g.status == "failed":
                continue
            fresh = run_fmu(fmu, M, p, stop_time=0.1, interface=interface)
            assert g.final == fresh.final, p  # exactly: nothing of the previous run survives fmi2Reset
        assert got[1].final == got[4].final
        assert got[0].final["mu"] == 0.05 and got[0].final["flagOut"] == 1.0 and got[1].final["mu"] == 0.8
    finally:
        s.close()


def test_reset_restores_string_parameters(strings_fmu):
    s = FMUSession(strings_fmu, "cs")
    try:
        a = s.run("S", {"greeting": "hola", "gear": 1}, stop_time=0.2, trajectories=False)
        b = s.run("S", {}, stop_time=0.2, trajectories=False)
        assert (a.final["message"], a.final["mode"]) == ("hola world", "up")
        assert (b.final["message"], b.final["mode"]) == ("hello world", "down")  # the FMU's defaults again
        assert s.instantiations == 1
    finally:
        s.close()


def test_sweep_rows_equal_single_runs(fmu, tmp_path):
    spec = parse_spec({"model": M, "parameters": {"k": [6e4, 1.2e5], "d": [800.0, 2500.0], "runway": "wet"},
                       "run": {"stop_time": 0.12}}, "spec")
    df = sweep(spec, tmp_path / "r.parquet", workers=1, progress=False, plot=False, fmu=fmu)
    assert (df["status"] == "ok").all() and len(df) == 4
    for _, row in df.iterrows():
        one = run_fmu(fmu, M, {"k": row["k"], "d": row["d"], "runway": 2}, stop_time=0.12)
        for o in ("x", "v", "mu", "energy"):
            assert row[o] == one.final[o], o


def test_chunk_size():
    assert chunk_size(1000, 2, None) == 1  # nothing measured yet: one run
    assert chunk_size(10000, 1, 0.001) == 500  # about CHUNK_SECONDS = 0.5 s of runs
    assert chunk_size(1000, 1, 1e-7) == 500  # at most half of the worker's share of what is left
    assert chunk_size(100000, 1, 1e-7) == 512  # and at most MAX_CHUNK
    assert chunk_size(10, 2, 0.001) == 3  # the tail: ceil(10 / 4)
    assert chunk_size(50, 2, 0.2) == 2  # 0.5 s of 0.2 s runs
    assert chunk_size(50, 2, 0.6) == 1  # long runs go one by one
