"""`landinggear sweep` on real FMUs: Dask LocalCluster, failing and hanging runs, kill and resume."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from landinggear.sweep import SpecError, design, parse_spec, sweep

M = "LandingGear.Tests.Harness.DampedDrop"
REPO = Path(__file__).resolve().parents[1]

SPEC50 = f"""
model = "{M}"
design = "grid"
[parameters]
k = {{ min = 5e4, max = 2e5, n = 6 }}
d = [500, 1000, 1500, 2000, 2500, 3000, 3500, 4000]
runway = "wet"
[[runs]]
m = -1              # fails its assert at initialization
[[runs]]
wHang = 1e7         # a forcing that makes the run take ~20 s (CVODE: ~2 s at 1e6): killed at the timeout
[run]
stop_time = 0.2
timeout_s = 3
"""


@pytest.fixture(scope="session")
def fmu():
    from landinggear.build import ensure_fmu

    return ensure_fmu(M)


@pytest.fixture(scope="session")
def sweep50(fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep50")
    spec = d / "spec.toml"
    spec.write_text(SPEC50)
    out = d / "results.parquet"
    t0 = time.perf_counter()
    df = sweep(spec, out, workers=2, progress=False, fmu=fmu)
    return df, out, time.perf_counter() - t0


def test_sweep_50_runs_48_ok_2_failed_with_reasons(sweep50):
    df, out, wall = sweep50
    assert len(df) == 50 and sorted(df["run_id"]) == list(range(50))
    assert (df["status"] == "ok").sum() == 48
    failed = df[df["status"] == "failed"].set_index("run_id")
    assert list(failed.index) == [48, 49]
    assert "m must be > 0, got -1" in failed.loc[48, "error"]
    assert "timeout" in failed.loc[49, "error"] and "3 s" in failed.loc[49, "error"]
    assert failed.loc[49, "wall_seconds"] == pytest.approx(3.0, abs=1.5)
    # the table on disk is the same, with parameters, every output, status, error and wall time
    disk = pd.read_parquet(out)
    assert len(disk) == 50
    for col in ("k", "d", "runway", "x", "v", "mu", "energy", "status", "error", "wall_seconds"):
        assert col in disk.columns, col
    ok = disk[disk["status"] == "ok"]
    assert (ok["mu"] == 0.5).all()  # runway = "wet" mapped to its literal for every run
    # final x against the closed form of the damped oscillator for one run
    r = ok[(ok["k"] == 5e4) & (ok["d"] == 500)].iloc[0]
    m, k, dd, v0, t = 100.0, 5e4, 500.0, 3.0, 0.2
    w0, z = np.sqrt(k / m), dd / (2 * np.sqrt(k * m))
    wd = w0 * np.sqrt(1 - z * z)
    assert r["x"] == pytest.approx(v0 / wd * np.exp(-z * w0 * t) * np.sin(wd * t), abs=1e-3 * v0 / wd)
    assert out.with_suffix(".png").stat().st_size > 5000  # the summary plot
    assert len(set(df["worker"].dropna())) == 2  # both workers ran
    assert wall < 60


def test_malformed_specs_name_the_field():
    cases = [
        ({"design": "grid", "parameters": {"k": [1]}}, "model"),
        ({"model": M, "design": "sobol", "parameters": {"k": [1]}}, "design"),
        ({"model": M, "design": "lhs", "parameters": {"k": {"min": 1, "max": 2}}}, "samples"),
        ({"model": M, "design": "lhs", "samples": 0, "parameters": {"k": {"min": 1, "max": 2}}}, "samples"),
        ({"model": M, "parameters": {"k": {"min": 2, "max": 1, "n": 3}}}, "parameters.k"),
        ({"model": M, "parameters": {"k": {"min": 1, "max": 2}}}, "parameters.k"),
        ({"model": M, "parameters": {"k": {"min": "a", "max": 2, "n": 2}}}, "parameters.k.min"),
        ({"model": M, "parameters": {"k": []}}, "parameters.k"),
        ({"model": M, "parameters": {"k": [1]}, "run": {"timeout_s": -1}}, "run.timeout_s"),
        ({"model": M, "parameters": {"k": [1]}, "run": {"stoptime": 1}}, "run.stoptime"),
        ({"model": M, "parameters": {"k": [1]}, "paramters": {}}, "paramters"),
    ]
    for data, field in cases:
        with pytest.raises(SpecError) as ei:
            parse_spec(data, "spec.toml")
        assert f"spec.toml: {field}:" in str(ei.value), (field, str(ei.value))


def test_unknown_parameter_in_spec_fails_before_running(fmu, tmp_path):
    spec = tmp_path / "s.toml"
    spec.write_text(f'model = "{M}"\n[parameters]\nrunwey = ["dry", "wet"]\n')
    with pytest.raises(SpecError, match="parameters.runwey: .* has no parameter 'runwey'. Closest: runway"):
        sweep(spec, tmp_path / "r.parquet", progress=False, fmu=fmu)


def test_designs():
    grid = design(parse_spec({"model": M, "parameters": {"k": [1, 2, 3], "runway": ["dry", "wet"], "m": 5}}))
    assert len(grid) == 6 and all(r["m"] == 5 for r in grid)
    assert {(r["k"], r["runway"]) for r in grid} == {(k, w) for k in (1, 2, 3) for w in ("dry", "wet")}
    spec = {"model": M, "samples": 40, "seed": 3,
            "parameters": {"k": {"min": 1e4, "max": 1e5}, "d": {"min": 1.0, "max": 100.0, "log": True},
                           "runway": ["dry", "wet"]}}
    rnd = design(parse_spec({**spec, "design": "random"}))
    assert len(rnd) == 40 and all(1e4 <= r["k"] <= 1e5 and 1 <= r["d"] <= 100 for r in rnd)
    assert rnd == design(parse_spec({**spec, "design": "random"}))  # reproducible with the seed
    lhs = design(parse_spec({**spec, "design": "lhs"}))
    # Latin hypercube: exactly one sample in each of the 40 equal strata of every range
    ks = sorted(int((r["k"] - 1e4) / (9e4 / 40)) for r in lhs)
    assert ks == list(range(40))
    ds = sorted(int(np.log(r["d"]) / np.log(100) * 40) for r in lhs)
    assert ds == list(range(40))
    assert {r["runway"] for r in lhs} == {"dry", "wet"}


def test_latin_hypercube_is_scipys_to_the_bit():
    """sweep.latin_hypercube draws as scipy.stats.qmc.LatinHypercube does: seeded designs stay."""
    from scipy.stats import qmc

    from landinggear.sweep import latin_hypercube

    for n, d, seed in ((40, 3, 1), (200, 2, 7), (5, 1, 0), (1, 4, 3)):
        u = latin_hypercube(n, d, seed)
        assert np.array_equal(u, qmc.LatinHypercube(d=d, seed=seed).random(n)), (n, d, seed)
        for axis in range(d):  # one point in each of the n strata of every axis
            assert sorted(np.floor(u[:, axis] * n).astype(int)) == list(range(n))


def _journal_rows(path: Path) -> int:
    if not path.exists():
        return 0
    return sum(1 for line in path.read_text().splitlines() if line.strip().endswith("}"))


def test_resume_after_kill(fmu, tmp_path):
    spec = tmp_path / "spec.toml"
    # each run takes ~0.3 s (a mild forcing), so the sweep is still running when we kill it
    spec.write_text(f'model = "{M}"\n[parameters]\nk = {{ min = 5e4, max = 2e5, n = 10 }}\n'
                    f'd = [500, 1000, 2000, 3000, 4000]\nwHang = 1e5\n[run]\nstop_time = 0.08\ntimeout_s = 20\n')
    out = tmp_path / "results.parquet"
    journal = out.with_name(out.name + ".journal.jsonl")
    cmd = [sys.executable, "-m", "landinggear", "sweep", str(spec), "--out", str(out), "--workers", "2", "--no-plot",
           "--fmu", str(fmu)]
    proc = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.time() + 120
        while _journal_rows(journal) < 8 and time.time() < deadline and proc.poll() is None:
            time.sleep(0.05)
        assert proc.poll() is None, "the sweep finished before it could be killed"
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    n_before = _journal_rows(journal)
    assert 8 <= n_before < 50
    # the killed sweep left a readable table (possibly a little behind the journal)
    if out.exists():
        assert len(pd.read_parquet(out)) <= n_before
    before = {json.loads(line)["run_id"]: json.loads(line) for line in journal.read_text().splitlines()
              if line.strip().endswith("}")}
    df = sweep(spec, out, workers=2, resume=True, progress=False, plot=False, fmu=fmu)
    assert len(df) == 50 and df["run_id"].is_unique and sorted(df["run_id"]) == list(range(50))
    assert (df["status"] == "ok").all()
    assert len(pd.read_parquet(out)) == 50
    # the runs finished before the kill were not rerun: their rows are unchanged
    again = df.set_index("run_id")
    for rid, row in before.items():
        assert again.loc[rid, "worker"] == row["worker"]
        assert again.loc[rid, "wall_seconds"] == pytest.approx(row["wall_seconds"])
    # resuming a finished sweep runs nothing
    df2 = sweep(spec, out, workers=2, resume=True, progress=False, plot=False, fmu=fmu)
    assert len(df2) == 50 and list(df2["worker"]) == list(df["worker"])
    assert list(df2["wall_seconds"]) == list(df["wall_seconds"])


def test_sweep_on_an_existing_scheduler(fmu, tmp_path):
    """--scheduler ADDRESS: the runs go to a cluster the user started (here a separate LocalCluster)."""
    from dask.distributed import LocalCluster

    spec = tmp_path / "s.toml"
    spec.write_text(f'model = "{M}"\ndesign = "random"\nsamples = 6\nseed = 2\n[parameters]\n'
                    f'k = {{ min = 5e4, max = 2e5 }}\nrunway = ["dry", "ice"]\n[run]\nstop_time = 0.05\n')
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        df = sweep(spec, tmp_path / "r.csv", scheduler=cluster.scheduler_address, progress=False, plot=False, fmu=fmu)
    assert len(df) == 6 and (df["status"] == "ok").all()
    assert set(df["mu"]) <= {0.8, 0.05} and all(5e4 <= k <= 2e5 for k in df["k"])
    assert len(pd.read_csv(tmp_path / "r.csv")) == 6


def test_cli_sweep_refuses_to_overwrite(fmu, tmp_path, capsys):
    from landinggear.cli import main

    spec = tmp_path / "s.toml"
    spec.write_text(f'model = "{M}"\n[parameters]\nk = [1e5]\n[run]\nstop_time = 0.02\n')
    out = tmp_path / "r.parquet"
    out.write_text("x")
    assert main(["sweep", str(spec), "--out", str(out), "--fmu", str(fmu)]) == 2
    assert "use --resume" in capsys.readouterr().err


def test_crashing_run_is_recorded_and_the_worker_recovers(fmu):
    """A run whose process dies (segfault) fails with the signal; the next run gets a fresh child."""
    from landinggear.harness.isolate import run_isolated

    crash = run_isolated({"backend": "_selftest_crash", "timeout_s": 20})
    assert crash["status"] == "failed" and "crashed with signal SIGSEGV" in crash["error"]
    ok = run_isolated({"backend": "fmu", "fmu": str(fmu), "model": M, "values": {"k": 1e5},
                       "stop_time": 0.02, "outputs": ["x"], "timeout_s": 20})
    assert ok["status"] == "ok" and "x" in ok["final"]
