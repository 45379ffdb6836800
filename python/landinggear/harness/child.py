"""The isolated child process of sweep runs: ``python -m landinggear.harness.child < task.json``
(one run), or ``... --serve`` (one task per stdin line; the Dask worker keeps it alive between runs).

It prints one line ``@@RESULT@@ {json}`` per run on stdout. Running each run in its own process means a
crashing FMU (segfault) or a hanging one (killed at the timeout) only fails that run.
"""

from __future__ import annotations

import json
import resource
import sys

MARK = "@@RESULT@@ "


def execute(task: dict) -> dict:
    from .backends import run_fmu, run_rumoca

    if task.get("backend") == "_selftest_crash":  # used by the tests: a run that segfaults
        import os
        import signal

        os.kill(os.getpid(), signal.SIGSEGV)
    if task.get("backend", "fmu") == "fmu":
        res = run_fmu(task["fmu"], task["model"], task.get("values"), stop_time=task.get("stop_time"),
                      interface=task.get("interface", "cs"), output_interval=task.get("output_interval"),
                      outputs=task.get("outputs"), unzipdir=task.get("unzipdir"))
    else:
        res = run_rumoca(task["model"], task.get("values"), stop_time=task.get("stop_time"),
                         output_interval=task.get("output_interval"), outputs=task.get("outputs"))
    return {"status": res.status, "error": res.error, "final": res.final,
            "wall_seconds": res.wall_seconds, "end_time": res.end_time}


def _one(task: dict) -> dict:
    try:
        out = execute(task)
    except Exception as exc:  # anything unexpected still becomes a failed run with its reason
        out = {"status": "failed", "error": f"{type(exc).__name__}: {exc}", "final": {}, "wall_seconds": 0.0}
    out["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return out


def main() -> int:
    if "--serve" in sys.argv:  # persistent child: one task per stdin line, one result per stdout line
        for line in sys.stdin:
            if not line.strip():
                continue
            out = _one(json.loads(line))
            sys.stdout.write(MARK + json.dumps(out) + "\n")
            sys.stdout.flush()
        return 0
    out = _one(json.loads(sys.stdin.read()))
    sys.stdout.write(MARK + json.dumps(out) + "\n")
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
