"""`landinggear sweep`: grid / random / Latin-hypercube designs over any parameters, on local
workers or Dask.

Every run executes in a run process apart from its worker (by default a thread of this process,
harness.localpool; with ``executor="dask"`` a Dask LocalCluster's worker, or an existing Dask
cluster's): a crashing or hanging FMU fails that run only, and the process is replaced. The
run process keeps the FMU loaded and instantiated between runs (fmi2Reset), and a task carries
a chunk of runs (:func:`chunk_size`), so a small run costs little more than the FMU's own work. One
row per run is appended as chunks finish: to a journal (``OUT.journal.jsonl``, fsync'ed per chunk)
and to the table OUT (.parquet or .csv, rewritten atomically), so a sweep killed at any moment
leaves a readable table and ``--resume`` reruns nothing that finished.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .harness import io
from .harness.model import HarnessError

DESIGNS = ("grid", "random", "lhs")
EXECUTORS = ("local", "dask")
TOP_KEYS = {"model", "design", "samples", "seed", "parameters", "run", "runs", "file", "outputs", "name", "fmu"}
RUN_KEYS = {"start_time", "stop_time", "timeout_s", "interface", "output_interval", "backend"}
CHUNK_SECONDS = 0.5  # a chunk (a Dask task on Dask) carries about this much run time (its runs' rows land together)
MAX_CHUNK = 512
META_COLS = ("run_id", "status", "error", "wall_seconds", "run_seconds", "cpu_seconds", "end_time", "worker",
             "peak_rss_mb", "key")


class SpecError(HarnessError):
    """A malformed sweep spec; the message names the field."""


@dataclass
class Spec:
    path: str
    model: str
    design: str = "grid"
    samples: int | None = None
    seed: int = 0
    parameters: dict = field(default_factory=dict)  # name -> fixed value | list | {min, max, n, log}
    runs: list = field(default_factory=list)  # explicit extra runs (tables of values)
    stop_time: float | None = None
    start_time: float | None = None
    fmu: str | None = None  # an FMU file (relative to the spec) instead of building the model
    timeout_s: float = 60.0
    interface: str = "cs"
    output_interval: float | None = None
    backend: str = "auto"
    file: str | None = None
    outputs: list | None = None


def _err(path, fld, msg) -> SpecError:
    return SpecError(f"{path}: {fld}: {msg}")


def _is_num(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def parse_spec(data: dict, path: str = "<spec>") -> Spec:
    unknown = set(data) - TOP_KEYS
    if unknown:
        import difflib

        k = sorted(unknown)[0]
        close = difflib.get_close_matches(k, TOP_KEYS, n=1)
        raise _err(path, k, f"unknown field{' (did you mean ' + close[0] + '?)' if close else ''}; "
                            f"allowed: {', '.join(sorted(TOP_KEYS))}")
    if "fmu" in data and (not isinstance(data["fmu"], str) or not data["fmu"]):
        raise _err(path, "fmu", f"must be the path of an FMU file, got {data['fmu']!r}")
    if "model" not in data and "fmu" not in data:
        raise _err(path, "model", 'missing; add e.g. model = "LandingGear.Examples.DropTest" '
                                  '(or fmu = "path/to/Model.fmu")')
    if "model" in data and (not isinstance(data["model"], str) or not data["model"]):
        raise _err(path, "model", f"must be a model name string, got {data['model']!r}")
    design = data.get("design", "grid")
    if design not in DESIGNS:
        raise _err(path, "design", f"must be one of {', '.join(DESIGNS)}, got {design!r}")
    samples = data.get("samples")
    if design in ("random", "lhs"):
        if samples is None:
            raise _err(path, "samples", f"required for design = \"{design}\" (number of runs)")
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
            raise _err(path, "samples", f"must be a positive integer, got {samples!r}")
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise _err(path, "seed", f"must be an integer, got {seed!r}")
    params = data.get("parameters", {})
    if not isinstance(params, dict):
        raise _err(path, "parameters", "must be a table: [parameters] name = value | [values] | {min=, max=}")
    for name, val in params.items():
        fld = f"parameters.{name}"
        if isinstance(val, list):
            if not val:
                raise _err(path, fld, "an empty list; give at least one value")
            if any(isinstance(v, (list, dict)) for v in val):
                raise _err(path, fld, "list entries must be numbers, booleans or literal names")
        elif isinstance(val, dict):
            bad = set(val) - {"min", "max", "n", "log", "values"}
            if bad:
                raise _err(path, f"{fld}.{sorted(bad)[0]}", "unknown key; a range has min, max, and optionally n, log")
            if "values" in val:
                if not isinstance(val["values"], list) or not val["values"]:
                    raise _err(path, f"{fld}.values", "must be a non-empty list")
                continue
            for k in ("min", "max"):
                if k not in val:
                    raise _err(path, f"{fld}.{k}", "missing; a range is { min = a, max = b }")
                if not _is_num(val[k]):
                    raise _err(path, f"{fld}.{k}", f"must be a number, got {val[k]!r}")
            if not val["min"] < val["max"]:
                raise _err(path, fld, f"needs min < max, got min={val['min']}, max={val['max']}")
            if val.get("log") and val["min"] <= 0:
                raise _err(path, f"{fld}.log", "a log range needs min > 0")
            if "n" in val and (not isinstance(val["n"], int) or val["n"] < 1):
                raise _err(path, f"{fld}.n", f"must be a positive integer, got {val['n']!r}")
            if design == "grid" and "n" not in val:
                raise _err(path, fld, "a range in a grid design needs n (number of points), e.g. "
                                      "{ min = 0.08, max = 0.15, n = 5 }")
        elif not (_is_num(val) or isinstance(val, (str, bool))):
            raise _err(path, fld, f"must be a value, a list or a range table, got {val!r}")
    runs = data.get("runs", [])
    if not isinstance(runs, list) or any(not isinstance(r, dict) for r in runs):
        raise _err(path, "runs", "must be an array of tables: [[runs]] name = value ...")
    run = data.get("run", {})
    if not isinstance(run, dict):
        raise _err(path, "run", "must be a table [run] with stop_time, timeout_s, interface, ...")
    bad = set(run) - RUN_KEYS
    if bad:
        raise _err(path, f"run.{sorted(bad)[0]}", f"unknown key; allowed: {', '.join(sorted(RUN_KEYS))}")
    for k in ("stop_time", "timeout_s", "output_interval"):
        if k in run and (not _is_num(run[k]) or run[k] <= 0):
            raise _err(path, f"run.{k}", f"must be a positive number, got {run[k]!r}")
    if "start_time" in run:
        if not _is_num(run["start_time"]):
            raise _err(path, "run.start_time", f"must be a number, got {run['start_time']!r}")
        if "stop_time" in run and run["start_time"] >= run["stop_time"]:
            raise _err(path, "run.start_time", f"({run['start_time']!r}) must be before run.stop_time "
                                               f"({run['stop_time']!r})")
    if run.get("interface", "cs") not in ("cs", "me"):
        raise _err(path, "run.interface", f"must be cs or me, got {run['interface']!r}")
    if run.get("backend", "auto") not in ("auto", "fmu", "rumoca"):
        raise _err(path, "run.backend", f"must be auto, fmu or rumoca, got {run['backend']!r}")
    if design == "grid" and not params and not runs:
        raise _err(path, "parameters", "empty: nothing to sweep")
    outs = data.get("outputs")
    if outs is not None and (not isinstance(outs, list) or not all(isinstance(o, str) for o in outs)):
        raise _err(path, "outputs", "must be a list of output names")
    fmu = data.get("fmu")
    if fmu is not None and not Path(fmu).is_absolute() and path != "<spec>":
        fmu = str((Path(path).parent / fmu).resolve())
    return Spec(path, data.get("model", ""), design, samples, seed, dict(params), list(runs),
                run.get("stop_time"), run.get("start_time"), fmu, float(run.get("timeout_s", 60.0)),
                run.get("interface", "cs"), run.get("output_interval"), run.get("backend", "auto"),
                data.get("file"), outs)


def load_spec(path: str | Path) -> Spec:
    path = Path(path)
    if not path.exists():
        raise SpecError(f"{path}: no such file (see `landinggear sweep --help` for the format)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{path}: not valid TOML: {exc}") from exc
    return parse_spec(data, str(path))


def _range_values(r: dict, n: int):
    import numpy as np

    if "values" in r:
        return list(r["values"])
    if r.get("log"):
        return list(np.geomspace(r["min"], r["max"], n))
    return list(np.linspace(r["min"], r["max"], n))


def latin_hypercube(n: int, d: int, seed: int):
    """n points of a Latin hypercube in [0, 1)^d (McKay, Beckman and Conover 1979): each of the n
    equal strata of every axis holds one point, at a uniform random place in it, the strata paired
    across the axes by random permutations. The draws are made in the order of scipy's
    ``qmc.LatinHypercube(d, seed=seed).random(n)`` (scipy 1.17: the offsets, then one shuffle per
    axis), so a seed gives the designs it gave before, without importing scipy.stats (seconds)."""
    import numpy as np

    rng = np.random.default_rng(seed)
    offsets = rng.uniform(size=(n, d))
    strata = np.tile(np.arange(1, n + 1), (d, 1))
    for axis in range(d):
        rng.shuffle(strata[axis, :])
    return (strata.T - offsets) / n


def design(spec: Spec) -> list[dict]:
    """The list of runs: parameter dicts (values as the user wrote them; literals stay names)."""
    import numpy as np

    fixed = {k: v for k, v in spec.parameters.items() if not isinstance(v, (list, dict))}
    varying = {k: v for k, v in spec.parameters.items() if isinstance(v, (list, dict))}
    runs: list[dict] = []
    if spec.design == "grid":
        axes = []
        for k, v in varying.items():
            axes.append(v if isinstance(v, list) else _range_values(v, v.get("n", 0)))
        for combo in itertools.product(*axes) if axes else ([()] if fixed else []):
            runs.append({**fixed, **dict(zip(varying, combo))})
    else:
        n, d = spec.samples, len(varying)
        rng = np.random.default_rng(spec.seed)
        if spec.design == "lhs" and d:
            u = latin_hypercube(n, d, spec.seed)
        else:
            u = rng.random((n, d))
        for i in range(n):
            row = dict(fixed)
            for j, (k, v) in enumerate(varying.items()):
                x = float(u[i, j])
                if isinstance(v, list) or "values" in v:
                    vals = v if isinstance(v, list) else v["values"]
                    row[k] = vals[min(int(x * len(vals)), len(vals) - 1)]
                elif v.get("log"):
                    row[k] = float(math.exp(math.log(v["min"]) + x * (math.log(v["max"]) - math.log(v["min"]))))
                else:
                    row[k] = float(v["min"] + x * (v["max"] - v["min"]))
            runs.append(row)
    for extra in spec.runs:
        runs.append({**fixed, **extra})
    return [{k: (v.item() if hasattr(v, "item") else v) for k, v in r.items()} for r in runs]


def run_key(run_id: int, params: dict) -> str:
    return f"{run_id}:{json.dumps(params, sort_keys=True, default=str)}"


# ---------------------------------------------------------------- results table
class Results:
    """Rows appended as runs finish: a journal (fsync per row) and the table, rewritten atomically."""

    def __init__(self, out: Path, resume: bool, min_interval: float = 2.0):
        self.out = Path(out)
        self.journal = self.out.with_name(self.out.name + ".journal.jsonl")
        self.rows: list[dict] = []
        self.min_interval = min_interval
        self._last = 0.0
        self._cost = 0.0  # seconds the last rewrite of the table took
        if resume:
            self.rows = self._read_existing()
        else:
            for p in (self.out, self.journal):
                if p.exists():
                    p.unlink()
        self.out.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(self.journal, "a", encoding="utf-8")
        if resume and self.rows and not self.journal.stat().st_size:
            for r in self.rows:  # table without journal (e.g. copied): seed the journal
                self._fh.write(json.dumps(r, default=str) + "\n")
            self._fh.flush()

    def _read_existing(self) -> list[dict]:
        rows: dict[str, dict] = {}
        if self.out.exists():
            try:
                df = io.read_table(self.out)
                for r in df.to_dict("records"):
                    rows[r["key"]] = {k: v for k, v in r.items() if not _isnan(v)}
            except Exception:
                pass
        if self.journal.exists():
            with open(self.journal, encoding="utf-8") as fh:
                for line in fh:
                    try:
                        r = json.loads(line)
                    except json.JSONDecodeError:  # a line cut by a kill
                        continue
                    rows[r["key"]] = r
        return list(rows.values())

    @property
    def done(self) -> set[str]:
        return {r["key"] for r in self.rows}

    def add(self, row: dict) -> None:
        self.add_many([row])

    def add_many(self, rows: list[dict]) -> None:
        """Append rows to the journal (one write and fsync for all) and, at most every
        ``min_interval`` (or 50 times as long as the last rewrite took: rewriting the table takes at
        most 2 % of the client's time, which it shares with the runs on a small machine), rewrite
        the table; the journal has every row at once."""
        self.rows.extend(rows)
        self._fh.write("".join(json.dumps(row, default=str) + "\n" for row in rows))
        self._fh.flush()
        os.fsync(self._fh.fileno())
        if time.monotonic() - self._last >= max(self.min_interval, 50 * self._cost):
            self.flush()

    def frame(self):
        import pandas as pd

        df = pd.DataFrame(self.rows)
        if not len(df):
            return df
        df = df.sort_values("run_id").reset_index(drop=True)
        first = ["run_id", "status"]
        return df[first + [c for c in df.columns if c not in first]]

    def flush(self) -> None:
        t0 = time.monotonic()
        df = self.frame()
        if len(df):
            for c in df.columns:  # object columns: None for missing, strings if any value is one
                if df[c].dtype == object:
                    vals = [x for x in df[c] if x is not None and not _isnan(x)]
                    as_str = any(isinstance(x, str) for x in vals) and not all(isinstance(x, str) for x in vals)
                    df[c] = df[c].map(lambda x: None if x is None or _isnan(x)
                                      else (str(x) if as_str and not isinstance(x, str) else x)).astype(object)
            io.atomic_write_table(self.out, df)
        self._last = time.monotonic()
        self._cost = self._last - t0

    def close(self) -> None:
        self.flush()
        self._fh.close()


def _isnan(v) -> bool:
    return isinstance(v, float) and math.isnan(v)


# ---------------------------------------------------------------- the sweep
def _row(run_id: int, params: dict, res: dict, outputs: list[str]) -> dict:
    row = {"run_id": run_id, **params}
    final = res.get("final") or {}
    for o in outputs:
        col = o if o not in params else f"out.{o}"
        v = final.get(o)
        row[col] = float(v) if isinstance(v, (int, float)) else (None if v is None else v)
    for k in ("status", "error", "wall_seconds", "run_seconds", "cpu_seconds", "end_time", "worker", "peak_rss_mb"):
        row[k] = res.get(k)
    row["key"] = run_key(run_id, params)
    return row


# A local cluster's own background work, which takes CPU from the runs: idle, a 2-worker
# LocalCluster with dask's defaults uses about 12 % of a core (the workers' statistical profiler
# every 10 ms, event-loop health checks every 20 ms, the nannies' memory checks every 100 ms, the
# system monitors every 0.5 s), about 1.3 % with these (measured with psutil, bench/RESULTS.md).
# Only the dashboard's diagnostics use them; the memory limit is still enforced (checked every second).
QUIET_CLUSTER = {
    "distributed.worker.profile.enabled": False,
    "distributed.worker.profile.interval": "1s",
    "distributed.worker.profile.cycle": "10s",
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def make_client(scheduler: str | None, workers: int):
    import logging

    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="20s"), None
        except Exception as exc:
            raise HarnessError(f"cannot reach the Dask scheduler at {scheduler}: {exc}. Start one with "
                               f"`dask scheduler` and workers with `dask worker {scheduler}` (each worker needs "
                               f"the landinggear package and the FMU path)") from exc
    import dask

    # the sweep keeps two chunks in flight per worker itself: the scheduler hands both to the worker
    # at once (no round trip through the scheduler between chunks)
    with dask.config.set({"distributed.scheduler.worker-saturation": float("inf"), **QUIET_CLUSTER}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def chunk_size(remaining: int, workers: int, run_seconds: float | None) -> int:
    """Runs per Dask task: about CHUNK_SECONDS of run time (one run while nothing is measured yet),
    and at most half of each worker's share of what is left, so that the last tasks are small and
    the workers finish together."""
    if run_seconds is None:
        return 1
    by_time = int(CHUNK_SECONDS / max(run_seconds, 1e-6))
    share = math.ceil(remaining / (2 * max(workers, 1)))
    return max(1, min(MAX_CHUNK, by_time, share))


def _check_times(spec: Spec, fmu) -> None:
    """The spec's times against the FMU's default experiment (a start time after the stop time)."""
    start, stop = spec.start_time, spec.stop_time
    if fmu is not None:
        from fmpy import read_model_description

        exp = read_model_description(str(fmu), validate=False).defaultExperiment
        if start is None and exp is not None and exp.startTime is not None:
            start = float(exp.startTime)
        if stop is None and exp is not None and exp.stopTime is not None:
            stop = float(exp.stopTime)
    from .harness.model import check_experiment

    try:
        check_experiment(start, stop, spec.output_interval, spec.timeout_s,
                         label=lambda k: "run." + ("timeout_s" if k == "timeout" else k))
    except HarnessError as exc:
        raise SpecError(f"{spec.path}: {exc} (the FMU's default experiment fills in what the spec leaves out)"
                        if fmu is not None else f"{spec.path}: {exc}") from None


def _warm_workers(client, base: dict, blob_f) -> int:
    """Start every worker's run process and load the FMU in it (in parallel); the number of workers."""
    from .harness.isolate import warm

    addrs = list(client.scheduler_info().get("workers", {}))
    if base.get("backend") == "fmu":
        futs = [client.submit(warm, base, blob_f, workers=[a], allow_other_workers=False, pure=False,
                              key=f"lg-warm-{k}-{os.getpid()}-{time.time_ns()}") for k, a in enumerate(addrs)]
        for f in futs:
            try:
                f.result(timeout=120)
            except Exception:  # noqa: BLE001 -- a failure to load shows again, with its reason, in the runs
                pass
    return max(1, len(addrs))


class _Collector:
    """The finished chunks of a sweep: their rows into the results, the run times that size the
    next chunks (:func:`chunk_size`), the progress bar."""

    def __init__(self, todo: list, outputs: list, results: "Results", progress: bool, total: int) -> None:
        import threading
        from collections import deque

        self.params_of = {i: p for i, p, _ in todo}
        self.outputs, self.results = outputs, results
        self.recent: deque = deque(maxlen=64)  # seconds per run of the last runs
        self._lock = threading.Lock()  # recent: local workers size their chunks while rows are added
        self.nfail = 0
        self.bar = None
        if progress:
            from tqdm import tqdm

            self.bar = tqdm(total=total, initial=total - len(todo), unit="run", file=sys.stderr, dynamic_ncols=True)

    def run_seconds(self) -> float | None:
        import statistics

        with self._lock:
            times = list(self.recent)
        return statistics.median(times) if times else None

    def add(self, pairs: list) -> None:
        with self._lock:
            for _, res in pairs:
                if res.get("wall_seconds") is not None and res.get("status") != "failed":
                    self.recent.append(float(res["wall_seconds"]))
            if not self.recent and pairs:  # every run failed so far: size the chunks by their time anyway
                self.recent.extend(float(r.get("wall_seconds") or 0.0) for _, r in pairs)
        self.nfail += sum(res.get("status") == "failed" for _, res in pairs)
        self.results.add_many([_row(i, self.params_of[i], res, self.outputs) for i, res in pairs])
        if self.bar is not None:
            self.bar.update(len(pairs))
            self.bar.set_postfix(failed=self.nfail)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _dispatch(client, todo: list, base: dict, blob_f, nworkers: int, collect: _Collector) -> None:
    """Submit the runs to Dask in chunks (see chunk_size), two chunks in flight per worker; hand
    each chunk's results to ``collect`` as it finishes."""
    from collections import deque

    from dask.distributed import as_completed

    from .harness.isolate import run_chunk

    pending = deque(todo)
    inflight: dict = {}
    ac = as_completed()

    def submit_next():
        n = chunk_size(len(pending), nworkers, collect.run_seconds())
        chunk = [pending.popleft() for _ in range(min(n, len(pending)))]
        f = client.submit(run_chunk, base, [(i, values) for i, _, values in chunk], blob_f, pure=False,
                          key=f"lg-runs-{chunk[0][0]}-{os.getpid()}-{time.time_ns()}")
        inflight[f] = chunk
        ac.add(f)

    for _ in range(2 * nworkers):
        if pending:
            submit_next()
    for f in ac:
        chunk = inflight.pop(f)
        try:
            pairs = f.result()
        except Exception as exc:  # the worker itself died
            err = {"status": "failed", "error": f"worker error: {type(exc).__name__}: {exc}"}
            pairs = [(i, err) for i, _, _ in chunk]
        collect.add(pairs)
        if pending:
            submit_next()


def _dispatch_local(pool, todo: list, base: dict, collect: _Collector) -> None:
    """The runs on the local pool's threads (harness.localpool), in the same chunks as on Dask:
    each thread takes the next chunk when its last one is done."""
    import threading
    from collections import deque

    pending = deque(todo)
    lock = threading.Lock()

    def take():
        with lock:
            if not pending:
                return None
            n = min(chunk_size(len(pending), pool.size, collect.run_seconds()), len(pending))
            return [(i, values) for i, _, values in (pending.popleft() for _ in range(n))]

    pool.drain(base, take, collect.add)


def _structural_groups(info, path, todo: list, spec) -> list:
    """[(FMU, runs)]: the runs grouped by the FMU they need. A run that sets a structural
    parameter (a value built into the FMU's code) to another value runs on a variant FMU built
    with it (harness.structural, built once per combination before the sweep starts); the values
    left in each run are the ones set through FMI."""
    from .harness import structural

    if path is None or not info.structural:
        return [(path, todo)] if todo else []
    by_key: dict = {}
    groups: dict = {}
    for i, params, values in todo:
        key = tuple(sorted((n, repr(v)) for n, v in structural.wanted(info, values).items()))
        if key not in by_key:
            try:
                by_key[key] = structural.apply(info, path, values)[0]
            except HarnessError as exc:
                raise SpecError(f"{spec.path}: parameters: {exc}") from None
        rest = {n: v for n, v in values.items() if n not in info.structural}
        groups.setdefault(by_key[key], []).append((i, params, rest))
    return list(groups.items())


def cpu_snapshot() -> dict:
    """CPU seconds (user + system) so far of this process (the client, and a LocalCluster's
    scheduler) and of each descendant process by pid: {"client": s, pid: (kind, s)}, kind "run
    process" (harness.child) or "worker" (Dask). Empty without psutil."""
    try:
        import psutil
    except ImportError:  # pragma: no cover - psutil comes with distributed
        return {}
    snap: dict = {"client": time.process_time()}
    for p in psutil.Process().children(recursive=True):
        try:
            with p.oneshot():
                ct = p.cpu_times()
                kind = "run processes" if "landinggear.harness.child" in " ".join(p.cmdline()) else "workers"
        except psutil.Error:
            continue
        snap[p.pid] = (kind, ct.user + ct.system)
    return snap


def cpu_delta(before: dict, after: dict) -> dict:
    """CPU seconds spent between two snapshots by the client, the Dask workers and the run
    processes (a process that ended in between is not counted: its time is lost to psutil)."""
    if not before or not after:
        return {}
    out = {"client": after["client"] - before["client"], "workers": 0.0, "run processes": 0.0}
    for pid, (kind, secs) in ((k, v) for k, v in after.items() if k != "client"):
        prev = before.get(pid)
        out[kind] += secs - (prev[1] if prev and prev[0] == kind else 0.0)
    return out


def _run_groups(groups: list, base: dict, timing: dict, prepare, dispatch) -> None:
    """Each group's runs (one FMU per combination of structural values, harness.structural; most
    sweeps have one): ``prepare(gbase, blob)`` loads the FMU on the workers and returns what
    ``dispatch(prepared, gtodo)`` needs; the start-up, the run phase and its CPU time by process
    go into ``timing``."""
    import hashlib

    for gpath, gtodo in groups:
        t_start = time.perf_counter()
        blob = Path(gpath).read_bytes() if gpath is not None else None
        gbase = {**base, "fmu": str(gpath) if gpath else None,
                 "fmu_sha": hashlib.sha256(blob).hexdigest() if blob is not None else None}
        prepared = prepare(gbase, blob)
        t_submit = time.perf_counter()
        timing["startup_seconds"] += t_submit - t_start
        cpu0 = cpu_snapshot()
        dispatch(prepared, gtodo)
        timing["runs_seconds"] += time.perf_counter() - t_submit
        timing["runs"] += len(gtodo)
        for k, v in cpu_delta(cpu0, cpu_snapshot()).items():
            timing.setdefault("cpu_seconds", {}).setdefault(k, 0.0)
            timing["cpu_seconds"][k] += v


def _run_on_dask(scheduler: str | None, workers: int, groups: list, base: dict, collect: _Collector,
                 timing: dict) -> None:
    """On a Dask cluster (``scheduler``) or a LocalCluster of ``workers`` processes: the FMU is
    scattered to every worker, whose run process loads it."""
    client, cluster = make_client(scheduler, workers)
    try:
        client.wait_for_workers(1 if scheduler else workers, timeout=60)

        def prepare(gbase, blob):
            blob_f = client.scatter(blob, broadcast=True) if blob is not None else None
            return gbase, blob_f, _warm_workers(client, gbase, blob_f)

        def dispatch(prepared, gtodo):
            gbase, blob_f, nworkers = prepared
            _dispatch(client, gtodo, gbase, blob_f, nworkers, collect)
        _run_groups(groups, base, timing, prepare, dispatch)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _run_local(workers: int, groups: list, base: dict, collect: _Collector, timing: dict) -> None:
    """On ``workers`` threads of this process, each with its own run process (harness.localpool);
    the FMU is unpacked once into this machine's cache."""
    from .harness.isolate import local_fmu
    from .harness.localpool import LocalPool

    pool = LocalPool(workers)
    try:
        def prepare(gbase, blob):
            if blob is not None:
                gbase = {**gbase, "unzipdir": local_fmu(blob, gbase["fmu_sha"])}
            if gbase.get("backend") == "fmu":  # rumoca's runs have nothing to load first
                pool.warm(gbase)
            return gbase

        def dispatch(gbase, gtodo):
            _dispatch_local(pool, gtodo, gbase, collect)
        _run_groups(groups, base, timing, prepare, dispatch)
    finally:
        pool.close()


def sweep(spec: Spec | str | Path, out: str | Path = "results.parquet", scheduler: str | None = None,
          workers: int = 2, resume: bool = False, progress: bool = True, plot: bool = True,
          fmu: str | Path | None = None, overwrite: bool = True, executor: str = "local"):
    """Run the design of ``spec``; returns the results DataFrame (also written to ``out``).
    ``executor``: "local" (worker threads of this process, each with its run process:
    harness.localpool) or "dask" (a Dask LocalCluster); with ``scheduler`` the runs go to that
    Dask cluster."""
    from .run import model_info, pick_backend

    if executor not in EXECUTORS:
        raise HarnessError(f"executor {executor!r}: choose one of {', '.join(EXECUTORS)}")

    if not isinstance(spec, Spec):
        spec = load_spec(spec)
    out = Path(out)
    if not resume and not overwrite and out.exists():
        raise HarnessError(f"{out} exists: use --resume to continue that sweep, or --overwrite to start over")
    runs = design(spec)
    fmu = fmu or spec.fmu
    backend = "fmu" if fmu else pick_backend(spec.backend)
    info, path = model_info(spec.model, backend, fmu, spec.file)
    spec.model = info.model  # with an FMU file: the FMU's model name
    _check_times(spec, path)
    outputs = spec.outputs or info.outputs
    for o in outputs:
        if o not in info.variables:
            from .harness.model import unknown_name_message

            raise SpecError(f"{spec.path}: outputs: " + unknown_name_message(spec.model, o, info.outputs, "output"))
    settable = set(info.parameters) | set(info.inputs)
    named = [(f"parameters.{n}", n) for n in spec.parameters] + \
        [(f"runs[{j}].{n}", n) for j, r in enumerate(spec.runs) for n in r]
    for fld, n in named:
        if n not in settable:
            from .harness.model import unknown_name_message

            raise SpecError(f"{spec.path}: {fld}: " + unknown_name_message(spec.model, n, settable))
    tasks = []
    for i, params in enumerate(runs):
        try:
            values = info.resolve(params)
        except HarnessError as exc:
            raise SpecError(f"{spec.path}: parameters: {exc}") from None
        tasks.append((i, params, values))
    results = Results(out, resume)
    valid = {run_key(i, p) for i, p, _ in tasks}
    stale = [r for r in results.rows if r.get("key") not in valid]
    if stale:
        print(f"warning: {len(stale)} rows of {out} are not runs of this spec (the spec changed?); "
              f"they are dropped from the table", file=sys.stderr)
        results.rows = [r for r in results.rows if r.get("key") in valid]
    done = results.done
    todo = [t for t in tasks if run_key(t[0], t[1]) not in done]
    groups = _structural_groups(info, path, todo, spec)
    base = {"backend": "fmu" if path is not None else "rumoca", "fmu": str(path) if path else None,
            "fmu_sha": None, "model": spec.model, "stop_time": spec.stop_time, "start_time": spec.start_time,
            "interface": spec.interface, "output_interval": spec.output_interval, "outputs": outputs,
            "timeout_s": spec.timeout_s}
    if progress:
        print(f"sweep {spec.model}: {len(tasks)} runs ({spec.design}), {len(tasks) - len(todo)} already done, "
              f"{len(todo)} to run on {scheduler or f'{workers} local workers ({executor})'} -> {out}", file=sys.stderr)
    timing = {"runs": 0, "runs_seconds": 0.0, "startup_seconds": 0.0}
    collect = _Collector(todo, outputs, results, progress, len(tasks))
    try:
        if todo and (scheduler or executor == "dask"):
            _run_on_dask(scheduler, workers, groups, base, collect, timing)
        elif todo:
            _run_local(workers, groups, base, collect, timing)
    finally:
        collect.close()
        results.close()
    df = results.frame()
    df.attrs["timing"] = timing  # wall time from the first submission to the last result
    if plot and len(df):
        from .plot import plot_sweep

        varying = [k for k, v in spec.parameters.items() if isinstance(v, (list, dict))]
        try:
            plot_sweep(df, varying, outputs, out.with_suffix(".png"), title=spec.model)
        except Exception as exc:  # a plot must never lose a sweep
            print(f"warning: summary plot failed: {exc}", file=sys.stderr)
    return df


EPILOG = """Example spec (sweep.toml):
  model = "LandingGear.Examples.AntiSkidLanding"   # or: fmu = "Other.fmu" (any FMI 2.0 FMU)
  design = "grid"            # grid | random | lhs
  samples = 100              # for random and lhs
  seed = 1
  [parameters]
  aircraftMass = [13500, 17400, 30000]         # a list: grid values (random/lhs: picked uniformly)
  runway = ["dry", "wet"]                      # enumeration literals by name
  slipSetpoint = { min = 0.08, max = 0.15 }    # a range for random/lhs (grid: add n = 5; log = true)
  supplyPressure = 2.07e7                      # a single value: fixed
  [[runs]]                                     # extra explicit runs, appended to the design
  aircraftMass = 20000
  [run]
  stop_time = 40           # > 0; start_time (default: the FMU's, else 0) must be before it
  timeout_s = 60           # per run; a run that takes longer is killed and recorded as failed
  interface = "cs"         # cs | me

Examples:
  landinggear sweep sweep.toml --out results.parquet --workers 4
  landinggear sweep sweep.toml --out results.parquet --resume         # after an interruption
  landinggear sweep sweep.toml --scheduler tcp://scheduler-host:8786         # an existing Dask cluster"""


def register(sub) -> None:
    p = sub.add_parser("sweep", help="run a design of experiments over parameters (local workers or Dask)",
                       description="Run a grid, random or Latin-hypercube design over a model's parameters "
                                   "on local workers or Dask, each run isolated in a child process with a timeout; one row per "
                                   "run appended to OUT as runs finish; a summary plot OUT.png.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="the sweep spec (TOML), see below")
    p.add_argument("--out", default="results.parquet", help="results table, .parquet or .csv (default results.parquet)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS", help="an existing Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, default=2, help="local workers, one run process each (default 2)")
    p.add_argument("--executor", choices=EXECUTORS, default="local",
                   help="local workers: threads of this process (local, the default) or a Dask LocalCluster "
                        "(dask); --scheduler sends the runs to that Dask cluster")
    p.add_argument("--resume", action="store_true", help="continue a sweep: rerun nothing already in OUT")
    p.add_argument("--overwrite", action="store_true", help="start over even if OUT exists")
    p.add_argument("--fmu", default=None, help="use this FMU file instead of building the model")
    p.add_argument("--no-plot", action="store_true", help="skip the summary plot")
    from .build import add_fmi_option
    add_fmi_option(p, "sweep")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        if getattr(args, "fmi", None):
            from .build import BuildError, use_fmi
            try:
                use_fmi(args.fmi)
            except BuildError as exc:
                raise HarnessError(str(exc)) from exc
        df = sweep(args.spec, args.out, args.scheduler, args.workers, args.resume, plot=not args.no_plot,
                   fmu=args.fmu, overwrite=args.overwrite, executor=args.executor)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    counts = df["status"].value_counts().to_dict() if len(df) else {}
    print(f"{len(df)} runs: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + f" -> {args.out}")
    failed = df[df["status"] == "failed"] if len(df) else df
    for _, r in failed.head(10).iterrows():
        print(f"  run {int(r['run_id'])} failed: {r['error']}")
    if len(failed) > 10:
        print(f"  ... and {len(failed) - 10} more (see the error column of {args.out})")
    return 0
