"""One FMU, extracted once per process, instantiated once and reused (fmi2Reset).

cosim.interface reads the modelDescription; this module extracts what an
importer needs from the archive, opens the FMU's shared library and calls its
fmi2 functions through their declared C signatures (cosim.fmi2_abi): fmi2Instantiate
with the importer's callbacks and logger (so that an FMU's own sentences reach
the caller), the life cycle and the raw functions the stepping loops call. An
FMI 2.0 run does not import fmpy (its import is about 0.025 s on the command's
path); cosim.fmu3 instantiates FMI 3.0 FMUs through fmpy's FMU3Slave.
"""
from __future__ import annotations

import atexit
import ctypes
import functools
import os
import re
import shutil
import tempfile
import zipfile
from pathlib import Path
from typing import Any, Callable

from . import archive as archive_, interface
from .fmi2_abi import (CO_SIMULATION_FUNCTIONS, SIGNATURES, fmi2CallbackAllocateMemory, fmi2CallbackFreeMemory,
                       fmi2CallbackFunctions, fmi2CallbackLogger, fmi2CoSimulation, fmi2Terminated)
from .interface import Variable
from .errors import ScenarioError
from .locate import HOW_TO_BUILD, build_dir

STATUS_NAMES = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_FMU_DIR = build_dir() / "fmus"     # see cosim.locate: COSIM_BUILD_DIR, the package's copy, build/


class FMUError(RuntimeError):
    """An FMI call failed; carries the status and the FMU's own messages."""

    def __init__(self, instance: str, function: str, status: int, messages: list[str]):
        self.instance, self.function, self.status, self.messages = instance, function, status, messages
        said = " ".join(messages) if messages else "(the FMU logged no message)"
        super().__init__(f"{instance}: {function} returned {STATUS_NAMES[status]}: {said}")


class Unusable(FMUError):
    """A call to an FMU an instance of which returned Fatal in this process: the FMI standard allows no call
    to any of its instances after that (the computations of all of them are corrupted), a new one included."""

    def __init__(self, fmu: Any, function: str):
        RuntimeError.__init__(self, f"{fmu.path}: an instance of it returned Fatal earlier in this process, after "
                                    f"which the FMI standard allows no call to any of its instances ({function} "
                                    f"not called): run it in a new process")
        self.instance, self.function, self.status, self.messages = fmu.name, function, FATAL, [str(self)]


# The binaries of the FMUs one instance of which returned Fatal in this process (see Unusable).
_FATAL: set[str] = set()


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
_FALLBACK_LOGGER = fmi2CallbackLogger(_dispatch)


@functools.cache
def _allocator() -> tuple[Any, Any]:
    """calloc and free as the process resolves them (an allocator preloaded in the C library's place
    included), as C function pointers: the FMU calls them without entering Python."""
    libc = ctypes.CDLL(None)
    return (fmi2CallbackAllocateMemory(ctypes.cast(libc.calloc, ctypes.c_void_p).value),
            fmi2CallbackFreeMemory(ctypes.cast(libc.free, ctypes.c_void_p).value))


@functools.cache
def _native_logger() -> int | None:
    """The address of cosimLogger, or None when build.py has not built the library."""
    if not NATIVE_LIBRARY.is_file():
        return None
    return ctypes.cast(ctypes.CDLL(str(NATIVE_LIBRARY)).cosimLogger, ctypes.c_void_p).value


C_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")   # what a modelIdentifier must be
PLATFORM = "linux64"   # the FMI 2.0 binaries' folder (cosim.fmu3.PLATFORM: FMI 3.0's)


@functools.cache
def _extraction() -> tuple[str, int]:
    """One temporary folder per process for its extracted FMUs, removed when the process exits, and
    the process that made it."""
    folder, owner = tempfile.mkdtemp(prefix="cosim-fmus-"), os.getpid()
    atexit.register(_remove_folder, folder, owner)
    return folder, owner


def _extraction_folder() -> str:
    return _extraction()[0]


def _remove_folder(folder: str, owner: int) -> None:
    if os.getpid() == owner:   # a forked child leaves its parent's folder alone
        shutil.rmtree(folder, ignore_errors=True)


def remove_extracted() -> None:
    """This process's extracted FMUs, removed now, for an exit that skips the atexit handlers (the
    command's after a Ctrl-C, cosim.__main__); the instances must be freed already."""
    if _extraction.cache_info().currsize:
        _remove_folder(*_extraction())


@functools.cache
def _extracted(path: str, mtime_ns: int) -> str:
    """Extract an FMU once per process (and again only if the file changed), into the process's
    folder: what an importer uses (modelDescription.xml, resources/, binaries/), not its sources or
    documentation."""
    del mtime_ns  # part of the cache key only
    target = tempfile.mkdtemp(prefix=f"{Path(path).stem}-", dir=_extraction_folder())
    wanted = ("resources/", "binaries/")
    try:
        opened = zipfile.ZipFile(path)
    except archive_.DAMAGE:
        raise ScenarioError(archive_.unreadable(path)) from None
    with opened as archive:
        names = archive.namelist()
        for name in names:
            _check_member(path, name)
        for name in names:   # one by one, so that a damaged member is named
            if name == "modelDescription.xml" or name.startswith(wanted):
                try:
                    archive.extract(name, target)
                except archive_.DAMAGE as error:
                    raise ScenarioError(archive_.damaged(path, name, error)) from None
    return target


def _check_member(path: str, name: str) -> None:
    """fmpy.extract's refusals, for every entry of the archive: a backslash, a drive or device letter, a
    leading slash. zipfile's extractall itself drops the ".." parts of a name (nothing lands outside)."""
    if "\\" in name:
        raise ScenarioError(f"{path}: illegal path {name!r} in the archive: every slash must be a forward slash")
    if ":" in name or name.startswith("/"):
        raise ScenarioError(f"{path}: illegal path {name!r} in the archive: it must not have a drive or device "
                            f"letter, or a leading slash")


class Fmi2Functions(dict):
    """The fmi2 entry points of one FMU's shared library that cosim calls, by name, each declared with
    its C signature (cosim.fmi2_abi); they return what the FMU returns, nothing is checked."""

    def __init__(self, library: ctypes.CDLL):
        super().__init__()
        for name, (restype, argtypes) in SIGNATURES.items():
            function = getattr(library, name)
            function.argtypes, function.restype = argtypes, restype
            self[name] = function


def fmu_path(name: str, fmu_dir: Path | None = None) -> Path:
    """Where build.py put the FMU of this model; a clear error if it is not built."""
    path = (fmu_dir or DEFAULT_FMU_DIR) / f"{name}.fmu"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: not found; {HOW_TO_BUILD}")
    return path


def shared_library(path: Path, unzipdir: str, platform: str, identifier: str) -> str:
    """The FMU's binary for this machine; a user's FMU without one is refused naming it and what it has,
    and so is a modelIdentifier that is not a C name (the standard's rule: it prefixes the FMU's functions
    and names its binary, which must be binaries/PLATFORM/<modelIdentifier>.so inside the archive, not
    a path elsewhere)."""
    if not identifier:
        raise ScenarioError(f"{path}: no CoSimulation element with a modelIdentifier in its modelDescription.xml: "
                            f"not a Co-Simulation FMU")
    if not C_NAME.fullmatch(identifier):
        raise ScenarioError(f"{path}: modelIdentifier {identifier!r} is not a C name (letters, digits and _, not "
                            f"starting with a digit), as the FMI standard requires: it names the binary "
                            f"binaries/{platform}/<modelIdentifier>.so inside the archive")
    library = os.path.join(unzipdir, "binaries", platform, identifier + ".so")
    if not os.path.isfile(library):
        folder = os.path.join(unzipdir, "binaries")
        found = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
        has = f"it has {', '.join(found)}" if found else "it has no binaries"
        raise ScenarioError(f"{path}: no {platform} binary (binaries/{platform}/{identifier}.so), which this "
                            f"machine needs; {has}")
    return library


# The FMUs declaring canBeInstantiatedOnlyOncePerProcess that have an instance in this process: their
# binary's path -> that instance's name. The flag is about the process (the FMU's library is loaded once
# for all of it), so this bookkeeping is too.
_ONLY_INSTANCE: dict[str, str] = {}


def claim_instance(fmu: Any) -> None:
    """Refuse a second instance of an FMU that may be instantiated only once per process."""
    if not fmu.interface.once_per_process:
        return
    other = _ONLY_INSTANCE.get(fmu.library_path)
    if other is not None:
        raise ScenarioError(f"{fmu.path}: declares canBeInstantiatedOnlyOncePerProcess and already has an instance "
                            f"in this process ({other!r}), so it cannot also be {fmu.name!r}: use it in one "
                            f"component, and close (Simulator.close) the simulator that holds it before another "
                            f"uses it")
    _ONLY_INSTANCE[fmu.library_path] = fmu.name


def release_instance(fmu: Any) -> None:
    if fmu.interface.once_per_process and _ONLY_INSTANCE.get(fmu.library_path) == fmu.name:
        del _ONLY_INSTANCE[fmu.library_path]


def open_library(path: Path, unzipdir: str, library_path: str) -> ctypes.CDLL:
    """The FMU's shared library, opened once per process (dlopen gives every instance of the same file
    the same one) with every function of the FMI 2.0 Co-Simulation interface; a binary that does not
    load or lacks one is refused naming the file."""
    shown = os.path.relpath(library_path, unzipdir)   # binaries/PLATFORM/IDENTIFIER.so
    try:
        library = ctypes.CDLL(library_path)
    except OSError as error:
        reason = str(error).removeprefix(f"{library_path}: ")
        raise ScenarioError(f"{path}: {shown} does not load: {reason}") from None
    missing = [name for name in CO_SIMULATION_FUNCTIONS if not hasattr(library, name)]
    if missing:
        named = ", ".join(missing[:3]) + (f" and {len(missing) - 3} other fmi2 functions" if len(missing) > 3 else "")
        raise ScenarioError(f"{path}: {shown} does not export {named}, which every FMI 2.0 Co-Simulation "
                            f"FMU does")
    return library


def refused(fmu: Any, function: str) -> ScenarioError:
    """An instantiation the FMU refused, naming the file and carrying its own sentences (a GUID of
    another binary, ...)."""
    said = " ".join(fmu.take_messages()) or "(the FMU logged no message)"
    return ScenarioError(f"{fmu.path}: {function} failed: {said}")


def instantiate(fmu: Any, function: str, call: Callable[[], Any]) -> None:
    """call() instantiates through fmpy (cosim.fmu3), which raises a bare Exception on a refusal."""
    try:
        call()
    except Exception:   # noqa: BLE001 - fmpy's "Failed to instantiate model"
        raise refused(fmu, function) from None


class FMU:
    """An instantiated FMI 2.0 Co-Simulation FMU with a message-capturing logger and fast raw calls.
    cosim.fmu3.FMU3 is the same for FMI 3.0; open_fmu picks the one a file needs."""

    fmi3 = False

    def __init__(self, path: Path, instance_name: str):
        self.path = Path(path)
        self.name = instance_name
        self.interface = interface.read(self.path)
        self.variables: dict[str, Variable] = self.interface.variables
        self.unzipdir = _extracted(str(self.path.resolve()), os.stat(self.path).st_mtime_ns)
        self.messages: list[str] = []
        identifier = self.interface.model_identifier
        self.library_path = shared_library(self.path, self.unzipdir, PLATFORM, identifier)
        self.raw = Fmi2Functions(open_library(self.path, self.unzipdir, self.library_path))
        self.check_usable("fmi2Instantiate")
        claim_instance(self)
        self._callbacks = self._make_callbacks()
        try:
            self.component = self._instantiate()
        except ScenarioError:
            release_instance(self)
            raise

    def _instantiate(self) -> int:
        """fmi2Instantiate as fmpy's FMU2Slave.instantiate called it for cosim: the resources folder's
        file URI (pathlib's as_uri, as fmpy builds it), visible and loggingOn false."""
        resources = Path(self.unzipdir, "resources").as_uri()
        component = self.raw["fmi2Instantiate"](self.name.encode("utf-8"), fmi2CoSimulation,
                                                self.interface.guid.encode("utf-8"), resources.encode("utf-8"),
                                                ctypes.byref(self._callbacks), 0, 0)
        if component is None:
            error = refused(self, "fmi2Instantiate")
            _LOG_SINKS.pop(self._sink_key, None)
            raise error
        return component

    # ---- logging

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        callbacks = fmi2CallbackFunctions()
        callbacks.allocateMemory, callbacks.freeMemory = _allocator()
        self._log_env = _LogEnvironment(_SINK)
        self._sink_key = ctypes.addressof(self._log_env)
        _LOG_SINKS[self._sink_key] = self.messages
        callbacks.componentEnvironment = self._sink_key
        native = _native_logger()
        if native is not None:
            callbacks.logger = ctypes.cast(native, fmi2CallbackLogger)
        else:   # the one path of an FMI 2.0 run that imports fmpy: its C proxy formats the variadic message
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
            self.failed(status)
            raise FMUError(self.name, function, status, self.take_messages())
        return status

    def call(self, function: str, *args: Any) -> int:
        return self.check(function, self.raw[function](self.component, *args))

    # ---- life cycle

    @property
    def usable(self) -> bool:
        """False once an instance of this FMU returned Fatal in this process: nothing may call it then."""
        return self.library_path not in _FATAL

    def check_usable(self, function: str) -> None:
        if not self.usable:
            raise Unusable(self, function)

    def failed(self, status: int) -> None:
        """A call of this instance returned status (worse than Warning): Fatal makes its FMU unusable."""
        if status == FATAL:
            _FATAL.add(self.library_path)

    def reset(self) -> None:
        self.check_usable("fmi2Reset")
        self.take_messages()
        self.call("fmi2Reset")

    def enter_initialization(self, start_time: float, stop_time: float) -> None:
        self.call("fmi2SetupExperiment", 0, 0.0, start_time, 1, stop_time)
        self.call("fmi2EnterInitializationMode")

    def exit_initialization(self) -> None:
        self.call("fmi2ExitInitializationMode")

    def terminated(self, status: int) -> bool:
        """fmi2GetBooleanStatus(fmi2Terminated) after a doStep that returned status: the FMU says it cannot go
        on (e.g. the plant past Assumption 1). Asked after a Discard only: FMI 2.0 allows the call in its
        state stepFailed, not in the states Error and Fatal."""
        if status != DISCARD:
            return False
        value = ctypes.c_int(0)
        status = self.raw["fmi2GetBooleanStatus"](self.component, fmi2Terminated, ctypes.byref(value))
        return status <= WARNING and bool(value.value)

    # ---- what the stepping loops call (master.Loop): the same roles in both versions

    def loop_functions(self) -> tuple[Any, Any, Any]:
        """The raw get, set and doStep functions of the Real values, for the C loop."""
        return self.raw["fmi2GetReal"], self.raw["fmi2SetReal"], self.raw["fmi2DoStep"]

    def references(self, names: list[str] | tuple[str, ...]) -> tuple[ctypes.Array, int]:
        """The value references of a call on these variables, and how many there are."""
        return (ctypes.c_uint * len(names))(*[self.variable(n).vr for n in names]), len(names)

    def python_calls(self) -> tuple[Callable[..., int], Callable[..., int]]:
        """get and set as f(instance, vr, nvr, values, n) -> status, for the Python loop."""
        get, set_ = self.raw["fmi2GetReal"], self.raw["fmi2SetReal"]
        return (lambda c, vr, nvr, values, n: get(c, vr, n, values)), (lambda c, vr, nvr, values, n: set_(c, vr, n, values))

    def get_reals(self, vr: ctypes.Array, nvr: int, values: ctypes.Array, n: int) -> None:
        self.call("fmi2GetReal", vr, n, values)

    def set_reals(self, vr: ctypes.Array, nvr: int, values: ctypes.Array, n: int) -> None:
        self.call("fmi2SetReal", vr, n, values)

    def do_step(self, t: float, h: float) -> int:
        return self.raw["fmi2DoStep"](self.component, t, h, 1)

    def terminate(self) -> int:
        return self.raw["fmi2Terminate"](self.component)

    def free(self) -> None:
        """fmi2FreeInstance. The library stays loaded for the process, as it did on fmpy (whose dlclose
        dropped one of two references): other instances of the same file share it."""
        if self.component is not None:
            if self.usable:   # after Fatal the instance is left as it is: FMI allows not even this call
                self.raw["fmi2FreeInstance"](self.component)
            self.component = None
            _LOG_SINKS.pop(self._sink_key, None)
            release_instance(self)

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
        return {**self.interface.parameter_starts(), **overrides}

    def names(self, causalities: tuple[str, ...], type_: str = "Real") -> list[str]:
        return self.interface.names(causalities, type_)


def open_fmu(path: Path, instance_name: str) -> FMU:
    """An instance of the FMU at path, through the class of its FMI version."""
    if interface.read(path).fmi_version.startswith("3."):
        from .fmu3 import FMU3
        return FMU3(path, instance_name)
    return FMU(path, instance_name)
