"""The FMI 2.0 C interface as ctypes declares it (fmi2TypesPlatform.h, fmi2FunctionTypes.h): the
callback structure an importer passes to fmi2Instantiate, and the C signature of every fmi2 function
cosim calls. The names are the header's, so each line can be read against it."""
from __future__ import annotations

import ctypes
from ctypes import CFUNCTYPE, POINTER, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p
from typing import Any

# fmi2Component and fmi2ComponentEnvironment are pointers, fmi2Boolean an int, fmi2Status an int (0 OK .. 4 Fatal)
fmi2CallbackLogger = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)   # variadic in C: see cosim.fmu
fmi2CallbackAllocateMemory = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
fmi2CallbackFreeMemory = CFUNCTYPE(None, c_void_p)
fmi2StepFinished = CFUNCTYPE(None, c_void_p, c_int)


class fmi2CallbackFunctions(ctypes.Structure):
    _fields_ = [("logger", fmi2CallbackLogger),
                ("allocateMemory", fmi2CallbackAllocateMemory),
                ("freeMemory", fmi2CallbackFreeMemory),
                ("stepFinished", fmi2StepFinished),
                ("componentEnvironment", c_void_p)]


fmi2CoSimulation = 1    # fmi2Type
fmi2Terminated = 3      # fmi2StatusKind

_VR = POINTER(c_uint)
# name -> (restype, argtypes)
SIGNATURES: dict[str, tuple[Any, list[Any]]] = {
    "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, POINTER(fmi2CallbackFunctions), c_int,
                                   c_int]),
    "fmi2FreeInstance": (None, [c_void_p]),
    "fmi2SetupExperiment": (c_int, [c_void_p, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [c_void_p]),
    "fmi2ExitInitializationMode": (c_int, [c_void_p]),
    "fmi2Terminate": (c_int, [c_void_p]),
    "fmi2Reset": (c_int, [c_void_p]),
    "fmi2GetReal": (c_int, [c_void_p, _VR, c_size_t, POINTER(c_double)]),
    "fmi2SetReal": (c_int, [c_void_p, _VR, c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [c_void_p, _VR, c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [c_void_p, _VR, c_size_t, POINTER(c_int)]),
    "fmi2DoStep": (c_int, [c_void_p, c_double, c_double, c_int]),
    "fmi2GetBooleanStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
}

# Every function of the FMI 2.0 Co-Simulation interface, those an FMU does not support included (they
# return fmi2Error): a binary without one of them is refused, as fmpy's FMU2Slave refuses it.
CO_SIMULATION_FUNCTIONS = (
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
)
