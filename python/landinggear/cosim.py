"""`landinggear cosim`: couple several Co-Simulation FMUs through their inputs and outputs with a
fixed-step master (Jacobi or Gauss-Seidel), write the system as SSP 1.0, and measure the
co-simulation error against the monolithic FMU for a range of communication steps.

System file (TOML)::

    name = "DropTestSplit"
    stop_time = 0.15
    step = 1e-4
    method = "jacobi"                      # jacobi | gauss-seidel
    [components.airframe]                  # components, in Gauss-Seidel order
    model = "LandingGear.Examples.CoSim.StrutAirframe"
    parameters = { sinkSpeed = 3.0 }
    fmi = 3                                # optional: the model's FMI 3.0 FMU (default: 2, or $LANDINGGEAR_FMI)
    fmu = "path/to/other-tool.fmu"         # optional: an FMU (FMI 2.0 or 3.0 CS) instead of a model
    [components.tyre]
    model = "LandingGear.Examples.CoSim.Tyre"
    [[connections]]
    from = "airframe.vAxle"
    to = "tyre.vAxle"
    [reference]                            # optional: the monolithic model
    model = "LandingGear.Examples.CoSim.DropTestMonolithic"
    compare = { "airframe.stroke" = "stroke" }
    [study]
    steps = [2e-3, 1e-3, 5e-4]
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
import tempfile
import time
import tomllib
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .harness import io
from .harness.model import HarnessError, ModelInfo, from_fmu, unknown_name_message

METHODS = ("jacobi", "gauss-seidel")
SYSTEMS_DIR = Path(__file__).parent / "data" / "cosim"


class SystemError_(HarnessError):
    """A malformed system file; the message names the field."""


@dataclass
class Component:
    name: str
    model: str
    parameters: dict = field(default_factory=dict)
    fmu: Path | None = None
    info: ModelInfo | None = None
    fmi: int | None = None  # the FMI version of the model's own FMU (None: build.default_fmi())


@dataclass
class Connection:
    src: str
    src_var: str
    dst: str
    dst_var: str


@dataclass
class System:
    name: str
    components: dict
    connections: list
    stop_time: float
    step: float
    method: str = "jacobi"
    reference: str | None = None
    reference_parameters: dict = field(default_factory=dict)
    compare: dict = field(default_factory=dict)
    steps: list = field(default_factory=list)
    path: str = "<system>"
    start_time: float = 0.0


def _e(path, fld, msg):
    return SystemError_(f"{path}: {fld}: {msg}")


def load_system(path: str | Path) -> System:
    p = Path(path)
    if not p.exists() and (SYSTEMS_DIR / p.name).exists():
        p = SYSTEMS_DIR / p.name
    if not p.exists():
        shipped = ", ".join(sorted(x.name for x in SYSTEMS_DIR.glob("*.toml")))
        raise SystemError_(f"{path}: no such file (shipped systems: {shipped})")
    try:
        d = tomllib.loads(p.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise SystemError_(f"{p}: not valid TOML: {exc}") from exc
    allowed = {"name", "start_time", "stop_time", "step", "method", "components", "connections", "reference", "study"}
    for k in d:
        if k not in allowed:
            raise _e(p, k, f"unknown field; allowed: {', '.join(sorted(allowed))}")
    comps = d.get("components")
    if not isinstance(comps, dict) or len(comps) < 2:
        raise _e(p, "components", "needs at least two [components.NAME] tables with model = \"...\"")
    components = {}
    for name, c in comps.items():
        if not isinstance(c, dict) or ("model" not in c and "fmu" not in c):
            raise _e(p, f"components.{name}.model", "missing: the library model (or fmu = \"file.fmu\")")
        bad = set(c) - {"model", "parameters", "fmu", "fmi"}
        if bad:
            raise _e(p, f"components.{name}.{sorted(bad)[0]}", "unknown key (model, parameters, fmu, fmi)")
        fmi = c.get("fmi")
        if fmi is not None and (fmi not in (2, 3) or isinstance(fmi, bool)):
            raise _e(p, f"components.{name}.fmi", f"must be 2 or 3, got {fmi!r}")
        if fmi is not None and "fmu" in c:
            raise _e(p, f"components.{name}.fmi", "applies to a model; an fmu file has its own FMI version")
        if not isinstance(c.get("parameters", {}), dict):
            raise _e(p, f"components.{name}.parameters", "must be a table { name = value }")
        fmu = Path(c["fmu"]) if "fmu" in c else None
        if fmu is not None and not fmu.is_absolute():
            fmu = (p.parent / fmu).resolve()
        components[name] = Component(name, c.get("model", fmu.stem if fmu else name), dict(c.get("parameters", {})), fmu,
                                     fmi=fmi)
    conns = []
    for i, c in enumerate(d.get("connections", [])):
        for k in ("from", "to"):
            v = c.get(k)
            if not isinstance(v, str) or "." not in v:
                raise _e(p, f"connections[{i}].{k}", f"must be \"component.variable\", got {v!r}")
        (s, sv), (t, tv) = c["from"].split(".", 1), c["to"].split(".", 1)
        for comp, fld in ((s, "from"), (t, "to")):
            if comp not in components:
                raise _e(p, f"connections[{i}].{fld}", unknown_name_message("the system", comp, components, "component"))
        conns.append(Connection(s, sv, t, tv))
    if not conns:
        raise _e(p, "connections", "none: add [[connections]] from = \"a.y\", to = \"b.u\"")
    stop = d.get("stop_time", 1.0)
    start = d.get("start_time", 0.0)
    if not isinstance(start, (int, float)) or isinstance(start, bool):
        raise _e(p, "start_time", f"must be a number, got {start!r}")
    if not isinstance(stop, (int, float)) or isinstance(stop, bool) or stop <= 0:
        raise _e(p, "stop_time", f"must be a positive number, got {stop!r}")
    if start >= stop:
        raise _e(p, "start_time", f"({start!r}) must be before stop_time ({stop!r})")
    step = d.get("step", (stop - start) / 1000.0)
    if not isinstance(step, (int, float)) or isinstance(step, bool) or step <= 0:
        raise _e(p, "step", f"must be a positive number, got {step!r}")
    if step > stop - start:
        raise _e(p, "step", f"({step!r}) is longer than the run (stop_time - start_time = {stop - start!r})")
    method = d.get("method", "jacobi")
    if method not in METHODS:
        raise _e(p, "method", f"must be jacobi or gauss-seidel, got {method!r}")
    ref = d.get("reference", {})
    study = d.get("study", {})
    steps = study.get("steps", [])
    if not isinstance(steps, list) or not all(isinstance(x, (int, float)) and x > 0 for x in steps):
        raise _e(p, "study.steps", "must be a list of positive step sizes")
    compare = ref.get("compare", {})
    for sysvar in compare:
        comp = sysvar.split(".", 1)[0]
        if "." not in sysvar or comp not in components:
            raise _e(p, f"reference.compare.{sysvar}", "keys must be \"component.variable\" of the system")
    return System(d.get("name", p.stem), components, conns, float(stop), float(step), method,
                  ref.get("model"), dict(ref.get("parameters", {})), dict(compare), [float(x) for x in steps], str(p),
                  float(start))


def prepare(system: System, progress: bool = True) -> None:
    """Build (if needed) every component's FMU and read what it exposes; check the connections."""
    from .harness import fmus
    from .harness.model import check_binaries

    for c in system.components.values():
        own = c.fmu is None
        if own:
            if progress:
                print(f"  FMU of {c.name}: {c.model}", file=sys.stderr, flush=True)
            c.fmu = fmus.ensure(c.model, fmi=c.fmi)
        elif not Path(c.fmu).exists():
            raise HarnessError(f"{system.path}: components.{c.name}.fmu: {c.fmu} does not exist")
        check_binaries(c.fmu)
        c.info = from_fmu(c.fmu, c.model if own else None)
        c.model = c.info.model  # an FMU file's own model name
        if not _has_cs(c.fmu):
            raise HarnessError(f"{system.path}: components.{c.name}: {Path(c.fmu).name} has no Co-Simulation "
                               f"interface (Model Exchange only); the co-simulation master needs CS FMUs")
        c.values = c.info.resolve(c.parameters)
        if c.info.structural:  # a value built into the FMU's code: a variant FMU with it (harness.structural)
            from .harness import structural

            c.fmu, c.values = structural.apply(c.info, c.fmu, c.values)
    for cn in system.connections:
        src, dst = system.components[cn.src], system.components[cn.dst]
        if cn.src_var not in src.info.variables:
            raise HarnessError(f"{system.path}: connection from {cn.src}.{cn.src_var}: " +
                               unknown_name_message(src.model, cn.src_var, src.info.outputs, "output"))
        if cn.dst_var not in dst.info.inputs:
            raise HarnessError(f"{system.path}: connection to {cn.dst}.{cn.dst_var}: " +
                               unknown_name_message(dst.model, cn.dst_var, dst.info.inputs, "input"))
        ts, td = src.info.variables[cn.src_var].type, dst.info.variables[cn.dst_var].type
        if (ts == "String") != (td == "String"):
            raise HarnessError(f"{system.path}: connection {cn.src}.{cn.src_var} -> {cn.dst}.{cn.dst_var}: a "
                               f"{ts} cannot drive a {td} (Strings connect to Strings only; numbers, Booleans "
                               f"and enumerations to each other)")


def _fmi_version(fmu) -> str:
    from fmpy import read_model_description

    return read_model_description(str(fmu), validate=False).fmiVersion


def _has_cs(fmu) -> bool:
    from fmpy import read_model_description

    return read_model_description(str(fmu), validate=False).coSimulation is not None


class _Slave:
    """One CS FMU instance driven by the master: what the coupling loop needs of it, whatever its
    FMI version (:class:`_Slave2`, :class:`_Slave3` do the API calls)."""

    def __init__(self, comp: Component, start: float, stop: float):
        from fmpy import extract, read_model_description

        self.comp = comp
        self.start, self.stop = start, stop
        self.md = read_model_description(str(comp.fmu), validate=False)
        self.unzip = extract(str(comp.fmu))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.log: list[str] = []
        self.fmu = None

    def _logged(self, msg) -> None:
        self.log.append(msg.decode("utf-8", "replace") if isinstance(msg, bytes) else str(msg))

    def _set_values(self) -> None:
        for n, v in getattr(self.comp, "values", {}).items():
            self.set(n, v)

    def value(self, name: str):
        """A recorded value: enumerations as their literal names, Strings as text."""
        x = self.get(name)
        lits = self.comp.info.variables[name].literals if self.comp.info is not None else None
        if self.vars[name].type == "Enumeration" and lits and 1 <= int(x) <= len(lits):
            return lits[int(x) - 1]
        return x

    def terminate_reason(self, last: float) -> str:
        """The reason a part that asked to terminate at ``last`` gives (with its log, if any)."""
        msg = self.last_messages()
        return f"{self.comp.name} ({self.comp.model}) asked to terminate at t={last:g}{': ' + msg if msg else ''}"

    def last_messages(self, n: int = 3) -> str:
        return "; ".join(m.strip() for m in self.log[-n:] if m.strip())

    def close(self) -> None:
        try:
            if self.fmu is not None:
                self.fmu.terminate()
                self.fmu.freeInstance()
        except Exception:
            pass
        shutil.rmtree(self.unzip, ignore_errors=True)


class _Slave2(_Slave):
    """An FMI 2.0 Co-Simulation instance (fmi2Instantiate, fmi2SetupExperiment, fmi2DoStep)."""

    def __init__(self, comp: Component, start: float, stop: float):
        super().__init__(comp, start, stop)
        from fmpy import calloc, free
        from fmpy.fmi2 import FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, \
            fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

        def logger(env, inst, status, cat, msg):
            self._logged(msg)

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        # no fmpy.logging.addLoggerProxy: it keeps ONE global Python logger for the whole process,
        # so a proxied logger of an instance that is gone later crashes any FMU that logs; our
        # FMUs pass the message already formatted
        self._cb = cb
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=comp.name)
        self.fmu.instantiate(callbacks=cb, loggingOn=False)
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        self._set_values()

    def enter_initialization(self) -> None:
        self.fmu.enterInitializationMode()

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()

    def do_step(self, t: float, h: float):
        """None when the step is done; (lastSuccessfulTime, reason) when it returned fmi2Discard
        with fmi2Terminated true (the FMU asks to terminate, FMI 2.0 section 4.2.3). Any other
        failure raises (fmpy raises on fmi2Discard and worse)."""
        from fmpy.fmi1 import FMICallException
        from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated

        try:
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        except FMICallException as exc:
            if exc.status != fmi2Discard or not self.fmu.getBooleanStatus(fmi2Terminated):
                raise
            last = self.fmu.getRealStatus(fmi2LastSuccessfulTime)
            return last, self.terminate_reason(last)
        return None

    def get(self, name: str):
        v = self.vars[name]
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type in ("Integer", "Enumeration"):
            return self.fmu.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(self.fmu.getBoolean([v.valueReference])[0])
        if v.type == "String":
            s = self.fmu.getString([v.valueReference])[0]
            return s.decode("utf-8", "replace") if isinstance(s, bytes) else s
        raise HarnessError(f"{self.comp.name}.{name}: type {v.type} cannot be read")

    def set(self, name: str, value) -> None:
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        elif v.type == "String":
            self.fmu.setString([v.valueReference], [str(value)])
        else:
            raise HarnessError(f"{self.comp.name}.{name}: type {v.type} cannot be set")


_FMI3_INTS = ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")


class _Slave3(_Slave):
    """An FMI 3.0 Co-Simulation instance (fmi3InstantiateCoSimulation with eventModeUsed and
    earlyReturnAllowed false: the FMU handles its events inside fmi3DoStep, and a step ends early
    only when the FMU asks to terminate). Value references are per variable; an array is one
    variable of nValues elements, read and set here by the element names of the FMI 2.0 scalars
    (``y[1]``, harness.arrays)."""

    def __init__(self, comp: Component, start: float, stop: float):
        super().__init__(comp, start, stop)
        from fmpy.fmi3 import FMU3Slave

        from .harness import arrays

        self.elements = arrays.elements(self.md)  # "y[2]" -> (array variable y, row-major offset)
        self.vars.update({n: v for n, (v, _) in self.elements.items()})
        self._sent: dict[int, list] = {}  # array value reference -> the values last set (inputs, parameters)
        self._initializing = False

        def logger(env, status, cat, msg):
            self._logged(msg)

        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.unzip, requireFunctions=False,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=comp.name)
        self.fmu.instantiate(visible=False, loggingOn=False, eventModeUsed=False, earlyReturnAllowed=False,
                             logMessage=logger)
        self._set_values()

    def enter_initialization(self) -> None:
        self.fmu.enterInitializationMode(startTime=self.start, stopTime=self.stop)
        self._initializing = True

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()  # to Step Mode (eventModeUsed false)

    def do_step(self, t: float, h: float):
        """None when the step reached t + h; (lastSuccessfulTime, reason) when the FMU asks to
        terminate. eventHandlingNeeded is not acted on: without Event Mode the FMU handles its
        events in the step."""
        _event, terminate, early, last = self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        if terminate:
            return last, self.terminate_reason(last)
        if early:
            raise RuntimeError(f"fmi3DoStep returned early at t={last:g} (before t={t + h:g}) although "
                               f"early return was not allowed")
        return None

    def _api(self, vtype: str) -> str:
        if vtype == "Enumeration":
            return "Int64"  # FMI 3.0 reads and sets enumerations as Int64
        if vtype in ("Float64", "Float32", "Boolean", "String") or vtype in _FMI3_INTS:
            return vtype
        raise HarnessError(f"{self.comp.name}: FMI 3.0 type {vtype} cannot be read or set by the master")

    def _array(self, name: str):
        """(getter, setter, value reference, nValues, offset) of ``name``."""
        v = self.vars[name]
        api = self._api(v.type)
        get, put = getattr(self.fmu, "get" + api), getattr(self.fmu, "set" + api)
        if name in self.elements:
            from .harness import arrays

            return get, put, v.valueReference, len(arrays.element_names(v)), self.elements[name][1]
        return get, put, v.valueReference, 1, 0

    def get(self, name: str):
        get, _, vr, n, k = self._array(name)
        x = get([vr], n)[k]
        if self.vars[name].type == "Boolean":
            return bool(x)
        return x.decode("utf-8", "replace") if isinstance(x, bytes) else x

    def set(self, name: str, value) -> None:
        get, put, vr, n, k = self._array(name)
        vtype = self.vars[name].type
        if vtype.startswith("Float"):
            value = float(value)
        elif vtype == "Boolean":
            value = bool(value)
        elif vtype == "String":
            value = str(value)
        else:
            value = int(value)
        if n == 1:
            put([vr], [value])
            return
        # an element of an array: the array is set as a whole, its other elements at the values
        # last set, else the FMU's (fmi3Get is not allowed before Initialization Mode: the start values)
        values = self._sent.get(vr)
        if values is None:
            values = list(get([vr], n)) if self._initializing else self._start_values(name)
        values[k] = value
        put([vr], values)
        self._sent[vr] = values

    def _start_values(self, name: str) -> list:
        from .harness import arrays

        var = self.vars[name]
        conv = float if var.type.startswith("Float") else str if var.type == "String" else \
            (lambda x: str(x).lower() in ("true", "1")) if var.type == "Boolean" else (lambda x: int(float(x)))
        zero = "" if var.type == "String" else 0
        return [conv(zero if x is None else x) for x in arrays.start_values(var)]


def _slave(comp: Component, start: float, stop: float) -> _Slave:
    md_version = _fmi_version(comp.fmu)
    return (_Slave3 if md_version.startswith("3") else _Slave2)(comp, start, stop)


@dataclass
class CoSimResult:
    time: np.ndarray
    values: dict  # "component.variable" -> array
    step: float
    method: str
    wall_seconds: float
    status: str = "ok"  # ok | terminated (a part asked to end the run: reason says which, and when)
    reason: str = ""

    @property
    def end_time(self) -> float:
        return float(self.time[-1])

    def frame(self):
        import pandas as pd

        return pd.DataFrame({"time": self.time, **self.values})


def cosimulate(system: System, step: float | None = None, method: str | None = None,
               stop_time: float | None = None) -> CoSimResult:
    """Run the coupled system with a fixed communication step; record every output of every component.
    Parts may be FMI 2.0 and FMI 3.0 FMUs in any mix (a per-version adapter, _Slave2/_Slave3, under
    one coupling loop). When a part asks to terminate (FMI 3.0 terminateSimulation), the
    communication step in progress is finished by the other parts, the last row is recorded at the
    part's lastSuccessfulTime and the result has status "terminated" with the reason."""
    step = float(system.step if step is None else step)
    method = method or system.method
    stop = float(system.stop_time if stop_time is None else stop_time)
    start = float(system.start_time)
    from .harness.model import check_experiment

    check_experiment(start, stop, step, label=lambda k: {"output_interval": "the step"}.get(k, k))
    if step > stop - start:
        raise HarnessError(f"the step ({step:g} s) is longer than the run ({stop - start:g} s)")
    if method not in METHODS:
        raise HarnessError(f"--method must be jacobi or gauss-seidel, got '{method}'")
    if any(c.info is None for c in system.components.values()):
        prepare(system, progress=False)
    order = list(system.components)
    into = {n: [c for c in system.connections if c.dst == n] for n in order}
    t0 = time.perf_counter()
    slaves: dict[str, _Slave] = {}
    recorded = {n: [v for v in system.components[n].info.outputs] for n in order}
    rec: dict[str, list] = {f"{n}.{v}": [] for n in order for v in recorded[n]}
    times: list[float] = []

    stopped: dict[str, tuple] = {}  # part -> (lastSuccessfulTime, reason)

    def feed(name: str) -> None:
        if name in stopped:  # a terminated part takes no more inputs (its outputs stay readable)
            return
        for c in into[name]:
            slaves[name].set(c.dst_var, slaves[c.src].get(c.src_var))

    def record(t: float) -> None:
        times.append(t)
        for n in order:
            for v in recorded[n]:
                rec[f"{n}.{v}"].append(slaves[n].value(v))

    def advance(name: str, t: float, h: float) -> None:
        if name not in stopped:
            stop_ = _do_step(slaves[name], t, h)
            if stop_ is not None:
                stopped[name] = stop_

    try:
        for n in order:
            slaves[n] = _slave(system.components[n], start, stop)
        for s in slaves.values():
            s.enter_initialization()
        for _ in range(len(order)):  # settle the coupled initial values (feedthrough chains)
            for n in order:
                feed(n)
        for s in slaves.values():
            s.exit_initialization()
        for n in order:
            feed(n)
        record(start)
        nsteps = max(1, int(round((stop - start) / step)))
        for k in range(nsteps):
            t = start + k * step
            h = step if k < nsteps - 1 or math.isclose(stop - t, step) else stop - t
            if method == "jacobi":
                for n in order:  # inputs at t (outputs of feedthrough parts updated in order)
                    feed(n)
                for n in order:
                    advance(n, t, h)
            else:
                for n in order:  # each part sees the parts before it already at t+h
                    feed(n)
                    advance(n, t, h)
            for n in order:
                feed(n)
            if stopped:
                end = min(last for last, _ in stopped.values())
                record(end)
                break
            record(t + h)
    finally:
        for s in slaves.values():
            s.close()
    reason = "; ".join(r for _, r in stopped.values())
    return CoSimResult(np.asarray(times), {k: _column(v) for k, v in rec.items()}, step, method,
                       time.perf_counter() - t0, "terminated" if stopped else "ok", reason)


def _column(values: list) -> np.ndarray:
    """Numbers as floats; Strings and enumeration literals as text."""
    if any(isinstance(x, str) for x in values):
        return np.asarray(values, dtype=object)
    return np.asarray(values, float)


def _do_step(slave: _Slave, t: float, h: float):
    """None, or (lastSuccessfulTime, reason) when the part asks to terminate."""
    try:
        return slave.do_step(t, h)
    except Exception as exc:
        msg = slave.last_messages()
        raise HarnessError(f"{slave.comp.name} ({slave.comp.model}) failed in doStep at t={t:g}: {exc}"
                           f"{': ' + msg if msg else ''}. Try a smaller --step, or run the part alone with "
                           f"`landinggear run {slave.comp.model}`") from exc


def reference_run(system: System, dt: float | None = None):
    """The monolithic FMU's trajectories of the compared variables (fine output grid)."""
    from .run import run

    if not system.reference:
        raise HarnessError(f"{system.path}: no [reference] model to compare with")
    dt = dt or min(system.steps + [system.step]) / 4.0
    res = run(system.reference, system.reference_parameters, stop_time=system.stop_time, backend="fmu",
              output_interval=dt, record=list(system.compare.values()))
    if res.status == "failed":
        raise HarnessError(f"reference {system.reference} failed: {res.error}")
    return res


def errors_against(result: CoSimResult, ref, compare: dict) -> dict:
    """Max abs error of each compared variable over the run, relative to the reference's max abs."""
    out = {}
    for sysvar, refvar in compare.items():
        r = np.interp(result.time, ref.time, np.asarray(ref.values[refvar], float))
        scale = max(np.max(np.abs(ref.values[refvar])), 1e-300)
        out[sysvar] = float(np.max(np.abs(result.values[sysvar] - r)) / scale)
    return out


def study(system: System, steps: list | None = None, method: str | None = None, progress: bool = True) -> list[dict]:
    """Co-simulation error against the monolithic reference for each step size."""
    steps = sorted(steps or system.steps or [system.step * 4, system.step * 2, system.step], reverse=True)
    ref = reference_run(system, dt=min(steps) / 4.0)
    rows, prev = [], None
    it = steps
    if progress:
        from tqdm import tqdm

        it = tqdm(steps, desc="step study", unit="step", file=sys.stderr)
    for h in it:
        res = cosimulate(system, h, method)
        err = errors_against(res, ref, system.compare)
        e = max(err.values()) if err else float("nan")
        row = {"step": h, "error": e, **{f"error[{k}]": v for k, v in err.items()}, "wall_seconds": res.wall_seconds}
        if prev is not None and e > 0 and prev["error"] > 0:
            row["order"] = math.log(prev["error"] / e) / math.log(prev["step"] / h)
            row["error_ratio"] = prev["error"] / e
        rows.append(row)
        prev = row
    return rows


# ---------------------------------------------------------------- SSP 1.0
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"


def _ssc_type(vtype: str) -> str:
    if vtype in _FMI3_INTS:  # FMI 3.0 integer types
        return "ssc:Integer"
    return {"Real": "ssc:Real", "Integer": "ssc:Integer", "Boolean": "ssc:Boolean", "String": "ssc:String",
            "Enumeration": "ssc:Integer"}.get(vtype, "ssc:Real")


def ssd_xml(system: System, sources: dict) -> str:
    q = quoteattr
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" xmlns:ssv="{SSV_NS}" '
             f'version="1.0" name={q(system.name)} generationTool="landinggear cosim">',
             f'  <ssd:System name={q(system.name)}>',
             '    <ssd:Elements>']
    for n, c in system.components.items():
        lines.append(f'      <ssd:Component name={q(n)} type="application/x-fmu-sharedlibrary" source={q(sources[n])}>')
        lines.append('        <ssd:Connectors>')
        for vname, v in c.info.variables.items():
            if v.causality in ("input", "output") or (v.causality == "parameter" and vname in c.parameters):
                kind = v.causality
                lines.append(f'          <ssd:Connector name={q(vname)} kind="{kind}"><{_ssc_type(v.type)}/></ssd:Connector>')
        lines.append('        </ssd:Connectors>')
        if c.parameters:
            lines.append('        <ssd:ParameterBindings>')
            lines.append('          <ssd:ParameterBinding>')
            lines.append('            <ssd:ParameterValues>')
            lines.append(f'              <ssv:ParameterSet version="1.0" name={q(n + "-parameters")}>')
            lines.append('                <ssv:Parameters>')
            for pn, pv in getattr(c, "values", c.parameters).items():
                var = c.info.variables[pn]
                if var.type == "Boolean":
                    val = f'<ssv:Boolean value="{str(bool(pv)).lower()}"/>'
                elif var.type in ("Integer", "Enumeration", *_FMI3_INTS) or var.literals:
                    val = f'<ssv:Integer value="{int(pv)}"/>'
                else:
                    val = f'<ssv:Real value="{float(pv)!r}"/>'
                lines.append(f'                  <ssv:Parameter name={q(pn)}>{val}</ssv:Parameter>')
            lines.append('                </ssv:Parameters>')
            lines.append('              </ssv:ParameterSet>')
            lines.append('            </ssd:ParameterValues>')
            lines.append('          </ssd:ParameterBinding>')
            lines.append('        </ssd:ParameterBindings>')
        lines.append('      </ssd:Component>')
    lines.append('    </ssd:Elements>')
    lines.append('    <ssd:Connections>')
    for c in system.connections:
        lines.append(f'      <ssd:Connection startElement={q(c.src)} startConnector={q(c.src_var)} '
                     f'endElement={q(c.dst)} endConnector={q(c.dst_var)}/>')
    lines.append('    </ssd:Connections>')
    lines.append('  </ssd:System>')
    lines.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{system.stop_time!r}"/>')
    lines.append('</ssd:SystemStructureDescription>')
    return "\n".join(lines) + "\n"


def write_ssp(system: System, out: str | Path) -> Path:
    """The system as an SSP 1.0 archive: SystemStructure.ssd + resources/<model>.fmu."""
    if any(c.info is None for c in system.components.values()):
        prepare(system, progress=False)
    out = Path(out)
    sources, files = {}, {}
    for n, c in system.components.items():
        res = f"resources/{Path(c.fmu).name}"
        sources[n] = res
        files[res] = Path(c.fmu)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".ssp.tmp", dir=out.parent)
    import os

    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("SystemStructure.ssd", ssd_xml(system, sources))
            for arc, src in files.items():
                z.write(src, arc)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


# ---------------------------------------------------------------- CLI
EPILOG = """Examples:
  landinggear cosim droptest.toml                           # the shipped split drop test
  landinggear cosim droptest.toml --step 5e-4 --method gauss-seidel --ssp droptest.ssp --out cosim.csv
  landinggear cosim my_system.toml --steps 1e-3 5e-4 2.5e-4 --no-study

The shipped systems live in python/landinggear/data/cosim/ (a bare file name finds them)."""


def register(sub) -> None:
    p = sub.add_parser("cosim", help="co-simulate several FMUs with a fixed-step master; write SSP",
                       description="Couple Co-Simulation FMUs through their inputs and outputs with a fixed-step "
                                   "master, write the system as SSP 1.0, and report the co-simulation error "
                                   "against the monolithic reference FMU for a range of step sizes.\n\n" +
                                   (__doc__ or "").split("System file (TOML)::", 1)[-1],
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("system", help="system file (TOML), or the name of a shipped one (droptest.toml)")
    p.add_argument("--step", type=float, default=None, help="communication step [s] (default: the file's step)")
    p.add_argument("--method", choices=METHODS, default=None, help="jacobi (default) or gauss-seidel")
    p.add_argument("--ssp", default=None, help="write the system as an SSP 1.0 archive")
    p.add_argument("--out", default=None, help="write the co-simulation trajectories (.csv/.parquet)")
    p.add_argument("--steps", nargs="+", type=float, default=None, help="step sizes of the error study")
    p.add_argument("--no-study", action="store_true", help="skip the error study against the reference")
    p.add_argument("--json", default=None, dest="json_file", help="write the error study as JSON")
    p.set_defaults(func=_main)


def _main(args) -> int:
    try:
        system = load_system(args.system)
        print(f"{system.name}: {len(system.components)} FMUs, {len(system.connections)} connections", file=sys.stderr)
        prepare(system)
        res = cosimulate(system, args.step, args.method)
        print(f"co-simulated to t={res.time[-1]:g} s with step {res.step:g} ({res.method}) in {res.wall_seconds:.2f} s")
        if res.status == "terminated":
            print(f"  terminated: {res.reason}")
        if args.out:
            io.atomic_write_table(args.out, res.frame())
            print(f"  -> {args.out}")
        if args.ssp:
            print(f"  -> {write_ssp(system, args.ssp)} (SSP 1.0)")
        if not args.no_study and system.reference and system.compare:
            rows = study(system, args.steps, args.method)
            print(f"\nerror against {system.reference} (max abs error / max abs value):")
            print(f"  {'step [s]':>10s}  {'error':>10s}  {'ratio':>6s}  {'order':>5s}")
            for r in rows:
                ratio = f"{r['error_ratio']:6.2f}" if "error_ratio" in r else "      "
                order = f"{r['order']:5.2f}" if "order" in r else "     "
                print(f"  {r['step']:10.3g}  {r['error']:10.3e}  {ratio}  {order}")
            if args.json_file:
                io.atomic_write_json(args.json_file, {"system": system.name, "method": args.method or system.method,
                                                      "study": rows})
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0
