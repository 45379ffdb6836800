"""`landinggear robust` (`make robust`): Latin-hypercube sweeps of every example over its documented
operating range, in Model Exchange and in Co-Simulation.

The ranges are the ``[[range]]`` blocks of the published cases (``data/cases/*.toml``), next to the
cases they extend; the shipped sweeps (``data/sweeps/*.toml``) are run in both interfaces with their
ranges unchanged. The requirement (issue 9): every run ends (ok or terminated by the model), and no
run takes more than ``MAX_RATIO`` times the median run time of its sweep (the run's CPU time in its
child process, see :func:`time_column`). The figures go into a delimited section of bench/RESULTS.md.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from . import library
from .harness import io
from .harness.model import HarnessError
from .sweep import Spec, SpecError, design, load_spec, parse_spec, sweep

DATA = Path(__file__).parent / "data"
CASES = DATA / "cases"
SHIPPED_SWEEPS = [DATA / "sweeps" / "droptest.toml"]
RESULTS = library.REPO_ROOT / "bench" / "RESULTS.md"
INTERFACES = ("me", "cs")
MAX_RATIO = 10.0
QUICK_SAMPLES = 3
BEGIN = "<!-- robust: begin (written by `landinggear robust`; the rest of this file is left as it is) -->"
END = "<!-- robust: end -->"
RANGE_KEYS = {"name", "model", "design", "samples", "seed", "parameters", "run", "text", "quick_stop_time"}


@dataclass
class Range:
    """A documented operating range of one example: a sweep spec over it, and where it is declared."""

    name: str
    spec: Spec
    source: str
    text: str = ""
    interfaces: tuple = INTERFACES
    quick_stop_time: float | None = None  # stop time of the `make test` subset (None: the spec's)


@dataclass
class Outcome:
    """The figures of one sweep (one range in one interface)."""

    name: str
    model: str
    interface: str
    total: int
    ended: int
    median_s: float
    max_ratio: float
    slowest: dict = field(default_factory=dict)
    failures: list = field(default_factory=list)
    sweep_seconds: float = 0.0

    @property
    def passed(self) -> bool:
        return self.total > 0 and self.ended == self.total and self.max_ratio <= MAX_RATIO


def parse_range(entry: dict, source: str, index: int) -> Range:
    """One ``[[range]]`` table -> Range; the fields are those of a sweep spec plus name and text."""
    where = f"{source}: range[{index}]"
    bad = set(entry) - RANGE_KEYS
    if bad:
        raise SpecError(f"{where}.{sorted(bad)[0]}: unknown key; allowed: {', '.join(sorted(RANGE_KEYS))}")
    name = entry.get("name")
    if not isinstance(name, str) or not name:
        raise SpecError(f"{where}.name: missing; give the example a short name, e.g. name = \"DropTest\"")
    data = {k: v for k, v in entry.items() if k not in ("name", "text", "quick_stop_time")}
    data.setdefault("design", "lhs")
    quick_t = entry.get("quick_stop_time")
    if quick_t is not None and (not isinstance(quick_t, (int, float)) or quick_t <= 0):
        raise SpecError(f"{where}.quick_stop_time: must be a positive number, got {quick_t!r}")
    return Range(name, parse_spec(data, f"{where} ({name})"), source, str(entry.get("text", "")),
                 quick_stop_time=quick_t)


def load_ranges(cases_dir: Path = CASES, shipped=SHIPPED_SWEEPS) -> list[Range]:
    """Every declared range (in file order), then the shipped sweeps."""
    out: list[Range] = []
    for path in sorted(Path(cases_dir).glob("*.toml")):
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        for i, entry in enumerate(data.get("range", [])):
            out.append(parse_range(entry, path.name, i))
    for path in shipped:
        spec = load_spec(path)
        out.append(Range(f"sweeps/{Path(path).name}", spec, f"sweeps/{Path(path).name}",
                         "the shipped sweep, ranges unchanged"))
    names = [r.name for r in out]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SpecError(f"range names must be unique, repeated: {', '.join(sorted(dup))}")
    return out


def select(ranges: list[Range], wanted: list[str] | None) -> list[Range]:
    """Ranges whose name or model (full, or its last component) is in ``wanted`` (all if empty)."""
    if not wanted:
        return ranges
    keep = [r for r in ranges if any(w in (r.name, r.spec.model, r.spec.model.rsplit(".", 1)[-1]) for w in wanted)]
    missing = [w for w in wanted if not any(w in (r.name, r.spec.model, r.spec.model.rsplit(".", 1)[-1])
                                            for r in ranges)]
    if missing:
        raise HarnessError(f"no declared range for {', '.join(missing)}; known: "
                           f"{', '.join(r.name for r in ranges)}")
    return keep


def quick_spec(spec: Spec, samples: int = QUICK_SAMPLES, stop_time: float | None = None) -> Spec:
    """A small Latin hypercube over the same ranges and lists (the `make test` subset), optionally
    over the first ``stop_time`` seconds only."""
    return replace(spec, design="lhs", samples=min(samples, spec.samples or samples), runs=[],
                   stop_time=stop_time or spec.stop_time)


def summarise(df, name: str, model: str, interface: str, params: list[str] = ()) -> Outcome:
    """Runs ended / total, and the slowest run against the median (of the runs that ended)."""
    total = len(df)
    if not total:
        return Outcome(name, model, interface, 0, 0, math.nan, 0.0)
    ended = df[df["status"] != "failed"]
    col = time_column(ended)
    times = [float(t) for t in ended[col] if t is not None and not math.isnan(float(t))]
    median = _median(times)
    ratio = max(times) / median if times and median > 0 else math.inf
    if len(ended) < total:
        ratio = math.inf
    slowest = {}
    if len(ended):
        row = ended.loc[ended[col].astype(float).idxmax()]
        slowest = {c: row[c] for c in params}
    failures = [f"run {int(r['run_id'])} ({_params_text(r, params)}): {r['error']}"
                for _, r in df[df["status"] == "failed"].iterrows()]
    return Outcome(name, model, interface, total, len(ended), median, ratio, slowest, failures)


def time_column(df) -> str:
    """The cost of a run: its CPU time in the run process (``cpu_seconds``) when the sweep recorded
    it, else the run's wall time there (``run_seconds``). On a machine other jobs share, a run of a few
    milliseconds is preempted now and then and its wall time jumps by 10 ms and more without the run
    doing more work (DropTestMonolithic CS: a 2.5 ms median, one run at 30 ms); CPU time does not."""
    if "cpu_seconds" in df.columns and len(df) and df["cpu_seconds"].notna().all():
        return "cpu_seconds"
    return "run_seconds"


def _median(xs: list[float]) -> float:
    if not xs:
        return math.nan
    s = sorted(xs)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def _params_text(row, params) -> str:
    return ", ".join(f"{c}={_fmt(row[c])}" for c in params)


def _fmt(v) -> str:
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def run_range(r: Range, interface: str, out_dir: Path, workers: int = 2, quick: bool = False,
              fmu: str | Path | None = None, log=None) -> Outcome:
    """Sweep one range in one interface; the table goes to OUT_DIR/<name>-<interface>.parquet."""
    spec = replace(r.spec, interface=interface)
    if quick:
        spec = quick_spec(spec, stop_time=r.quick_stop_time)
    safe = r.name.replace("/", "_").replace(".toml", "").replace(" ", "_")
    out = Path(out_dir) / f"{safe}-{interface}.parquet"
    t0 = time.perf_counter()
    df = sweep(spec, out, workers=workers, progress=False, plot=False, fmu=fmu)
    params = [k for k, v in spec.parameters.items() if isinstance(v, (list, dict))]
    res = summarise(df, r.name, spec.model, interface, params)
    res.sweep_seconds = time.perf_counter() - t0
    if log:
        log(f"{r.name} [{interface}]: {res.ended}/{res.total} ended, median {res.median_s:.3g} s, "
            f"max/median {res.max_ratio:.2f}{'' if res.passed else '  <-- FAILS'}")
    return res


def robust(wanted: list[str] | None = None, interfaces=INTERFACES, workers: int = 2, quick: bool = False,
           out_dir: str | Path | None = None, fmus: dict | None = None, log=None) -> list[Outcome]:
    """Run the sweeps of the selected ranges in each interface; ``fmus`` maps model -> FMU path
    (default: the project's FMUs, built when missing or stale)."""
    ranges = select(load_ranges(), wanted)
    out_dir = Path(out_dir or tempfile.mkdtemp(prefix="landinggear-robust-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    outcomes = []
    for r in ranges:
        for iface in interfaces:
            if iface not in r.interfaces:
                continue
            fmu = (fmus or {}).get(r.spec.model)
            outcomes.append(run_range(r, iface, out_dir, workers, quick, fmu, log))
    return outcomes


def report(outcomes: list[Outcome], ranges: list[Range], seconds: float, quick: bool) -> str:
    """The Markdown section (between BEGIN and END)."""
    import platform

    declared = {r.name: r for r in ranges}
    npass = sum(o.passed for o in outcomes)
    L = [BEGIN, "## Robustness sweeps over the documented operating ranges", "",
         f"`landinggear robust{' --quick' if quick else ''}` on {platform.node()} "
         f"({platform.machine()}), {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
         f"{seconds:.0f} s in total. Each example is swept over its declared range (the `[[range]]` "
         "blocks of `python/landinggear/data/cases/*.toml`; the shipped sweeps with their ranges unchanged) "
         "in Model Exchange (fmpy's CVODE) and Co-Simulation (the FMU's own solver). Requirement: every "
         f"run ends, and no run takes more than {MAX_RATIO:g} x the median FMU time of its sweep (CPU time of "
         "the run in its run process, so that other jobs on a shared machine do not count).", "",
         f"**{npass} of {len(outcomes)} sweeps pass.**", "",
         "| example | model | interface | runs ended / total | median run CPU [s] | max / median | result |",
         "|---|---|---|---:|---:|---:|---|"]
    for o in outcomes:
        ratio = "—" if math.isinf(o.max_ratio) else f"{o.max_ratio:.2f}"
        med = "—" if math.isnan(o.median_s) else f"{o.median_s:.4f}"
        L.append(f"| {o.name} | `{o.model.replace('LandingGear.Examples.', '')}` | {o.interface.upper()} | "
                 f"{o.ended} / {o.total} | {med} | {ratio} | {'pass' if o.passed else '**FAIL**'} |")
    L += ["", "Ranges:", ""]
    for name in dict.fromkeys(o.name for o in outcomes):
        r = declared.get(name)
        if r is None:
            continue
        par = ", ".join(f"`{k}` {_range_text(v)}" for k, v in r.spec.parameters.items())
        L.append(f"- {name} ({r.source}; {r.spec.design}, {len(design(r.spec))} runs"
                 f"{', stop time ' + format(r.spec.stop_time, 'g') + ' s' if r.spec.stop_time else ''}): {par}"
                 + (f". {r.text}" if r.text else ""))
    fails = [(o, f) for o in outcomes for f in o.failures]
    if fails:
        L += ["", "Runs that did not end:", ""]
        for o, f in fails[:30]:
            L.append(f"- {o.name} [{o.interface}] {f}")
    L += [END]
    return "\n".join(L) + "\n"


def _range_text(v) -> str:
    if isinstance(v, dict):
        return f"{v['min']:g} .. {v['max']:g}"
    if isinstance(v, list):
        return "{" + ", ".join(map(str, v)) + "}"
    return f"= {v}"


def merge_section(existing: str, section: str) -> str:
    """``existing`` with its robust section replaced by ``section`` (appended if there is none)."""
    if BEGIN in existing and END in existing:
        head, rest = existing.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        return head + section.rstrip("\n") + tail
    sep = "" if not existing or existing.endswith("\n\n") else ("\n" if existing.endswith("\n") else "\n\n")
    return existing + sep + section


def keep_section(path: str | Path, text: str) -> str:
    """``text`` (a new RESULTS.md written by another command) with the robust section of the file at
    ``path`` carried over, so that `landinggear bench` does not drop it."""
    path = Path(path)
    old = path.read_text(encoding="utf-8") if path.exists() else ""
    if BEGIN not in old or END not in old:
        return text
    section = BEGIN + old.split(BEGIN, 1)[1].split(END, 1)[0] + END + "\n"
    return merge_section(text, section)


def write_results(section: str, path: str | Path = RESULTS) -> None:
    path = Path(path)
    old = path.read_text(encoding="utf-8") if path.exists() else ""
    io.atomic_write_text(path, merge_section(old, section))


EPILOG = """Examples:
  make robust                                   # every example, ME and CS; writes bench/RESULTS.md
  landinggear robust DropTest --interface cs    # one example, one interface
  landinggear robust --quick                    # 3 runs per example and interface
  landinggear robust --list                     # the declared ranges"""


def register(sub) -> None:
    p = sub.add_parser("robust", help="sweep every example over its documented range, ME and CS",
                       description="Latin-hypercube sweeps of each example over its declared operating range "
                                   "(the [[range]] blocks of the published cases) and the shipped sweeps, in "
                                   "Model Exchange and Co-Simulation; checks that every run ends and none takes "
                                   f"more than {MAX_RATIO:g} x its sweep's median; writes a section of "
                                   "bench/RESULTS.md. Exit status 1 when a sweep fails the requirement.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("examples", nargs="*", metavar="EXAMPLE", help="range names or model names (default: all)")
    p.add_argument("--interface", choices=("me", "cs", "both"), default="both")
    p.add_argument("--quick", action="store_true", help=f"{QUICK_SAMPLES} runs per range and interface")
    p.add_argument("--workers", type=int, default=2, help="local sweep workers, one run process each (default 2)")
    p.add_argument("--out-dir", default=None, help="where the sweep tables go (default: a temporary directory)")
    p.add_argument("--results", default=str(RESULTS), help="Markdown file to update (default bench/RESULTS.md)")
    p.add_argument("--no-results", action="store_true", help="do not write the Markdown section")
    p.add_argument("--list", action="store_true", help="list the declared ranges and exit")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        ranges = select(load_ranges(), args.examples)
        if args.list:
            for r in ranges:
                par = ", ".join(f"{k} {_range_text(v)}" for k, v in r.spec.parameters.items())
                print(f"{r.name:28s} {r.spec.model:45s} {len(design(r.spec))} runs: {par}")
            return 0
        ifaces = INTERFACES if args.interface == "both" else (args.interface,)
        # the local workers report the scheduler gone when each sweep's cluster closes: not an error
        os.environ.setdefault("DASK_LOGGING__DISTRIBUTED", "critical")
        t0 = time.perf_counter()
        log = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731
        outcomes = robust(args.examples, ifaces, args.workers, args.quick, args.out_dir, log=log)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    section = report(outcomes, ranges, time.perf_counter() - t0, args.quick)
    print(section)
    if not args.no_results:
        write_results(section, args.results)
        print(f"-> {args.results}", file=sys.stderr)
    return 0 if all(o.passed for o in outcomes) else 1
