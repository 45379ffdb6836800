"""Local sweep workers (harness.localpool): threads of the sweep's process, each with its own run
process, in place of a Dask LocalCluster.

- A run that hangs in the middle of a chunk is killed at its timeout and fails alone; the runs
  after it in the chunk go on in a fresh process, and give the damped oscillator's closed form.
- A run that crashes its process (SIGSEGV) fails with the signal; the same worker runs the next
  chunk in a fresh process.
- The local workers and a Dask LocalCluster give the same rows to the bit (only the worker names
  and times differ), and both workers take part.
- When the rows cannot be taken (the results table fails, Ctrl-C) the pool stops taking chunks,
  kills its run processes and the error reaches the caller.
"""

from __future__ import annotations

import math
import threading
import time

import pytest

from landinggear.harness.localpool import LocalPool
from landinggear.harness.model import HarnessError
from landinggear.sweep import parse_spec, sweep

M = "LandingGear.Tests.Harness.DampedDrop"


@pytest.fixture(scope="module")
def fmu():
    from landinggear.build import ensure_fmu

    return ensure_fmu(M)


def _base(fmu, **kw):
    return {"backend": "fmu", "fmu": str(fmu), "model": M, "stop_time": 0.2, "outputs": ["x"],
            "timeout_s": 2.0, **kw}


def _x_closed_form(k, m=100.0, d=2000.0, v0=3.0, t=0.2):
    """DampedDrop's x(t) from rest at x = 0 with velocity v0 (under-damped)."""
    w0, z = math.sqrt(k / m), d / (2 * math.sqrt(k * m))
    wd = w0 * math.sqrt(1 - z * z)
    return v0 / wd * math.exp(-z * w0 * t) * math.sin(wd * t)


def _drain_one(pool, base, runs):
    got, lock = [], threading.Lock()
    chunks = iter([runs])

    def take():
        with lock:
            return next(chunks, None)
    pool.drain(base, take, got.extend)
    return dict(got)


def test_a_hanging_run_fails_alone_and_the_chunk_goes_on(fmu):
    pool = LocalPool(1)
    try:
        res = _drain_one(pool, _base(fmu), [(0, {"k": 5e4, "d": 2000.0}), (1, {"wHang": 1e7}),
                                           (2, {"k": 1e5, "d": 2000.0})])
    finally:
        pool.close()
    assert [res[i]["status"] for i in range(3)] == ["ok", "failed", "ok"]
    assert "timeout" in res[1]["error"] and "2 s" in res[1]["error"]
    for i, k in ((0, 5e4), (2, 1e5)):
        assert res[i]["final"]["x"] == pytest.approx(_x_closed_form(k), abs=1e-4 * 3.0 / math.sqrt(k / 100.0))
    assert res[0]["worker"] == res[2]["worker"] == pool.names[0]


def test_a_crashing_run_fails_with_the_signal_and_the_worker_recovers(fmu):
    pool = LocalPool(1)
    try:
        crash = _drain_one(pool, {"backend": "_selftest_crash", "timeout_s": 20}, [(0, {})])
        ok = _drain_one(pool, _base(fmu), [(1, {"k": 1e5, "d": 2000.0})])
    finally:
        pool.close()
    assert crash[0]["status"] == "failed" and "crashed with signal SIGSEGV" in crash[0]["error"]
    assert ok[1]["status"] == "ok"
    assert ok[1]["final"]["x"] == pytest.approx(_x_closed_form(1e5), abs=1e-4 * 3.0 / math.sqrt(1e5 / 100.0))


def test_local_workers_and_dask_give_the_same_rows(fmu, tmp_path):
    spec = parse_spec({"model": M, "design": "lhs", "samples": 12, "seed": 4,
                       "parameters": {"k": {"min": 5e4, "max": 2e5}, "d": {"min": 500.0, "max": 4000.0}},
                       "run": {"stop_time": 0.1}}, "s.toml")
    local = sweep(spec, tmp_path / "l.parquet", workers=2, progress=False, plot=False, fmu=fmu)
    dask = sweep(spec, tmp_path / "d.parquet", workers=2, progress=False, plot=False, fmu=fmu, executor="dask")
    cols = ["run_id", "status", "k", "d", "x", "v", "energy"]
    assert local[cols].equals(dask[cols])
    assert (local["status"] == "ok").all()
    assert all("/local-" in w for w in local["worker"]) and local["worker"].nunique() == 2


def test_unknown_executor_is_refused(fmu, tmp_path):
    with pytest.raises(HarnessError, match="executor 'threads': choose one of local, dask"):
        sweep(parse_spec({"model": M, "parameters": {"k": [1e5]}}, "s.toml"), tmp_path / "r.csv",
              progress=False, plot=False, fmu=fmu, executor="threads")


def _run_processes() -> set:
    """pids of this process's run processes (an earlier test's run_isolated keeps one, the
    module's own worker process)"""
    import psutil

    return {c.pid for c in psutil.Process().children(recursive=False)
            if "landinggear.harness.child" in " ".join(c.cmdline())}


def test_a_failing_delivery_stops_the_pool_and_kills_its_processes(fmu):
    before = _run_processes()
    pool = LocalPool(2)
    runs = iter([[(i, {"k": 1e5})] for i in range(1000)])
    lock = threading.Lock()
    taken = []

    def take():
        with lock:
            chunk = next(runs, None)
            taken.append(chunk)
            return chunk

    def deliver(pairs):
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        pool.drain(_base(fmu), take, deliver)
    n = len(taken)
    time.sleep(0.3)
    assert len(taken) == n < 1000  # the workers stopped taking chunks
    assert not [t for t in threading.enumerate() if t.name in pool.names]
    assert all(p._proc is None for p in pool.procs)
    assert not _run_processes() - before  # no run process of the pool left behind


def test_a_run_process_reports_its_own_peak_memory_not_its_parents(fmu):
    """ru_maxrss survives fork and exec: a run process started by a sweep process holding 400 MB
    would report 400 MB. The run process reads its own high-water mark (VmHWM)."""
    import resource
    import sys

    if not sys.platform.startswith("linux"):
        pytest.skip("VmHWM is Linux's")
    ballast = bytearray(400 << 20)
    ballast[::4096] = b"\x01" * len(ballast[::4096])  # touch every page: resident
    parent_peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    pool = LocalPool(1)
    try:
        res = _drain_one(pool, _base(fmu), [(0, {"k": 1e5, "d": 2000.0})])
    finally:
        pool.close()
    del ballast
    assert parent_peak > 400
    assert res[0]["status"] == "ok" and 10 < res[0]["peak_rss_mb"] < parent_peak - 300
