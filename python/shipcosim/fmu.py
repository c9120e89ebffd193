"""One FMI 2.0 Co-Simulation instance driven through FMPy's FMU2Slave, addressed by
variable names, with every line the FMU logs collected in ``log``."""

from __future__ import annotations

import itertools
import shutil
import tempfile
from ctypes import byref, c_void_p
from dataclasses import dataclass, field

from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
)

try:
    from fmpy.logging import addLoggerProxy
except ImportError:  # older FMPy: messages arrive unformatted, which is fine for ours
    addLoggerProxy = None

STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}


# FMPy's native logger proxy (which does the printf formatting) keeps ONE Python logger
# for the whole process: the last one registered. So every Fmu registers the same
# module-level logger, which lives as long as the process, and tells the instances
# apart by their componentEnvironment. A logger per instance would leave the proxy
# pointing at a freed callback once that instance is gone.
_LOGS = {}
_ENVIRONMENTS = itertools.count(1)


def _dispatch(environment, instance, status, category, message):
    text = lambda b: b.decode("utf-8", "replace") if b else ""
    line = LogLine(text(instance), STATUS.get(status, str(status)), text(category), text(message))
    log = _LOGS.get(environment or 0)
    if log is not None:
        log.append(line)
    else:  # an FMU that some other code loaded with this proxy in place
        print(f"[{line.status}] {line.instance}: {line.message}")


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)


class FmuError(RuntimeError):
    """An FMI call returned an error status; ``log`` holds what the FMU said."""


@dataclass
class LogLine:
    instance: str
    status: str
    category: str
    message: str


@dataclass
class Fmu:
    """An instantiated FMU. ``parameters`` are set in initialization mode."""

    path: str
    instance_name: str = "instance"
    logging_on: bool = False
    log: list = field(default_factory=list)

    def __post_init__(self):
        self.description = read_model_description(self.path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self._unzipped = extract(self.path, unzipdir=tempfile.mkdtemp(prefix="fmu-"))
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self._unzipped,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=self.instance_name,
        )
        self._callbacks = self._make_callbacks()
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=self.logging_on)

    def _make_callbacks(self):
        self._environment = next(_ENVIRONMENTS)
        _LOGS[self._environment] = self.log
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = _LOGGER
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(0)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(0)
        callbacks.componentEnvironment = c_void_p(self._environment)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(callbacks))
        return callbacks

    # -- values by name -------------------------------------------------------------
    def _vr(self, name):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.description.modelName} has no variable '{name}'") from None

    def set(self, **values):
        """Set variables by name (Real, Integer, Enumeration or Boolean)."""
        for name, value in values.items():
            v = self._vr(name)
            self._call(lambda: self._setter(v.type)([v.valueReference], [value]))

    def _setter(self, kind):
        return {
            "Real": self.slave.setReal,
            "Integer": self.slave.setInteger,
            "Enumeration": self.slave.setInteger,
            "Boolean": self.slave.setBoolean,
        }[kind]

    def get(self, name):
        v = self._vr(name)
        getter = {
            "Real": self.slave.getReal,
            "Integer": self.slave.getInteger,
            "Enumeration": self.slave.getInteger,
            "Boolean": self.slave.getBoolean,
        }[v.type]
        return self._call(lambda: getter([v.valueReference])[0])

    def get_many(self, names):
        return {n: self.get(n) for n in names}

    def _call(self, function):
        try:
            return function()
        except Exception as error:  # FMPy raises on fmi2Error
            errors = [l.message for l in self.log if l.status in ("Error", "Fatal")]
            raise FmuError(f"{error}; the FMU logged: {errors[-3:]}") from error

    # -- life cycle -------------------------------------------------------------------
    def initialize(self, start_time=0.0, stop_time=None, **parameters):
        self._call(lambda: self.slave.setupExperiment(startTime=start_time, stopTime=stop_time))
        self._call(self.slave.enterInitializationMode)
        self.set(**parameters)
        self._call(self.slave.exitInitializationMode)
        self.time = start_time
        return self

    def step(self, step_size):
        self._call(lambda: self.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=step_size))
        self.time += step_size

    def errors_and_warnings(self):
        return [l for l in self.log if l.status != "OK"]

    def close(self):
        try:
            self.slave.terminate()
        except Exception:
            pass
        self.slave.freeInstance()
        _LOGS.pop(self._environment, None)
        shutil.rmtree(self._unzipped, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
