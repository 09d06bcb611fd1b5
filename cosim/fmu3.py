"""One FMI 3.0 Co-Simulation FMU, as cosim.fmu.FMU is one FMI 2.0 FMU: the same roles
(instantiate once, reset, initialise, values by FMI 2.0-style element names, the raw
functions the stepping loops call), through the fmi3 functions.

FMI 3.0 gives an array one value reference (cosim.interface3 reads its elements), so a
call passes one reference per array and the number of values: a get or set of x[1]..x[4]
is one reference and four values. A call on part of an array, or on its elements out of
order, is refused with a sentence: FMI 3.0 reads and writes arrays whole.
"""
from __future__ import annotations

import ctypes
import os
from pathlib import Path
from typing import Any, Callable

from fmpy.fmi3 import FMU3Slave

from . import interface
from .errors import PartialArray, ScenarioError
from .fmu import FMU, _extracted, claim_instance, instantiate, release_instance, shared_library

_C = ctypes
_VR = _C.POINTER(_C.c_uint)
# The fmi3 functions cosim calls, with their C signatures (fmi3Functions.h): fmi3Boolean is a C bool.
FMI3_SIGNATURES: dict[str, list[Any]] = {
    "fmi3EnterInitializationMode": [_C.c_void_p, _C.c_bool, _C.c_double, _C.c_double, _C.c_bool, _C.c_double],
    "fmi3ExitInitializationMode": [_C.c_void_p],
    "fmi3Terminate": [_C.c_void_p],
    "fmi3Reset": [_C.c_void_p],
    "fmi3GetFloat64": [_C.c_void_p, _VR, _C.c_size_t, _C.POINTER(_C.c_double), _C.c_size_t],
    "fmi3SetFloat64": [_C.c_void_p, _VR, _C.c_size_t, _C.POINTER(_C.c_double), _C.c_size_t],
    "fmi3SetInt32": [_C.c_void_p, _VR, _C.c_size_t, _C.POINTER(_C.c_int32), _C.c_size_t],
    "fmi3SetBoolean": [_C.c_void_p, _VR, _C.c_size_t, _C.POINTER(_C.c_bool), _C.c_size_t],
    "fmi3DoStep": [_C.c_void_p, _C.c_double, _C.c_double, _C.c_bool, _C.POINTER(_C.c_bool), _C.POINTER(_C.c_bool),
                   _C.POINTER(_C.c_bool), _C.POINTER(_C.c_double)],
}
SETTERS = {"Real": ("fmi3SetFloat64", _C.c_double, float), "Integer": ("fmi3SetInt32", _C.c_int32, int),
           "Boolean": ("fmi3SetBoolean", _C.c_bool, bool)}
PLATFORM = "x86_64-linux"



class Fmi3Functions(dict):
    """The declared fmi3 entry points of one FMU's shared library, by name: status back, no checking."""

    def __init__(self, library_path: str):
        super().__init__()
        library = ctypes.CDLL(library_path)
        for name, argtypes in FMI3_SIGNATURES.items():
            function = getattr(library, name)
            function.argtypes, function.restype = argtypes, ctypes.c_int
            self[name] = function


class FMU3(FMU):
    """An instantiated FMI 3.0 Co-Simulation FMU with a message-capturing logger and fast raw calls."""

    fmi3 = True

    def __init__(self, path: Path, instance_name: str):   # noqa: super().__init__ is FMI 2.0's
        self.path = Path(path)
        self.name = instance_name
        self.interface = interface.read(self.path)
        self.variables = self.interface.variables
        unzipdir = _extracted(str(self.path.resolve()), os.stat(self.path).st_mtime_ns)
        self.messages: list[str] = []
        self.last_terminate = False     # terminateSimulation of the last doStep that failed
        identifier = self.interface.model_identifier
        self.library_path = shared_library(self.path, unzipdir, PLATFORM, identifier)
        self.slave = FMU3Slave(guid=self.interface.guid, unzipDirectory=unzipdir, modelIdentifier=identifier,
                               instanceName=instance_name)
        self.check_usable("fmi3InstantiateCoSimulation")
        claim_instance(self)
        try:
            instantiate(self, "fmi3InstantiateCoSimulation", lambda: self.slave.instantiate(logMessage=self._log))
        except ScenarioError:
            release_instance(self)
            raise
        self.component = self.slave.component
        self.raw = Fmi3Functions(self.library_path)

    def _log(self, environment: Any, status: int, category: bytes, message: bytes) -> None:
        self.messages.append(" ".join(message.decode("utf-8", "replace").split()) if message else "")

    # ---- life cycle

    def reset(self) -> None:
        self.check_usable("fmi3Reset")
        self.take_messages()
        self.last_terminate = False
        self.call("fmi3Reset")

    def enter_initialization(self, start_time: float, stop_time: float) -> None:
        self.call("fmi3EnterInitializationMode", False, 0.0, start_time, True, stop_time)

    def exit_initialization(self) -> None:
        self.call("fmi3ExitInitializationMode")

    def terminated(self, status: int) -> bool:
        """FMI 3.0 says it with the failed doStep's terminateSimulation (the plant past Assumption 1): no call."""
        return self.last_terminate

    def free(self) -> None:
        if self.component is not None:
            if self.usable:   # after Fatal: not even this call
                self.slave.freeInstance()
            self.component = None
            release_instance(self)

    # ---- values: whole arrays

    def references(self, names: list[str] | tuple[str, ...]) -> tuple[ctypes.Array, int]:
        """One reference per array; the names must be whole arrays, each in element order."""
        vrs: list[int] = []
        k = 0
        while k < len(names):
            first = self.variable(names[k])
            run = [self.variable(n) for n in names[k:k + first.size]]
            if [v.vr for v in run] != [first.vr] * first.size or [v.element for v in run] != list(range(first.size)):
                raise PartialArray(self.name, self.path.name, names[k].split("[")[0], first.size, names)
            vrs.append(first.vr)
            k += first.size
        return (ctypes.c_uint * len(vrs))(*vrs), len(vrs)

    def set_values(self, values: dict[str, Any]) -> None:
        """Each array touched is set whole: its other elements keep their start values (a reset instance's)."""
        arrays: dict[int, list[Any]] = {}
        for name, value in values.items():
            v = self.variable(name)
            if v.vr not in arrays:
                arrays[v.vr] = [w.start for w in self.variables.values() if w.vr == v.vr]
            arrays[v.vr][v.element] = value
        for vr, items in arrays.items():
            type_ = next(w.type for w in self.variables.values() if w.vr == vr)
            function, ctype, convert = SETTERS[type_]
            self.call(function, (ctypes.c_uint * 1)(vr), 1, (ctype * len(items))(*map(convert, items)), len(items))

    # ---- what the stepping loops call

    def loop_functions(self) -> tuple[Any, Any, Any]:
        return self.raw["fmi3GetFloat64"], self.raw["fmi3SetFloat64"], self.raw["fmi3DoStep"]

    def python_calls(self) -> tuple[Callable[..., int], Callable[..., int]]:
        return self.raw["fmi3GetFloat64"], self.raw["fmi3SetFloat64"]

    def get_reals(self, vr: ctypes.Array, nvr: int, values: ctypes.Array, n: int) -> None:
        self.call("fmi3GetFloat64", vr, nvr, values, n)

    def set_reals(self, vr: ctypes.Array, nvr: int, values: ctypes.Array, n: int) -> None:
        self.call("fmi3SetFloat64", vr, nvr, values, n)

    def do_step(self, t: float, h: float) -> int:
        flags = [ctypes.c_bool(False) for _ in range(3)]
        last = ctypes.c_double(t)
        status = self.raw["fmi3DoStep"](self.component, t, h, True, *[ctypes.byref(f) for f in flags],
                                        ctypes.byref(last))
        self.last_terminate = flags[1].value
        return status

    def terminate(self) -> int:
        return self.raw["fmi3Terminate"](self.component)
