"""The FMI 2.0 Co-Simulation communication loop in C (cloop.c), for :class:`~.runner.FMUSession`.

A run of a small FMU with output at every communication step spends most of its time in Python:
two ctypes calls (fmi2DoStep, fmi2GetReal) and the bookkeeping per communication point. cloop.c
runs the same loop (the same communication points, the same FMI calls in the same order, the same
values) in one ctypes call per run. It is compiled once per source with the C compiler that builds
the FMUs (``$CC``, default gcc) into a per-user cache; without a compiler the Python loop runs
(the same results, slower). ``LG_HARNESS_CLOOP=0`` forces the Python loop.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

SOURCE = Path(__file__).with_name("cloop.c")
DONE, STEP_STATUS, GET_STATUS, TIMEOUT, FULL = range(5)  # lg_cloop_run's return codes
SLICE_SECONDS = 0.2  # the loop comes back to Python this often (signals, Ctrl-C), then goes on
_LIB: list = []  # [the loaded function, or None when it could not be built]


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    d = Path(base) / "landinggear"
    try:
        d.mkdir(parents=True, exist_ok=True)
        if os.access(d, os.W_OK):
            return d
    except OSError:
        pass
    d = Path(tempfile.gettempdir()) / f"landinggear-{os.getuid()}"
    d.mkdir(mode=0o700, exist_ok=True)
    return d


def _build() -> Path:
    src = SOURCE.read_bytes()
    cc = os.environ.get("CC", "gcc")
    tag = hashlib.sha256(src + cc.encode() + sys.platform.encode()).hexdigest()[:16]
    so = _cache_dir() / f"cloop-{tag}.so"
    if not so.exists():
        tmp = so.with_name(f"{so.name}.{os.getpid()}.tmp")
        subprocess.run([cc, "-O2", "-shared", "-fPIC", "-o", str(tmp), str(SOURCE), "-lm"], check=True,
                       capture_output=True, text=True, timeout=120)
        os.replace(tmp, so)  # atomic: a concurrent build of the same source writes the same library
    return so


def function():
    """``lg_cloop_run`` from the compiled loop, or None (no compiler, or LG_HARNESS_CLOOP=0)."""
    if os.environ.get("LG_HARNESS_CLOOP", "1") == "0":
        return None
    if not _LIB:
        try:
            fn = ctypes.CDLL(str(_build())).lg_cloop_run
        except Exception as exc:  # noqa: BLE001 -- no compiler here: the Python loop does the same
            print(f"note: the harness's C communication loop could not be built ({type(exc).__name__}: "
                  f"{str(exc).strip().splitlines()[-1] if str(exc).strip() else ''}); using the Python loop",
                  file=sys.stderr)
            fn = None
        else:
            d, p = ctypes.c_double, ctypes.c_void_p
            fn.restype = ctypes.c_int
            i = ctypes.c_int
            fn.argtypes = [p, i, p, p, p, p, d, d, d, i, p, ctypes.c_size_t, i, p, p, ctypes.c_long, d, p, p]
        _LIB.append(fn)
    return _LIB[0]


def address(cfunc) -> int:
    """The address of a ctypes function (fmpy's loaded FMI function)."""
    return ctypes.cast(cfunc, ctypes.c_void_p).value
