"""Issue 10: CPU time of each example's Co-Simulation run, one tree against another, in one run.

    .venv/bin/python bench/before_after.py /path/to/other/checkout [model[:law] ...]

"before" is the other checkout's harness code (its python/) with its FMUs (its fmus/), "after"
this tree's; each case runs once in each, alternating, in fresh processes (process CPU time of
run_fmu, the smallest of 3; the PBM + fuzzy law once), so both see the same machine load.  Also
the largest relative change of the published outputs (the final values of the outputs)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
CASES = ["AntiSkidLanding", "AntiSkidLandingBondGraph", "CoSim.AntiSkidMonolithic", "CoSim.DropTestMonolithic",
         "DropTest", "GearWalkBraking", "GearWalkBraking:2", "GearWalkBraking:3", "NH90CrashLanding",
         "NH90HardLanding", "NoseGearShimmy", "NoseGearShimmyLimitCycle", "NoseGearSteering",
         "PilotBrakingLanding", "TaxiBump"]
ONE = r"""
import sys, json, time
root, fmu, model, params, reps = sys.argv[1], sys.argv[2], sys.argv[3], json.loads(sys.argv[4]), int(sys.argv[5])
sys.path.insert(0, root + "/python")
from fmpy import extract, read_model_description
from landinggear.harness.backends import run_fmu
unz = extract(fmu); md = read_model_description(fmu, validate=False)
best, res = 1e9, None
for _ in range(reps):
    t0 = time.process_time()
    res = run_fmu(fmu, model, parameters=params or None, interface="cs", unzipdir=unz, md=md)
    best = min(best, time.process_time() - t0)
print(json.dumps({"cpu": best, "final": res.final, "end": res.end_time, "status": res.status}, default=str))
"""


def run_one(root: Path, model: str, params: dict, reps: int) -> dict:
    fmu = root / "fmus" / f"{model}.fmu"
    r = subprocess.run([sys.executable, "-c", ONE, str(root), str(fmu), model, json.dumps(params), str(reps)],
                       capture_output=True, text=True, cwd=root)
    if r.returncode != 0:
        raise RuntimeError(f"{model} in {root}: {r.stderr[-500:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def max_rel_change(before: dict, after: dict) -> float:
    return max((abs(after[k] - v) / max(abs(v), 1e-12) for k, v in before.items()
                if isinstance(v, float) and isinstance(after.get(k), float)), default=0.0)


def main(argv: list[str]) -> int:
    other = Path(argv[0]).resolve()
    for case in argv[1:] or CASES:
        name, _, law = case.partition(":")
        params = {"law": int(law)} if law else {}
        model = "LandingGear.Examples." + name
        reps = 1 if law == "3" else 3
        b = run_one(other, model, params, reps)
        a = run_one(HERE, model, params, reps)
        print(json.dumps({"model": name, "params": params, "end": a["end"], "before": b["cpu"], "after": a["cpu"],
                          "speedup": b["cpu"] / a["cpu"], "rt_before": b["end"] / b["cpu"],
                          "rt_after": a["end"] / a["cpu"], "max_rel_change": max_rel_change(b["final"], a["final"]),
                          "status": [b["status"], a["status"]]}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
