"""One FMI 2.0 Co-Simulation instance driven through FMPy's FMU2Slave, addressed by
variable names, with every line the FMU logs collected in ``log``; and, for loops that
call the same functions every step, the FMU's own ``fmi2*`` functions by value
reference (``value_references``, ``c_function``, ``check``)."""

from __future__ import annotations

import atexit
import itertools
import os
import shutil
import tempfile
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p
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

# Argument types of the FMU's functions as ``c_function`` binds them: arrays are passed
# as addresses (a ctypes array or an int), so a caller can point fmi2GetReal straight
# into a row of a numpy array.
_ARRAY_CALL = [c_void_p, c_void_p, c_size_t, c_void_p]
C_ARGUMENTS = {
    "fmi2GetReal": _ARRAY_CALL, "fmi2SetReal": _ARRAY_CALL,
    "fmi2GetInteger": _ARRAY_CALL, "fmi2SetInteger": _ARRAY_CALL,
    "fmi2GetBoolean": _ARRAY_CALL, "fmi2SetBoolean": _ARRAY_CALL,
    "fmi2DoStep": [c_void_p, c_double, c_double, c_int],
}
# FMI type of a variable -> the C type of its values and the getter/setter suffix.
C_TYPES = {"Real": (c_double, "Real"), "Integer": (c_int, "Integer"),
           "Enumeration": (c_int, "Integer"), "Boolean": (c_int, "Boolean")}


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


# extract_once: (real path, size, mtime) -> (model description, unzipped directory),
# the directories removed when the process exits.
_EXTRACTED = {}


@atexit.register
def _remove_extracted():
    for _description, directory in _EXTRACTED.values():
        shutil.rmtree(directory, ignore_errors=True)


def _extracted_once(path):
    stat = os.stat(path)
    key = (os.path.realpath(path), stat.st_size, stat.st_mtime_ns)
    if key not in _EXTRACTED:
        _EXTRACTED[key] = (read_model_description(path), extract(path, unzipdir=tempfile.mkdtemp(prefix="fmu-")))
    return _EXTRACTED[key]


@dataclass
class Fmu:
    """An instantiated FMU. ``parameters`` are set in initialization mode.

    ``extract_once``: reuse this process's extraction (and parsed model description) of
    the same file, kept until the process exits, instead of unzipping it into a fresh
    directory removed by ``close``. Saves about 20 ms per instance (closed_loop uses it).
    Instances of one file that are alive at the same time then load the same copy of
    its binary, so they share its global state: fine for FMUs that support several
    instances per process, as ours do."""

    path: str
    instance_name: str = "instance"
    logging_on: bool = False
    log: list = field(default_factory=list)
    extract_once: bool = False

    def __post_init__(self):
        if self.extract_once:
            self.description, self._unzipped = _extracted_once(self.path)
        else:
            self.description = read_model_description(self.path)
            self._unzipped = extract(self.path, unzipdir=tempfile.mkdtemp(prefix="fmu-"))
        self.variables = {v.name: v for v in self.description.modelVariables}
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

    # -- by value reference, for loops ---------------------------------------------------
    def has(self, name):
        return name in self.variables

    def value_references(self, names):
        """A ctypes array of the value references of ``names`` (for ``c_function``)."""
        return (c_uint * len(names))(*(self._vr(n).valueReference for n in names))

    def c_function(self, name, typed=True):
        """The FMU's own ``fmi2GetReal``, ``fmi2SetBoolean``, ``fmi2DoStep``... as a
        ctypes function: call it with ``self.slave.component`` first; it returns the
        fmi2Status (pass it to ``check``). No FMPy wrapper in between, so a call costs
        one ctypes call.

        ``typed``: ctypes converts the arguments as C_ARGUMENTS says (arrays as
        addresses: a ctypes array or an int). ``typed=False``: no conversion, which
        saves about a third of the cost of a call, but then every argument must be a
        ctypes object of the right C type (c_void_p for the component and addresses,
        c_size_t for counts, c_double for times); a plain Python int would go as a
        C int."""
        dll = self.slave.dll
        function = dll._FuncPtr((name, dll))   # a function object of our own: FMPy's keeps its argtypes
        function.argtypes = C_ARGUMENTS[name] if typed else None
        function.restype = c_int
        return function

    def check(self, status, function):
        """Raise FmuError, as the name-based calls do, when an fmi2* call returned
        Discard, Error or Fatal (FMPy's rule: anything above Warning)."""
        if status > 1:
            errors = [l.message for l in self.log if l.status in ("Error", "Fatal")]
            raise FmuError(f"{function} returned fmi2{STATUS.get(status, status)}; "
                           f"the FMU logged: {errors[-3:]}")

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
        if not self.extract_once:
            shutil.rmtree(self._unzipped, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
