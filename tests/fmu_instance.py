"""An fmpy instance of one of our FMUs (FMI 2.0 or 3.0, Co-Simulation or Model Exchange) whose
logger keeps the messages: the tests that call the FMI API directly (test_fmi3, test_fmu_state,
test_fmu_state_machine) build theirs from it."""

from __future__ import annotations

import shutil

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (FMU2Model, FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.fmi3 import FMU3Model, FMU3Slave

_CLASSES = {(2, "CS"): FMU2Slave, (2, "ME"): FMU2Model, (3, "CS"): FMU3Slave, (3, "ME"): FMU3Model}


def _text(message) -> str:
    return message.decode() if isinstance(message, bytes) else str(message)


def fmi2_callbacks(keep) -> fmi2CallbackFunctions:
    """FMI 2.0 callbacks whose logger calls keep(status, text). (No fmpy.logging.addLoggerProxy: it
    replaces one process-wide logger; our FMUs pass the message already formatted.)"""
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, inst, status, cat, msg: keep(status, _text(msg)))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return cb


class FMUInstance:
    """``f``: the instantiated fmpy FMU2Slave/FMU2Model/FMU3Slave/FMU3Model; ``md``: the model
    description; ``vr``: value reference by variable name; ``messages``: (status, text) of every log
    message in order, ``log``: their texts. ``instantiate``: further arguments of fmpy's instantiate
    (FMI 3.0 Co-Simulation: eventModeUsed, earlyReturnAllowed)."""

    def __init__(self, fmu, kind: str = "CS", name: str = "inst", **instantiate):
        self.md = read_model_description(str(fmu))
        self.dir = extract(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[tuple[int, str]] = []
        self.version = 3 if self.md.fmiVersion.startswith("3") else 2
        ident = (self.md.coSimulation if kind == "CS" else self.md.modelExchange).modelIdentifier
        self.f = _CLASSES[(self.version, kind)](guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=ident,
                                                instanceName=name)
        if self.version == 3:
            self._logger = lambda env, status, category, message: self._keep(status, _text(message))
            self.f.instantiate(logMessage=self._logger, **instantiate)
        else:
            self._cb = fmi2_callbacks(self._keep)  # kept: the FMU calls it until freeInstance
            self.f.instantiate(callbacks=self._cb, **instantiate)

    def _keep(self, status, text: str) -> None:
        self.messages.append((status, text))

    @property
    def log(self) -> list[str]:
        return [text for _, text in self.messages]

    def get(self, names) -> list[float]:
        """The Real (Float64) values of ``names``."""
        getter = self.f.getFloat64 if self.version == 3 else self.f.getReal
        return list(getter([self.vr[n] for n in names]))

    def close(self) -> None:
        self.f.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)
