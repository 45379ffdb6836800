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


# ---------------------------------------------------------------- the C communication loop
@pytest.fixture(scope="module")
def loop_fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("loop")
    return {k: build_fmu(k, d) for k in ("fixedstep", "terminator")}


def _both_loops(monkeypatch, fn):
    """fn() with the C loop (harness/cloop.c) and with the Python loop (LG_HARNESS_CLOOP=0)."""
    from landinggear.harness import cloop

    assert cloop.function() is not None  # gcc builds the FMUs here: the C loop must build too
    c = fn()
    monkeypatch.setenv("LG_HARNESS_CLOOP", "0")
    assert cloop.function() is None
    py = fn()
    monkeypatch.delenv("LG_HARNESS_CLOOP")
    return c, py


def _session_run(path, model, params, **kw):
    s = FMUSession(path, "cs")
    try:
        return s.run(model, params, **kw)
    finally:
        s.close()


def _same(a, b):
    assert (a.status, a.error, a.end_time) == (b.status, b.error, b.end_time)
    assert np.array_equal(a.time, b.time)
    assert a.final == b.final
    assert set(a.values) == set(b.values)
    for n in a.values:
        assert np.array_equal(np.asarray(a.values[n]), np.asarray(b.values[n])), n


@pytest.mark.parametrize("stop, interval", [(0.15, 0.004), (0.2, None), (0.1, 0.1), (0.3, 0.07)])
def test_c_loop_equals_python_loop(fmu, monkeypatch, stop, interval):
    """The same communication points (a last short step when the span is not a whole number of
    intervals), the same recorded values bit for bit, with and without trajectories."""
    p = {"k": 8e4, "d": 700.0}
    for traj in (True, False):
        def one():
            s = FMUSession(fmu, "cs")
            try:
                return s.run(M, p, stop_time=stop, output_interval=interval, trajectories=traj)
            finally:
                s.close()
        c, py = _both_loops(monkeypatch, one)
        _same(c, py)
        assert c.status == "ok" and c.end_time == pytest.approx(stop, rel=1e-12)
        if traj and interval:
            n = int(np.ceil(stop / interval - 1e-9))
            assert len(c.time) == n + 1 and c.time[-1] == stop  # start, n - 1 regular points, the stop


def test_c_loop_fixed_step_terminate_and_timeout(loop_fmus, monkeypatch):
    """A fixed-step FMU that cannot take the short last step (fails at the last whole step), an FMU
    that terminates inside a step (fmi2Discard + fmi2Terminated: ends at fmi2LastSuccessfulTime),
    an FMU error in a step, and a run stopped by its timeout give the same in both loops."""
    fx, term = str(loop_fmus["fixedstep"]), str(loop_fmus["terminator"])
    cases = [
        (fx, "Foreign.FixedStepEuler", {"a": 3.0}, dict(stop_time=0.105, output_interval=0.01)),
        (fx, "Foreign.FixedStepEuler", {"h": 0.003}, dict(stop_time=0.1, output_interval=0.01)),  # not a multiple
        (term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, dict(stop_time=1.0, output_interval=0.01)),
        (term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, dict(stop_time=1.0, output_interval=0.01,
                                                             trajectories=False)),
    ]
    for path, model, params, kw in cases:
        c, py = _both_loops(monkeypatch, lambda: _session_run(path, model, params, **kw))
        _same(c, py)
    fixed, bad, t_early, t_final = (run_fmu(fx, "Foreign.FixedStepEuler", {"a": 3.0}, stop_time=0.105,
                                            output_interval=0.01),
                                    run_fmu(fx, "Foreign.FixedStepEuler", {"h": 0.003}, stop_time=0.1,
                                            output_interval=0.01),
                                    run_fmu(term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, stop_time=1.0,
                                            output_interval=0.01),
                                    _session_run(term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, stop_time=1.0,
                                                 trajectories=False))
    assert fixed.status == "failed" and fixed.end_time == pytest.approx(0.1) and "short of the stop time" in fixed.error
    assert fixed.final["x"] == pytest.approx((1 - 3.0 * 0.01) ** 10, rel=1e-12)
    assert bad.status == "failed" and "not a multiple of the internal step" in bad.error
    for t in (t_early, t_final):
        assert t.status == "terminated" and t.end_time == pytest.approx(0.33, abs=1e-9)
        assert t.final["x"] == pytest.approx(0.33, abs=1e-9)
    assert t_early.time[-1] == pytest.approx(0.33) and t_early.time[-2] == pytest.approx(0.32)  # the last regular point
    # the timeout: a run far too long for it stops early in both loops, failed with the reason
    for loop_off in (False, True):
        if loop_off:
            monkeypatch.setenv("LG_HARNESS_CLOOP", "0")
        r = run_fmu(fx, "Foreign.FixedStepEuler", {"h": 1e-9}, stop_time=1.0, output_interval=0.01, timeout=0.3)
        assert r.status == "failed" and "timeout after 0.3 s" in r.error and r.end_time < 1.0, loop_off
    monkeypatch.delenv("LG_HARNESS_CLOOP")


def test_c_loop_records_integer_and_boolean_outputs(loop_fmus, monkeypatch):
    """Integer and Boolean outputs (fmi2GetInteger, fmi2GetBoolean) are recorded by the C loop too,
    with the values and types of the Python loop: the Euler FMU counts its internal steps (h = 0.01,
    one per 0.01 s interval: steps = 10 n at t = 0.1 n) and the terminator's flag turns true at tEnd."""
    from landinggear.harness import cloop

    real, calls = cloop.function(), []
    fx, term = str(loop_fmus["fixedstep"]), str(loop_fmus["terminator"])
    cases = [(fx, "Foreign.FixedStepEuler", {}, dict(stop_time=0.5, output_interval=0.1)),
             (term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, dict(stop_time=1.0, output_interval=0.01))]
    for path, model, params, kw in cases:
        monkeypatch.setattr(cloop, "_LIB", [lambda *a: calls.append(1) or real(*a)])
        c = _session_run(path, model, params, **kw)
        monkeypatch.setattr(cloop, "_LIB", [])
        assert calls, model  # the run went through the C loop
        calls.clear()
        monkeypatch.setenv("LG_HARNESS_CLOOP", "0")
        py = _session_run(path, model, params, **kw)
        monkeypatch.delenv("LG_HARNESS_CLOOP")
        _same(c, py)
        for n in c.values:
            assert np.asarray(c.values[n]).dtype == np.asarray(py.values[n]).dtype, n
            assert type(c.final[n]) is type(py.final[n]), n
    steps = _session_run(fx, "Foreign.FixedStepEuler", {}, stop_time=0.5, output_interval=0.1)
    assert list(steps.values["steps"]) == [0, 10, 20, 30, 40, 50] and steps.values["steps"].dtype.kind == "i"
    done = _session_run(term, "Foreign.EarlyTerminator", {"tEnd": 0.33}, stop_time=1.0, output_interval=0.01)
    assert done.values["done"].dtype == bool and done.final["done"] is True and not done.values["done"][0]


def test_loaded_library_serves_the_next_session(fmu, tmp_path):
    """run_fmu on an unpacked FMU leaves its library loaded for the next session on it (_LOADED):
    the next run instantiates the same bound library again and gives the same run bit for bit; a
    failed run frees its library instead."""
    from fmpy import extract

    from landinggear.harness import runner

    unz = extract(str(fmu), unzipdir=str(tmp_path / "unz"))
    p = {"k": 9e4, "d": 1200.0}
    first = run_fmu(fmu, M, p, stop_time=0.1, unzipdir=unz)
    pool = [v for k, v in runner._LOADED.items() if k[0] == unz]
    assert len(pool) == 1 and len(pool[0]) == 1
    kept = pool[0][0]
    s = FMUSession(fmu, "cs", unzipdir=unz)
    try:
        again = s.run(M, p, stop_time=0.1)
        assert s.inst is kept and not pool[0]  # the kept library, taken out while in use
    finally:
        s.close()
    assert pool[0] == [kept]
    _same(first, again)
    bad = run_fmu(fmu, M, {"m": -1.0}, stop_time=0.1, unzipdir=unz)
    assert bad.status == "failed" and pool[0] == []  # the failed run's library was freed, not kept
    assert run_fmu(fmu, M, p, stop_time=0.1, unzipdir=unz).final == first.final


def test_c_loop_in_time_slices_equals_one_call(fmu, monkeypatch):
    """The C loop returns to Python every SLICE_SECONDS (so Ctrl-C is handled) and goes on from
    where it stopped: slices of a few communication steps give the same run bit for bit."""
    from landinggear.harness import cloop

    def one():
        s = FMUSession(fmu, "cs")
        try:
            return s.run(M, {"k": 1.5e5}, stop_time=0.2, output_interval=1e-4)
        finally:
            s.close()

    whole = one()
    calls = []
    real = cloop.function()
    monkeypatch.setattr(cloop, "SLICE_SECONDS", 1e-5)
    monkeypatch.setattr(cloop, "_LIB", [lambda *a: calls.append(1) or real(*a)])
    sliced = one()
    assert len(calls) > 10  # it did come back to Python in between
    _same(whole, sliced)
    assert len(sliced.time) == 2001
