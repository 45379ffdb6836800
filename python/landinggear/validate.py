"""`landinggear validate`: run every published case of the seeds and write validation/report.md.

Cases live in ``python/landinggear/data/cases/*.toml`` (one file per topic): each ``[[case]]``
names a model, its parameters, an output and the published value with a tolerance; entries
without ``published`` are predictions of results the seeds withhold. ``[[comparison]]`` entries
compare two models on the same outputs (e.g. the bond-graph drawing against the component
drawing), and ``[[plot]]`` entries draw the figures the papers show.
"""

from __future__ import annotations

import argparse
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import library, stability_report
from .harness.io import atomic_write_json, atomic_write_text
from .plot import save_figure

CASES_DIR = Path(__file__).resolve().parent / "data" / "cases"
DEFAULT_OUT = library.REPO_ROOT / "validation"


class CaseError(ValueError):
    """A malformed case file; the message names the file and the field."""


@dataclass
class Case:
    id: str
    title: str
    seed: str
    model: str
    parameters: dict
    output: str
    published: float | None
    unit: str
    tolerance: float | None
    abs_tolerance: float | None
    kind: str
    stop_time: float | None
    source: str
    note: str = ""
    deviation: str = ""  # a documented, understood deviation from the published value (an xfail)

    @property
    def key(self):
        return run_key(self.model, self.parameters, self.stop_time)


@dataclass
class Comparison:
    id: str
    title: str
    seed: str
    model: str
    reference_model: str
    parameters: dict
    outputs: list[str]
    tolerance: float
    stop_time: float | None
    source: str


@dataclass
class Plot:
    id: str
    title: str
    model: str
    parameters: dict
    x: str
    y: list[str]
    stop_time: float | None
    source: str
    ylabel: str = ""
    xlabel: str = ""


@dataclass
class Outcome:
    case: Case
    ours: float | None = None
    error: str | None = None

    @property
    def difference(self) -> float | None:
        if self.ours is None or self.case.published is None:
            return None
        return self.ours - self.case.published

    @property
    def relative(self) -> float | None:
        d = self.difference
        if d is None or self.case.published == 0:
            return None
        return d / abs(self.case.published)

    @property
    def status(self) -> str:
        if self.error:
            return "error"
        if self.case.published is None:
            return "prediction"
        d = abs(self.difference)
        if self.case.abs_tolerance is not None:
            ok = d <= self.case.abs_tolerance
        else:
            tol = self.case.tolerance if self.case.tolerance is not None else 0.10
            ok = d <= tol * abs(self.case.published)
        if self.case.deviation:
            return "unexpected pass" if ok else "known deviation"
        return "pass" if ok else "fail"


def run_key(model: str, parameters: dict, stop_time):
    return model, tuple(sorted((k, str(v)) for k, v in parameters.items())), stop_time


def _req(entry: dict, name: str, fname: str, where: str):
    if name not in entry:
        raise CaseError(f"{fname}: {where} has no '{name}' field")
    return entry[name]


def load_cases(directory: Path | None = None) -> tuple[list[Case], list[Comparison], list[Plot]]:
    """Read every case file; malformed entries fail naming the file and field."""
    directory = Path(directory) if directory is not None else CASES_DIR
    cases, comparisons, plots = [], [], []
    seen = set()
    for path in sorted(directory.glob("*.toml")):
        try:
            data = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise CaseError(f"{path.name}: {exc}") from exc
        for i, e in enumerate(data.get("case", [])):
            where = f"case #{i + 1} ({e.get('id', '?')})"
            cid = _req(e, "id", path.name, where)
            if cid in seen:
                raise CaseError(f"{path.name}: duplicate case id '{cid}'")
            seen.add(cid)
            kind = e.get("kind", "value")
            if kind not in ("value", "max", "min"):
                raise CaseError(f"{path.name}: {where}: kind must be value, max or min, got '{kind}'")
            pub = e.get("published")
            cases.append(Case(
                id=cid, title=e.get("title", cid), seed=str(e.get("seed", "")),
                model=_req(e, "model", path.name, where), parameters=dict(e.get("parameters", {})),
                output=_req(e, "output", path.name, where),
                published=None if pub is None else float(pub), unit=e.get("unit", ""),
                tolerance=e.get("tolerance"), abs_tolerance=e.get("abs_tolerance"), kind=kind,
                stop_time=e.get("stop_time"), source=path.name, note=e.get("note", ""),
                deviation=e.get("deviation", "")))
        for i, e in enumerate(data.get("comparison", [])):
            where = f"comparison #{i + 1} ({e.get('id', '?')})"
            comparisons.append(Comparison(
                id=_req(e, "id", path.name, where), title=e.get("title", e.get("id")), seed=str(e.get("seed", "")),
                model=_req(e, "model", path.name, where),
                reference_model=_req(e, "reference_model", path.name, where),
                parameters=dict(e.get("parameters", {})), outputs=list(_req(e, "outputs", path.name, where)),
                tolerance=float(e.get("tolerance", 0.05)), stop_time=e.get("stop_time"), source=path.name))
        for i, e in enumerate(data.get("plot", [])):
            where = f"plot #{i + 1} ({e.get('id', '?')})"
            y = _req(e, "y", path.name, where)
            plots.append(Plot(
                id=_req(e, "id", path.name, where), title=e.get("title", e.get("id")),
                model=_req(e, "model", path.name, where), parameters=dict(e.get("parameters", {})),
                x=e.get("x", "time"), y=[y] if isinstance(y, str) else list(y), stop_time=e.get("stop_time"),
                source=path.name, ylabel=e.get("ylabel", ""), xlabel=e.get("xlabel", "")))
        if "report" in data:
            SECTIONS[path.name] = dict(data["report"])
        try:
            STABILITY[path.name] = stability_report.load(data, path.name)
        except ValueError as exc:
            raise CaseError(str(exc)) from exc
    return cases, comparisons, plots


# optional prose per case file: [report] title = "...", text = "..." (markdown)
SECTIONS: dict[str, dict] = {}
# [[stability]] entries per case file (linearisation charts and boundaries, landinggear.stability_report)
STABILITY: dict[str, list] = {}


# ---------------------------------------------------------------- running models

class Backend:
    """Runs a model through the harness (``landinggear.run.run``): its FMU, or rumoca's simulator."""

    def __init__(self, name: str = "auto"):
        from .run import pick_backend

        self.name = pick_backend(name)

    def simulate(self, model, parameters, stop_time, record=None):
        from .run import run as run_model

        res = run_model(model, parameters, stop_time=stop_time, backend=self.name, record=record)
        if res.status == "failed":
            raise RuntimeError(res.error or "the run failed")
        return res.time, res.values


def make_backend(name: str) -> Backend:
    return Backend(name)


def _value(time_values, output: str, kind: str) -> float:
    _, values = time_values
    if output not in values:
        import difflib

        close = difflib.get_close_matches(output, list(values), n=4, cutoff=0.4)
        raise KeyError(f"no variable '{output}'" + (f" (closest: {', '.join(close)})" if close else ""))
    arr = values[output]
    if kind == "max":
        return float(np.max(arr))
    if kind == "min":
        return float(np.min(arr))
    return float(arr[-1])


def _simulate_task(task):
    """One run, in this process or a pool worker: ('ok', (time, values), s) or ('error', message, s)."""
    backend_name, model, params, stop, record = task
    t0 = time.perf_counter()
    try:
        data = Backend(backend_name).simulate(model, params, stop, record=record)
        return "ok", data, time.perf_counter() - t0
    except Exception as exc:  # recorded per run, never loses the others
        return "error", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0


def run(backend, cases, comparisons, plots, progress=None, jobs: int = 1):
    """Simulate each distinct (model, parameters, stop time) once; evaluate every case."""
    keys: dict = {}
    needed: dict = {}

    def want(key, model, params, stop, names):
        keys.setdefault(key, (model, params, stop))
        needed.setdefault(key, set()).update(names)

    for c in cases:
        want(c.key, c.model, c.parameters, c.stop_time, [c.output])
    for c in comparisons:
        for m in (c.model, c.reference_model):
            want(run_key(m, c.parameters, c.stop_time), m, c.parameters, c.stop_time, c.outputs)
    for p in plots:
        want(run_key(p.model, p.parameters, p.stop_time), p.model, p.parameters, p.stop_time,
             [*p.y, *([] if p.x == "time" else [p.x])])
    results, errors, seconds = {}, {}, {}
    if backend.name == "fmu":  # build what is missing or stale once, before runs share the FMUs
        from .build import ensure_fmu

        for model in dict.fromkeys(m for m, _, _ in keys.values()):
            try:
                ensure_fmu(model)
            except Exception as exc:  # the runs of this model will report it
                print(f"warning: {model}: {exc}", file=sys.stderr)
    tasks = [(k, (backend.name, model, params, stop, sorted(needed[k]))) for k, (model, params, stop) in keys.items()]
    if jobs > 1 and len(tasks) > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        ctx = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(jobs, mp_context=ctx) as pool:
            done = pool.map(_simulate_task, [t for _, t in tasks])
            for i, ((k, task), (status, value, secs)) in enumerate(zip(tasks, done)):
                if progress:
                    progress(i, len(tasks), task[1], task[2])
                (results if status == "ok" else errors)[k] = value
                seconds[k] = secs
    else:
        for i, (k, task) in enumerate(tasks):
            if progress:
                progress(i, len(tasks), task[1], task[2])
            status, value, secs = _simulate_task(task)
            (results if status == "ok" else errors)[k] = value
            seconds[k] = secs
    outcomes = []
    for c in cases:
        if c.key in errors:
            outcomes.append(Outcome(c, error=errors[c.key]))
            continue
        try:
            outcomes.append(Outcome(c, ours=_value(results[c.key], c.output, c.kind)))
        except KeyError as exc:
            outcomes.append(Outcome(c, error=str(exc)))
    comp_rows = []
    for c in comparisons:
        ka, kb = run_key(c.model, c.parameters, c.stop_time), run_key(c.reference_model, c.parameters, c.stop_time)
        for out in c.outputs:
            row = {"comparison": c, "output": out, "a": None, "b": None, "error": None}
            if ka in errors or kb in errors:
                row["error"] = errors.get(ka) or errors.get(kb)
            else:
                try:
                    row["a"] = _value(results[ka], out, "value")
                    row["b"] = _value(results[kb], out, "value")
                except KeyError as exc:
                    row["error"] = str(exc)
            comp_rows.append(row)
    return outcomes, comp_rows, results, errors, seconds


# ---------------------------------------------------------------- report

def _fmt(x, unit=""):
    if x is None:
        return "–"
    unit = "" if unit in ("1", "-") else unit
    return f"{x:.4g} {unit}".strip()


def _plot(plot: Plot, data, out_dir: Path) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, values = data
    xs = t if plot.x == "time" else values.get(plot.x)
    if xs is None:
        return None
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=110)
    for name in plot.y:
        if name in values:
            ax.plot(xs, np.broadcast_to(values[name], np.shape(xs)), label=name)
    ax.set_xlabel(plot.xlabel or ("time [s]" if plot.x == "time" else plot.x))
    if plot.ylabel:
        ax.set_ylabel(plot.ylabel)
    ax.set_title(plot.title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(fig, out_dir / f"{plot.id}.png")


def write_report(out_dir: Path, backend_name: str, outcomes, comp_rows, plots, results, errors, seconds) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    lines = ["# Validation of the LandingGear library against the published cases", ""]
    n_pass = sum(o.status == "pass" for o in outcomes)
    n_fail = sum(o.status == "fail" for o in outcomes)
    n_err = sum(o.status == "error" for o in outcomes)
    n_pred = sum(o.status == "prediction" for o in outcomes)
    n_dev = sum(o.status == "known deviation" for o in outcomes)
    lines += [
        f"Simulated with: **{backend_name}**. Runs: {len(results) + len(errors)} "
        f"({len(errors)} failed), {sum(seconds.values()):.1f} s of simulation in all.",
        "",
        f"**{n_pass} published values reproduced within tolerance, {n_fail} outside, {n_dev} outside as known "
        f"and explained deviations, {n_err} not computed; {n_pred} predictions of results the seeds withhold.**",
        "",
        "Each published number of the seed documents is compared with the final (or extreme) value of the "
        "corresponding output of the example model. Tolerances are relative unless given in absolute units. "
        "Predictions are values the seeds withhold: the models must predict them from physics, so they are "
        "reported without a reference. A known deviation is a published value the model does not reach, "
        "with the reason found; it is listed below its table and does not fail the run, but one that starts "
        "to pass is flagged (unexpected pass) so the explanation is revisited.",
        "",
    ]
    by_seed: dict[str, list[Outcome]] = {}
    for o in outcomes:
        by_seed.setdefault(o.case.source, []).append(o)
    for source, group in by_seed.items():
        sec = SECTIONS.get(source, {})
        lines += [f"## {sec.get('title') or source.removesuffix('.toml').replace('_', ' ').title()}", ""]
        if sec.get("text"):
            lines += [sec["text"].strip(), ""]
        lines += [
                  "| case | seed | model output | published | ours | difference | tolerance | status |",
                  "|---|---|---|---|---|---|---|---|"]
        for o in group:
            c = o.case
            tol = (f"±{_fmt(c.abs_tolerance, c.unit)}" if c.abs_tolerance is not None
                   else (f"±{100 * (c.tolerance if c.tolerance is not None else 0.10):.0f} %"
                         if c.published is not None else "–"))
            diff = "–" if o.relative is None else f"{_fmt(o.difference, c.unit)} ({100 * o.relative:+.1f} %)"
            status = {"pass": "✅ pass", "fail": "❌ FAIL", "error": "⚠️ error", "prediction": "prediction",
                      "known deviation": "❌ known deviation", "unexpected pass": "✅ unexpected pass"}[o.status]
            lines.append(f"| {c.title} | {c.seed} | `{c.model.rsplit('.', 1)[-1]}.{c.output}`"
                         f"{' (' + c.kind + ')' if c.kind != 'value' else ''} | {_fmt(c.published, c.unit)} | "
                         f"{_fmt(o.ours, c.unit)} | {diff} | {tol} | {status} |")
        errs = [o for o in group if o.error]
        if errs:
            lines.append("")
            for o in errs:
                lines.append(f"- `{o.case.id}`: {o.error.splitlines()[0][:300]}")
        notes = [o for o in group if o.case.note or o.case.deviation]
        if notes:
            lines.append("")
            for o in notes:
                text = " ".join(x for x in (o.case.note, f"Known deviation: {o.case.deviation}"
                                            if o.case.deviation else "") if x)
                lines.append(f"- `{o.case.id}`: {text}")
        lines.append("")
    if comp_rows:
        lines += ["## Model-to-model comparisons", "",
                  "| comparison | output | model | reference model | difference | status |", "|---|---|---|---|---|---|"]
        for r in comp_rows:
            c = r["comparison"]
            if r["error"]:
                lines.append(f"| {c.title} | {r['output']} | – | – | – | ⚠️ {r['error'].splitlines()[0][:120]} |")
                continue
            rel = (r["a"] - r["b"]) / abs(r["b"]) if r["b"] else float("inf")
            ok = abs(rel) <= c.tolerance
            lines.append(f"| {c.title} | {r['output']} | {_fmt(r['a'])} | {_fmt(r['b'])} | {100 * rel:+.2f} % | "
                         f"{'✅ within' if ok else '❌ outside'} ±{100 * c.tolerance:.0f} % |")
        lines.append("")
    figs = []
    for p in plots:
        k = run_key(p.model, p.parameters, p.stop_time)
        if k in results:
            path = _plot(p, results[k], out_dir)
            if path:
                figs.append((p, path))
    if figs:
        lines += ["## Figures", ""]
        for p, path in figs:
            lines += [f"### {p.title}", "", f"![{p.title}]({path.name})", ""]
    report = out_dir / "report.md"
    atomic_write_text(report, "\n".join(lines) + "\n")
    return report


def validate(out_dir: Path = DEFAULT_OUT, backend: str = "auto", only: str | None = None, progress=None,
             jobs: int = 1, cases_dir: Path | None = None) -> dict:
    cases, comparisons, plots = load_cases(cases_dir)
    if only:
        cases = [c for c in cases if only in c.id or only in c.model]
        comparisons = [c for c in comparisons if only in c.id or only in c.model]
        plots = [p for p in plots if only in p.id or only in p.model]
    be = make_backend(backend)
    outcomes, comp_rows, results, errors, seconds = run(be, cases, comparisons, plots, progress, jobs=jobs)
    report = write_report(Path(out_dir), be.name, outcomes, comp_rows, plots, results, errors, seconds)
    stab_failed = _stability_section(report, be.name, only)
    comp_fail = [r for r in comp_rows if r["error"] or (
        r["b"] and abs((r["a"] - r["b"]) / r["b"]) > r["comparison"].tolerance)]
    return {
        "backend": be.name,
        "report": str(report),
        "cases": [{"id": o.case.id, "model": o.case.model, "output": o.case.output, "published": o.case.published,
                   "ours": o.ours, "status": o.status, "error": o.error} for o in outcomes],
        "comparisons": [{"id": r["comparison"].id, "output": r["output"], "model": r["a"], "reference": r["b"],
                         "error": r["error"]} for r in comp_rows],
        "failed": [o.case.id for o in outcomes if o.status in ("fail", "error", "unexpected pass")]
                  + [r["comparison"].id for r in comp_fail] + stab_failed,
        "known_deviations": [o.case.id for o in outcomes if o.status == "known deviation"],
    }


def _stability_section(report: Path, backend: str, only: str | None) -> list[str]:
    """Append the [[stability]] entries (FMU linearisation) to the report; the ids that failed."""
    entries = [e for group in STABILITY.values() for e in group
               if not only or only in e.id or only in e.model]
    if not entries:
        return []
    if backend != "fmu":
        text = "\n## Linear stability\n\nNot computed: the linearisation needs the FMU backend.\n"
        atomic_write_text(report, report.read_text() + text)
        return []
    lines, failed = stability_report.run(entries, report.parent)
    text = "\n".join(["", "## Linear stability (FMU linearisation)", "",
                      "Eigenvalues of the FMU's Jacobian (`landinggear linearize`) over a parameter range, and the "
                      "stability boundary they give against the closed form.", "", *lines])
    atomic_write_text(report, report.read_text() + text + "\n")
    return failed


def register(sub) -> None:
    p = sub.add_parser(
        "validate",
        help="run every published case and write validation/report.md",
        description="Run every published case of the seeds (python/landinggear/data/cases/*.toml), compare with "
                    "the published numbers, write validation/report.md with the figures, and exit non-zero when a "
                    "case leaves its tolerance.\n\nExample:\n  landinggear validate --json validation.json\n"
                    "  landinggear validate --only antiskid --backend rumoca",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--json", default=None, metavar="FILE", help="also write the results as JSON")
    p.add_argument("--out", default=str(DEFAULT_OUT), help="output folder (default validation/)")
    p.add_argument("--backend", choices=["auto", "fmu", "rumoca"], default="auto",
                   help="run the FMUs (auto, the default) or rumoca's simulator")
    p.add_argument("--only", default=None, help="only cases whose id or model contains this text")
    p.add_argument("--jobs", type=int, default=1, help="runs in parallel processes (default 1)")
    from .build import add_fmi_option
    add_fmi_option(p, "validate")
    p.set_defaults(func=_main)


def _main(args) -> int:
    def progress(i, n, model, params):
        ps = ", ".join(f"{k}={v}" for k, v in params.items())
        print(f"[{i + 1}/{n}] {model}({ps})", file=sys.stderr, flush=True)

    if getattr(args, "fmi", None):
        from .build import use_fmi
        use_fmi(args.fmi)
    try:
        res = validate(Path(args.out), args.backend, args.only, progress, jobs=max(1, args.jobs))
    except CaseError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        atomic_write_json(args.json, res)
    for c in res["cases"]:
        ours = "error" if c["ours"] is None else f"{c['ours']:.4g}"
        pub = "withheld" if c["published"] is None else f"{c['published']:.4g}"
        print(f"{c['status']:>10}  {c['id']}: published {pub}, ours {ours}" + (f"  ({c['error'][:200]})" if c["error"] else ""))
    print(f"report: {res['report']}")
    if res["failed"]:
        print(f"{len(res['failed'])} case(s) outside tolerance or not computed: {', '.join(res['failed'])}", file=sys.stderr)
        return 1
    return 0
