"""Reference trajectories (`landinggear conform --references check|update`, `make references`).

A safety net in the style of the Buildings library's regression tests: for every model with an
experiment annotation in ``LandingGear.Examples`` and ``LandingGear.Tests``, the Co-Simulation FMU's
result (every output and every state, the signals ``landinggear conform`` compares) is stored in
``tests/references/<model>.json.gz``, compactly:

- the run's status (ok, terminated, failed: a ``Bad*`` model must keep failing) and end time;
- every signal on ``POINTS`` evenly spaced times from 0 to the end time (at an event the value
  after it), 10 significant digits;
- every signal's value at the end time.

``check`` runs the CS FMU of each model again (built from the tree as it is, at the experiment's
tolerance and output interval) and compares it with its reference: each signal's worst difference on
the stored times, and at the end time, against ``rtol * range + atol`` (``range``: the span of the
reference signal, at least ``floor`` of its peak magnitude). The defaults (``Tolerances``) are tight:
a change of the generator or the runtime that is meant to change nothing must give the same numbers
to round-off. A model whose result is sensitive to round-off (a relay limit cycle) has a looser
tolerance of its own in ``tests/references/tolerances.toml``, with the reason.

``update`` rewrites the references from the tree. Only an explained, deliberate change may do that
(``tests/references/README.md``).

Python API: ``compact(run, points)``, ``compare(ref, new, tol) -> ModelCheck``, ``check(...)``,
``update(...)``.
"""

from __future__ import annotations

import gzip
import io
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import library

REF_DIR = library.REPO_ROOT / "tests" / "references"
TOLERANCE_FILE = REF_DIR / "tolerances.toml"
POINTS = 201
DIGITS = 10
OK = ("ok", "terminated")


@dataclass
class Tolerances:
    """What counts as a difference from a reference (see the module docstring)."""

    rtol: float = 1e-6  # of the reference signal's range
    atol: float = 1e-12
    floor: float = 1e-2  # the range of a signal that hardly moves: this share of its peak magnitude
    end_time_rtol: float = 1e-9  # of the stop time, for the end time of the run
    reason: str = ""


def ref_path(model: str, ref_dir: Path = REF_DIR) -> Path:
    return Path(ref_dir) / f"{model}.json.gz"


def load_tolerances(path: Path = TOLERANCE_FILE) -> dict[str, Tolerances]:
    """Per-model tolerances: ``[model."Full.Name"] rtol = ..., reason = "..."`` (a reason is required)."""
    if not Path(path).exists():
        return {}
    data = tomllib.loads(Path(path).read_text())
    out = {}
    for model, entry in data.get("model", {}).items():
        unknown = set(entry) - set(Tolerances.__dataclass_fields__)
        if unknown:
            raise ValueError(f"{path}: {model}: unknown key {sorted(unknown)[0]}")
        if not entry.get("reason"):
            raise ValueError(f"{path}: {model}: a looser tolerance needs a reason")
        out[model] = Tolerances(**entry)
    return out


# ------------------------------------------------------------------------------ compact form
def _round(x) -> list:
    return [None if not math.isfinite(v) else float(f"{v:.{DIGITS}g}") for v in np.asarray(x, float)]


def _after_events(t: np.ndarray, v: np.ndarray, grid: np.ndarray) -> np.ndarray:
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    keep = np.ones(len(t), bool)
    keep[:-1] = t[1:] > t[:-1]  # of equal times (an event) keep the value after it
    return np.interp(grid, t[keep], v[keep])


def compact(run: dict, points: int = POINTS) -> dict:
    """The stored form of one run (a dict of ``conform._run_backend``)."""
    ref = {"status": run["status"], "error": (str(run.get("error") or "").splitlines() or [""])[0][:300],
           "end_time": run.get("end_time"), "time": [], "signals": {}, "final": {}}
    if run["status"] not in OK or run.get("time") is None or len(run["time"]) == 0:
        ref["end_time"] = None
        return ref
    end = float(run["end_time"])
    grid = np.linspace(0.0, end, points)
    ref["time"] = _round(grid)
    for name in sorted(run["values"]):
        v = np.asarray(run["values"][name], float)
        ref["signals"][name] = _round(_after_events(run["time"], v, grid))
        ref["final"][name] = _round(v[-1:])[0]
    return ref


def dumps(model: str, ref: dict, settings: dict) -> bytes:
    """Gzipped JSON, byte-for-byte the same for the same numbers (no time stamp in the gzip header)."""
    text = json.dumps({"model": model, "settings": settings, **ref}, separators=(",", ":"), allow_nan=False)
    buf = io.BytesIO()
    with gzip.GzipFile(fileobj=buf, mode="wb", mtime=0, compresslevel=9, filename="") as gz:
        gz.write(text.encode())
    return buf.getvalue()


def load(model: str, ref_dir: Path = REF_DIR) -> dict | None:
    p = ref_path(model, ref_dir)
    if not p.exists():
        return None
    return json.loads(gzip.decompress(p.read_bytes()))


# ------------------------------------------------------------------------------ comparison
@dataclass
class VarDiff:
    name: str
    ratio: float  # worst |new - ref| / allowed on the stored times
    at: float  # time of the worst point
    abs_diff: float
    allowed: float
    final_ratio: float  # at the end time
    ref_final: float | None
    new_final: float | None


@dataclass
class ModelCheck:
    model: str
    verdict: str  # same | differ | missing (no reference) | error
    notes: list[str] = field(default_factory=list)  # status, end time, signals gone or new
    diffs: list[VarDiff] = field(default_factory=list)  # every signal, worst first
    tol: Tolerances = field(default_factory=Tolerances)

    @property
    def worst(self) -> VarDiff | None:
        return self.diffs[0] if self.diffs else None


def _arr(xs) -> np.ndarray:
    return np.array([np.nan if x is None else x for x in xs], float)


def _signal_diff(name: str, ref: dict, new: dict, tol: Tolerances) -> VarDiff:
    r, n = _arr(ref["signals"][name]), _arr(new["signals"][name])
    fin = r[np.isfinite(r)]
    span = float(fin.max() - fin.min()) if len(fin) else 0.0
    peak = float(np.abs(fin).max()) if len(fin) else 0.0
    allowed = tol.rtol * max(span, tol.floor * peak) + tol.atol
    d = np.abs(n - r) if len(n) == len(r) else np.full(len(r), np.inf)
    d[np.isnan(r) & np.isnan(n)] = 0.0
    d[np.isnan(d)] = np.inf  # a value on one side only
    i = int(np.argmax(d)) if len(d) else 0
    rf, nf = ref["final"].get(name), new["final"].get(name)
    if rf is None or nf is None:
        fd = 0.0 if rf is None and nf is None else math.inf
    else:
        fd = abs(nf - rf)
    t = _arr(ref["time"])
    return VarDiff(name, float(d[i] / allowed) if len(d) else 0.0, float(t[i]) if len(t) else 0.0,
                   float(d[i]) if len(d) else 0.0, allowed, fd / allowed, rf, nf)


def compare(model: str, ref: dict | None, new: dict, tol: Tolerances | None = None) -> ModelCheck:
    """Compare a new compact result with the stored one."""
    tol = tol or Tolerances()
    res = ModelCheck(model, "same", tol=tol)
    if ref is None:
        res.verdict = "missing"
        res.notes.append(f"no reference ({ref_path(model).name}); `landinggear conform --references update "
                         f"{model}` writes one")
        return res
    if (ref["status"] in OK) != (new["status"] in OK):
        res.verdict = "differ"
        res.notes.append(f"status {new['status']} ({new['error'] or 'no message'}), reference {ref['status']}"
                         f" ({ref['error'] or 'no message'})")
        return res
    if ref["status"] not in OK:
        return res  # fails as it must (a Bad* model)
    stop = float(ref.get("settings", {}).get("stop_time") or ref["end_time"] or 1.0)
    if abs(float(new["end_time"]) - float(ref["end_time"])) > tol.end_time_rtol * stop:
        res.verdict = "differ"
        res.notes.append(f"end time {new['end_time']:.9g} s, reference {ref['end_time']:.9g} s")
        new = {**new, "signals": {k: list(_arr(v)[:len(ref["time"])]) for k, v in new["signals"].items()}}
    gone = sorted(set(ref["signals"]) - set(new["signals"]))
    added = sorted(set(new["signals"]) - set(ref["signals"]))
    if gone:
        res.verdict = "differ"
        res.notes.append(f"{len(gone)} signal(s) no longer in the FMU: {', '.join(gone[:8])}"
                         f"{' ...' if len(gone) > 8 else ''}")
    if added:
        res.verdict = "differ"
        res.notes.append(f"{len(added)} new signal(s) without a reference: {', '.join(added[:8])}"
                         f"{' ...' if len(added) > 8 else ''}")
    res.diffs = sorted((_signal_diff(n, ref, new, tol) for n in ref["signals"] if n in new["signals"]),
                       key=lambda d: -max(d.ratio, d.final_ratio))
    if res.diffs and max(res.worst.ratio, res.worst.final_ratio) > 1.0:
        res.verdict = "differ"
    return res


# ------------------------------------------------------------------------------ running
def _run_cs(model: str, fmu_dir: Path, timeout: float) -> tuple[dict, dict]:
    """Build the model's FMU and run it in CS (in a child process, as conform does)."""
    from . import conform

    settings, runs, _ = conform.run_backends(model, fmu_dir, None, timeout, ("fmu-cs",))
    if "build" in runs:
        run = {"status": "build failed", "error": runs["build"]["error"], "end_time": None, "time": None,
               "values": {}}
    else:
        run = runs["fmu-cs"]
    return settings, run


def check_model(model: str, fmu_dir: Path, timeout: float = 300.0, ref_dir: Path = REF_DIR,
                tolerances: dict[str, Tolerances] | None = None) -> ModelCheck:
    settings, run = _run_cs(model, fmu_dir, timeout)
    return check_run(model, run, settings, ref_dir, tolerances)


def check_run(model: str, run: dict, settings: dict, ref_dir: Path = REF_DIR,
              tolerances: dict[str, Tolerances] | None = None) -> ModelCheck:
    """Compare one CS run (a dict of ``conform._run_backend``) with the model's reference."""
    tols = load_tolerances(Path(ref_dir) / TOLERANCE_FILE.name) if tolerances is None else tolerances
    try:
        return compare(model, load(model, ref_dir), {**compact(run), "settings": settings}, tols.get(model))
    except Exception as exc:  # noqa: BLE001 -- a comparison that fails is this model's error
        return ModelCheck(model, "error", notes=[f"{type(exc).__name__}: {exc}"])


def update_model(model: str, fmu_dir: Path, timeout: float = 300.0, ref_dir: Path = REF_DIR) -> tuple[str, bool]:
    """Rewrite the model's reference from the tree; returns (status, whether the file changed)."""
    settings, run = _run_cs(model, fmu_dir, timeout)
    return write(model, run, settings, ref_dir)


def write(model: str, run: dict, settings: dict, ref_dir: Path = REF_DIR) -> tuple[str, bool]:
    data = dumps(model, compact(run), settings)
    p = ref_path(model, ref_dir)
    p.parent.mkdir(parents=True, exist_ok=True)
    changed = not p.exists() or p.read_bytes() != data
    if changed:
        p.write_bytes(data)
    return run["status"], changed


def stale(models: list[str], ref_dir: Path = REF_DIR) -> list[str]:
    """Reference files of models that no longer exist (or lost their experiment annotation)."""
    have = {p.name[: -len(".json.gz")] for p in Path(ref_dir).glob("*.json.gz")}
    return sorted(have - set(models))


# ------------------------------------------------------------------------------ report
def _g(x) -> str:
    return "–" if x is None else f"{x:.6g}"


def markdown(checks: list[ModelCheck], seconds: float, top: int = 3) -> str:
    """Per model: the verdict and its worst signals (worst difference, where, allowed), notes."""
    n = {v: sum(c.verdict == v for c in checks) for v in ("same", "differ", "missing", "error")}
    lines = [f"References ({REF_DIR.relative_to(library.REPO_ROOT)}): {len(checks)} models, {n['same']} same, "
             f"{n['differ']} differ, {n['missing']} without a reference, {n['error']} errors ({seconds:.0f} s).", "",
             "Cells: worst |new - reference| / (rtol * range + atol) over the stored times, and at the end time; "
             "above 1 is a difference. Tolerances per model: default rtol = "
             f"{Tolerances.rtol:g}, atol = {Tolerances.atol:g}, or tests/references/tolerances.toml.", "",
             "| model | result | worst signal | ratio @ t [s] | abs. difference | allowed | end-time ratio (ref → new) |",
             "|---|---|---|---|---|---|---|"]
    missing = sorted(c.model for c in checks if c.verdict == "missing")
    for c in sorted(checks, key=lambda c: (c.verdict == "same", c.model)):
        if c.verdict == "missing":  # listed in one line below the table
            continue
        verdict = c.verdict if c.verdict == "same" else f"**{c.verdict.upper()}**"
        for j, d in enumerate(c.diffs[:top] if c.verdict != "same" else c.diffs[:1]):
            name = _short(c.model) if j == 0 else ""
            lines.append(f"| {name} | {verdict if j == 0 else ''} | `{d.name}` | {d.ratio:.3g} @ {d.at:.6g} | "
                         f"{d.abs_diff:.3g} | {d.allowed:.3g} | {d.final_ratio:.3g} ({_g(d.ref_final)} → "
                         f"{_g(d.new_final)}) |")
        if not c.diffs:
            lines.append(f"| {_short(c.model)} | {verdict} | – | – | – | – | – |")
        for note in c.notes:
            lines.append(f"| | | {note} | | | | |")
    if missing:
        lines += ["", f"Without a reference ({len(missing)}; `landinggear conform --references update MODEL` writes "
                      f"one): {', '.join(_short(m) for m in missing)}."]
    return "\n".join(lines) + "\n"


def _short(model: str) -> str:
    return model.removeprefix("LandingGear.")
