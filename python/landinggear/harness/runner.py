"""An FMU loaded and instantiated once, run many times (``fmi2Reset`` between runs).

:class:`FMUSession` is what ``landinggear run`` uses for one run and what a sweep's run process
keeps between runs: loading the shared library and instantiating cost more than a small run, so a
sweep worker pays them once per FMU. Co-Simulation of FMI 2.0 FMUs is driven by our own loop (the
same communication points and FMI call sequence as ``fmpy.simulate_fmu``, so the results are the
same); Model Exchange (fmpy's CVODE) and FMI 3.0 go through ``fmpy.simulate_fmu`` on the kept
instance. Every output type is recorded: Real, Integer and Boolean as numbers, String as text,
Enumeration as its literal name.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import time as _time
from pathlib import Path

import numpy as np

from . import arrays
from .backends import STATUS_FAILED, STATUS_OK, STATUS_TERMINATED, RunResult, _clean, _json_params, \
    explain_fmu_error

_LOG: list[str] = []  # the log of the run in progress (one run at a time per process)
# FMI 2.0 libraries without an instance, loaded and with their functions bound (fmpy's binding of
# ~40 functions costs about 1 ms), by (unpacked directory, interface, guid, model identifier): the
# next FMUSession on the same unpacked FMU (run_fmu with unzipdir, as a benchmark or a script
# calls it) instantiates one of these instead of loading the library again. Only a library whose
# last instance ran and was freed cleanly comes back here.
_LOADED: dict[tuple, list] = {}
_LOADED_PER_FMU = 2
_LOGGER = None  # the ctypes callback of _log_message; lives as long as the process
_FMPY: dict = {}  # fmpy's names of a run (_fmpy_names)


def _fmpy_names() -> dict:
    """The fmpy names the FMI 2.0 Co-Simulation run needs, imported once: an import statement in
    the run's functions costs about 3 us each time (seven of them: a twentieth of the harness's
    Python time of a 4-state run)."""
    if not _FMPY:
        from fmpy.fmi1 import FMICallException
        from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated
        from fmpy.simulation import apply_start_values, settable_in_initialization_mode, \
            settable_in_instantiated

        from . import cloop
        from .model import check_experiment

        _FMPY.update(FMICallException=FMICallException, fmi2Discard=fmi2Discard,
                     fmi2LastSuccessfulTime=fmi2LastSuccessfulTime, fmi2Terminated=fmi2Terminated,
                     apply_start_values=apply_start_values,
                     settable_in_initialization_mode=settable_in_initialization_mode,
                     settable_in_instantiated=settable_in_instantiated, cloop=cloop,
                     check_experiment=check_experiment)
    return _FMPY


def _log_message(env, instance, status, category, message):
    try:
        _LOG.append(message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message))
    except Exception:  # pragma: no cover - never let logging break a run
        pass


def _fmi3_log_message(env, status, category, message):
    _log_message(env, None, status, category, message)


def _fmi2_callbacks():
    """Callbacks whose logger outlives every instance: fmpy's native proxy (which formats the
    printf-style messages of other exporters' FMUs) keeps one global Python logger per process, so
    it always points at this one."""
    global _LOGGER
    from ctypes import byref

    from fmpy import calloc, free
    from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, \
        fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

    if _LOGGER is None:
        _LOGGER = fmi2CallbackLoggerTYPE(_log_message)
    cb = fmi2CallbackFunctions()
    cb.logger = _LOGGER
    # the C library's calloc and free themselves (a cast of their addresses): wrapped as Python
    # callbacks (fmi2CallbackAllocateMemoryTYPE(calloc)) every allocation of the FMU would go
    # through the interpreter, a few microseconds each
    cb.allocateMemory = ctypes.cast(calloc, fmi2CallbackAllocateMemoryTYPE)
    cb.freeMemory = ctypes.cast(free, fmi2CallbackFreeMemoryTYPE)
    try:
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(byref(cb))
    except Exception:  # noqa: BLE001 -- no native proxy on this platform: the plain callback logs
        pass
    return cb


def default_output_interval(md, stop_time: float, start_time: float = 0.0) -> float:
    exp = md.defaultExperiment
    step = float(exp.stepSize) if exp is not None and exp.stepSize else None
    span = stop_time - start_time
    return step if step and span / step <= 20000 else span / 500.0


def _raw_do_step(inst):
    """fmi2DoStep(t, h) straight through its ctypes function when fmpy exposes it (fmpy's
    wrapper costs several microseconds of Python per call), raising FMICallException for a
    status above fmi2Warning as fmpy does; fmpy's doStep otherwise."""
    raw = getattr(inst, "_functions", {}).get("fmi2DoStep")
    if raw is None:
        return lambda t, h: inst.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    from fmpy.fmi1 import FMICallException

    comp = inst.component

    def do_step(t, h):
        st = raw(comp, t, h, 1)  # noSetFMUStatePriorToCurrentPoint = fmi2True, as fmpy passes
        if st > 1:
            raise FMICallException(function="fmi2DoStep", status=st)

    return do_step


class FMUSession:
    """One FMU, instantiated at the first run and reset (``fmi2Reset``) for every further run.

    A run that fails (an FMI error, a timeout) drops the instance; the next run instantiates a
    fresh one. ``close()`` frees it and removes the unpacked FMU if this session unpacked it.
    """

    def __init__(self, fmu: Path | str, interface: str = "cs", unzipdir: str | None = None, md=None):
        from fmpy import extract, read_model_description

        self.fmu = str(fmu)
        self.interface = interface
        self.md = md or read_model_description(str(unzipdir or fmu), validate=False)
        self._own_dir = unzipdir is None
        self.unzipdir = unzipdir or extract(str(fmu))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.vars = {v.name: v for v in self.md.modelVariables}
        # FMI 3.0 arrays: recorded and set element by element, by the names of the 2.0 scalars
        self.elements = arrays.elements(self.md)
        self.vars.update({n: v for n, (v, _) in self.elements.items()})
        self.inst = None
        self._fresh = False
        self.runs = 0
        self.instantiations = 0
        self._kind = {"cs": self.md.coSimulation, "me": self.md.modelExchange}[interface]
        if self._kind is None:
            from .model import HarnessError

            have = "Model Exchange" if interface == "cs" else "Co-Simulation"
            self.close()
            raise HarnessError(f"{fmu} has no {'Co-Simulation' if interface == 'cs' else 'Model Exchange'} "
                               f"interface, only {have}: use --interface {'me' if interface == 'cs' else 'cs'} "
                               f"(sweeps: [run] interface = \"{'me' if interface == 'cs' else 'cs'}\")")

    # ------------------------------------------------------------ instance
    def _instantiate(self):
        from fmpy.fmi2 import FMU2Model, FMU2Slave

        if self.fmi3:
            from fmpy.simulation import instantiate_fmu

            inst = instantiate_fmu(self.unzipdir, self.md, {"cs": "CoSimulation", "me": "ModelExchange"}[
                self.interface], logger=_fmi3_log_message, require_functions=False)
        else:
            cls = FMU2Slave if self.interface == "cs" else FMU2Model
            pooled = _LOADED.get(self._pool_key())
            inst = pooled.pop() if pooled else \
                cls(guid=self.md.guid, unzipDirectory=self.unzipdir, requireFunctions=False,
                    modelIdentifier=self._kind.modelIdentifier, instanceName=self._kind.modelIdentifier)
            try:
                inst.instantiate(callbacks=_fmi2_callbacks(), loggingOn=False)
            except Exception:
                inst.freeLibrary()
                raise
        self.instantiations += 1
        return inst

    def load(self) -> None:
        """Load and instantiate the FMU now (a sweep's start-up), not at the first run; with it the
        run path's one-time work (its imports, the C loop's library), which would otherwise make
        the first run of a run process several times dearer than the others (4 ms against 0.3 ms
        for a 4-state drop)."""
        if self.inst is None:
            self.inst, self._fresh = self._instantiate(), True
        F = _fmpy_names()
        if self.interface == "cs":
            F["cloop"].function()

    def _ready_instance(self):
        """The instance, in the state fmi2Instantiate leaves it in: fresh, or reset after a run."""
        if self.inst is not None and not self._fresh:
            try:
                self.inst.reset()
            except Exception:  # noqa: BLE001 -- an FMU whose reset fails gets a fresh instance
                self._drop()
        self.load()
        self._fresh = False
        return self.inst

    def _pool_key(self) -> tuple:
        return (self.unzipdir, self.interface, self.md.guid, self._kind.modelIdentifier)

    def _drop(self, keep_library: bool = False) -> None:
        """Free the instance; ``keep_library``: an FMI 2.0 library that ran cleanly stays loaded, with its
        functions bound, for the next session on the same unpacked FMU (``_LOADED``)."""
        inst, self.inst = self.inst, None
        self._inst_cache = self._getter_cache = None  # their functions hold the freed instance
        if inst is None:
            return
        keep = keep_library and not self.fmi3 and not self._own_dir
        try:
            inst.fmi2FreeInstance(inst.component) if keep else inst.freeInstance()
        except Exception:  # noqa: BLE001 -- an instance in error may refuse to be freed
            return
        if keep:
            pool = _LOADED.setdefault(self._pool_key(), [])
            if len(pool) < _LOADED_PER_FMU:
                pool.append(inst)
            else:
                inst.freeLibrary()

    def close(self) -> None:
        self._drop(keep_library=True)
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    # ------------------------------------------------------------ one run
    def run(self, model: str, values: dict | None = None, stop_time: float | None = None,
            output_interval: float | None = None, outputs: list[str] | None = None,
            record: list[str] | None = None, relative_tolerance: float | None = None,
            timeout: float | None = None, trajectories: bool = True, start_time: float | None = None) -> RunResult:
        """One run; never raises for FMU failures (status "failed" with the reason).

        ``trajectories=False`` (sweeps) keeps only the final values of ``outputs``."""
        md = self.md
        exp = md.defaultExperiment
        if outputs is None:
            outputs = [n for v in md.modelVariables if v.causality == "output" for n in arrays.element_names(v)]
        if start_time is None:
            start_time = float(exp.startTime) if exp is not None and exp.startTime else 0.0
        if stop_time is None:
            stop_time = float(exp.stopTime) if exp is not None and exp.stopTime else start_time + 1.0
        stop_time = float(stop_time)
        if output_interval is None:
            output_interval = default_output_interval(md, stop_time, start_time)
        _fmpy_names()["check_experiment"](start_time, stop_time, output_interval, timeout)
        if relative_tolerance is None and exp is not None and exp.tolerance is not None:
            relative_tolerance = float(exp.tolerance)
        rec = [n for n in dict.fromkeys([*(record or []), *outputs]) if n in self.vars] if trajectories \
            else [n for n in outputs if n in self.vars]
        params = dict(values or {})
        res = RunResult(model, _json_params(params), STATUS_FAILED, stop_time=stop_time,
                        backend=f"fmu-{self.interface}", log=[])
        _LOG.clear()
        t0 = _time.perf_counter()
        self.runs += 1
        try:
            inst = self._ready_instance()
            params = arrays.whole_arrays(params, self.elements) if self.elements else params
            if self.interface == "cs" and not self.fmi3:
                times, cols, early = self._cs2(inst, params, start_time, stop_time, output_interval,
                                                        rec, relative_tolerance, timeout, t0, trajectories)
            elif self.interface == "cs" and self._own_fmi3_cs():
                times, cols, early = self._cs3(inst, params, start_time, stop_time, output_interval,
                                               rec, relative_tolerance, timeout, t0, trajectories)
            else:
                early = None  # fmpy does not say whether the FMU asked to stop
                times, cols = self._fmpy(inst, params, start_time, stop_time, output_interval, rec,
                                         relative_tolerance, timeout)
        except Exception as exc:  # fmpy raises plain Exception / FMICallException on fmi2Error
            res.log = list(_LOG)
            res.error = explain_fmu_error(model, exc, res.log, self.interface)
            res.wall_seconds = _time.perf_counter() - t0
            self._drop()
            return res
        res.log = list(_LOG)
        res.wall_seconds = _time.perf_counter() - t0
        res.time = np.asarray(times, float)
        if trajectories:
            res.values = {n: self._named(n, cols[n]) for n in rec if n in cols}
            res.final = {n: _final(res.values[n][-1]) for n in outputs if n in res.values and len(res.values[n])}
        else:  # a sweep run: only the final values, without building arrays
            res.final = {n: _final(self._named(n, cols[n][-1:])[0]) for n in outputs if n in cols and cols[n]}
        res.end_time = float(res.time[-1]) if len(res.time) else start_time
        finished = res.end_time >= stop_time - 1e-9 * max(1.0, abs(stop_time))
        if timeout is not None and not finished and res.wall_seconds >= timeout:
            res.status, res.error = STATUS_FAILED, f"{model}: timeout after {timeout:g} s at t={res.end_time:g}"
            self._drop()
        elif not finished and early is False:  # a fixed communication step that does not reach the stop time
            res.status = STATUS_FAILED
            res.error = (f"{model}: stopped at t={res.end_time:g}, short of the stop time {stop_time:g}: the FMU "
                         f"takes only fixed communication steps ({output_interval:g} s) and cannot take the "
                         f"shorter last step; choose a stop time that is a multiple of the output interval")
        else:
            res.status = STATUS_OK if finished else STATUS_TERMINATED
            if not finished:
                why = next((m for m in reversed(res.log) if "terminat" in m.lower()), "terminate() called")
                res.log.append(f"terminated at t={res.end_time:g}: {why}")
        return res

    def _named(self, name: str, column) -> np.ndarray:
        """Enumeration values as literal names, strings as str; numbers as they are."""
        v = self.vars[name]
        if v.type == "Enumeration" and v.declaredType is not None and getattr(v.declaredType, "items", None):
            names = {int(it.value): it.name for it in v.declaredType.items}
            return np.asarray([names.get(int(x), str(int(x))) for x in column], dtype=object)
        if v.type == "String":
            return np.asarray(list(column), dtype=object)
        if v.type == "Boolean":
            return np.asarray(column, dtype=bool)
        return np.asarray(column)

    def _getters(self, inst, names: list[str]):
        """[(names, getter)] per FMI type, each getter returning the values of its names."""
        groups: dict[str, list] = {}
        for n in names:
            t = self.vars[n].type
            if t == "Enumeration":
                t = "Int64" if self.fmi3 else "Integer"  # FMI 3.0 reads enumerations as Int64
            groups.setdefault(t, []).append(n)
        out = []
        for t, ns in groups.items():
            vrs = [self.vars[n].valueReference for n in ns]
            get = getattr(inst, "get" + t)
            if any(n in self.elements for n in ns):
                out.append((ns, self._array_getter(ns, get)))
            elif t == "String":
                out.append((ns, lambda vrs=vrs, get=get: [s.decode("utf-8", "replace") if isinstance(s, bytes)
                                                          else s for s in get(vrs)]))
            else:
                out.append((ns, lambda vrs=vrs, get=get: get(vrs)))
        return out

    def _array_getter(self, names, get):
        """A getter of ``names`` (scalars and elements of FMI 3.0 arrays): each variable once, with
        nValues counting the elements, then the values of ``names`` picked from the flat list."""
        variables = list(dict.fromkeys(self.vars[n].name for n in names))
        offset, n_values = {}, 0
        for name in variables:
            offset[name] = n_values
            n_values += max(1, int(np.prod(arrays.shape(self.vars[name]))))
        pick = [offset[self.vars[n].name] + (self.elements[n][1] if n in self.elements else 0) for n in names]
        vrs = [self.vars[n].valueReference for n in variables]

        def getter():
            values = get(vrs, n_values)
            return [values[i] for i in pick]

        return getter

    def _cs2(self, inst, params, start, stop, interval, rec, tol, timeout, t0, trajectories):
        """FMI 2.0 Co-Simulation: the communication points and call sequence of fmpy.simulate_fmu."""
        F = _fmpy_names()
        FMICallException, fmi2Discard, fmi2Terminated = F["FMICallException"], F["fmi2Discard"], F["fmi2Terminated"]
        fmi2LastSuccessfulTime, apply_start_values = F["fmi2LastSuccessfulTime"], F["apply_start_values"]
        settable_in_instantiated = F["settable_in_instantiated"]
        settable_in_initialization_mode = F["settable_in_initialization_mode"]

        md = self.md
        inst.setupExperiment(tolerance=tol, startTime=start, stopTime=stop)
        # no start values: apply_start_values would make no FMI call (and costs tens of us)
        left = apply_start_values(inst, md, params, settable=settable_in_instantiated) if params else {}
        inst.enterInitializationMode()
        left = apply_start_values(inst, md, left, settable=settable_in_initialization_mode) if left else {}
        inst.exitInitializationMode()
        if left:
            raise ValueError("the start values of " + ", ".join(left) + " could not be set")
        getters = self._cs2_getters(inst, rec)
        do_step = self._per_instance(inst, "do_step", _raw_do_step)

        def step(t, h):
            try:
                do_step(t, h)
            except FMICallException as exc:
                if exc.status == fmi2Discard and inst.getBooleanStatus(fmi2Terminated):
                    return inst.getRealStatus(fmi2LastSuccessfulTime)
                raise
            return None

        variable = bool(md.coSimulation.canHandleVariableCommunicationStepSize)
        loop = self._per_instance(inst, "c_loop", _c_loop) \
            if not trajectories or all(self.vars[n].type in _C_LOOP_TYPES for n in rec) else None
        if loop is not None:
            args = self._per_instance(inst, ("c_loop_args", tuple(rec), trajectories),
                                      lambda _: _c_loop_args(loop, getters, trajectories))
            return self._communicate_c(inst, loop, getters, variable, start, stop, interval, timeout, t0,
                                       trajectories, args)
        return self._communicate(inst, getters, step, variable, start, stop, interval, timeout, t0, trajectories)

    def _per_instance(self, inst, what: str, make):
        """make(inst), made once per instance (the FMI functions of an instance do not change)."""
        cache = getattr(self, "_inst_cache", None)
        if cache is None or cache[0] is not inst:
            cache = self._inst_cache = (inst, {})
        if what not in cache[1]:
            cache[1][what] = make(inst)
        return cache[1][what]

    def _cs2_getters(self, inst, rec):
        """The getters of ``rec`` for ``inst``, made once per instance and recorded set (a sweep's
        runs record the same outputs)."""
        key = tuple(rec)
        cached = getattr(self, "_getter_cache", None)
        if cached is not None and cached[0] is inst and cached[1] == key:
            return cached[2]
        getters = self._fast_real_getters(inst, self._getters(inst, rec))
        self._getter_cache = (inst, key, getters)
        return getters

    @staticmethod
    def _communicate_c(inst, loop, getters, variable, start, stop, interval, timeout, t0, trajectories, args):
        """_communicate with the loop in C (harness/cloop.c): the same communication points, FMI
        calls and values, one ctypes call per run. ``getters`` (all Real when ``trajectories``)
        sample the start, the end of a terminated run and, without trajectories, the final point;
        ``args``: their C arrays (_c_loop_args, made once per instance and recorded set). The start
        is row 0 of the buffers, the loop writes the communication points after it."""
        F = _fmpy_names()
        cloop = F["cloop"]
        run, do_step, _ = loop
        names, kinds, g_fns, g_kinds, g_counts, iscratch, vr = args

        def sample():
            row = []
            for _, get in getters:
                row.extend(get())
            return row

        nv = len(names)
        cap = int(math.ceil((stop - start) / interval)) + 3 if trajectories else 0
        tbuf, vbuf = np.empty(max(cap, 1)), np.empty((max(cap, 1), max(nv, 1)))
        state = np.array([start, 0.0, 0.0, 0.0])
        if trajectories:
            tbuf[0] = start
            vbuf[0, :nv] = sample()
            state[2] = 1.0
        deadline = t0 + timeout if timeout is not None else math.inf
        comp = inst.component.value if hasattr(inst.component, "value") else inst.component
        ngroups = len(getters) if trajectories else 0
        while True:
            # the loop returns to Python at least every SLICE_SECONDS (Ctrl-C is handled there)
            until = min(deadline, _time.perf_counter() + cloop.SLICE_SECONDS)
            rc = run(do_step, ngroups, g_fns, g_kinds, g_counts, comp, start, stop, interval, int(variable),
                     vr.ctypes.data, nv, int(trajectories), tbuf.ctypes.data, vbuf.ctypes.data, cap, until,
                     state.ctypes.data, iscratch)
            if rc == cloop.FULL:
                cap *= 2  # more points than ceil(span / interval) + 2 (never with a variable step): grow
                tbuf, vbuf = np.resize(tbuf, cap), np.resize(vbuf, (cap, max(nv, 1)))
            elif not (rc == cloop.TIMEOUT and _time.perf_counter() <= deadline):
                break  # done, an FMI status, or the run's timeout
        t, rows, early = float(state[0]), int(state[2]), False
        last: list = []
        if rc == cloop.STEP_STATUS:
            status = int(state[3])
            if status == F["fmi2Discard"] and inst.getBooleanStatus(F["fmi2Terminated"]):
                t, early = inst.getRealStatus(F["fmi2LastSuccessfulTime"]), True
                if trajectories:
                    last = [sample()]
            else:
                raise F["FMICallException"](function="fmi2DoStep", status=status)
        elif rc == cloop.GET_STATUS:
            raise F["FMICallException"](function="fmi2Get" + ("Real" if len(set(kinds)) == 1 and kinds[0] == "Real"
                                                               else "Real/Integer/Boolean"), status=int(state[3]))
        if trajectories:
            times, table = tbuf[:rows], vbuf[:rows, :nv]
            if last:
                times = np.concatenate([times, [t]])
                table = np.vstack([table, np.asarray(last, float).reshape(1, nv)])
            cols = {n: table[:, i] for i, n in enumerate(names)}
            for (ns, _), k in zip(getters, kinds):
                if k == "Integer":  # the values of fmi2GetInteger as integers, as the Python loop has them
                    cols.update({n: cols[n].astype(np.int64) for n in ns})
        else:
            times, row = [t], sample()
            cols = {n: [row[i]] for i, n in enumerate(names)}
        inst.terminate()
        return times, cols, early

    @staticmethod
    def _communicate(inst, getters, step, variable, start, stop, interval, timeout, t0, trajectories):
        """The communication loop of fmpy.simulate_fmu shared by both FMI versions: steps to
        start + n*interval (the last one shortened to the stop time when ``variable``), sampling the
        getters; ``step(t, h)`` returns None, or the last successful time when the FMU terminated."""
        times: list[float] = []
        rows: list[list] = []

        def sample(t):
            times.append(t)
            row = []
            for _, get in getters:
                row.extend(get())
            rows.append(row)

        if trajectories:
            sample(start)
        t, n, early = start, 0, False
        while not (t > stop or math.isclose(t, stop)):
            if timeout is not None and _time.perf_counter() - t0 > timeout:
                break
            regular = start + (n + 1) * interval
            nxt = regular
            if nxt > stop and not math.isclose(nxt, stop):
                if not variable:
                    break
                nxt = stop
            last = step(t, nxt - t)
            if last is not None:
                t, early = last, True
                if trajectories:
                    sample(t)
                break
            t = nxt
            if trajectories:
                sample(t)
            if math.isclose(t, regular):
                n += 1
        if not trajectories:
            sample(t)
        inst.terminate()
        names = [n for ns, _ in getters for n in ns]
        cols = {n: [r[i] for r in rows] for i, n in enumerate(names)}
        return times, cols, early

    def _own_fmi3_cs(self) -> bool:
        """An FMI 3.0 CS FMU with a variable communication step (ours, and most exporters'): run by
        _cs3, which ends a terminated run at its lastSuccessfulTime."""
        return bool(self.fmi3 and self.md.coSimulation.canHandleVariableCommunicationStepSize)

    def _cs3(self, inst, params, start, stop, interval, rec, tol, timeout, t0, trajectories):
        """FMI 3.0 Co-Simulation (eventModeUsed and earlyReturnAllowed false, as fmpy instantiates):
        the communication points of fmpy.simulate_fmu; when fmi3DoStep returns terminateSimulation the
        run ends at lastSuccessfulTime (fmpy records the communication point instead)."""
        from fmpy.simulation import apply_start_values, settable_in_initialization_mode, \
            settable_in_instantiated

        md = self.md
        left = apply_start_values(inst, md, params, settable=settable_in_instantiated)
        inst.enterInitializationMode(tolerance=tol, startTime=start, stopTime=stop)
        left = apply_start_values(inst, md, left, settable=settable_in_initialization_mode)
        inst.exitInitializationMode()
        if left:
            raise ValueError("the start values of " + ", ".join(left) + " could not be set")
        getters = self._getters(inst, rec)

        def step(t, h):
            _event, terminate, _early, last = inst.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            return last if terminate else None

        return self._communicate(inst, getters, step, True, start, stop, interval, timeout, t0, trajectories)
    def _fast_real_getters(self, inst, getters):
        """The Real, Integer and Boolean getters of _getters with their value-reference and value
        arrays made once (fmpy's getReal builds both at every call: a third of the Python time of a
        CS run with output at every communication step); the same FMI calls and the same values
        (Integer and Boolean as ints, as fmpy gives them). Each keeps its value references and FMI
        type for the C loop (_communicate_c)."""
        fns = getattr(inst, "_functions", {})
        from ctypes import c_double, c_int, c_uint

        from fmpy.fmi1 import FMICallException

        out = []
        for ns, get in getters:
            types = {self.vars[n].type for n in ns}
            kind = "Integer" if types <= {"Integer", "Enumeration"} else types.pop() if len(types) == 1 else None
            raw = fns.get(f"fmi2Get{kind}") if kind in _C_LOOP_TYPES else None
            if ns and raw is not None and not any(n in self.elements for n in ns):
                vr = (c_uint * len(ns))(*[self.vars[n].valueReference for n in ns])
                val = ((c_double if kind == "Real" else c_int) * len(ns))()

                def get(vr=vr, val=val, n=len(ns), comp=inst.component, raw=raw, what=f"fmi2Get{kind}"):
                    st = raw(comp, vr, n, val)
                    if st > 1:  # fmi2Discard or worse, as fmpy raises
                        raise FMICallException(function=what, status=st)
                    return val[:]

                get.vrs = list(vr)
                get.fmi_type = kind
            out.append((ns, get))
        return out

    def _fmpy(self, inst, params, start, stop, interval, rec, tol, timeout):
        """Model Exchange (fmpy's CVODE) and FMI 3.0: fmpy.simulate_fmu on the kept instance.
        fmpy's recorder leaves String variables out: while it runs, its Recorder class is replaced
        by one that also reads the Strings at every sample (the same rows, the same times)."""
        import fmpy
        import fmpy.simulation as fsim

        strings = [n for n in rec if self.vars[n].type == "String"]
        numeric = list(dict.fromkeys(self.vars[n].name for n in rec if n not in strings))
        text_rows: list[list] = []
        str_get = self._getters(inst, strings)[0][1] if strings else None
        plain = fsim.Recorder
        recorders: list = []  # the run's recorder (for the row after a terminating event)

        class RunRecorder(plain):
            def __init__(self, *args, **kwargs):
                super().__init__(*args, **kwargs)
                recorders.append(self)
                self.last_time = start

            def sample(self, time, force=False):
                super().sample(time, force)
                self.last_time = time
                if str_get is not None:
                    text_rows.append(str_get())

        fsim.Recorder = RunRecorder
        undo = _record_after_terminating_event(inst, recorders)
        try:
            out = fmpy.simulate_fmu(self.unzipdir, validate=False, start_time=start, stop_time=stop,
                                    fmi_type={"cs": "CoSimulation", "me": "ModelExchange"}[self.interface],
                                    start_values=params, output=numeric, output_interval=interval,
                                    relative_tolerance=tol, timeout=timeout, model_description=self.md,
                                    fmu_instance=inst)
        finally:
            fsim.Recorder = plain
            undo()
        cols = {}
        for n in out.dtype.names:
            if n != "time":
                cols.update(self._columns(n, out[n]))
        for i, n in enumerate(strings):
            cols[n] = [r[i] for r in text_rows]
        return list(out["time"]), cols


    def _columns(self, name, column) -> dict:
        """{name: values} of a recorded variable; an array (rows of its shape) element by element."""
        var = self.vars.get(name)
        if var is None or not arrays.shape(var):
            return {name: list(column)}
        flat = np.asarray(column).reshape(len(column), -1)
        return {n: list(flat[:, k]) for k, n in enumerate(arrays.element_names(var))}
def _record_after_terminating_event(inst, recorders: list):
    """Make fmpy's Model Exchange loop record the row after a terminating event; returns the undo.

    At an event fmpy's loop records the values before the event iteration and, when the FMU asks
    to stop (fmi2NewDiscreteStates / fmi3UpdateDiscreteStates with terminateSimulation), leaves
    without the values after it, so a run that ends by terminate() would end with its row from
    before that event (the Co-Simulation path and tests/me_driver.py end with the values after
    it). The instance's event-update call is wrapped: on terminateSimulation the recorder samples
    once more at the event instant, in Event Mode, where the FMU's values are those of the event
    iteration's last round (FMI 2.0 sect. 3.2.2)."""
    name = next((n for n in ("newDiscreteStates", "updateDiscreteStates") if hasattr(inst, n)), None)
    if name is None:
        return lambda: None
    update = getattr(inst, name)

    def wrapped(*args, **kwargs):
        result = update(*args, **kwargs)
        if result[1] and recorders:  # (newDiscreteStatesNeeded, terminateSimulation, ...)
            recorders[-1].sample(recorders[-1].last_time, force=True)
        return result

    setattr(inst, name, wrapped)
    return lambda: inst.__dict__.pop(name, None)


# the FMI 2.0 types the C loop records (Enumeration through fmi2GetInteger), with the getter each uses
_C_LOOP_TYPES = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}


def _c_loop(inst):
    """(lg_cloop_run, fmi2DoStep address, {"Real": fmi2GetReal address, "Integer": ..., "Boolean": ...})
    when the C loop can drive ``inst``."""
    from . import cloop

    fns = getattr(inst, "_functions", {})
    names = ("fmi2DoStep", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean")
    if any(n not in fns for n in names):
        return None
    run = cloop.function()
    if run is None:
        return None
    return run, cloop.address(fns["fmi2DoStep"]), {k: cloop.address(fns[f"fmi2Get{k}"])
                                                   for k in ("Real", "Integer", "Boolean")}


def _c_loop_args(loop, getters, trajectories: bool) -> tuple:
    """What lg_cloop_run reads of the getters, as C arrays (made once per instance and recorded set):
    (names, FMI types, the getter functions, ints or doubles, counts per group, an int scratch, the
    value references)."""
    _, _, fns = loop
    names = [n for ns, _ in getters for n in ns]
    vrs = [v for ns, get in getters for v in getattr(get, "vrs", ())]
    if trajectories and len(vrs) != len(names):  # a getter without its value references
        raise RuntimeError("internal: the C loop needs the value references of every recorded variable")
    # the groups of getters as the C loop reads them: the FMI function, ints or doubles, how many
    kinds = [_C_LOOP_TYPES.get(getattr(get, "fmi_type", ""), "Real") for _, get in getters]
    g_fns = (ctypes.c_void_p * max(len(getters), 1))(*[fns[k] for k in kinds])
    g_kinds = (ctypes.c_int * max(len(getters), 1))(*[0 if k == "Real" else 1 for k in kinds])
    g_counts = (ctypes.c_size_t * max(len(getters), 1))(*[len(ns) for ns, _ in getters])
    iscratch = (ctypes.c_int * max([len(ns) for ns, _ in getters] + [1]))()
    return names, kinds, g_fns, g_kinds, g_counts, iscratch, np.asarray(vrs, dtype=np.uintc)


def _final(x):
    if isinstance(x, str):
        return x
    return _clean(x)
