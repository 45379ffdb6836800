"""`landinggear bench` (`make bench`): throughput and cost of the harness, written to bench/RESULTS.md.

1. Sweep throughput (runs/s) with 1 and 2 Dask workers, the scaling ratio, and peak memory per worker;
2. single-run cost of the two-body drop test: FMU-CS vs FMU-ME (fmpy CVODE) vs rumoca's simulator vs a
   plain scipy integration of the same equations (LandingGear.Examples.CoSim.DropTestMonolithic);
3. per example (issue 3's benchmark): build time, and ME / CS run time against rumoca's simulator as
   ratios measured in one run;
4. the embedded CS solver's own benchmark (tests/solver/bench_solver.c), when it exists.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import library
from .harness import io
from .harness.model import HarnessError

DROP = "LandingGear.Examples.CoSim.DropTestMonolithic"
SWEEP_MODEL = "LandingGear.Tests.Harness.DampedDrop"
RESULTS = library.REPO_ROOT / "bench" / "RESULTS.md"


def _median_time(fn, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def scipy_drop(stop_time: float = 0.5, rtol: float = 1e-6):
    """The equations of DropTestMonolithic (StrutAirframe + Tyre, default parameters) with scipy."""
    from scipy.integrate import solve_ivp

    M, m, ks, cs, kt, ct, v0, lift, g = 1000.0, 100.0, 2e5, 1e4, 1e6, 2e3, 3.0, 1.0, 9.81

    def f(t, y):
        va, vu, s, dl = y
        ds = vu - va
        fs = ks * s + cs * ds
        ft = max(0.0, kt * dl - ct * vu)
        return [(-(1 - lift) * M * g + fs) / M, (-m * g - fs + ft) / m, ds, -vu]

    sol = solve_ivp(f, (0.0, stop_time), [-v0, -v0, 0.0, 0.0], method="LSODA", rtol=rtol, atol=1e-9,
                    dense_output=False, max_step=stop_time / 50)
    return sol


def bench_single(repeats: int, log) -> list[dict]:
    from fmpy import extract

    from .harness.backends import run_fmu
    from .harness.fmus import ensure
    from .simulate import simulate

    fmu = ensure(DROP)
    unz = extract(str(fmu))
    stop = 0.5
    rows = []
    log(f"single run: {DROP} to t={stop} s, median of {repeats}")
    t_cs, r_cs = _median_time(lambda: run_fmu(fmu, DROP, stop_time=stop, interface="cs", unzipdir=unz), repeats)
    t_me, r_me = _median_time(lambda: run_fmu(fmu, DROP, stop_time=stop, interface="me", unzipdir=unz), repeats)
    simulate(DROP, stop_time=stop)  # warm the compile cache once
    t_ru, r_ru = _median_time(lambda: simulate(DROP, stop_time=stop), repeats)
    t_sp, sol = _median_time(lambda: scipy_drop(stop), repeats)
    peak_sp = float(np.max(sol.y[2]))
    for name, t, peak in (("FMU co-simulation (embedded solver)", t_cs, float(np.max(r_cs.values["stroke"]))),
                          ("FMU model exchange (fmpy CVODE)", t_me, float(np.max(r_me.values["stroke"]))),
                          ("rumoca simulator", t_ru, float(np.max(r_ru["stroke"]))),
                          ("scipy solve_ivp LSODA, same equations", t_sp, peak_sp)):
        rows.append({"what": name, "seconds": t, "peak_stroke": peak})
    return rows


def bench_sweep(n_runs: int, log) -> list[dict]:
    """Two workloads: tiny runs (the harness overhead dominates) and ~0.2 s runs (the FMU dominates;
    a forcing wHang in the test model makes its integrator take small steps)."""
    from .harness.fmus import ensure
    from .sweep import parse_spec, sweep

    fmu = ensure(SWEEP_MODEL)
    rows = []
    for label, extra in (("tiny runs", {}), ("0.2 s runs", {"wHang": 1e5})):
        for workers in (1, 2):
            spec = parse_spec({"model": SWEEP_MODEL, "design": "lhs", "samples": n_runs, "seed": 1,
                               "parameters": {"k": {"min": 5e4, "max": 2e5}, "d": {"min": 500.0, "max": 4000.0},
                                              **extra},
                               "run": {"stop_time": 0.2 if not extra else 0.08, "timeout_s": 60}}, "bench")
            with tempfile.TemporaryDirectory() as d:
                log(f"sweep ({label}): {n_runs} runs of {SWEEP_MODEL} on {workers} worker(s)")
                t0 = time.perf_counter()
                df = sweep(spec, Path(d) / "r.parquet", workers=workers, progress=True, plot=False, fmu=fmu)
                total = time.perf_counter() - t0
            tm = df.attrs.get("timing", {})
            mem = df.groupby("worker")["peak_rss_mb"].max()
            rows.append({"workload": label, "workers": workers, "runs": len(df),
                         "ok": int((df["status"] == "ok").sum()),
                         "runs_seconds": tm.get("runs_seconds", total), "total_seconds": total,
                         "runs_per_s": len(df) / tm.get("runs_seconds", total),
                         "peak_mb": float(mem.max()) if len(mem) else float("nan"),
                         "median_run_s": float(df["run_seconds"].median())})
    return rows


def bench_examples(rebuild: bool, log) -> list[dict]:
    from fmpy import extract

    from . import build
    from .harness.backends import run_fmu
    from .harness.model import from_fmu
    from .simulate import simulate

    rows = []
    models = library.example_models()
    manifest = build.read_manifest().get("fmus", {}) if hasattr(build, "read_manifest") else {}
    from tqdm import tqdm

    bar = tqdm(models, desc="examples", unit="model", file=sys.stderr)
    for model in bar:
        bar.set_postfix_str(model.rsplit(".", 1)[-1])
        row = {"model": model}
        try:
            if rebuild:
                with tempfile.TemporaryDirectory() as d:
                    t0 = time.perf_counter()
                    build.build_fmu(model, out_dir=d, force=True)
                    row["build_s"] = time.perf_counter() - t0
                fmu = build.ensure_fmu(model)
            else:
                fmu = build.ensure_fmu(model)
                row["build_s"] = (build.read_manifest().get("fmus", {}).get(model) or manifest.get(model) or {}).get(
                    "build_seconds", float("nan"))
        except Exception as exc:
            row["error"] = f"build failed: {str(exc).splitlines()[0][:120]}"
            rows.append(row)
            continue
        unz = extract(str(fmu))
        t0 = time.perf_counter()
        cs = run_fmu(fmu, model, interface="cs", unzipdir=unz)
        row["cs_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        me = run_fmu(fmu, model, interface="me", unzipdir=unz)
        row["me_s"] = time.perf_counter() - t0
        if from_fmu(fmu, model).inputs:
            row["rumoca_error"] = "a co-simulation part with inputs: not run standalone by rumoca"
            rows.append(row)
            continue
        try:
            simulate(model)  # compile once (cached), then time the simulation
            t0 = time.perf_counter()
            simulate(model)
            row["rumoca_s"] = time.perf_counter() - t0
        except Exception as exc:
            row["rumoca_error"] = str(exc).splitlines()[0][:120]
        for k, r in (("cs", cs), ("me", me)):
            if r.status == "failed":
                row[f"{k}_error"] = (r.error or "")[:120]
        rows.append(row)
    return rows


def bench_solver(log) -> str | None:
    src = library.REPO_ROOT / "tests" / "solver" / "bench_solver.c"
    rt = library.REPO_ROOT / "python" / "landinggear" / "target" / "runtime"
    if not src.exists():
        return None
    out = library.REPO_ROOT / "build" / "bench_solver"
    out.parent.mkdir(exist_ok=True)
    log("CS solver benchmark: tests/solver/bench_solver.c")
    cc = subprocess.run(["gcc", "-std=c99", "-O2", f"-I{rt}", f"-I{src.parent}", str(src), str(rt / "lg_solver.c"),
                         "-lm", "-o", str(out)], capture_output=True, text=True)
    if cc.returncode:
        return f"(bench_solver.c did not compile: {cc.stderr.strip().splitlines()[-1] if cc.stderr.strip() else cc.returncode})"
    run = subprocess.run([str(out)], capture_output=True, text=True, timeout=600)
    return run.stdout.strip() or run.stderr.strip()


def _f(x, fmt="{:.3g}"):
    return "—" if x is None or (isinstance(x, float) and np.isnan(x)) else fmt.format(x)


def report(single, sweeps, examples, solver, seconds) -> str:
    import platform

    L = ["# Benchmark results", "",
         f"`landinggear bench` on {platform.node()} ({platform.machine()}, {__import__('os').cpu_count()} CPUs, "
         f"Python {platform.python_version()}), {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
         f"{seconds:.0f} s in total.", ""]
    if sweeps:
        L += ["## Sweep throughput", "",
              f"Latin-hypercube sweeps of `{SWEEP_MODEL}`, each run in an isolated child process on a Dask "
              "LocalCluster worker; runs/s from the first submission to the last result (cluster start-up "
              "excluded, shown in the total). *Tiny runs* (~15 ms of FMU time) measure the harness overhead; "
              "*0.2 s runs* (a fast forcing, `wHang = 1e5`, makes the FMU's integrator work) measure scaling "
              "when the FMU dominates. Peak memory is the largest resident set of a worker's run process.", "",
              "| workload | workers | runs | ok | runs/s | run phase [s] | total incl. cluster start [s] | median run [s] | peak memory per worker [MB] |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for r in sweeps:
            L.append(f"| {r['workload']} | {r['workers']} | {r['runs']} | {r['ok']} | {r['runs_per_s']:.1f} | "
                     f"{r['runs_seconds']:.2f} | {r['total_seconds']:.2f} | {_f(r['median_run_s'], '{:.4f}')} | "
                     f"{_f(r['peak_mb'], '{:.0f}')} |")
        L.append("")
        for label in dict.fromkeys(r["workload"] for r in sweeps):
            pair = [r for r in sweeps if r["workload"] == label]
            if len(pair) == 2:
                L.append(f"- scaling ratio 2 workers / 1 worker, {label}: "
                         f"**{pair[1]['runs_per_s'] / pair[0]['runs_per_s']:.2f}**")
        L.append("")
    if single:
        base = single[0]["seconds"]
        L += ["## Single-run cost: two-body drop test", "",
              f"`{DROP}` (airframe, linear strut, axle, tyre; 4 states) to t = 0.5 s, median of repeated runs. "
              "The FMU rows exclude unzipping (pre-extracted, as in a sweep).", "",
              "| simulator | seconds | relative to FMU-CS | peak stroke [m] |", "|---|---:|---:|---:|"]
        for r in single:
            L.append(f"| {r['what']} | {r['seconds']:.4f} | {r['seconds'] / base:.2f} | {r['peak_stroke']:.5f} |")
        L.append("")
    if examples:
        L += ["## Examples: build time and FMU run time against rumoca's simulator", "",
              "| model | build [s] | CS [s] | ME [s] | rumoca [s] | CS/rumoca | ME/rumoca | notes |",
              "|---|---:|---:|---:|---:|---:|---:|---|"]
        for r in examples:
            ru = r.get("rumoca_s")
            notes = "; ".join(str(r[k]) for k in ("error", "cs_error", "me_error", "rumoca_error") if k in r)
            cs = "failed" if "cs_error" in r else _f(r.get("cs_s"), "{:.3f}")
            me = "failed" if "me_error" in r else _f(r.get("me_s"), "{:.3f}")
            cs_ratio = "—" if "cs_error" in r or not ru or "cs_s" not in r else f"{r['cs_s'] / ru:.2f}"
            me_ratio = "—" if "me_error" in r or not ru or "me_s" not in r else f"{r['me_s'] / ru:.2f}"
            L.append(f"| `{r['model']}` | {_f(r.get('build_s'), '{:.1f}')} | {cs} | {me} | {_f(ru, '{:.3f}')} | "
                     f"{cs_ratio} | {me_ratio} | {notes.replace('|', '/')} |")
        L.append("")
    if solver:
        L += ["## Embedded CS solver (tests/solver/bench_solver.c)", "", solver, ""]
    return "\n".join(L) + "\n"


def bench(runs: int = 40, repeats: int = 5, examples: bool = True, rebuild: bool = False,
          out: Path | str = RESULTS, log=None) -> str:
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    t0 = time.perf_counter()
    sweeps = bench_sweep(runs, log) if runs else []
    single = bench_single(repeats, log) if repeats else []
    ex = bench_examples(rebuild, log) if examples else []
    solver = bench_solver(log)
    text = report(single, sweeps, ex, solver, time.perf_counter() - t0)
    from .robust import keep_section  # the section `landinggear robust` writes stays

    io.atomic_write_text(out, keep_section(out, text))
    return text


EPILOG = """Examples:
  make bench                                  # the same as: landinggear bench
  landinggear bench --runs 100 --repeats 10
  landinggear bench --no-examples             # skip the per-example build/run table (faster)"""


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmark sweeps, single runs, builds; writes bench/RESULTS.md",
                       description="Measure sweep throughput (1 and 2 Dask workers), single-run cost (FMU-CS, "
                                   "FMU-ME, rumoca, scipy), per-example build and run times, and the CS solver; "
                                   "print the tables and write bench/RESULTS.md.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=40, help="runs per sweep (default 40)")
    p.add_argument("--repeats", type=int, default=5, help="repetitions of each single run (default 5)")
    p.add_argument("--no-examples", action="store_true", help="skip the per-example table")
    p.add_argument("--rebuild", action="store_true",
                   help="rebuild every example to measure its build time (default: the build seconds that "
                        "fmus/manifest.json recorded when `make fmus` built the current FMU)")
    p.add_argument("--out", default=str(RESULTS), help="Markdown file (default bench/RESULTS.md)")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        text = bench(args.runs, args.repeats, not args.no_examples, args.rebuild, args.out)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(text)
    print(f"-> {args.out}")
    return 0
