"""Run tasks in a child process with a timeout (what every sweep worker executes).

By default each worker (a Dask worker, or a thread of a local sweep: harness.localpool) keeps one
persistent run process (:class:`RunProcess`: ``child --serve``, which keeps the FMU loaded and
instantiated between runs) and sends it one chunk of runs at a time; a run that exceeds its
timeout gets the process killed (and a fresh one started for the next run); a run that crashes it
(segfault in an FMU) is reported with the signal. A task carries a chunk of runs
(:func:`run_chunk`, :meth:`RunProcess.run_chunk`), so the cost per task is shared by the runs of the chunk. With
``isolation = "run"`` every run gets a fresh process (slower: ~0.5 s of Python start-up per run).
The run process's stderr goes to a file (never a pipe nobody reads, which a chatty FMU would fill
and block on); its last lines are quoted when the process dies.
"""

from __future__ import annotations

import json
import os
import select
import signal
import socket
import subprocess
import sys
import threading
import time

from .child import MARK

_ERR_KEEP = 1 << 20  # the stderr file of the persistent process is emptied beyond this size


def _err_file() -> int:
    """An unlinked temporary file in append mode for a run process's stderr."""
    import tempfile

    fd, path = tempfile.mkstemp(prefix="landinggear-run-", suffix=".err")
    os.close(fd)
    fd = os.open(path, os.O_RDWR | os.O_APPEND)
    os.unlink(path)
    return fd


def _spawn(serve: bool) -> subprocess.Popen:
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    args = [sys.executable, "-m", "landinggear.harness.child"] + (["--serve"] if serve else [])
    err = _err_file()
    try:
        proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=err,
                                env=env, start_new_session=True, bufsize=0)
    except BaseException:
        os.close(err)
        raise
    proc.err_fd = err
    return proc


def _err_tail(proc: subprocess.Popen, n: int = 4096) -> str:
    fd = getattr(proc, "err_fd", None)
    if fd is None:
        return ""
    try:
        size = os.fstat(fd).st_size
        return os.pread(fd, n, max(0, size - n)).decode("utf-8", "replace")
    except OSError:
        return ""


def _trim_err(proc: subprocess.Popen) -> None:
    fd = getattr(proc, "err_fd", None)
    try:
        if fd is not None and os.fstat(fd).st_size > _ERR_KEEP:
            os.ftruncate(fd, 0)
    except OSError:
        pass


def _kill(proc: subprocess.Popen) -> str:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        proc.kill()
    try:
        proc.communicate(timeout=5)
    except Exception:
        pass
    err = _err_tail(proc)
    fd = getattr(proc, "err_fd", None)
    if fd is not None:
        try:
            os.close(fd)
        except OSError:
            pass
        proc.err_fd = None
    return err


def _died(proc: subprocess.Popen, err: str) -> str:
    rc = proc.poll()
    if rc is not None and rc < 0:
        try:
            sig = signal.Signals(-rc).name
        except ValueError:
            sig = str(-rc)
        why = f"crashed with signal {sig}"
    else:
        why = f"exited with code {rc} without a result"
    tail = " | ".join(err.strip().splitlines()[-3:])
    return f"the run {why}{': ' + tail if tail else ''}"


def failed_run(worker, t0, error) -> dict:
    return {"status": "failed", "final": {}, "worker": worker, "peak_rss_mb": None,
            "wall_seconds": time.perf_counter() - t0, "error": error}


def _timeout_msg(timeout) -> str:
    return (f"timeout: no result after {timeout:g} s (the run was killed; raise [run] timeout_s "
            f"if the model is just slow)")


def local_fmu(blob: bytes, sha: str) -> str:
    """Unpack the FMU sent with the task into this machine's cache (once per FMU and machine)."""
    import tempfile
    import zipfile
    from io import BytesIO

    root = os.path.join(tempfile.gettempdir(), f"landinggear-fmu-{sha[:16]}")
    done = os.path.join(root, ".complete")
    if not os.path.exists(done):
        tmp = f"{root}.{os.getpid()}.tmp"
        with zipfile.ZipFile(BytesIO(blob)) as z:
            z.extractall(tmp)
        try:
            os.rename(tmp, root)
        except OSError:  # another worker of this machine was first
            import shutil

            shutil.rmtree(tmp, ignore_errors=True)
        open(done, "w").close()
    return root


def _unpacked(task: dict, fmu_blob) -> dict:
    if fmu_blob is not None and task.get("fmu_sha"):
        return {**task, "unzipdir": local_fmu(fmu_blob, task["fmu_sha"])}
    return task


def run_isolated(task: dict, fmu_blob: bytes | None = None) -> dict:
    """Execute ``task`` (see :mod:`.child`) in a child process; never raises.

    ``fmu_blob``: the FMU's bytes (scattered once to every worker by the sweep), so workers on other
    machines need no shared file system. Returns the child's result plus ``worker`` (host:pid) and
    ``wall_seconds`` measured here; a timeout or a crash gives status "failed" with the reason.
    """
    return run_chunk({k: v for k, v in task.items() if k != "values"}, [(None, task.get("values"))],
                     fmu_blob)[0][1]


def run_chunk(base: dict, runs: list, fmu_blob: bytes | None = None) -> list:
    """Execute the runs ``[(run_id, values), ...]`` of one Dask task in this worker's run process;
    returns ``[(run_id, result), ...]`` (see :meth:`RunProcess.run_chunk`)."""
    worker = f"{socket.gethostname()}:{os.getpid()}"
    try:
        base = _unpacked(base, fmu_blob)
    except Exception as exc:
        return [(rid, failed_run(worker, time.perf_counter(), f"could not unpack the FMU on {worker}: {exc}"))
                for rid, _ in runs]
    return _WORKER_PROCESS.run_chunk(base, runs, worker)


def warm(base: dict, fmu_blob: bytes | None = None) -> dict:
    """Start this worker's run process and load the FMU (a sweep's start-up, before the runs)."""
    return run_isolated({**base, "warm": True, "values": {}}, fmu_blob)


class RunProcess:
    """One persistent run process (``child --serve``: the FMU stays loaded and instantiated between
    runs), started on first use and started again after a run killed it (a crash) or was killed
    in it (a timeout). A Dask worker has one (:data:`_WORKER_PROCESS`); a local sweep has one per
    worker thread. Thread-safe: one chunk at a time."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._proc: subprocess.Popen | None = None
        self._buf = b""
        self._closed = False

    def run_chunk(self, base: dict, runs: list, worker: str) -> list:
        """The chunk goes to the process in one message and the results stream back one line per
        run, each run with its own timeout. A run that crashes or hangs fails alone: the process is
        killed, a fresh one started, and the rest of the chunk goes on. ``isolation = "run"`` in
        ``base``: a fresh process for every run instead."""
        if base.get("isolation", "worker") == "run":
            return [(rid, _run_fresh({**base, "values": values}, worker)) for rid, values in runs]
        out: list = []
        with self._lock:
            while len(out) < len(runs):
                rest = runs[len(out):]
                if self._closed:  # the sweep is stopping: the rest of the chunk is not run
                    t0 = time.perf_counter()
                    return out + [(rid, failed_run(worker, t0, "not run: the sweep was stopped")) for rid, _ in rest]
                got = self._stream(base, [v for _, v in rest], worker)
                out.extend((rid, res) for (rid, _), res in zip(rest, got))
        return out

    def close(self) -> None:
        """Stop the process for good (a local sweep's end or interruption; a Dask worker's process
        ends with the worker): a run in it is killed at once and the rest of its chunk is not run."""
        self._closed = True
        proc = self._proc
        if proc is not None and proc.poll() is None:
            try:  # without the lock: a chunk in progress holds it
                os.killpg(proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        with self._lock:
            if self._proc is not None:
                _kill(self._proc)
                self._proc, self._buf = None, b""

    def _dead(self, proc: subprocess.Popen, t0: float, worker: str, error: str | None = None) -> dict:
        err = _kill(proc)
        self._proc = None
        return failed_run(worker, t0, error or _died(proc, err))

    def _stream(self, base: dict, values: list, worker: str) -> list:
        """Send the runs to the process; collect their results until all are in, or until a run
        times out or kills the process (that run is the last result: failed, with the reason)."""
        timeout = base.get("timeout_s")
        t0 = time.perf_counter()
        if self._proc is None or self._proc.poll() is not None:
            if self._proc is not None:
                _kill(self._proc)
            self._proc, self._buf = _spawn(True), b""
        proc = self._proc
        _trim_err(proc)
        results: list = []
        try:
            proc.stdin.write((json.dumps({"base": base, "runs": values}) + "\n").encode())
            proc.stdin.flush()
        except (BrokenPipeError, OSError):
            return [self._dead(proc, t0, worker)]
        fd = proc.stdout.fileno()
        while len(results) < len(values):
            deadline = None if timeout is None else t0 + timeout
            nl = self._buf.find(b"\n")
            if nl >= 0:
                line, self._buf = self._buf[:nl].decode("utf-8", "replace"), self._buf[nl + 1:]
                if not line.startswith(MARK):
                    continue  # not a result line
                res = json.loads(line[len(MARK):])
                now = time.perf_counter()
                res["worker"] = worker
                res["run_seconds"] = res.get("wall_seconds")
                res["wall_seconds"] = now - t0
                results.append(res)
                t0 = now  # the next run's time (and timeout) starts here
                continue
            remaining = None if deadline is None else deadline - time.perf_counter()
            if remaining is not None and remaining <= 0:
                results.append(self._dead(proc, t0, worker, _timeout_msg(timeout)))
                return results
            ready, _, _ = select.select([fd], [], [], remaining)
            if not ready:
                continue
            chunk = os.read(fd, 65536)
            if not chunk:  # the child died
                results.append(self._dead(proc, t0, worker))
                return results
            self._buf += chunk
        return results


_WORKER_PROCESS = RunProcess()  # the run process of this (Dask worker) process


def _run_fresh(task: dict, worker: str) -> dict:
    timeout = task.get("timeout_s")
    t0 = time.perf_counter()
    proc = _spawn(False)
    try:
        out, _ = proc.communicate(json.dumps(task).encode(), timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill(proc)
        return failed_run(worker, t0, _timeout_msg(timeout))
    err = _kill(proc)  # already exited: collects its stderr and closes the file
    out = out.decode("utf-8", "replace")
    line = next((ln for ln in reversed(out.splitlines()) if ln.startswith(MARK)), None)
    if line is None:
        return failed_run(worker, t0, _died(proc, err))
    res = json.loads(line[len(MARK):])
    res["worker"] = worker
    res["run_seconds"] = res.get("wall_seconds")
    res["wall_seconds"] = time.perf_counter() - t0
    return res
