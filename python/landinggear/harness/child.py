"""The isolated run process of sweeps: ``python -m landinggear.harness.child < task.json``
(one run), or ``... --serve`` (one task per stdin line; the sweep worker keeps it alive between runs).

It prints one line ``@@RESULT@@ {json}`` per run on its original stdout; the FMU's own prints are sent
to stderr (fd 1 is pointed at stderr), so they can never cut a result line. A serving process keeps
each FMU it has run loaded and instantiated (:class:`~.runner.FMUSession`, ``fmi2Reset`` between
runs), so a run costs only the FMU's own work. Running in a separate process means a crashing FMU
(segfault) or a hanging one (killed at the timeout) only fails that run; the sweep worker (a local
worker thread or a Dask worker, harness.isolate.RunProcess) starts a fresh process for the next.
"""

from __future__ import annotations

import json
import os
import resource
import sys
import time
from collections import OrderedDict

MARK = "@@RESULT@@ "
MAX_SESSIONS = 4  # FMUs kept loaded per run process (least recently used freed first)
_SESSIONS: OrderedDict = OrderedDict()


def session_for(task: dict):
    """The loaded FMU of ``task`` (instantiated once per run process and interface)."""
    from .runner import FMUSession

    key = (task.get("unzipdir") or task["fmu"], task.get("interface", "cs"))
    s = _SESSIONS.pop(key, None)
    if s is None:
        s = FMUSession(task["fmu"] if not task.get("unzipdir") else task["unzipdir"], key[1],
                       unzipdir=task.get("unzipdir"))
    _SESSIONS[key] = s
    while len(_SESSIONS) > MAX_SESSIONS:
        _SESSIONS.popitem(last=False)[1].close()
    return s


def execute(task: dict) -> dict:
    from .backends import run_rumoca

    if task.get("backend") == "_selftest_crash":  # used by the tests: a run that segfaults
        import signal

        os.kill(os.getpid(), signal.SIGSEGV)
    cpu0 = time.process_time()  # CPU time of the run: what it costs, whatever else the machine runs
    if task.get("backend", "fmu") == "fmu":
        session = session_for(task)
        if task.get("warm"):  # load and instantiate the FMU before the first run (sweep start-up)
            session.load()
            return {"status": "ok", "error": None, "final": {}, "wall_seconds": 0.0, "end_time": None}
        res = session.run(task["model"], task.get("values"), stop_time=task.get("stop_time"),
                          output_interval=task.get("output_interval"), outputs=task.get("outputs"),
                          start_time=task.get("start_time"), trajectories=False)
    else:
        res = run_rumoca(task["model"], task.get("values"), stop_time=task.get("stop_time"),
                         output_interval=task.get("output_interval"), outputs=task.get("outputs"))
    return {"status": res.status, "error": res.error, "final": res.final,
            "wall_seconds": res.wall_seconds, "cpu_seconds": time.process_time() - cpu0, "end_time": res.end_time}


_RSS = {"mb": None, "at": 0.0}


def _peak_rss_mb(now: bool) -> float:
    """The process's peak resident set so far. Reading it can cost milliseconds (more than a small
    run), so within a chunk it is read at most every 0.5 s and always for the chunk's last run."""
    import time

    t = time.monotonic()
    if now or _RSS["mb"] is None or t - _RSS["at"] > 0.5:
        _RSS["mb"], _RSS["at"] = _high_water_mb(), t
    return _RSS["mb"]


def _high_water_mb() -> float:
    """VmHWM of /proc/self/status (Linux): this process image's own peak. getrusage's ru_maxrss
    keeps the parent's peak across fork and exec, so a run process started by a large sweep
    process would report the sweep's memory; it is the fallback elsewhere."""
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _one(task: dict, last: bool = True) -> dict:
    try:
        out = execute(task)
    except Exception as exc:  # anything unexpected still becomes a failed run with its reason
        out = {"status": "failed", "error": f"{type(exc).__name__}: {exc}", "final": {}, "wall_seconds": 0.0}
    out["peak_rss_mb"] = _peak_rss_mb(last)
    return out


def _result_channel():
    """The original stdout for results; fd 1 (C printf, Python print) goes to stderr from now on."""
    sys.stdout.flush()
    fd = os.dup(1)
    os.dup2(2, 1)
    return os.fdopen(fd, "w", buffering=1)


def main() -> int:
    results = _result_channel()
    if "--serve" in sys.argv:  # persistent child: one task per stdin line, one result per stdout line
        for line in sys.stdin:
            if not line.strip():
                continue
            msg = json.loads(line)
            if "runs" in msg:  # a chunk: {"base": task without values, "runs": [values, ...]}
                n = len(msg["runs"])
                for k, values in enumerate(msg["runs"]):
                    out = _one({**msg["base"], "values": values}, last=k == n - 1)
                    results.write(MARK + json.dumps(out) + "\n")
                    results.flush()
                continue
            out = _one(msg)
            results.write(MARK + json.dumps(out) + "\n")
            results.flush()
        return 0
    out = _one(json.loads(sys.stdin.read()))
    results.write(MARK + json.dumps(out) + "\n")
    results.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
