"""One FMU, extracted once per process, instantiated once and reused (fmi2Reset).

fmpy reads the modelDescription, extracts the archive and loads the shared
library; this module keeps the instance, the importer's logger (so that an
FMU's own sentences reach the caller) and the name -> value reference maps,
and exposes the raw fmi2 function pointers to the stepping loop.
"""
from __future__ import annotations

import ctypes
import functools
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy import calloc, free

from .locate import HOW_TO_BUILD, build_dir

STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
OK, WARNING, DISCARD, ERROR = 0, 1, 2, 3

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_FMU_DIR = build_dir() / "fmus"     # see cosim.locate: COSIM_BUILD_DIR, the package's copy, build/


class FMUError(RuntimeError):
    """An FMI call failed; carries the status and the FMU's own messages."""

    def __init__(self, instance: str, function: str, status: int, messages: list[str]):
        self.instance, self.function, self.status, self.messages = instance, function, status, messages
        said = " ".join(messages) if messages else "(the FMU logged no message)"
        super().__init__(f"{instance}: {function} returned {STATUS_NAMES[status]}: {said}")


@dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str            # "Real", "Integer", "Boolean"
    causality: str
    variability: str
    start: Any
    unit: str
    description: str


# Each instance's messages go to its own list. The logger is cosimLogger of
# build/lib/libcosimloop.so (cosim/native/cosim_loop.c): it formats the
# variadic message and calls the sink stored in the instance's own
# componentEnvironment. fmpy's formatting proxy is the fallback when that
# library is not built; it keeps one logger per process, so sinks are also
# found by the environment's address.
NATIVE_LIBRARY = build_dir() / "lib" / "libcosimloop.so"
_SINK_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)


class _LogEnvironment(ctypes.Structure):
    """Mirror of LogEnvironment in cosim/native/cosim_loop.c."""
    _fields_ = [("sink", _SINK_TYPE)]


_LOG_SINKS: dict[int, list[str]] = {}


def _dispatch(env: Any, instance: bytes, status: int, category: bytes, message: bytes) -> None:
    text = " ".join(message.decode("utf-8", "replace").split()) if message else ""   # one line, single spaces
    sink = _LOG_SINKS.get(env or 0)
    if sink is None:
        print(f"[{STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else status}] "
              f"{instance.decode('utf-8', 'replace') if instance else ''}: {text}")
    else:
        sink.append(text)


_SINK = _SINK_TYPE(_dispatch)
_FALLBACK_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)


@functools.cache
def _native_logger() -> int | None:
    """The address of cosimLogger, or None when build.py has not built the library."""
    if not NATIVE_LIBRARY.is_file():
        return None
    return ctypes.cast(ctypes.CDLL(str(NATIVE_LIBRARY)).cosimLogger, ctypes.c_void_p).value


@functools.cache
def _extracted(path: str, mtime_ns: int) -> str:
    """Extract an FMU once per process (and again only if the file changed)."""
    del mtime_ns  # part of the cache key only
    return extract(path)


def fmu_path(name: str, fmu_dir: Path | None = None) -> Path:
    """Where build.py put the FMU of this model; a clear error if it is not built."""
    path = (fmu_dir or DEFAULT_FMU_DIR) / f"{name}.fmu"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: not found; {HOW_TO_BUILD}")
    return path


class FMU:
    """An instantiated FMU with a message-capturing logger and fast raw calls."""

    def __init__(self, path: Path, instance_name: str):
        self.path = Path(path)
        self.name = instance_name
        self.model_description = read_model_description(str(self.path))
        self.variables: dict[str, Variable] = {
            v.name: Variable(v.name, v.valueReference, v.type, v.causality, v.variability, v.start,
                             v.unit or "", v.description or "")
            for v in self.model_description.modelVariables
        }
        unzipdir = _extracted(str(self.path.resolve()), os.stat(self.path).st_mtime_ns)
        self.messages: list[str] = []
        self._callbacks = self._make_callbacks()
        self.slave = FMU2Slave(guid=self.model_description.guid, unzipDirectory=unzipdir,
                               modelIdentifier=self.model_description.coSimulation.modelIdentifier,
                               instanceName=instance_name)
        self.slave.instantiate(callbacks=self._callbacks)
        self.component = self.slave.component
        self.raw = self.slave._functions  # the ctypes function pointers, no status checking
        self.library_path = os.path.join(unzipdir, "binaries", "linux64",
                                         self.model_description.coSimulation.modelIdentifier + ".so")

    # ---- logging

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        callbacks = fmi2CallbackFunctions()
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._log_env = _LogEnvironment(_SINK)
        self._sink_key = ctypes.addressof(self._log_env)
        _LOG_SINKS[self._sink_key] = self.messages
        callbacks.componentEnvironment = self._sink_key
        native = _native_logger()
        if native is not None:
            callbacks.logger = ctypes.cast(native, fmi2CallbackLoggerTYPE)
        else:
            from fmpy.logging import addLoggerProxy
            callbacks.logger = _FALLBACK_LOGGER
            addLoggerProxy(ctypes.byref(callbacks))
        return callbacks

    def take_messages(self) -> list[str]:
        messages = list(self.messages)
        self.messages.clear()  # the same list object stays registered with the dispatcher
        return messages

    def check(self, function: str, status: int) -> int:
        """Raise FMUError with the FMU's messages if status is worse than Warning."""
        if status > WARNING:
            raise FMUError(self.name, function, status, self.take_messages())
        return status

    def call(self, function: str, *args: Any) -> int:
        return self.check(function, self.raw[function](self.component, *args))

    # ---- life cycle

    def reset(self) -> None:
        self.take_messages()
        self.call("fmi2Reset")

    def enter_initialization(self, start_time: float, stop_time: float) -> None:
        self.call("fmi2SetupExperiment", 0, 0.0, start_time, 1, stop_time)
        self.call("fmi2EnterInitializationMode")

    def exit_initialization(self) -> None:
        self.call("fmi2ExitInitializationMode")

    def free(self) -> None:
        if self.component is not None:
            self.slave.freeInstance()
            self.component = None
            _LOG_SINKS.pop(self._sink_key, None)

    # ---- values by name

    def variable(self, name: str) -> Variable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.path.name} has no variable {name!r}") from None

    def set_values(self, values: dict[str, Any]) -> None:
        for name, value in values.items():
            v = self.variable(name)
            vr = (ctypes.c_uint * 1)(v.vr)
            if v.type == "Real":
                self.call("fmi2SetReal", vr, 1, (ctypes.c_double * 1)(float(value)))
            elif v.type == "Integer":
                self.call("fmi2SetInteger", vr, 1, (ctypes.c_int * 1)(int(value)))
            elif v.type == "Boolean":
                self.call("fmi2SetBoolean", vr, 1, (ctypes.c_int * 1)(1 if value else 0))
            else:
                raise TypeError(f"{self.path.name}: variable {name} has unsupported type {v.type}")

    def parameter_values(self, overrides: dict[str, Any]) -> dict[str, Any]:
        """Every parameter's value in a run: its start value, or the scenario's."""
        def typed(v: Variable) -> Any:
            if v.type == "Boolean":
                return str(v.start).lower() == "true"
            return int(v.start) if v.type == "Integer" else float(v.start)
        values = {n: typed(v) for n, v in self.variables.items() if v.causality == "parameter"}
        values.update(overrides)
        return values

    def names(self, causalities: tuple[str, ...], type_: str = "Real") -> list[str]:
        return [v.name for v in self.variables.values() if v.causality in causalities and v.type == type_]
