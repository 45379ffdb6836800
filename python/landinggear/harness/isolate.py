"""Run one task in a child process with a timeout (what every Dask worker executes)."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time

from .child import MARK


def run_isolated(task: dict) -> dict:
    """Execute ``task`` (see :mod:`.child`) in a fresh Python process; never raises.

    Returns the child's result plus ``worker`` (host:pid) and ``wall_seconds`` measured here; a
    timeout or a crash gives status "failed" with the reason.
    """
    timeout = task.get("timeout_s")
    t0 = time.perf_counter()
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    proc = subprocess.Popen([sys.executable, "-m", "landinggear.harness.child"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            start_new_session=True)
    worker = f"{socket.gethostname()}:{os.getpid()}"
    try:
        out, err = proc.communicate(json.dumps(task), timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill(proc)
        return {"status": "failed", "final": {}, "worker": worker, "peak_rss_mb": None,
                "wall_seconds": time.perf_counter() - t0,
                "error": f"timeout: no result after {timeout:g} s (the run was killed; raise [run] "
                         f"timeout_s if the model is just slow)"}
    wall = time.perf_counter() - t0
    line = next((ln for ln in reversed(out.splitlines()) if ln.startswith(MARK)), None)
    if line is None:
        if proc.returncode and proc.returncode < 0:
            try:
                sig = signal.Signals(-proc.returncode).name
            except ValueError:
                sig = str(-proc.returncode)
            why = f"crashed with signal {sig}"
        else:
            why = f"exited with code {proc.returncode} without a result"
        tail = " | ".join(err.strip().splitlines()[-3:])
        return {"status": "failed", "final": {}, "worker": worker, "peak_rss_mb": None,
                "wall_seconds": wall, "error": f"the run {why}{': ' + tail if tail else ''}"}
    res = json.loads(line[len(MARK):])
    res["worker"] = worker
    res["run_seconds"] = res.get("wall_seconds")
    res["wall_seconds"] = wall
    return res


def _kill(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        proc.kill()
    try:
        proc.communicate(timeout=5)
    except Exception:
        pass
