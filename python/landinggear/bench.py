"""`landinggear bench` (`make bench`): throughput and cost of the harness, written to bench/RESULTS.md.

1. Sweep throughput (runs/s) with 1 and 2 workers, local and on Dask, the scaling ratio, and peak memory per worker;
2. single-run cost of the two-body drop test: FMU-CS vs FMU-ME (fmpy CVODE) vs rumoca's simulator vs a
   plain scipy integration of the same equations (LandingGear.Examples.CoSim.DropTestMonolithic);
3. per example: build time, and ME / CS run time against rumoca's simulator as
   ratios measured in one run;
4. per example: the CS solver's statistics and CPU time, before (the Rosenbrock methods) and after
   (CVODE), against fmpy's ME + CVODE;
5. the landing runs of issue 10: AntiSkidLanding and GearWalkBraking with every law on every runway,
   in CS (CPU time, real-time factor, solver statistics);
6. the embedded CS solver's own benchmark (tests/solver/bench_solver.c), when it exists;
7. issue 10's goals, each with its target, the figure of this run and whether it is met.

``--only`` runs some of these (the goals table is written from what ran) into a separate file.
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


def scipy_drop(stop_time: float = 0.5, rtol: float = 1e-6, atol: float = 1e-6, t_eval=None):
    """The equations of DropTestMonolithic (StrutAirframe + Tyre, default parameters) with scipy's
    LSODA; with ``t_eval`` its outputs (stroke, tyre force and deflection, axle velocity) at those
    times, as the FMU's are, in ``sol.outputs``. The FMU's tolerances by default: rtol 1e-6 and
    atol = rtol x state nominal (1) = 1e-6 (target/runtime/lg_cosim.c new_solver)."""
    from scipy.integrate import solve_ivp

    M, m, ks, cs, kt, ct, v0, lift, g = 1000.0, 100.0, 2e5, 1e4, 1e6, 2e3, 3.0, 1.0, 9.81

    def f(t, y):
        va, vu, s, dl = y
        ds = vu - va
        fs = ks * s + cs * ds
        ft = max(0.0, kt * dl - ct * vu)
        return [(-(1 - lift) * M * g + fs) / M, (-m * g - fs + ft) / m, ds, -vu]

    sol = solve_ivp(f, (0.0, stop_time), [-v0, -v0, 0.0, 0.0], method="LSODA", rtol=rtol, atol=atol,
                    t_eval=t_eval, dense_output=False)
    va, vu, s, dl = sol.y
    sol.outputs = {"stroke": s, "deflection": dl, "vAxle": vu, "fTyre": np.maximum(0.0, kt * dl - ct * vu)}
    return sol


def _timed(fn, repeats: int) -> tuple[float, float, object]:
    """(median wall time, smallest CPU time, last result) of ``repeats`` calls."""
    walls, cpus, out = [], [], None
    for _ in range(repeats):
        w, c = time.perf_counter(), time.process_time()
        out = fn()
        cpus.append(time.process_time() - c)
        walls.append(time.perf_counter() - w)
    return statistics.median(walls), min(cpus), out


# runs of one simulator back to back in the single-run table (a sweep runs its FMU back to back); the
# first of each block follows the other simulators and pays for their use of the caches
SINGLE_BLOCK = 4


def bench_single(repeats: int, log) -> list[dict]:
    """DropTestMonolithic to 0.5 s, output every 1 ms (the FMU's default experiment: 501 points).
    The FMU as a user's sweep runs it: loaded and instantiated once (FMUSession), reset for every
    run, the harness's own Co-Simulation loop; also one `landinggear run` (load, instantiate, run,
    free: what a single run costs) and fmpy's ME + CVODE. LSODA: the same equations in Python at
    the same output points and tolerances, the same outputs computed. The rows alternate in blocks
    of SINGLE_BLOCK runs (a shared machine: each gets the same load); the first run of a block is
    also kept apart (cold caches)."""
    from fmpy import extract, read_model_description

    from .harness.backends import run_fmu
    from .harness.fmus import ensure
    from .harness.runner import FMUSession
    from .simulate import simulate

    fmu = ensure(DROP)
    unz = extract(str(fmu))
    md = read_model_description(str(fmu), validate=False)
    stop = 0.5
    outs = ["stroke", "fTyre", "deflection", "vAxle"]
    log(f"single run: {DROP} to t={stop} s, {repeats * SINGLE_BLOCK} runs of each, alternating in blocks")
    cs = FMUSession(fmu, "cs", unzipdir=unz, md=md)
    cs_py = FMUSession(fmu, "cs", unzipdir=unz, md=md)  # the same with the harness's Python loop
    me = FMUSession(fmu, "me", unzipdir=unz, md=md)

    def python_loop():
        import os

        saved = os.environ.get("LG_HARNESS_CLOOP")
        os.environ["LG_HARNESS_CLOOP"] = "0"  # read when the instance's loop is chosen (its first run)
        try:
            return cs_py.run(DROP, stop_time=stop, outputs=outs, record=[])
        finally:
            if saved is None:
                os.environ.pop("LG_HARNESS_CLOOP", None)
            else:
                os.environ["LG_HARNESS_CLOOP"] = saved
    try:
        first = cs.run(DROP, stop_time=stop, outputs=outs, record=[])
        grid = np.asarray(first.time)
        cases = [
            ("FMU co-simulation (embedded solver), loaded once, reset per run",
             lambda: cs.run(DROP, stop_time=stop, outputs=outs, record=[])),
            ("FMU co-simulation, loaded once, the harness's Python loop (LG_HARNESS_CLOOP=0)", python_loop),
            ("FMU co-simulation, one `landinggear run` (load + instantiate + run)",
             lambda: run_fmu(fmu, DROP, stop_time=stop, interface="cs", unzipdir=unz, md=md, outputs=outs,
                             record=[])),
            ("FMU model exchange (fmpy CVODE), loaded once, reset per run",
             lambda: me.run(DROP, stop_time=stop, outputs=outs, record=[])),
            ("scipy solve_ivp LSODA, same equations, outputs and points",
             lambda: scipy_drop(stop, t_eval=grid)),
        ]
        samples: dict[str, list] = {name: [] for name, _ in cases}
        cold: dict[str, list] = {name: [] for name, _ in cases}  # CPU of the first run of each block
        last: dict = {}
        for _ in range(repeats):
            for name, fn in cases:
                for k in range(SINGLE_BLOCK):
                    w, c = time.perf_counter(), time.process_time()
                    last[name] = fn()
                    samples[name].append((time.perf_counter() - w, time.process_time() - c))
                    if k == 0:
                        cold[name].append(samples[name][-1][1])
    finally:
        cs.close()
        cs_py.close()
        me.close()
    simulate(DROP, stop_time=stop)  # warm the compile cache once
    t_ru, c_ru, r_ru = _timed(lambda: simulate(DROP, stop_time=stop), repeats)
    ref = scipy_drop(stop, rtol=1e-11, atol=1e-13, t_eval=grid)  # the error of every row against this
    rows = []
    for name, _ in cases:
        out = last[name]
        stroke = np.asarray(out.outputs["stroke"] if hasattr(out, "outputs") else out.values["stroke"], float)
        err = float(np.max(np.abs(stroke - ref.outputs["stroke"]))) if len(stroke) == len(grid) else float("nan")
        rows.append({"what": name, "seconds": statistics.median(w for w, _ in samples[name]),
                     "cpu_seconds": min(c for _, c in samples[name]), "cpu_seconds_cold": min(cold[name]),
                     "peak_stroke": float(np.max(stroke)),
                     "points": len(stroke), "stroke_error": err})
    rows.append({"what": "rumoca simulator", "seconds": t_ru, "cpu_seconds": c_ru,
                 "peak_stroke": float(np.max(r_ru["stroke"])), "points": len(r_ru["stroke"]),
                 "stroke_error": float("nan")})
    return rows


def bench_sweep(n_runs: int, log, tiny_runs: int = 2000, rounds: int = 3) -> list[dict]:
    """Two workloads: tiny runs (the harness overhead dominates; ``tiny_runs`` of them, enough to
    last seconds at hundreds of runs/s) and ~0.2 s runs (the FMU dominates; a forcing wHang in the
    test model makes its integrator take small steps). Each workload runs on the local workers (the
    default) and on a Dask LocalCluster, on 1 and 2 workers, alternating, ``rounds`` times; the best
    round of each counts (the machine is shared: the best round is the one least disturbed by other
    load)."""
    from .harness.fmus import ensure
    from .sweep import EXECUTORS

    fmu = ensure(SWEEP_MODEL)
    rows = []
    for label, extra, n in (("tiny runs", {}, tiny_runs or n_runs), ("0.2 s runs", {"wHang": 1e5}, n_runs)):
        for executor in EXECUTORS:
            best: dict[int, dict] = {}
            for rnd in range(rounds):
                for workers in (1, 2):
                    row = _sweep_row(fmu, label, extra, n, rnd, workers, executor, log)
                    row["rounds"] = rounds
                    if workers not in best or row["runs_per_s"] > best[workers]["runs_per_s"]:
                        best[workers] = row
            rows += [best[1], best[2]]
    return rows


def _sweep_row(fmu, label: str, extra: dict, n: int, rnd: int, workers: int, executor: str, log) -> dict:
    """One sweep of ``n`` runs of SWEEP_MODEL on ``workers`` workers of ``executor``, as a table row."""
    import os

    from .sweep import parse_spec, sweep

    spec = parse_spec({"model": SWEEP_MODEL, "design": "lhs", "samples": n, "seed": 1 + rnd,
                       "parameters": {"k": {"min": 5e4, "max": 2e5}, "d": {"min": 500.0, "max": 4000.0}, **extra},
                       "run": {"stop_time": 0.2 if not extra else 0.08, "timeout_s": 60}}, "bench")
    with tempfile.TemporaryDirectory() as d:
        log(f"sweep ({label}, {executor}, round {rnd + 1}): {n} runs of {SWEEP_MODEL} on {workers} worker(s)")
        load = os.getloadavg()[0]
        t0 = time.perf_counter()
        df = sweep(spec, Path(d) / "r.parquet", workers=workers, progress=False, plot=False, fmu=fmu,
                   executor=executor)
        total = time.perf_counter() - t0
    tm = df.attrs.get("timing", {})
    mem = df.groupby("worker")["peak_rss_mb"].max()
    phase = tm.get("runs_seconds", total)
    return {"workload": label, "executor": executor, "workers": workers, "runs": len(df),
            "ok": int((df["status"] == "ok").sum()), "load": load,
            "runs_seconds": phase, "total_seconds": total,
            "startup_seconds": tm.get("startup_seconds", float("nan")),
            "runs_per_s": len(df) / phase,
            "busy": float(df["run_seconds"].sum()) / (workers * phase),
            "peak_mb": float(mem.max()) if len(mem) else float("nan"),
            "median_run_s": float(df["run_seconds"].median()),
            "cpu": dict(tm.get("cpu_seconds") or {})}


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


CS_METHODS = (("rosenbrock", "before: Rosenbrock (ROS34PW2 / RODAS4 by Jacobian cost)"),
              ("cvode", "after: CVODE (BDF, Jacobian reuse)"))
_STATS = ("steps", "rejected", "rhs", "jacobians", "LU", "indicator evaluations", "roots", "resets")


def _solver_stats(log_lines) -> dict:
    """The counts of the FMU's last 'solver: N steps, ...' log line (fmi2Terminate)."""
    import re

    line = next((m for m in reversed(log_lines) if re.search(r"solver: \d+ steps", m)), "")
    return {k: int(m.group(1)) for k in _STATS for m in [re.search(rf"(\d+) {k}\b", line)] if m}


def _cpu_time(fn, repeats: int):
    """Smallest process CPU time of repeats calls (robust to other load on a shared machine)."""
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def _experiment(md) -> tuple[float, float]:
    """(stop time, communication step) of the default experiment (at most 20000 steps)."""
    exp = md.defaultExperiment
    stop = float(exp.stopTime) if exp is not None and exp.stopTime else 1.0
    step = float(exp.stepSize) if exp is not None and exp.stepSize else stop / 500
    return stop, (stop / 500 if stop / step > 20000 else step)


def _logged_stats(unz: str, md, start_values: dict | None = None) -> dict:
    """The solver statistics of one CS run of the default experiment with debug logging (the FMU
    logs them at fmi2Terminate)."""
    import fmpy

    lines: list[str] = []
    stop, step = _experiment(md)
    fmpy.simulate_fmu(unz, validate=False, fmi_type="CoSimulation", stop_time=stop, output_interval=step,
                      debug_logging=True, model_description=md, start_values=start_values or {},
                      logger=lambda c, i, st, cat, msg: lines.append(
                          msg.decode("utf-8", "replace") if isinstance(msg, bytes) else str(msg)))
    return _solver_stats(lines)


LANDING = "LandingGear.Examples.AntiSkidLanding"
GEAR_WALK = "LandingGear.Examples.GearWalkBraking"
LAWS = ("deceleration", "pbm", "pbmFuzzy")   # Controllers.BrakingLaws.Law, values 1..3
RUNWAYS = ("dry", "wet", "snow", "ice")       # Tyres.Friction.RunwayCondition, values 1..4


def landing_cases() -> list[tuple[str, str, dict]]:
    """(label, model, parameters) of the landing runs of issue 10: AntiSkidLanding's default stop and
    GearWalkBraking with every braking law on every runway."""
    cases = [("AntiSkidLanding", LANDING, {})]
    for i, law in enumerate(LAWS, 1):
        cases += [(f"GearWalkBraking {law} {rw}", GEAR_WALK, {"law": i, "runway": j})
                  for j, rw in enumerate(RUNWAYS, 1)]
    return cases


def _built_example(model: str, log, section: str):
    """(fmu, unzipped directory, model description) of an example built from this tree, or None
    when its build fails (logged; the examples table reports the failure)."""
    from fmpy import extract, read_model_description

    from . import build
    try:
        fmu = build.ensure_fmu(model)
    except Exception as exc:
        log(f"{section}: {model}: {str(exc).splitlines()[0][:120]}")
        return None
    return fmu, extract(str(fmu)), read_model_description(str(fmu), validate=False)


def bench_landing(log, repeats: int = 5, long_cpu: float = 1.0) -> list[dict]:
    """The landing runs in CS: the CPU time of a run with the FMU loaded once and reset per run (as
    a sweep runs it; the smallest of ``repeats``, a run of more than ``long_cpu`` s once), the
    simulated time (the default experiment) and the solver statistics of a logged run."""
    from .harness.runner import FMUSession

    rows = []
    for model in dict.fromkeys(m for _, m, _ in landing_cases()):
        built = _built_example(model, log, "landing runs")
        if built is None:
            continue
        fmu, unz, md = built
        session = FMUSession(fmu, "cs", unzipdir=unz, md=md)
        try:
            for label, m, params in (c for c in landing_cases() if c[1] == model):
                log(f"landing runs: {label}")
                best, res = float("inf"), None
                for k in range(repeats):
                    t0 = time.process_time()
                    res = session.run(model, params or None, outputs=[], record=[])
                    best = min(best, time.process_time() - t0)
                    if best > long_cpu:
                        break
                rows.append({"case": label, "model": model, "parameters": params, "cpu_s": best,
                             "end_time": res.end_time, "status": res.status,
                             "stats": _logged_stats(unz, md, params)})
        finally:
            session.close()
    return rows


def _rej_pct(st: dict) -> float:
    return 100.0 * st.get("rejected", 0) / max(1, st.get("steps", 0) + st.get("rejected", 0))


def _landing_report(rows: list[dict]) -> list[str]:
    L = ["## Landing runs in Co-Simulation (issue 10)", "",
         "AntiSkidLanding (its default stop) and GearWalkBraking with every braking law on every runway, "
         "the CS FMU with its embedded CVODE: CPU seconds of one run with the FMU loaded once and reset "
         "per run (as a sweep runs it; the smallest of 5, a run over 1 s once), the simulated time (the "
         "default experiment: AntiSkidLanding ends when the aircraft has stopped, GearWalkBraking runs its "
         "30 s, which holds the whole stop on the dry runway), the real-time factor (simulated / CPU time) and the "
         "solver's statistics from a logged run (columns as in the CS solver table).", "",
         "| case | simulated [s] | CPU [s] | x real time | steps | rejected | rej. % | rhs | Jacobians | LU | roots | resets |",
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        st = r["stats"]
        rt = r["end_time"] / r["cpu_s"] if r["cpu_s"] > 0 else float("nan")
        status = "" if r["status"] != "failed" else " (failed)"
        L.append(f"| {r['case']}{status} | {r['end_time']:.2f} | {r['cpu_s']:.4f} | {rt:.0f} | "
                 + " | ".join(str(st.get(k, "—")) for k in ("steps", "rejected")) + f" | {_rej_pct(st):.1f} | "
                 + " | ".join(str(st.get(k, "—")) for k in ("rhs", "jacobians", "LU", "roots", "resets")) + " |")
    L.append("")
    return L


def bench_cs_solver(log, repeats: int = 3, examples_rows: list[dict] | None = None) -> list[dict]:
    """Per example: the CS solver before (LG_CS_METHOD=rosenbrock) and after (cvode): its
    statistics (debug log of fmi2Terminate) and the CPU time of a run, with fmpy's ME + CVODE on
    the same FMU for comparison."""
    import os

    from .harness.backends import run_fmu

    rows = []
    saved = os.environ.get("LG_CS_METHOD")
    saved_er = os.environ.get("LG_EXPLICIT_RUN")
    try:
        for model in library.example_models():
            built = _built_example(model, log, "CS solver")
            if built is None:
                continue
            fmu, unz, md = built
            log(f"CS solver: {model}")
            row = {"model": model}
            for meth, _ in CS_METHODS:
                os.environ["LG_CS_METHOD"] = meth
                # before: also the generated code's evaluation of that time, one call per explicit
                # block (the runtime reads LG_EXPLICIT_RUN when the FMU is instantiated)
                os.environ["LG_EXPLICIT_RUN"] = "0" if meth == "rosenbrock" else "1"
                stats = _logged_stats(unz, md)
                secs, res = _cpu_time(lambda: run_fmu(fmu, model, interface="cs", unzipdir=unz, md=md), repeats)
                row[meth] = {"seconds": secs, "stats": stats, "status": res.status,
                             "end_time": res.end_time, "final": res.final}
            os.environ.pop("LG_CS_METHOD", None)
            os.environ.pop("LG_EXPLICIT_RUN", None)
            row["me_s"], _ = _cpu_time(lambda: run_fmu(fmu, model, interface="me", unzipdir=unz, md=md), repeats)
            ru = next((r.get("rumoca_s") for r in examples_rows or [] if r.get("model") == model), None)
            row["rumoca_s"] = ru
            rows.append(row)
    finally:
        if saved is None:
            os.environ.pop("LG_CS_METHOD", None)
        else:
            os.environ["LG_CS_METHOD"] = saved
        if saved_er is None:
            os.environ.pop("LG_EXPLICIT_RUN", None)
        else:
            os.environ["LG_EXPLICIT_RUN"] = saved_er
    return rows


def _cs_solver_report(rows: list[dict]) -> list[str]:
    L = ["## Co-Simulation solver: before / after (issue 10)", "",
         "Each example's CS FMU with the embedded solver before (`LG_CS_METHOD=rosenbrock`: ROS34PW2 or "
         "RODAS4, chosen by Jacobian cost; with `LG_EXPLICIT_RUN=0`, the explicit algebraic blocks solved by one "
         "call each as the generated code of the filing did, the same values to the bit) and after (the default: SUNDIALS CVODE, BDF with modified Newton "
         "and Jacobian/LU reuse, linked statically). CPU seconds of one `run_fmu` (fmpy, output every "
         "experiment interval; smallest of 3, process time), the real-time factor (simulated / CPU time), "
         "fmpy's ME + CVODE on the same FMU, rumoca's simulator (wall time, from the table above) and the "
         "solver's statistics from its log at fmi2Terminate (LU: factorisations of the iteration matrix; "
         "ind.: indicator evaluations; resets: restarts after events and at the start).", "",
         "| model | solver | CPU [s] | x real time | ME/CS | rumoca/CS | steps | rejected | rej. % | rhs | Jacobians | LU | ind. | roots | resets | max rel. change of outputs |",
         "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        base = r.get("rosenbrock", {}).get("final", {})
        for meth, label in CS_METHODS:
            d = r.get(meth)
            if not d:
                continue
            st, secs = d["stats"], d["seconds"]
            rej = _rej_pct(st)
            change = "—"
            if meth != "rosenbrock" and base:
                diffs = [abs(d["final"][k] - v) / max(abs(v), 1e-12) for k, v in base.items()
                         if isinstance(v, float) and isinstance(d["final"].get(k), float) and np.isfinite(v)]
                change = f"{max(diffs):.1e}" if diffs else "—"
            ru = r.get("rumoca_s")
            L.append(f"| `{r['model'].rsplit('.', 1)[-1]}` | {label.split(':')[0]} | {secs:.4f} | "
                     f"{d['end_time'] / secs if secs > 0 else float('nan'):.0f} | {r['me_s'] / secs:.2f} | "
                     f"{_f(ru / secs if ru else None, '{:.2f}')} | "
                     + " | ".join(str(st.get(k, "—")) for k in ("steps", "rejected")) + f" | {rej:.1f} | "
                     + " | ".join(str(st.get(k, "—")) for k in _STATS[2:]) + f" | {change} |")
    L.append("")
    return L


IMPACT = ("LandingGear.Examples.DropTest", "LandingGear.Examples.NH90HardLanding",
          "LandingGear.Examples.NH90CrashLanding")


def _goal(goal: str, target: str, measured: str | None, met: bool | None) -> dict:
    return {"goal": goal, "target": target, "measured": measured or "not measured in this run",
            "met": None if measured is None else met}


def _short(model: str) -> str:
    return model.rsplit(".", 1)[-1]


def goals(single=None, sweeps=None, cs_solver=None, landing=None) -> list[dict]:
    """Issue 10's goals from this run's tables: goal, target, the measured figure and whether it is
    met (None: not measured in this run)."""
    single, sweeps, cs_solver, landing = single or [], sweeps or [], cs_solver or [], landing or []
    G = []
    asl = next((r for r in landing if r["model"] == LANDING and not r["parameters"]), None)
    rt = asl and asl["end_time"] / asl["cpu_s"]
    G.append(_goal("AntiSkidLanding CS real-time factor", ">= 300x (<= 25 ms CPU for the 7.4 s stop)",
                   asl and f"{rt:.0f}x ({1e3 * asl['cpu_s']:.1f} ms CPU for {asl['end_time']:.2f} s)", bool(rt and rt >= 300)))
    after = [r for r in cs_solver if r.get("cvode") and r["cvode"]["seconds"] > 0]
    if after:
        worst = min(after, key=lambda r: r["me_s"] / r["cvode"]["seconds"])
        x = worst["me_s"] / worst["cvode"]["seconds"]
        G.append(_goal("every example's CS FMU faster than fmpy ME + CVODE on the same FMU", "ME / CS > 1",
                       f"lowest ME / CS {x:.2f} (`{_short(worst['model'])}`)", x > 1))
    else:
        G.append(_goal("every example's CS FMU faster than fmpy ME + CVODE on the same FMU", "ME / CS > 1", None, None))
    ru = [r for r in after if r.get("rumoca_s")]
    if ru:
        worst = min(ru, key=lambda r: r["rumoca_s"] / r["cvode"]["seconds"])
        x = worst["rumoca_s"] / worst["cvode"]["seconds"]
        G.append(_goal("every example's CS FMU faster than rumoca's simulator", ">= 3x",
                       f"lowest rumoca / CS {x:.1f} (`{_short(worst['model'])}`; rumoca wall time, CS CPU time)", x >= 3))
    else:
        G.append(_goal("every example's CS FMU faster than rumoca's simulator", ">= 3x", None, None))
    if landing:
        worst = min(landing, key=lambda r: r["end_time"] / r["cpu_s"] if r["cpu_s"] > 0 else 0.0)
        x = worst["end_time"] / worst["cpu_s"]
        failed = [r["case"] for r in landing if r["status"] == "failed"]
        G.append(_goal("landing runs (AntiSkidLanding, GearWalkBraking: every law and runway) in CS", ">= 50x real time",
                       f"lowest {x:.0f}x ({worst['case']})" + (f"; failed: {', '.join(failed)}" if failed else ""),
                       x >= 50 and not failed))
    else:
        G.append(_goal("landing runs (AntiSkidLanding, GearWalkBraking: every law and runway) in CS", ">= 50x real time",
                       None, None))
    imp = [r for r in cs_solver if r["model"] in IMPACT and r.get("cvode") and r.get("rosenbrock")]
    if imp:
        ratios = {_short(r["model"]): r["rosenbrock"]["seconds"] / r["cvode"]["seconds"] for r in imp}
        G.append(_goal("impact cases (DropTest, NH90HardLanding, NH90CrashLanding) faster than at the issue's filing",
                       ">= 3x (CS CPU time against the Rosenbrock solver and block-by-block evaluation of that time, `LG_CS_METHOD=rosenbrock LG_EXPLICIT_RUN=0`, same run)",
                       ", ".join(f"{k} {v:.1f}x" for k, v in ratios.items()), min(ratios.values()) >= 3))
    else:
        G.append(_goal("impact cases (DropTest, NH90HardLanding, NH90CrashLanding) faster than at the issue's filing",
                       ">= 3x", None, None))
    rej = [(f"`{_short(r['model'])}`", _rej_pct(r["cvode"]["stats"])) for r in after if r["cvode"]["stats"]]
    rej += [(r["case"], _rej_pct(r["stats"])) for r in landing if r["stats"]]
    if rej:
        over = [f"{k} {v:.1f} %" for k, v in rej if v >= 10]
        top = max(rej, key=lambda kv: kv[1])
        G.append(_goal("rejected steps on every example and landing run", "< 10 % of the step attempts",
                       f"highest {top[1]:.1f} % ({top[0]})" + (f"; at or over 10 %: {', '.join(over)}" if over else ""),
                       not over))
    else:
        G.append(_goal("rejected steps on every example and landing run", "< 10 % of the step attempts", None, None))
    n_stats = sum(1 for r in after if r["cvode"]["stats"])
    G.append(_goal("solver statistics per example in bench/RESULTS.md", "a table: steps, rejected, rhs, Jacobians, LU, events, roots",
                   f"{n_stats} of {len(after)} examples in the CS solver table" if after else None,
                   bool(after) and n_stats == len(after)))
    fmu = next((r for r in single if r["what"].startswith("FMU co-simulation (embedded solver)")), None)
    lsoda = next((r for r in single if r["what"].startswith("scipy")), None)
    if fmu and lsoda and fmu["cpu_seconds"] > 0:
        x = lsoda["cpu_seconds"] / fmu["cpu_seconds"]
        G.append(_goal("DropTestMonolithic CS against scipy LSODA on the same equations", ">= 10x faster (CPU time)",
                       f"{x:.1f}x", x >= 10))
    else:
        G.append(_goal("DropTestMonolithic CS against scipy LSODA on the same equations", ">= 10x faster (CPU time)", None, None))
    sweeps = [r for r in sweeps if r.get("executor", "local") == "local"]  # the goals are the default's
    tiny = [r for r in sweeps if r["workload"] == "tiny runs"]
    if tiny:
        per = {r["workers"]: r["runs_per_s"] / r["workers"] for r in tiny}
        G.append(_goal("sweep overhead: tiny runs per worker", ">= 300 runs/s",
                       ", ".join(f"{v:.0f} runs/s per worker with {k}" for k, v in sorted(per.items())),
                       min(per.values()) >= 300))
    else:
        G.append(_goal("sweep overhead: tiny runs per worker", ">= 300 runs/s", None, None))
    fmu_bound = [r for r in sweeps if r["workload"] == "0.2 s runs"]
    if len(fmu_bound) == 2:
        x = fmu_bound[1]["runs_per_s"] / fmu_bound[0]["runs_per_s"]
        G.append(_goal("sweep scaling from 1 to 2 workers on FMU-bound runs", ">= 1.8", f"{x:.2f} (wall time)", x >= 1.8))
    else:
        G.append(_goal("sweep scaling from 1 to 2 workers on FMU-bound runs", ">= 1.8", None, None))
    return G


def _goals_report(G: list[dict]) -> list[str]:
    L = ["## Issue 10's goals in this run", "",
         "Written by `landinggear bench` from the tables of this file (this run): each goal of issue 10, its "
         "target, the figure measured and whether it is met. The machine is shared: the figures are those "
         "of this run at the load given at the top.", "",
         "| goal | target | measured | met |", "|---|---|---|---|"]
    for g in G:
        met = "—" if g["met"] is None else ("met" if g["met"] else "**not met**")
        L.append(f"| {g['goal']} | {g['target']} | {g['measured']} | {met} |")
    L.append("")
    return L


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


def _cpu_per_run(r: dict) -> float | None:
    cpu = r.get("cpu") or {}
    return sum(cpu.values()) / r["runs"] if cpu and r.get("runs") else None


def _cpu_scaling(pair: list[dict]) -> float | None:
    """The 2-worker / 1-worker scaling that the CPU time implies on two free cores: 2 x (CPU per
    run with 1 worker) / (CPU per run with 2 workers), i.e. what the second worker would add if
    both cores were free; the wall-time ratio is that bounded by the other load of the machine."""
    one, two = _cpu_per_run(pair[0]), _cpu_per_run(pair[1])
    return 2.0 * one / two if one and two else None


def _sweep_cpu_table(sweeps: list[dict]) -> list[str]:
    if not any(r.get("cpu") for r in sweeps):
        return []
    L = ["CPU time of the run phase by process (psutil: user + system), per run: the run processes "
         "(the FMU and the run's Python), the Dask workers (chunks, pipes to the run process; none with the "
         "local workers) and this process (the sweep: with the local workers their threads, with Dask the "
         "client and the scheduler). The machine's other load does not inflate these much, so they carry "
         "the comparison when the wall times are noisy.", "",
         "| workload | executor | workers | CPU per run [ms] | run processes [ms] | Dask workers [ms] | sweep process [ms] | runs per CPU second |",
         "|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in sweeps:
        cpu, n = r.get("cpu") or {}, max(1, r["runs"])
        tot = _cpu_per_run(r)
        if tot is None:
            continue
        L.append(f"| {r['workload']} | {r.get('executor', 'local')} | {r['workers']} | {1e3 * tot:.3f} | {1e3 * cpu.get('run processes', 0) / n:.3f} | "
                 f"{1e3 * cpu.get('workers', 0) / n:.3f} | {1e3 * cpu.get('client', 0) / n:.3f} | {1 / tot:.0f} |")
    L.append("")
    return L


def _single_report(single: list[dict]) -> list[str]:
    base_w, base_c = single[0]["seconds"], single[0]["cpu_seconds"]
    L = ["## Single-run cost: two-body drop test", "",
         f"`{DROP}` (airframe, linear strut, axle, tyre; 4 states) to t = 0.5 s with output every 1 ms (the "
         "FMU's default experiment: 501 points of stroke, tyre force, tyre deflection and axle velocity). "
         "The FMU as a sweep (`landinggear sweep`) runs it: loaded and instantiated once, fmi2Reset per run, "
         "the harness's Co-Simulation loop in C (harness/cloop.c); a single `landinggear run` also loads and "
         "instantiates the FMU. LSODA runs the same equations in Python at the FMU's tolerances (rtol 1e-6, "
         "atol 1e-6 = rtol x state nominal) with the same outputs at the same 501 points (`t_eval`). The "
         f"rows alternate in blocks of {SINGLE_BLOCK} runs of one simulator back to back, as a sweep runs its "
         "FMU; *wall* is the median, *CPU* the smallest process time (robust to other load on the shared "
         "machine); *CPU, cold* the smallest of the first runs of the blocks, each right after the other "
         "simulators (their use of the caches costs the small runs most). *stroke error*: the largest "
         "difference of the stroke from LSODA at rtol 1e-11 over the 501 points.", "",
         "| simulator | wall [s] | CPU [s] | CPU relative to FMU-CS | CPU, cold [s] | points | peak stroke [m] "
         "| stroke error [m] |",
         "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in single:
        L.append(f"| {r['what']} | {r['seconds']:.5f} | {r['cpu_seconds']:.5f} | {r['cpu_seconds'] / base_c:.2f} | "
                 f"{_f(r.get('cpu_seconds_cold'), '{:.5f}')} | {r.get('points', '—')} | {r['peak_stroke']:.5f} | "
                 f"{_f(r.get('stroke_error'), '{:.1e}')} |")
    lsoda = next((r for r in single if r["what"].startswith("scipy")), None)
    if lsoda:
        L += ["", f"- LSODA / FMU-CS (loaded once): **{lsoda['cpu_seconds'] / base_c:.1f}x** in CPU time, "
                  f"**{lsoda['seconds'] / base_w:.1f}x** in wall time"]
        if lsoda.get("cpu_seconds_cold") and single[0].get("cpu_seconds_cold"):
            L.append(f"- the first runs of the blocks only (cold caches): "
                     f"**{lsoda['cpu_seconds_cold'] / single[0]['cpu_seconds_cold']:.1f}x** in CPU time")
    L.append("")
    return L


def report(single, sweeps, examples, solver, seconds, cs_solver=None, landing=None, loads=None,
           only=None) -> str:
    import platform

    L = ["# Benchmark results", "",
         f"`landinggear bench` on {platform.node()} ({platform.machine()}, {__import__('os').cpu_count()} CPUs, "
         f"Python {platform.python_version()}), {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
         f"{seconds:.0f} s in total"
         + (f"; only {', '.join(only)} (`--only`)" if only else "") + "."
         + (f" Machine load (1-minute average, `os.getloadavg`): {loads[0]:.1f} at the start, {loads[1]:.1f} at "
            "the end; compare ratios within one run." if loads else ""), ""]
    L += _goals_report(goals(single, sweeps, cs_solver, landing))
    if sweeps:
        L += ["## Sweep throughput", "",
              f"Latin-hypercube sweeps of `{SWEEP_MODEL}` on the local workers (`--executor local`, the "
              "default: threads of the sweep's process) and on a Dask LocalCluster (`--executor dask`). Each "
              "worker keeps one isolated run process that loads and instantiates the FMU once (fmi2Reset "
              "between runs) and is replaced when a run crashes or hangs; a chunk carries about 0.5 s of "
              "runs. The goals are measured on the local workers. runs/s from "
              "the first submission to the last result; the start-up (cluster, run processes, loading the "
              "FMU) is in the total only. *Tiny runs* (well under 1 ms of FMU time) measure the harness "
              "overhead; *0.2 s runs* (a fast forcing, `wHang = 1e5`, makes the FMU's integrator work) "
              "measure scaling when the FMU dominates. Each row is the best of "
              f"{sweeps[0].get('rounds', 1)} alternating rounds (the machine is shared; *load* is its 1-minute "
              "load average when the row started). *busy* = summed run time / (workers x run phase): the "
              "share of the workers' time spent inside runs. Peak memory is the largest resident set of a "
              "worker's run process.", "",
              "| workload | executor | workers | runs | ok | runs/s | run phase [s] | start-up [s] | total [s] | median run [s] | busy | load | peak memory per worker [MB] |",
              "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for r in sweeps:
            L.append(f"| {r['workload']} | {r.get('executor', 'local')} | {r['workers']} | {r['runs']} | {r['ok']} | {r['runs_per_s']:.1f} | "
                     f"{r['runs_seconds']:.2f} | {_f(r.get('startup_seconds'), '{:.2f}')} | {r['total_seconds']:.2f} | "
                     f"{_f(r['median_run_s'], '{:.4f}')} | {_f(r.get('busy'), '{:.2f}')} | "
                     f"{_f(r.get('load'), '{:.1f}')} | {_f(r['peak_mb'], '{:.0f}')} |")
        L.append("")
        L += _sweep_cpu_table(sweeps)
        for label, ex in dict.fromkeys((r["workload"], r.get("executor", "local")) for r in sweeps):
            pair = [r for r in sweeps if r["workload"] == label and r.get("executor", "local") == ex]
            if len(pair) == 2:
                proj = _cpu_scaling(pair)
                L.append(f"- scaling ratio 2 workers / 1 worker, {label}, {ex}: "
                         f"**{pair[1]['runs_per_s'] / pair[0]['runs_per_s']:.2f}** in wall time"
                         + (f"; from CPU time: **{proj:.2f}**" if proj else ""))
        for ex in dict.fromkeys(r.get("executor", "local") for r in sweeps):
            tiny = [r for r in sweeps if r["workload"] == "tiny runs" and r.get("executor", "local") == ex]
            if tiny:
                L.append(f"- tiny runs per second per worker, {ex}: **{tiny[0]['runs_per_s']:.0f}** (1 worker), "
                         f"**{tiny[-1]['runs_per_s'] / tiny[-1]['workers']:.0f}** (2 workers)")
        L.append("")
    if single:
        L += _single_report(single)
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
    if cs_solver:
        L += _cs_solver_report(cs_solver)
    if landing:
        L += _landing_report(landing)
    if solver:
        L += ["## Embedded CS solver (tests/solver/bench_solver.c)", "", solver, ""]
    return "\n".join(L) + "\n"


SECTIONS = ("sweep", "single", "examples", "cs-solver", "landing", "solver")
PARTIAL = library.REPO_ROOT / "build" / "bench" / "RESULTS-partial.md"


def bench(runs: int = 80, repeats: int = 5, examples: bool = True, rebuild: bool = False,
          out: Path | str | None = RESULTS, log=None, tiny_runs: int = 2000, rounds: int = 3,
          only: list[str] | None = None) -> str:
    """Every section (``only``: those named, from SECTIONS; the goals table is written from what
    ran; ``examples=False`` leaves out the examples, CS solver and landing tables)."""
    import os

    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    want = set(only or SECTIONS)
    if not examples:
        want -= {"examples", "cs-solver", "landing"}
    unknown = want - set(SECTIONS)
    if unknown:
        raise HarnessError(f"unknown bench section(s) {', '.join(sorted(unknown))}: choose from {', '.join(SECTIONS)}")
    t0, load0 = time.perf_counter(), os.getloadavg()[0]
    sweeps = bench_sweep(runs, log, tiny_runs, rounds) if runs and "sweep" in want else []
    single = bench_single(repeats, log) if repeats and "single" in want else []
    ex = bench_examples(rebuild, log) if "examples" in want else []
    cs = bench_cs_solver(log, examples_rows=ex) if "cs-solver" in want else []
    landing = bench_landing(log) if "landing" in want else []
    solver = bench_solver(log) if "solver" in want else None
    text = report(single, sweeps, ex, solver, time.perf_counter() - t0, cs, landing,
                  (load0, os.getloadavg()[0]), [k for k in SECTIONS if k in want] if only else None)
    if out is None:
        out = PARTIAL if only else RESULTS
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    from .robust import keep_section  # the section `landinggear robust` writes stays

    io.atomic_write_text(out, text if only else keep_section(out, text))
    return text


EPILOG = """Examples:
  make bench                                  # the same as: landinggear bench
  landinggear bench --runs 100 --repeats 10
  landinggear bench --no-examples             # skip the per-example tables (faster)
  landinggear bench --only landing,cs-solver  # some sections, into build/bench/RESULTS-partial.md"""


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmark sweeps, single runs, builds; writes bench/RESULTS.md",
                       description="Measure sweep throughput (1 and 2 workers, local and on Dask), single-run cost (FMU-CS, "
                                   "FMU-ME, rumoca, scipy), per-example build and run times, and the CS solver; "
                                   "print the tables and write bench/RESULTS.md.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=80,
                   help="runs per sweep of 0.2 s runs (default 80: the last run of a 2-worker sweep, which one "
                        "worker finishes alone, is then a small share of its time)")
    p.add_argument("--tiny-runs", type=int, default=2000, help="runs per sweep of tiny runs (default 2000)")
    p.add_argument("--rounds", type=int, default=3, help="alternating 1/2-worker rounds per sweep workload (default 3)")
    p.add_argument("--repeats", type=int, default=5, help="repetitions of each single run (default 5)")
    p.add_argument("--no-examples", action="store_true", help="skip the per-example table")
    p.add_argument("--rebuild", action="store_true",
                   help="rebuild every example to measure its build time (default: the build seconds that "
                        "fmus/manifest.json recorded when `make fmus` built the current FMU)")
    p.add_argument("--out", default=None,
                   help="Markdown file (default bench/RESULTS.md; with --only build/bench/RESULTS-partial.md)")
    p.add_argument("--only", default=None, metavar="SECTIONS",
                   help="comma-separated sections to run, of " + ", ".join(SECTIONS) + " (the goals table is "
                        "written from them; the file is build/bench/RESULTS-partial.md unless --out is given)")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        only = [k.strip() for k in args.only.split(",") if k.strip()] if args.only else None
        text = bench(args.runs, args.repeats, not args.no_examples, args.rebuild, args.out,
                     tiny_runs=args.tiny_runs, rounds=args.rounds, only=only)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(text)
    print(f"-> {args.out or (PARTIAL if args.only else RESULTS)}")
    return 0
