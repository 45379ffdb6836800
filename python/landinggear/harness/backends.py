"""One run of a model: through its FMU with fmpy (Co-Simulation or Model Exchange with CVODE), or
through rumoca's own simulator (no FMU needed). Both return a :class:`RunResult`.

This module is imported in the isolated child process of every sweep run, so it keeps its imports
light (fmpy, numpy) and imports rumoca/the build only when asked to.
"""

from __future__ import annotations

import re
import time as _time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


STATUS_OK = "ok"
STATUS_TERMINATED = "terminated"  # the model called terminate() before the stop time
STATUS_FAILED = "failed"


@dataclass
class RunResult:
    model: str
    parameters: dict
    status: str
    final: dict = field(default_factory=dict)  # every output variable at the end of the run
    error: str | None = None
    wall_seconds: float = 0.0
    stop_time: float | None = None
    end_time: float | None = None
    backend: str = ""
    time: np.ndarray | None = None
    values: dict = field(default_factory=dict)  # trajectories of the recorded variables
    log: list = field(default_factory=list)

    def to_json(self) -> dict:
        return {"model": self.model, "parameters": self.parameters, "final": self.final,
                "status": self.status, "wall_seconds": round(self.wall_seconds, 6),
                "error": self.error, "backend": self.backend, "stop_time": self.stop_time,
                "end_time": self.end_time}

    def frame(self):
        """The trajectories as a pandas DataFrame (time first)."""
        import pandas as pd

        cols = {"time": self.time}
        for n, v in self.values.items():
            v = np.asarray(v)
            if v.dtype.kind not in "OUS":  # numbers and Booleans as floats; text (Strings, literals) as is
                v = v.astype(float)
            cols[n] = np.broadcast_to(v, self.time.shape)
        return pd.DataFrame(cols)


def _clean(x):
    if isinstance(x, (np.bool_, bool)):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    return float(x)


_ASSERT_RE = re.compile(r"(assert\w*[^:]*:|assertion[^:]*:)\s*(?P<msg>.+)", re.I)


def explain_fmu_error(model: str, exc: Exception, log: list[str], interface: str = "cs") -> str:
    """The model's own message from the FMU log (e.g. its assert), plus the FMI call that failed."""
    msgs = [m.strip() for m in log if m.strip()]
    errs = [m for m in msgs if re.search(r"assert|error|fail|invalid|must|terminat", m, re.I)] or msgs
    detail = "; ".join(dict.fromkeys(errs[-3:]))
    base = (str(exc).strip() or type(exc).__name__).rstrip(".")
    call = re.match(r"(fmi2\w+) failed with status (\d+) \((\w+)\)", base)
    if call:
        base = f"{call.group(1)} returned fmi2{call.group(3).capitalize()}"
    if detail:
        hint = (" Fix the parameter named in the message (see the model's documentation for its valid range)."
                if re.search(r"assert|must be", detail, re.I) else "")
        return f"{model}: {detail} ({base}).{hint}"
    other = "me" if interface == "cs" else "cs"
    return (f"{model}: {base}, and the FMU logged no message. Rerun with `landinggear run {model} --log`, "
            f"or try --interface {other} or --backend rumoca to narrow it down.")


def run_fmu(fmu: Path | str, model: str, parameters: dict | None = None, stop_time: float | None = None,
            interface: str = "cs", output_interval: float | None = None, outputs: list[str] | None = None,
            record: list[str] | None = None, unzipdir: str | None = None, timeout: float | None = None,
            relative_tolerance: float | None = None, md=None, start_time: float | None = None) -> RunResult:
    """Run ``fmu`` once. ``parameters`` must already be converted (see ModelInfo.resolve).

    ``record``: variables to record over time besides ``outputs`` (``None``: every output).
    Never raises for FMU failures: they give status "failed". One run of a
    :class:`~.runner.FMUSession` (the FMU instantiated for this run and freed after it).
    """
    from .runner import FMUSession

    session = FMUSession(fmu, interface, unzipdir=unzipdir, md=md)
    try:
        return session.run(model, parameters, stop_time=stop_time, output_interval=output_interval,
                           outputs=outputs, record=record, relative_tolerance=relative_tolerance,
                           timeout=timeout, start_time=start_time)
    finally:
        session.close()


_PERMANENT_LOGGER = None


def restore_fmpy_logger_proxy() -> None:
    """Point fmpy's process-wide native logger proxy back at a callback that lives as long as
    the process.

    fmpy.simulate_fmu(logger=...) wraps the logger in a ctypes callback that is freed when the
    call returns, and its native proxy (fmpy.logging, one global per process) keeps pointing at
    it; the next FMU that logs through fmpy's default callbacks then jumps into freed memory (a
    segmentation fault far from the cause)."""
    global _PERMANENT_LOGGER
    try:
        from ctypes import byref

        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
        from fmpy.logging import addLoggerProxy
    except Exception:  # noqa: BLE001 -- no native proxy on this platform: nothing to repair
        return
    if _PERMANENT_LOGGER is None:
        _PERMANENT_LOGGER = fmi2CallbackLoggerTYPE(printLogMessage)  # fmpy's own default logger
    cb = fmi2CallbackFunctions()
    cb.logger = _PERMANENT_LOGGER
    addLoggerProxy(byref(cb))


def run_rumoca(model: str, parameters: dict | None = None, stop_time: float | None = None,
               output_interval: float | None = None, outputs: list[str] | None = None,
               file: str | None = None) -> RunResult:
    """Run ``model`` with rumoca's simulator (the development backend, no FMU)."""
    from .. import library
    from ..simulate import SimulationFailed, simulate

    params = {k: (float(v) if isinstance(v, (bool, int, float)) else v) for k, v in (parameters or {}).items()}
    t0 = _time.perf_counter()
    res = RunResult(model, _json_params(parameters or {}), STATUS_FAILED, backend="rumoca")
    try:
        tr = simulate(model, stop_time=stop_time, params=params, dt=output_interval, file=file)
    except (SimulationFailed, library.LibraryError) as exc:
        res.error = str(exc)
        res.wall_seconds = _time.perf_counter() - t0
        return res
    res.wall_seconds = _time.perf_counter() - t0
    res.time, res.values = tr.time, tr.values
    res.end_time = float(tr.time[-1])
    res.stop_time = stop_time if stop_time is not None else library.experiment(model).get("StopTime", 1.0)
    if outputs is None:
        from .model import from_rumoca

        outputs = from_rumoca(model, file=file).outputs
    res.final = {n: _clean(tr.values[n][-1]) for n in outputs if n in tr.values}
    res.status = STATUS_TERMINATED if tr.termination else STATUS_OK
    if tr.termination:
        res.log.append(f"terminated at t={res.end_time:g}: {tr.termination}")
    return res


def _json_params(params: dict) -> dict:
    return {k: _clean(v) if not isinstance(v, str) else v for k, v in params.items()}
