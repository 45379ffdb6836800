"""Tolerance and perturbation study of GearWalkBraking with the PBM + fuzzy law on snow and ice.

Question (issue 9): with law = pbmFuzzy, runway = snow and a 120 s horizon, Co-Simulation stops the
aircraft at 69.0 s and Model Exchange not within 120 s; on ice ME gives 54.2 s and CS 52.3 s. Is the
law chaotic there (the stop time depends on every small perturbation), or is one interface wrong?

Each backend runs at several relative tolerances; every backend also runs with the touchdown speed
and the disc friction raised by one part in a million. If the stop time moves by seconds under
these perturbations inside one backend, the spread between backends is that of the dynamics, not
of an interface. Writes validation/studies/fuzzy-tolerance.json and prints a markdown table.

    python validation/studies/fuzzy_tolerance.py [--fmu PATH] [--runs N]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

MODEL = "LandingGear.Examples.GearWalkBraking"
HERE = Path(__file__).resolve().parent
STOP = 120.0
PERTURB = [("data.touchdownSpeed", 77.0), ("discFriction", 0.25)]


def run_fmu(fmu, runway, interface, rtol, extra=None):
    from landinggear.harness.backends import run_fmu as _run

    params = {"law": 3, "runway": RUNWAYS[runway], **(extra or {})}
    r = _run(fmu, MODEL, params, stop_time=STOP, interface=interface, output_interval=0.01,
             relative_tolerance=rtol, record=["aircraftSpeed", "stopTime"], timeout=900)
    return _summary(r)


def run_rumoca(runway, rtol, extra=None):
    from landinggear.simulate import SimulationFailed, simulate

    t0 = time.perf_counter()
    try:
        tr = simulate(MODEL, stop_time=STOP, params={"law": 3.0, "runway": float(RUNWAYS[runway]),
                                                     **(extra or {})}, dt=0.01, rtol=rtol, atol=rtol)
    except SimulationFailed as exc:
        return {"status": "failed", "error": str(exc)[:200], "wall": time.perf_counter() - t0}
    return {"status": "ok", "stopTime": float(tr["stopTime"][-1]), "end": float(tr.time[-1]),
            "vFinal": float(tr["aircraftSpeed"][-1]), "wall": time.perf_counter() - t0,
            "v": _speed_marks(tr.time, tr["aircraftSpeed"])}


def _speed_marks(t, v):
    """The time the speed first falls below 40, 20, 10, 5 and 2 m/s (where the runs part)."""
    out = {}
    for level in (40, 20, 10, 5, 2):
        idx = np.nonzero(np.asarray(v) < level)[0]
        out[str(level)] = float(t[idx[0]]) if len(idx) else None
    return out


def _summary(r):
    if r.time is None:
        return {"status": "failed", "error": (r.error or "")[:200], "wall": r.wall_seconds}
    return {"status": r.status, "stopTime": float(r.values["stopTime"][-1]), "end": r.end_time,
            "vFinal": float(r.values["aircraftSpeed"][-1]), "wall": r.wall_seconds,
            "v": _speed_marks(r.time, r.values["aircraftSpeed"])}


RUNWAYS = {"dry": 1, "wet": 2, "snow": 3, "ice": 4, "icy": 4}  # seed 002's icy is the literal ice


# (runway, backend, relative tolerance, perturbed parameter or None), most telling first: the
# machine is shared, a run takes one to three minutes, and rows are written as they finish
PLAN = [
    ("snow", "fmu-cs", 1e-6, None), ("snow", "fmu-me", 1e-6, None), ("snow", "fmu-cs", 1e-4, None),
    ("snow", "rumoca", 1e-6, None), ("icy", "rumoca", 1e-6, None),
    ("icy", "rumoca", 1e-6, "data.touchdownSpeed"), ("icy", "rumoca", 1e-8, None),
    ("snow", "rumoca", 1e-6, "data.touchdownSpeed"), ("icy", "rumoca", 1e-6, "discFriction"),
    ("snow", "rumoca", 1e-8, None),
    ("icy", "fmu-cs", 1e-6, None), ("icy", "fmu-me", 1e-6, None),
    ("snow", "fmu-cs", 1e-6, "data.touchdownSpeed"), ("snow", "fmu-me", 1e-6, "data.touchdownSpeed"),
    ("snow", "fmu-me", 1e-8, None), ("snow", "fmu-cs", 1e-8, None),
]
# the dry runway of the published case (validation: CS 17.48 s), for the same interface question
DRY_PLAN = [("dry", "rumoca", 1e-6, None), ("dry", "fmu-me", 1e-6, None), ("dry", "fmu-cs", 1e-6, None)]
BASE = dict(PERTURB)


def one(fmu, runway, backend, rtol, perturbed):
    extra = {perturbed: BASE[perturbed] * (1 + 1e-6)} if perturbed else None
    if backend == "rumoca":
        r = run_rumoca(runway, rtol, extra)
    else:
        r = run_fmu(fmu, runway, backend[4:], rtol, extra)
    return {"runway": runway, "backend": backend, "rtol": rtol,
            "perturbation": f"{perturbed} +1e-6" if perturbed else "", **r}


def study(fmu, plan, out: Path):
    rows = json.loads(out.read_text()) if out.exists() else []
    done = {(r["runway"], r["backend"], r["rtol"], r["perturbation"]) for r in rows}
    for runway, backend, rtol, perturbed in plan:
        key = (runway, backend, rtol, f"{perturbed} +1e-6" if perturbed else "")
        if key in done:
            print(_line(next(r for r in rows if (r["runway"], r["backend"], r["rtol"], r["perturbation"]) == key)))
            continue
        rows.append(one(fmu, runway, backend, rtol, perturbed))
        out.write_text(json.dumps(rows, indent=1) + "\n")
        print(_line(rows[-1]), flush=True)
    return rows


def _line(r):
    st = f"{r['stopTime']:.2f}" if r.get("stopTime") is not None and r["stopTime"] < STOP - 1e-6 else "not stopped"
    marks = r.get("v") or {}
    m = " ".join(f"{k}:{v:.2f}" if v is not None else f"{k}:-" for k, v in marks.items())
    return (f"| {r['runway']} | {r['backend']} | {r['rtol']:g} | {r['perturbation'] or '-'} | {st} | "
            f"{r.get('vFinal', float('nan')):.3f} | {m} | {r['wall']:.1f} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=None, help="the GearWalkBraking FMU (default: build/ensure it)")
    ap.add_argument("--runs", type=int, default=None, help="the first RUNS runs of the plan only")
    ap.add_argument("--dry", action="store_true", help="the dry-runway runs instead")
    ap.add_argument("--stop", type=float, default=STOP, help=f"stop time [s] (default {STOP:g})")
    ap.add_argument("--out", default=str(HERE / "fuzzy-tolerance.json"), help="rows so far (resumed)")
    ap.add_argument("--backend", action="append", choices=("fmu-cs", "fmu-me", "rumoca"),
                    help="only the plan's runs of this backend (repeatable; default: all)")
    args = ap.parse_args(argv)
    globals()["STOP"] = args.stop
    fmu = args.fmu
    if fmu is None:
        from landinggear.build import ensure_fmu

        fmu = str(ensure_fmu(MODEL))
    print("| runway | backend | rtol | perturbation | stop time [s] | v(120 s) [m/s] | first below 40/20/10/5/2 m/s [s] | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    plan = [p for p in (DRY_PLAN if args.dry else PLAN) if not args.backend or p[1] in args.backend]
    study(fmu, plan[:args.runs], Path(args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
