"""`landinggear conform`: every model with an experiment annotation, run three ways and compared.

For each model of ``LandingGear.Examples`` and ``LandingGear.Tests`` (or those under PREFIX) that
has an experiment annotation, the FMU is built and run in Co-Simulation and in Model Exchange with
fmpy, and the model is run with rumoca's simulator. Every output and every state is compared
between each pair of backends over the whole horizon and at the final time:

- the results are interpolated onto one grid (the experiment's output interval, 0 to the earliest
  end time of the pair);
- at each grid point the difference is measured against the band the other result spans within
  ``time_tol`` of that point (one output interval by default): an event that one backend places a
  little later than the other is not a difference, a different value is;
- a difference counts against ``rtol * range + atol``, where ``range`` is the span of the signal
  over the horizon, at least 1e-2 of its peak magnitude (for a signal that hardly moves: 2e-5 of
  its value, ten times a solver tolerance of 1e-6); the table gives the worst ratio, 1.0 is the limit.

A model disagrees when a ratio exceeds 1, when one backend fails and another does not, or when the
runs end at different times. A disagreement fails the command unless the model is listed in
``data/conform_explained.toml`` with the backend that is wrong and the test that shows with a
closed form which side is right. A model every backend rejects (an invalid parameter caught at
initialisation, as the ``Bad*`` test models do on purpose) agrees.

Each model runs in its own process with a timeout, so a build that fails, a crashing FMU or a hang
is recorded for that model and the others go on. The comparison uses only the public interfaces
(fmpy on the FMU, :func:`landinggear.simulate.simulate`), never the solvers' internals.

Python API: ``conform(prefix=None, jobs=1) -> Report``; ``compare_signals(ta, a, tb, b, grid)``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import library

BACKENDS = ("fmu-cs", "fmu-me", "rumoca")
NOT_APPLICABLE = "n/a"  # rumoca 0.10.2 cannot drive a model's top-level inputs
PAIRS = (("fmu-cs", "fmu-me"), ("fmu-cs", "rumoca"), ("fmu-me", "rumoca"))
PACKAGES = ("LandingGear.Examples", "LandingGear.Tests")
EXPLAINED_FILE = Path(__file__).resolve().parent / "data" / "conform_explained.toml"
DEFAULT_FMU_DIR = library.REPO_ROOT / "build" / "conform" / "fmus"
DEFAULT_TOLERANCE = 1e-6  # solver tolerance of a model whose experiment annotation gives none
MAX_GRID = 20001
INSTANT = 1e-9  # relative: output rows this close in time are one instant (an event's rows before and after)


@dataclass
class Limits:
    """What counts as a disagreement (see the module docstring)."""

    rtol: float = 2e-3
    atol: float = 1e-9
    floor: float = 1e-2  # the range of a signal that hardly moves is taken as this share of its peak
    time_tol: float | None = None  # [s]; default: one output interval
    end_time_tol: float = 1e-3  # relative to the stop time, for runs that end early (terminate())


# ---------------------------------------------------------------------------------- selection
def conform_models(prefix: str | None = None) -> list[str]:
    """Models with an experiment annotation in Examples and Tests (or under ``prefix``)."""
    if prefix:
        names = library.models(prefix)
    else:
        names = [m for p in PACKAGES for m in library.models(p)]
    return [m for m in names if library.experiment(m).get("StopTime")]


def run_settings(model: str, tolerance: float | None = None) -> dict:
    """Stop time, output interval and solver tolerance of ``model`` (from its experiment)."""
    exp = library.experiment(model)
    stop = float(exp.get("StopTime", 1.0))
    interval = float(exp.get("Interval", stop / 500.0))
    if stop / interval > MAX_GRID - 1:
        interval = stop / (MAX_GRID - 1)
    tol = tolerance if tolerance is not None else float(exp.get("Tolerance", DEFAULT_TOLERANCE))
    return {"stop_time": stop, "interval": interval, "tolerance": tol}


# ---------------------------------------------------------------------------------- comparison
def _sample(t: np.ndarray, v: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """``v(t)`` on ``grid``; at a repeated time (an event) the value after the event is taken."""
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    keep = np.ones(len(t), bool)
    keep[:-1] = t[1:] > t[:-1]  # of equal times keep the last
    return np.interp(grid, t[keep], v[keep])


def _end_at(t, end: float) -> np.ndarray:
    """The output times of a run that ended at ``t[-1]``, within the end-time tolerance of the
    common end ``end``, with its final point (and the points at that instant) moved to ``end``:
    "at the final time" is each run's own final value. Interpolated 4 us before a run's end,
    a Boolean that turns true at a terminate() event read 0.998 (PilotBrakingLanding.stopped).
    Rows within ``INSTANT`` (relative) of the last are that instant: rumoca 0.10.2's simulator writes
    the rows before and after a terminating event 1.3e-13 s apart (AntiSkidLandingBondGraph at
    7.4076576 s), and only its row before the event was left in place: stopped = 0 against 1."""
    t = np.array(t, float)
    last = t[-1]
    if last > end:
        at_last = t >= last - INSTANT * max(1.0, abs(last))
        before = t[~at_last]
        if len(before) == 0 or before[-1] < end:
            t[at_last] = end
    return t


def _band(x: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Running minimum and maximum of ``x`` over the ``k`` neighbours on each side."""
    if k <= 0:
        return x, x
    padded = np.pad(x, k, mode="edge")
    win = np.lib.stride_tricks.sliding_window_view(padded, 2 * k + 1)
    return win.min(axis=1), win.max(axis=1)


@dataclass
class SignalDiff:
    name: str
    ratio: float  # worst |difference| / allowed over the horizon
    at: float  # time of the worst difference
    abs_diff: float
    allowed: float
    final_ratio: float  # at the final time
    final_a: float
    final_b: float


def compare_signals(name: str, ta, a, tb, b, grid: np.ndarray, k: int, limits: Limits) -> SignalDiff:
    """How far two results of one signal are apart on ``grid`` (tube of ``k`` points in time)."""
    sa, sb = _sample(ta, a, grid), _sample(tb, b, grid)
    both = np.concatenate([sa, sb])
    finite = both[np.isfinite(both)]
    span = float(finite.max() - finite.min()) if len(finite) else 0.0
    peak = float(np.abs(finite).max()) if len(finite) else 0.0
    allowed = limits.rtol * max(span, limits.floor * peak) + limits.atol
    lo_b, hi_b = _band(sb, k)
    lo_a, hi_a = _band(sa, k)
    d_ab = np.maximum.reduce([lo_b - sa, sa - hi_b, np.zeros_like(sa)])
    d_ba = np.maximum.reduce([lo_a - sb, sb - hi_a, np.zeros_like(sb)])
    d = np.maximum(d_ab, d_ba)
    d[~(np.isfinite(sa) & np.isfinite(sb))] = np.inf  # a NaN on one side only is a difference
    d[np.isnan(sa) & np.isnan(sb)] = 0.0
    i = int(np.argmax(d))
    fa, fb = float(sa[-1]), float(sb[-1])
    final = abs(fa - fb) if math.isfinite(fa) and math.isfinite(fb) else (0.0 if fa == fb else math.inf)
    return SignalDiff(name, float(d[i] / allowed), float(grid[i]), float(d[i]), allowed,
                      float(final / allowed), fa, fb)


@dataclass
class PairResult:
    a: str
    b: str
    verdict: str  # agree | differ | status | skipped
    worst: SignalDiff | None = None
    worst_final: SignalDiff | None = None
    compared: int = 0
    missing: list[str] = field(default_factory=list)
    note: str = ""
    ratios: dict = field(default_factory=dict)  # signal -> [horizon ratio, final-time ratio]


def common_grid(end: float, dt: float) -> np.ndarray:
    """The output grid 0, dt, 2 dt, ... up to ``end`` (and ``end`` itself: a run that terminate()s
    between two output points), where every backend has its own output points."""
    n = int(math.floor(end / dt + 1e-9)) + 1
    if n > MAX_GRID:
        return np.linspace(0.0, end, MAX_GRID)
    grid = np.arange(n) * dt
    return grid if end - grid[-1] <= 1e-9 * max(1.0, end) else np.append(grid, end)


def compare_pair(ra: dict, rb: dict, names: list[str], settings: dict, limits: Limits) -> PairResult:
    """Compare two backend results (dicts of :func:`_run_backend`) over ``names``."""
    a, b = ra["backend"], rb["backend"]
    if NOT_APPLICABLE in (ra["status"], rb["status"]):
        return PairResult(a, b, "skipped", note="not applicable")
    ok_a, ok_b = ra["status"] in ("ok", "terminated"), rb["status"] in ("ok", "terminated")
    if not ok_a or not ok_b:
        if not ok_a and not ok_b:
            return PairResult(a, b, "skipped", note="both failed")
        bad = a if not ok_a else b
        return PairResult(a, b, "status", note=f"{bad} {(ra if not ok_a else rb)['status']}")
    end = min(ra["end_time"], rb["end_time"])
    res = PairResult(a, b, "agree")
    stop = settings["stop_time"]
    if abs(ra["end_time"] - rb["end_time"]) > limits.end_time_tol * stop:
        res.verdict = "status"
        res.note = f"end times {ra['end_time']:.6g} s ({a}) and {rb['end_time']:.6g} s ({b})"
    grid = common_grid(end, settings["interval"])
    dt = settings["interval"]
    step = grid[1] - grid[0] if len(grid) > 1 else dt
    time_tol = limits.time_tol if limits.time_tol is not None else dt
    k = max(0, int(math.ceil(time_tol / step - 1e-9)))
    ta, tb = ra["time"], rb["time"]
    if res.verdict == "agree":  # end times within the tolerance: compare the final values at the end
        ta, tb = _end_at(ta, end), _end_at(tb, end)
    for name in names:
        if name not in ra["values"] or name not in rb["values"]:
            res.missing.append(name)
            continue
        d = compare_signals(name, ta, ra["values"][name], tb, rb["values"][name], grid, k, limits)
        res.compared += 1
        res.ratios[name] = [d.ratio, d.final_ratio]
        if res.worst is None or d.ratio > res.worst.ratio:
            res.worst = d
        if res.worst_final is None or d.final_ratio > res.worst_final.final_ratio:
            res.worst_final = d
    if res.verdict == "agree" and res.worst is not None and max(res.worst.ratio, res.worst_final.final_ratio) > 1.0:
        res.verdict = "differ"
    return res


# ---------------------------------------------------------------------------------- explained
@dataclass
class Explained:
    model: str
    wrong: str  # the backend the closed-form test shows wrong; "fmu": the FMU export refuses the model;
    # "fmu-cs, fmu-me": both FMU interfaces
    test: str  # tests/file.py::test_name
    reason: str

    @property
    def wrongs(self) -> list[str]:
        return [w.strip() for w in self.wrong.split(",")]


def load_explained(path: Path = EXPLAINED_FILE) -> dict[str, Explained]:
    """The explained disagreements; each must name its backend and an existing test."""
    if not Path(path).exists():
        return {}
    data = tomllib.loads(Path(path).read_text())
    out = {}
    for entry in data.get("explained", []):
        wrong = entry["wrong"]
        e = Explained(entry["model"], ", ".join(wrong) if isinstance(wrong, list) else wrong, entry["test"],
                      entry.get("reason", ""))
        if not set(e.wrongs) <= {*BACKENDS, "fmu"}:
            raise ValueError(f"{path}: {e.model}: wrong = '{e.wrong}' is not one of {', '.join(BACKENDS)} or fmu")
        file, _, func = e.test.partition("::")
        test_file = library.REPO_ROOT / file
        if not func or not test_file.exists() or f"def {func}(" not in test_file.read_text():
            raise ValueError(f"{path}: {e.model}: test '{e.test}' does not exist (file::function)")
        out[e.model] = e
    return out


# ---------------------------------------------------------------------------------- model verdict
@dataclass
class ModelResult:
    model: str
    verdict: str = "agree"  # agree | rejected | explained | disagree | error
    settings: dict = field(default_factory=dict)
    runs: dict = field(default_factory=dict)  # backend -> {status, error, end_time, wall}
    pairs: list[PairResult] = field(default_factory=list)
    error: str = ""
    explained: Explained | None = None
    wall: float = 0.0
    reference: object = None  # references.ModelCheck of the CS run, when checked


def judge(model: str, runs: dict[str, dict], names: list[str], settings: dict, limits: Limits,
          explained: dict[str, Explained]) -> ModelResult:
    res = ModelResult(model, settings=settings,
                      runs={b: {k: r.get(k) for k in ("status", "error", "end_time", "wall")} for b, r in runs.items()})
    if "build" in runs:
        res.verdict, res.error = "error", runs["build"]["error"]
        e = explained.get(model)
        if e is not None and "fmu" in e.wrongs:
            res.verdict, res.explained = "explained", e
    elif all(runs[b]["status"] not in ("ok", "terminated") for b in BACKENDS if runs[b]["status"] != NOT_APPLICABLE):
        res.verdict = "rejected"
    else:
        res.pairs = [compare_pair(runs[a], runs[b], names, settings, limits) for a, b in PAIRS]
        bad = [p for p in res.pairs if p.verdict in ("differ", "status")]
        if bad:
            res.verdict = "disagree"
            e = explained.get(model)
            if e is not None and all(set(e.wrongs) & {p.a, p.b} for p in bad):
                res.verdict, res.explained = "explained", e
    return res


# ---------------------------------------------------------------------------------- running
def _run_backend(backend: str, model: str, fmu: Path | None, settings: dict, names: list[str],
                 timeout: float, inputs: list[str] | None = None) -> dict:
    """One run; returns {backend, status, error, end_time, time, values, wall}. Never raises.
    A model with top-level inputs runs as FMU with the inputs at their start values; rumoca's
    simulator (0.10.2) takes no inputs, so its run is not applicable."""
    t0 = time.perf_counter()
    out = {"backend": backend, "status": "failed", "error": None, "end_time": None, "time": None, "values": {}}
    try:
        if backend == "rumoca" and inputs:
            out.update(status=NOT_APPLICABLE, error=f"top-level inputs ({', '.join(inputs)}): rumoca's "
                                                    "simulator takes none; CS and ME compared with them at their start values")
        elif backend == "rumoca":
            from .simulate import SimulationFailed, simulate

            try:
                tr = simulate(model, stop_time=settings["stop_time"], dt=settings["interval"],
                              rtol=settings["tolerance"], atol=settings["tolerance"])  # as fmpy's CVODE
            except (SimulationFailed, library.LibraryError) as exc:
                out["error"] = str(exc)
            else:
                out.update(status="terminated" if tr.termination else "ok", time=tr.time,
                           end_time=float(tr.time[-1]),
                           values={n: np.asarray(tr.values[n], float) for n in names if n in tr.values})
        else:
            from .harness.backends import run_fmu

            r = run_fmu(fmu, model, {}, stop_time=settings["stop_time"], interface=backend[4:],
                        output_interval=settings["interval"], outputs=[], record=names, timeout=timeout,
                        relative_tolerance=settings["tolerance"])
            out.update(status=r.status, error=r.error, end_time=r.end_time, time=r.time,
                       values={n: np.asarray(v, float) for n, v in r.values.items()})
    except Exception as exc:  # noqa: BLE001 -- anything unexpected is this run's failure
        out["error"] = f"{type(exc).__name__}: {exc}"
    out["wall"] = time.perf_counter() - t0
    return out


def compared_names(fmu: Path) -> tuple[list[str], list[str]]:
    """Every output and every state of the FMU (numeric variables only), and its inputs."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu), validate=False)
    states = [d.variable.derivative.name for d in md.derivatives if d.variable.derivative is not None]
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Integer", "Boolean", "Enumeration")]
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    return list(dict.fromkeys(outs + states)), inputs


def _save(path: Path, run: dict) -> None:
    meta = {k: run[k] for k in ("backend", "status", "error", "end_time", "wall")}
    arrays = {}
    if run.get("time") is not None:
        arrays["__time__"] = np.asarray(run["time"], float)
        arrays.update({f"v:{n}": v for n, v in run["values"].items()})
    np.savez(path.with_suffix(".npz"), **arrays)
    path.with_suffix(".json").write_text(json.dumps(meta))


def _load(path: Path) -> dict | None:
    if not path.with_suffix(".json").exists():
        return None
    run = json.loads(path.with_suffix(".json").read_text())
    with np.load(path.with_suffix(".npz")) as z:
        run["time"] = z["__time__"] if "__time__" in z else None
        run["values"] = {k[2:]: z[k] for k in z.files if k.startswith("v:")}
    return run


def worker(model: str, fmu_dir: Path, result_dir: Path, tolerance: float | None, timeout: float,
           backends: tuple[str, ...] = BACKENDS) -> int:
    """The per-model child: build, run the backends, save each result as soon as it ends."""
    from .build import build_fmu

    settings = run_settings(model, tolerance)
    (result_dir / "settings.json").write_text(json.dumps(settings))
    try:
        fmu = build_fmu(model, out_dir=fmu_dir, compiler="rumoca")
    except Exception as exc:  # noqa: BLE001 -- a failing build is this model's result
        (result_dir / "build.json").write_text(json.dumps({"error": f"build failed: {exc}"}))
        return 0
    names, inputs = compared_names(fmu)
    (result_dir / "names.json").write_text(json.dumps(names))
    for backend in backends:
        (result_dir / f"{backend}.started").write_text("")
        _save(result_dir / backend, _run_backend(backend, model, fmu, settings, names, timeout, inputs))
    return 0


def run_backends(model: str, fmu_dir: Path, tolerance: float | None, timeout: float,
                 backends: tuple[str, ...] = BACKENDS) -> tuple[dict, dict, list[str]]:
    """Build ``model`` and run it on ``backends`` in a child process (killed after 3 * timeout);
    returns (settings, runs, names): ``runs`` maps each backend to its result, or has ``build``."""
    with tempfile.TemporaryDirectory(prefix="lg-conform-") as tmp:
        tmp = Path(tmp)
        cmd = [sys.executable, "-m", "landinggear.conform", "--worker", model, str(fmu_dir), str(tmp),
               repr(tolerance), repr(timeout), ",".join(backends)]
        env = {**os.environ, "OMP_NUM_THREADS": "1"}
        why = None
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=3 * timeout + 60, env=env)
            if proc.returncode != 0:
                tail = " | ".join(proc.stderr.strip().splitlines()[-3:])
                why = f"crashed (exit {proc.returncode}){': ' + tail if tail else ''}"
        except subprocess.TimeoutExpired:
            why = f"timeout after {3 * timeout + 60:g} s"
        settings = (json.loads((tmp / "settings.json").read_text()) if (tmp / "settings.json").exists()
                    else run_settings(model, tolerance))
        runs: dict[str, dict] = {}
        if (tmp / "build.json").exists():
            runs["build"] = json.loads((tmp / "build.json").read_text())
        elif not (tmp / "names.json").exists():
            runs["build"] = {"error": f"the build {why or 'gave no result'}"}
        else:
            for backend in backends:
                r = _load(tmp / backend)
                if r is None:
                    status = "crashed" if (tmp / f"{backend}.started").exists() and why else "not run"
                    r = {"backend": backend, "status": status, "error": why, "end_time": None, "time": None,
                         "values": {}, "wall": None}
                runs[backend] = r
        names = json.loads((tmp / "names.json").read_text()) if (tmp / "names.json").exists() else []
    return settings, runs, names


def run_model(model: str, fmu_dir: Path, tolerance: float | None, timeout: float, limits: Limits,
              explained: dict[str, Explained], references: bool | str = False) -> ModelResult:
    """Run ``model`` on every backend and judge its results; with ``references``, the CS run is also
    compared with the model's stored reference trajectory (:mod:`landinggear.references`), or with
    ``references="record"`` the reference is written from it."""
    t0 = time.perf_counter()
    settings, runs, names = run_backends(model, fmu_dir, tolerance, timeout)
    try:
        res = judge(model, runs, names, settings, limits, explained)
    except Exception as exc:  # noqa: BLE001 -- a comparison that fails is this model's error
        res = ModelResult(model, "error", settings=settings, error=f"comparison failed: {type(exc).__name__}: {exc}")
    if references and tolerance is None:
        from . import references as refs

        cs = runs.get("fmu-cs") or {"status": "build failed", "error": runs.get("build", {}).get("error"),
                                    "end_time": None, "time": None, "values": {}}
        if references == "record":
            refs.write(model, cs, settings)
        res.reference = refs.check_run(model, cs, settings)
    res.wall = time.perf_counter() - t0
    return res


@dataclass
class Report:
    results: list[ModelResult]
    limits: Limits
    seconds: float
    unused: list[str] = field(default_factory=list)  # explained entries whose model now agrees

    def count(self, verdict: str) -> int:
        return sum(r.verdict == verdict for r in self.results)

    @property
    def failed(self) -> bool:
        return any(r.verdict in ("disagree", "error") for r in self.results) or bool(self.reference_failures)

    @property
    def reference_failures(self) -> list:
        """Reference checks that fail: a difference or an error (a model without a reference is listed
        in the report, and fails nothing: `--references update MODEL` writes it)."""
        return [r.reference for r in self.results if r.reference is not None
                and r.reference.verdict in ("differ", "error")]

    def unused_explanations(self, explained: dict[str, Explained]) -> list[str]:
        """Entries of the explained file whose model ran here and no longer disagrees (to prune)."""
        ran = {r.model: r for r in self.results}
        return sorted(m for m in explained if m in ran and ran[m].verdict not in ("explained",))


def conform(prefix: str | None = None, jobs: int = 1, fmu_dir: Path | str = DEFAULT_FMU_DIR,
            tolerance: float | None = None, timeout: float = 300.0, limits: Limits | None = None,
            models: list[str] | None = None, explained_file: Path = EXPLAINED_FILE, progress=None,
            references: bool | str = False) -> Report:
    """Run and compare every selected model (see the module docstring); with ``references`` each CS
    run is also checked against its stored reference trajectory."""
    limits = limits or Limits()
    explained = load_explained(explained_file)
    models = models if models is not None else conform_models(prefix)
    fmu_dir = Path(fmu_dir)
    fmu_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()

    def one(m):
        r = run_model(m, fmu_dir, tolerance, timeout, limits, explained, references)
        if progress:
            progress(r)
        return r

    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        results = list(pool.map(one, models))
    report = Report(results, limits, time.perf_counter() - t0)
    report.unused = report.unused_explanations(explained)
    return report


# ---------------------------------------------------------------------------------- output
def _short(model: str) -> str:
    return model.removeprefix("LandingGear.")


def _cell(p: PairResult) -> str:
    if p.verdict == "skipped":
        return "n/a" if p.note == "not applicable" else "–"
    if p.verdict == "status":
        return f"**{p.note}**"
    w = p.worst
    if w is None:
        return "no signals"
    text = f"{w.ratio:.2g} `{w.name}` @{w.at:.4g}"
    return f"**{text}**" if p.verdict == "differ" else text


def _final_cell(r: ModelResult) -> str:
    finals = [p.worst_final for p in r.pairs if p.worst_final is not None]
    if not finals:
        return "–"
    w = max(finals, key=lambda d: d.final_ratio)
    text = f"{w.final_ratio:.2g} `{w.name}`"
    return f"**{text}**" if w.final_ratio > 1 else text


VERDICT_TEXT = {"agree": "agree", "rejected": "rejected by all", "explained": "explained",
                "disagree": "**DISAGREE**", "error": "**ERROR**"}


def worst_rows(report: Report, top: int = 15) -> list[tuple]:
    """The largest differences: per model its worst pair (over the horizon or at the final time,
    whichever ratio is larger; a failed run, build or different end time counts as infinite), the
    disagreements and errors first (all of them), then the ``top`` largest others; rows (model result, pair or None,
    SignalDiff or None, ratio, note)."""
    rows = []
    for r in report.results:
        if r.error:  # a build (or comparison) that failed: no pair to compare
            rows.append((r, None, None, math.inf, r.error.splitlines()[0][:160]))
        for p in r.pairs:
            if p.verdict == "status":
                rows.append((r, p, None, math.inf, p.note))
            elif p.worst is not None:
                d = max((p.worst, p.worst_final), key=lambda x: max(x.ratio, x.final_ratio))
                rows.append((r, p, d, max(d.ratio, d.final_ratio), ""))
    best: dict[str, tuple] = {}
    for row in rows:  # one row per model: its worst pair
        m = row[0].model
        if m not in best or row[3] > best[m][3]:
            best[m] = row
    ordered = sorted(best.values(), key=lambda row: (row[0].verdict not in ("disagree", "error"), -row[3]))
    failing = sum(row[0].verdict in ("disagree", "error") for row in ordered)
    return ordered[:failing + top]


def _worst_table(report: Report, top: int = 15) -> list[str]:
    rows = worst_rows(report, top)
    if not rows:
        return []
    lines = [f"Worst differences (every disagreement and error first, then the {top} others farthest apart; each "
             "model by its worst pair of backends; ratio = |difference| / allowed, 1 is the limit; `final`: at "
             "the final time):", "",
             "| model | result | pair | ratio | signal | at [s] | difference | allowed |",
             "|---|---|---|---|---|---|---|---|"]
    for r, p, d, ratio, note in rows:
        pair = f"{p.a.removeprefix('fmu-')}–{p.b.removeprefix('fmu-')}" if p else "–"
        if d is None:
            lines.append(f"| {_short(r.model)} | {VERDICT_TEXT[r.verdict]} | {pair} | – | {note} | | | |")
            continue
        final = d.final_ratio >= d.ratio
        at = "final" if final else f"{d.at:.4g}"
        diff = abs(d.final_a - d.final_b) if final else d.abs_diff
        text = f"{ratio:.3g}"
        lines.append(f"| {_short(r.model)} | {VERDICT_TEXT[r.verdict]} | {pair} | {f'**{text}**' if ratio > 1 else text} "
                     f"| `{d.name}` | {at} | {diff:.3g} | {d.allowed:.3g} |")
    return lines + [""]


def markdown(report: Report) -> str:
    lim = report.limits
    lines = [
        f"{len(report.results)} models: {report.count('agree')} agree, {report.count('rejected')} rejected by every "
        f"backend (invalid parameters on purpose), {report.count('explained')} explained, "
        f"{report.count('disagree')} disagree, {report.count('error')} errors ({report.seconds:.0f} s).",
        "",
        *_worst_table(report),
        "Every model:",
        "",
        f"Cells: worst difference over the horizon / (rtol * range + atol), rtol = {lim.rtol:g}, atol = {lim.atol:g}, "
        f"time tube {'one output interval' if lim.time_tol is None else f'{lim.time_tol:g} s'}; the signal and "
        "the time [s] of the worst point. Final: the worst ratio at the final time. Above 1 (bold) is a difference. "
        "n/a: the model has top-level inputs (a co-simulation part), which rumoca's simulator does not take.",
        "",
        "| model | result | CS–ME | CS–rumoca | ME–rumoca | final | wall [s] |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in report.results:
        if r.error:
            cells = [f"{r.error.splitlines()[0][:120]}", "", ""]
        elif r.verdict == "rejected":
            msg = next((x["error"] for x in r.runs.values() if x.get("error")), "") or ""
            cells = [f"every backend: {msg.splitlines()[0][:100] if msg else 'failed'}", "", ""]
        else:
            cells = [_cell(p) for p in r.pairs]
        final = _final_cell(r) if r.pairs else "–"
        lines.append(f"| {_short(r.model)} | {VERDICT_TEXT[r.verdict]} | {' | '.join(cells)} | {final} | {r.wall:.1f} |")
    notes = []
    for r in report.results:
        if r.explained is not None:
            notes.append(f"- {_short(r.model)}: {r.explained.wrong} is wrong, shown by `{r.explained.test}`: "
                         f"{r.explained.reason}")
        if r.verdict in ("disagree", "explained"):
            for b, run in r.runs.items():
                if run.get("error") and run.get("status") not in ("ok", "terminated"):
                    notes.append(f"- {_short(r.model)} {b}: {run['status']}: {str(run['error']).splitlines()[0][:300]}")
    if report.unused:
        notes.append(f"- listed in {EXPLAINED_FILE.name} but no longer disagreeing (prune the entry): "
                     f"{', '.join(_short(m) for m in report.unused)}")
    if notes:
        lines += ["", "Notes:", "", *notes]
    checks = [r.reference for r in report.results if r.reference is not None]
    if checks:
        from . import references as refs

        lines += ["", refs.markdown(checks, report.seconds).rstrip("\n")]
    return "\n".join(lines) + "\n"


def to_json(report: Report) -> dict:
    def pair(p: PairResult):
        d = asdict(p)
        return d

    return {"limits": asdict(report.limits), "seconds": report.seconds,
            "counts": {v: report.count(v) for v in VERDICT_TEXT},
            "models": [{"model": r.model, "verdict": r.verdict, "settings": r.settings, "runs": r.runs,
                        "error": r.error, "wall": r.wall, "explained": asdict(r.explained) if r.explained else None,
                        "pairs": [pair(p) for p in r.pairs],
                        "reference": asdict(r.reference) if r.reference is not None else None}
                       for r in report.results],
            "unused_explanations": report.unused}


def from_json(data: dict) -> Report:
    """The :class:`Report` of a :func:`to_json` dict (to write the markdown again from a saved run)."""
    from . import references as refs

    def diff(d):
        return SignalDiff(**d) if d else None

    def check(c):
        if not c:
            return None
        return refs.ModelCheck(c["model"], c["verdict"], list(c["notes"]), [refs.VarDiff(**v) for v in c["diffs"]],
                               refs.Tolerances(**c["tol"]))

    results = []
    for m in data["models"]:
        pairs = [PairResult(**{**p, "worst": diff(p["worst"]), "worst_final": diff(p["worst_final"])})
                 for p in m["pairs"]]
        results.append(ModelResult(m["model"], m["verdict"], m["settings"], m["runs"], pairs, m["error"],
                                   Explained(**m["explained"]) if m["explained"] else None, m["wall"],
                                   check(m.get("reference"))))
    return Report(results, Limits(**data["limits"]), data["seconds"], list(data.get("unused_explanations", [])))


# ---------------------------------------------------------------------------------- CLI
def register(sub) -> None:
    p = sub.add_parser(
        "conform",
        help="run every model as FMU (CS, ME) and with rumoca, and compare the results",
        description="Run every model with an experiment annotation in LandingGear.Examples and "
                    "LandingGear.Tests (or under PREFIX) as an FMU in Co-Simulation and Model Exchange "
                    "(fmpy) and with rumoca's simulator; compare every output and state over the whole "
                    "horizon and at the final time; print the table of the worst differences. Exits 1 on "
                    "a disagreement not listed in data/conform_explained.toml.\n\nExamples:\n"
                    "  landinggear conform LandingGear.Tests.Hybrid --jobs 2\n"
                    "  landinggear conform --jobs 2 --out validation/conformance-table.md --json conform.json",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("prefix", nargs="?", default=None, help="a package or model name (default: Examples and Tests)")
    p.add_argument("--jobs", "-j", type=int, default=1, help="models run in parallel (default 1)")
    p.add_argument("--json", default=None, dest="json_file", help="write every figure to this JSON file")
    p.add_argument("--out", default=None, help="write the markdown table to this file too")
    p.add_argument("--fmus", default=str(DEFAULT_FMU_DIR), help="where the FMUs are built (default build/conform/fmus)")
    p.add_argument("--tolerance", type=float, default=None,
                   help=f"solver tolerance of every backend (default: the experiment's, else {DEFAULT_TOLERANCE:g})")
    p.add_argument("--rtol", type=float, default=Limits.rtol, help="allowed difference, relative to the signal's range")
    p.add_argument("--atol", type=float, default=Limits.atol, help="allowed absolute difference")
    p.add_argument("--time-tol", type=float, default=None, help="time tube [s] (default: one output interval)")
    p.add_argument("--timeout", type=float, default=300.0, help="per run [s] (default 300)")
    p.add_argument("--references", choices=("check", "update", "record", "skip"), default=None,
                   help="check: run only the CS FMUs and compare them with tests/references/ (worst difference "
                        "per model and signal); update: rewrite those references from this tree (a deliberate, "
                        "explained change only: tests/references/README.md); record: a full conform that writes "
                        "the references from its CS runs (the same update, in one pass); skip: a full conform "
                        "without the reference check it otherwise does")
    p.add_argument("--from-json", default=None, metavar="FILE.json",
                   help="run nothing: write the table again from the --json file of an earlier run")
    p.set_defaults(func=_main)


def _main(args) -> int:
    if args.from_json:
        text = markdown(from_json(json.loads(Path(args.from_json).read_text())))
        print(text)
        if args.out:
            Path(args.out).parent.mkdir(parents=True, exist_ok=True)
            Path(args.out).write_text(text)
        return 0
    models = conform_models(args.prefix)
    if not models:
        print(f"no model with an experiment annotation under {args.prefix}", file=sys.stderr)
        return 2
    if args.references in ("check", "update"):
        return _references_main(args, models)

    def progress(r: ModelResult):
        worst = ""
        if r.verdict in ("disagree", "explained", "error"):
            worst = "  " + ("; ".join(f"{p.a}-{p.b}: {_cell(p).replace('**', '')}" for p in r.pairs
                                      if p.verdict in ("differ", "status")) or (r.error.splitlines() or [""])[0][:200])
        print(f"{VERDICT_TEXT[r.verdict].strip('*'):>16}  {r.model} ({r.wall:.1f} s){worst}", file=sys.stderr, flush=True)

    limits = Limits(rtol=args.rtol, atol=args.atol, time_tol=args.time_tol)
    try:
        report = conform(jobs=args.jobs, fmu_dir=args.fmus, tolerance=args.tolerance, timeout=args.timeout,
                         limits=limits, models=models, progress=progress,
                         references=(False if args.references == "skip" or args.tolerance is not None
                                     else "record" if args.references == "record" else True))
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    text = markdown(report)
    print(text)
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(text)
    if args.json_file:
        Path(args.json_file).write_text(json.dumps(to_json(report), indent=1, default=float) + "\n")
    return 1 if report.failed else 0


def _references_main(args, models: list[str]) -> int:
    """`--references check|update`: the CS FMU of every selected model against tests/references/."""
    from . import references as refs

    t0 = time.perf_counter()
    tolerances = refs.load_tolerances()

    def one(m):
        if args.references == "update":
            status, changed = refs.update_model(m, Path(args.fmus), args.timeout)
            print(f"{'written' if changed else 'unchanged':>10}  {m} ({status})", file=sys.stderr, flush=True)
            return None
        c = refs.check_model(m, Path(args.fmus), args.timeout, tolerances=tolerances)
        w = c.worst
        print(f"{c.verdict:>10}  {m}" + (f"  worst {w.name} {max(w.ratio, w.final_ratio):.3g}" if w else ""),
              file=sys.stderr, flush=True)
        return c

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        checks = list(pool.map(one, models))
    if args.references == "update":
        gone = refs.stale(conform_models(None)) if args.prefix is None else []
        for m in gone:
            refs.ref_path(m).unlink()
            print(f"{'removed':>10}  {m} (no longer a model with an experiment annotation)", file=sys.stderr)
        print(f"{len(models)} references in {refs.REF_DIR}: review `git diff --stat tests/references` and say why "
              "in the commit message (tests/references/README.md)", file=sys.stderr)
        return 0
    text = refs.markdown(checks, time.perf_counter() - t0)
    gone = refs.stale(conform_models(None)) if args.prefix is None else []
    if gone:
        text += f"\nReferences of models that no longer exist: {', '.join(gone)}\n"
    print(text)
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(text)
    if args.json_file:
        Path(args.json_file).write_text(json.dumps([asdict(c) for c in checks], indent=1, default=float) + "\n")
    return 1 if any(c.verdict in ("differ", "error") for c in checks) or gone else 0


def _worker_cli(argv: list[str]) -> int:
    model, fmu_dir, result_dir, tol, timeout, *rest = argv
    backends = tuple(rest[0].split(",")) if rest else BACKENDS
    return worker(model, Path(fmu_dir), Path(result_dir), None if tol == "None" else float(tol), float(timeout),
                  backends)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        sys.exit(_worker_cli(sys.argv[2:]))
    sys.exit(1)
