"""Local sweep workers: threads of the sweep's own process, each driving its own run process.

On one machine a Dask LocalCluster puts a scheduler and one worker process between the sweep and
every run process; they only relay chunks and results, and cost CPU time the runs compete for (on
2 cores about 3 ms per chunk and 3 % of a core while idle). Here each worker is a thread that takes
the next chunk as soon as its last one is done and sends it to its :class:`~.isolate.RunProcess`,
the same run process a Dask worker keeps: the same chunks, the same timeout per run, the same
kill-and-replace of a process a run crashed or hung. The threads wait on pipes (no GIL held),
so the sweep's process stays idle while the runs work.
"""

from __future__ import annotations

import os
import queue
import socket
import threading
import time

from .isolate import RunProcess, failed_run

_DONE = object()


class LocalPool:
    """``workers`` run processes, each driven by one thread; :meth:`drain` runs chunks on them."""

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        host = f"{socket.gethostname()}:{os.getpid()}"
        self.names = [f"{host}/local-{k + 1}" for k in range(workers)]
        self.procs = [RunProcess() for _ in range(workers)]
        self._stop = threading.Event()

    @property
    def size(self) -> int:
        return len(self.procs)

    def warm(self, base: dict) -> None:
        """Start every run process and load the FMU in it, in parallel (a failure to load shows
        again, with its reason, in the runs)."""
        warm = {**base, "warm": True}
        threads = [threading.Thread(target=proc.run_chunk, args=(warm, [(None, {})], name), daemon=True)
                   for proc, name in zip(self.procs, self.names)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    def drain(self, base: dict, take, deliver) -> None:
        """Every thread calls ``take()`` (thread-safe: a list of (run_id, values), or None when
        nothing is left) and runs what it gets in its run process; ``deliver(pairs)`` is called in
        the calling thread for each finished chunk, in the order they finish."""
        done: queue.Queue = queue.Queue()
        threads = [threading.Thread(target=self._work, args=(k, base, take, done), daemon=True,
                                    name=self.names[k]) for k in range(self.size)]
        self._stop.clear()
        for t in threads:
            t.start()
        live = len(threads)
        try:
            while live:
                item = done.get()
                if item is _DONE:
                    live -= 1
                else:
                    deliver(item)
        except BaseException:  # Ctrl-C, or the table could not be written: no new chunk, runs killed
            self._stop.set()
            self.close()
            for t in threads:
                t.join(timeout=10)
            raise
        for t in threads:
            t.join()

    def _work(self, k: int, base: dict, take, done: queue.Queue) -> None:
        try:
            while not self._stop.is_set() and (runs := take()) is not None:
                try:
                    pairs = self.procs[k].run_chunk(base, runs, self.names[k])
                except Exception as exc:  # noqa: BLE001 -- the chunk fails, the sweep goes on
                    t0 = time.perf_counter()
                    pairs = [(rid, failed_run(self.names[k], t0, f"worker error: {type(exc).__name__}: {exc}"))
                             for rid, _ in runs]
                done.put(pairs)
        finally:
            done.put(_DONE)

    def close(self) -> None:
        for p in self.procs:
            p.close()
