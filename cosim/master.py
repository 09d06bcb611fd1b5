"""The co-simulation master: the components of a system (cosim/system.py) at a fixed step.

The paper's system is QuadrotorPlant (plant) and RiseController (controller);
any system of FMI 2.0 Co-Simulation FMUs runs the same way (cosim/schedule.py
turns it into the calls of each exchange), and so does its FMI 3.0 build
([simulation] fmi_version, cosim/versions.py; cosim/fmu3.py makes the fmi3 calls). For the paper's loop the couplings
(scenario [simulation] coupling) read:

- "gauss-seidel" (default, no step of delay): at each communication point t_k
  the plant's outputs x(t_k) go to the controller, whose output u(t_k) (it has
  direct feedthrough) goes to the plant; then both step to t_k+1. This is a
  sampled controller with a zero-order hold, as the paper's law is meant.
- "jacobi": each FMU sees the other's outputs of the previous exchange; the
  controller's u(t_k) is computed from x(t_k-1), as fmpy's container FMUs and
  libcosim couple. It adds one step of delay in the loop, so its trajectory
  differs from gauss-seidel by O(step) and the difference halves with the step.

Each Simulator extracts its FMUs once and reuses their instances across runs
(fmi2Reset). Every status is checked; a Discard or an Error ends the run with
the FMU's own message, and the rows computed so far are kept.

Up to the C loop's first step nothing here needs NumPy (its import took 0.035-0.04 s
of the 0.27 s a paper run spent besides stepping, bench_end_to_end.py): the row, the gather indices and the record are
ctypes and mmap memory, which NumPy views without a copy once the FMUs have stepped,
while cosim.run imports it in a thread meanwhile. The Python loop uses NumPy throughout.
"""
from __future__ import annotations

import ctypes
import errno
import functools
import mmap
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

from . import interrupt, phases, schedule, versions
from .fmu import DISCARD, FMU, NATIVE_LIBRARY, STATUS_NAMES, FMUError, open_fmu
from .locate import HOW_TO_BUILD
from .errors import PartialArray
from .scenario import Scenario, ScenarioError
from .system import System, paper_system

if TYPE_CHECKING:
    import numpy as np

ProgressCallback = Callable[[int, int], None]
CHUNK = 4000   # steps per call into the native loop, between progress updates


class _Component(ctypes.Structure):
    """Mirror of Component in cosim/native/cosim_loop.c."""
    _fields_ = [("instance", ctypes.c_void_p), ("get", ctypes.c_void_p), ("set", ctypes.c_void_p),
                ("step", ctypes.c_void_p), ("fmi3", ctypes.c_int), ("terminated", ctypes.c_int)]


class _Operation(ctypes.Structure):
    """Mirror of Operation in cosim/native/cosim_loop.c."""
    _fields_ = [("isSet", ctypes.c_int), ("component", ctypes.c_size_t), ("n", ctypes.c_size_t),
                ("vr", ctypes.c_void_p), ("offset", ctypes.c_size_t), ("from_", ctypes.c_void_p),
                ("staging", ctypes.c_void_p), ("nvr", ctypes.c_size_t)]


class _LoopSpec(ctypes.Structure):
    """Mirror of LoopSpec in cosim/native/cosim_loop.c."""
    _fields_ = [("nComponents", ctypes.c_size_t), ("components", ctypes.POINTER(_Component)),
                ("nOperations", ctypes.c_size_t), ("operations", ctypes.POINTER(_Operation)),
                ("width", ctypes.c_size_t), ("values", ctypes.c_void_p)]


def _native_loop(path: Path = NATIVE_LIBRARY):
    """The compiled loop (build.py builds it), or None when it is not built."""
    if not path.is_file():
        return None
    function = ctypes.CDLL(str(path)).cosimLoop
    function.restype = ctypes.c_long
    function.argtypes = [ctypes.POINTER(_LoopSpec), ctypes.c_double, ctypes.c_double, ctypes.c_long,
                         ctypes.c_long, ctypes.c_long, ctypes.POINTER(ctypes.c_double),
                         ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int)]
    return function


def partial_array(system: System, error: PartialArray) -> str:
    """The connections that touch part of an FMI 3.0 array, and the ways out, as one sentence."""
    array = f"{error.instance}.{error.base}"
    ends = [(c, c.end if c.end.partition("[")[0] == array else c.start) for c in system.connections
            if array in (c.end.partition("[")[0], c.start.partition("[")[0])]
    if not ends:
        return str(error)
    fed = "feeds" if ends[0][1] == ends[0][0].end else "reads"
    count = len({end for _, end in ends})
    return (f"{'the connection' if len(ends) == 1 else 'the connections'} {', '.join(str(c) for c, _ in ends)} "
            f"{fed if len(ends) == 1 else fed.rstrip('s')} {count} of the {error.size} elements of {array}, and "
            f"{error.file} in FMI 3.0 (simulation.fmi_version = \"3.0\") reads and writes an array whole: connect "
            f"all {error.size} elements, or run FMI 2.0")


@functools.cache
def _say_python_loop(path: Path) -> None:
    """Once per process (and library path): the C loop was looked for and is missing, so runs step in the
    Python loop, bit-identical and about 2x slower; Simulator(native=False) chooses that loop without a word."""
    print(f"warning: {path}: no native stepping loop there, so the runs step in Python (bit-identical, about 2x "
          f"slower); build it: {HOW_TO_BUILD}", file=sys.stderr, flush=True)


@dataclass
class RunResult:
    scenario: Scenario
    columns: list[str]          # "time", then "COMPONENT.NAME" of every component, in the system's order
    data: np.ndarray            # one row per communication point reached
    status: str                 # "OK", "Discard" or "Error"
    message: str                # the FMU's sentence when status is not OK
    end_time: float             # the last time with valid values
    parameters: dict[str, dict[str, Any]] = field(default_factory=dict)   # component -> every parameter's value
    failed: str = ""            # the component whose call ended the run ("exchange" for a get or set)
    terminated: bool = False    # that component's fmi2GetBooleanStatus(fmi2Terminated) after it failed

    def column(self, name: str) -> np.ndarray:
        return self.data[:, self.columns.index(name)]

    @property
    def time(self) -> np.ndarray:
        return self.data[:, 0]


def _address(x: Any) -> int:
    return ctypes.cast(x, ctypes.c_void_p).value


@dataclass
class _Call:
    """One scheduled call with its preallocated arguments."""
    is_set: bool
    component: int
    vr: ctypes.Array
    nvr: int                        # value references in vr (FMI 3.0: one per array)
    values: ctypes.Array            # a get's target (a view into the row), a set's values (a view or a staging)
    sources: ctypes.Array | None    # a set's indices into the row (size_t), when they are not one run of it


class _Record:
    """The rows a run records, time first: an anonymous private mapping (the kernel's zero pages, so
    nothing is filled twice: ctypes' own zero-filled arrays took 14 ms for the paper's 27 MB, np.empty's
    lazily mapped memory nothing), written by the C loop through its address, viewed by NumPy afterwards
    without a copy."""

    def __init__(self, rows: int, width: int):
        self.rows, self.width = rows, width
        size = max(rows * width, 1) * ctypes.sizeof(ctypes.c_double)
        private = {"flags": mmap.MAP_PRIVATE} if hasattr(mmap, "MAP_PRIVATE") else {}   # as malloc's memory:
        try:
            self._memory = mmap.mmap(-1, size, **private)                              # not shared with a child
        except OSError as error:   # as np.empty would say it: nothing is computed yet (cosim.exits)
            if error.errno == errno.ENOMEM:
                raise MemoryError(f"a record of {rows} rows x {width} values ({size / 2**20:.0f} MiB)") from None
            raise
        self._first = ctypes.c_double.from_buffer(self._memory)   # the C loop's pointer into the mapping

    def pointer(self) -> Any:
        return ctypes.pointer(self._first)

    def array(self) -> np.ndarray:
        """rows x width float64, C-contiguous, over the mapping (which it keeps alive)."""
        import numpy as np
        return np.frombuffer(self._memory, dtype=np.float64, count=self.rows * self.width).reshape(
            self.rows, self.width)


class Loop:
    """Preallocated buffers and raw calls for one system: no allocation per step."""

    def __init__(self, system: System, fmus: dict[str, FMU], order: list[str]):
        self.system, self.order = system, order
        self.fmus = [fmus[c] for c in system.components]
        self.layout = lay = schedule.layout(system)
        self.columns = lay.columns()
        self.row = (ctypes.c_double * max(lay.width, 1))()
        self.initial = [self._call(op) for op in schedule.initial_exchange(system, order, lay)]
        self.calls: dict[bool, list[_Call]] = {}
        for jacobi in (False, True):
            self.calls[jacobi] = [self._call(op) for op in schedule.exchange(system, order, lay, jacobi)]

    def _view(self, offset: int, n: int) -> ctypes.Array:
        return (ctypes.c_double * n).from_buffer(self.row, offset * ctypes.sizeof(ctypes.c_double))

    def _call(self, op: schedule.Get | schedule.Set) -> _Call:
        fmu = self.fmus[op.component]
        n = len(op.names)
        vr, nvr = fmu.references(op.names)
        if isinstance(op, schedule.Get):
            return _Call(False, op.component, vr, nvr, self._view(op.offset, n), None)
        first = op.sources[0]
        if op.sources == tuple(range(first, first + n)):   # one run of the row: set straight from it
            return _Call(True, op.component, vr, nvr, self._view(first, n), None)
        return _Call(True, op.component, vr, nvr, (ctypes.c_double * n)(), (ctypes.c_size_t * n)(*op.sources))

    @property
    def view(self) -> np.ndarray:
        """The row as NumPy sees it (the Python loop's)."""
        import numpy as np
        return np.ctypeslib.as_array(self.row)[:self.layout.width]

    def exchange_initial(self) -> None:
        """In initialization mode: the gauss-seidel sweep of schedule.initial_exchange, statuses checked."""
        row = self.row
        for call in self.initial:
            fmu = self.fmus[call.component]
            if call.is_set:
                if call.sources is not None:   # gathered as the C loop gathers them
                    for j, source in enumerate(call.sources):
                        call.values[j] = row[source]
                fmu.set_reals(call.vr, call.nvr, call.values, len(call.values))
            else:
                fmu.get_reals(call.vr, call.nvr, call.values, len(call.values))

    def spec(self, jacobi: bool) -> _LoopSpec:
        calls = self.calls[jacobi]
        self._components = (_Component * len(self.fmus))(*[
            _Component(f.component, *map(_address, f.loop_functions()), int(f.fmi3), 0) for f in self.fmus])
        self._operations = (_Operation * max(len(calls), 1))(*[
            _Operation(int(c.is_set), c.component, len(c.values), _address(c.vr),
                       0 if c.is_set else (_address(c.values) - _address(self.row)) // ctypes.sizeof(ctypes.c_double),
                       0 if c.sources is None else _address(c.sources), _address(c.values) if c.is_set else 0,
                       c.nvr)
            for c in calls])
        self._spec = _LoopSpec(len(self.fmus), self._components, len(calls), self._operations,
                               self.layout.width, _address(self.row))
        return self._spec

    def _who(self, who: int) -> tuple[str, str]:
        if who == 1:
            return "exchange", "an exchange"
        fmu = self.fmus[who - 2]
        return fmu.name, "fmi3DoStep" if fmu.fmi3 else "fmi2DoStep"

    def run_native(self, native, t0: float, h: float, n: int, jacobi: bool, record: _Record,
                   progress: ProgressCallback | None) -> tuple[int, int, str, str]:
        """The same calls as run(), made by the C loop; bit-identical results."""
        assert record.rows == n + 1 and record.width == len(self.columns)
        spec, status, who = self.spec(jacobi), ctypes.c_int(0), ctypes.c_int(0)
        data = record.pointer()
        rows = 0
        for begin in range(0, n + 1, CHUNK):
            rows = native(ctypes.byref(spec), t0, h, n, begin, min(begin + CHUNK, n + 1),
                          data, ctypes.byref(status), ctypes.byref(who))
            if progress is not None:
                progress(min(begin + CHUNK, n), n)
            if status.value or interrupt.requested():   # Ctrl-C: keep the rows so far
                break
        for fmu, component in zip(self.fmus, self._components):
            if fmu.fmi3:
                fmu.last_terminate = bool(component.terminated)
        if not status.value:
            return rows, 0, "", ""
        return (rows, status.value, *self._who(who.value))

    def run(self, t0: float, h: float, n: int, jacobi: bool, record: _Record,
            progress: ProgressCallback | None) -> tuple[int, int, str, str]:
        """The reference path in Python: rows 0..k of record filled; returns
        (rows, status, failing instance, function)."""
        import numpy as np
        record = record.array()
        instances = [f.component for f in self.fmus]
        functions = [f.python_calls() for f in self.fmus]     # (get, set) as f(instance, vr, nvr, values, n)
        view = self.view
        calls = [(instances[c.component], functions[c.component][c.is_set], c.vr, c.nvr, len(c.values),
                  c.values, None if c.sources is None else np.ctypeslib.as_array(c.sources).astype(np.intp),
                  None if c.sources is None else np.ctypeslib.as_array(c.values))
                 for c in self.calls[jacobi]]
        for k in range(n + 1):
            t = t0 + k * h
            s = 0
            for instance, function, vr, nvr, count, values, sources, staging in calls:
                if sources is not None:
                    np.take(view, sources, out=staging)
                s |= function(instance, vr, nvr, values, count)
            if s > 1:
                return (k, 3, *self._who(1))   # as the C loop says: same message on both paths
            record[k, 0] = t
            record[k, 1:] = view
            if k == n:
                break
            for index, fmu in enumerate(self.fmus):
                st = fmu.do_step(t, h)
                if st > 1:
                    return (k + 1, st, *self._who(index + 2))
            if progress is not None and k % 2000 == 0:
                progress(k, n)
            if k % 2000 == 0 and interrupt.requested():   # Ctrl-C: keep the rows so far, as the C loop does
                return k + 1, 0, "", ""
        return n + 1, 0, "", ""


def _may_terminate(fmu: FMU, source: FMU | None, status: int) -> bool:
    """Whether FMI allows fmi2Terminate (fmi3Terminate) of fmu after the run ended in status from source
    (None: from an exchange, whose get or set of any instance may have failed): not in the state Error an
    Error or Fatal leaves (fmi2Reset and fmi2FreeInstance are allowed there; cosim resets before the next
    run), and after Fatal no instance of that FMU is called at all."""
    if not fmu.usable:
        return False
    return status <= DISCARD or (source is not None and fmu is not source)


class Simulator:
    """The FMUs of the systems it runs, extracted and instantiated once, reused for every run (fmi2Reset)."""

    def __init__(self, fmu_dir: Path | None = None, native: bool | None = None):
        """native: step in C (True), in Python (False), or in C when build.py built the loop (None).
        fmu_dir: where the paper's system is built (it is checked here, so a missing build fails early)."""
        self.native = _native_loop() if native is not False else None
        if native is None and self.native is None:
            _say_python_loop(NATIVE_LIBRARY)
        if native and self.native is None:
            raise FileNotFoundError(f"{NATIVE_LIBRARY}: not found; {HOW_TO_BUILD}")
        self.fmu_dir = fmu_dir
        for path in paper_system(fmu_dir).components.values():
            if not path.is_file():
                raise FileNotFoundError(f"{path}: not found; {HOW_TO_BUILD}")
        self._instances: dict[tuple[str, Path], FMU] = {}
        self._loops: dict[tuple, Loop] = {}
        self._used: set[tuple[str, Path]] = set()

    def close(self) -> None:
        for fmu in self._instances.values():
            fmu.free()
        self._instances.clear()
        self._loops.clear()

    def __enter__(self) -> "Simulator":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def fmus(self, system: System, fmi_version: str = versions.DEFAULT) -> dict[str, FMU]:
        """One instance per (component name, FMU file), made on first use; the file is each component's
        build of that FMI version (cosim.versions)."""
        out = {}
        for name, path in system.components.items():
            path = versions.fmu_for(path, fmi_version)
            key = (name, Path(path).resolve())
            if key not in self._instances:
                self._instances[key] = open_fmu(path, name)
            out[name] = self._instances[key]
        return out

    def loop(self, scenario: Scenario) -> Loop:
        key = (scenario.system.key(), scenario.fmi_version)
        if key not in self._loops:
            try:
                self._loops[key] = Loop(scenario.system, self.fmus(scenario.system, scenario.fmi_version),
                                        scenario.order)
            except PartialArray as error:   # a call FMI 3.0 cannot make (part of an array)
                raise ScenarioError(f"{scenario.source}: [system] {partial_array(scenario.system, error)}") from None
        return self._loops[key]

    def prepare(self, scenario: Scenario) -> Loop:
        """Reset, parameterise and initialise every component; an FMU's refusal is a ScenarioError."""
        loop = self.loop(scenario)
        pairs = list(self.fmus(scenario.system, scenario.fmi_version).items())
        for name, fmu in pairs:
            key = (name, Path(fmu.path).resolve())
            if key in self._used:   # whatever the last run left (a refusal mid-initialisation too)
                fmu.reset()
            self._used.add(key)
        for name, fmu in pairs:
            fmu.enter_initialization(scenario.start_time, scenario.end_time)
            self._as_scenario_error(scenario, name, fmu.set_values, scenario.parameters(name))
        loop.exchange_initial()
        for name, fmu in pairs:
            self._as_scenario_error(scenario, name, fmu.exit_initialization)
        return loop

    @staticmethod
    def _as_scenario_error(scenario: Scenario, section: str, call: Callable[..., None], *args: Any) -> None:
        try:
            call(*args)
        except FMUError as error:
            raise ScenarioError(f"{scenario.source}: [{section}] {' '.join(error.messages)}") from None

    def run(self, scenario: Scenario, progress: ProgressCallback | None = None,
            stepping: Callable[[], Any] | None = None) -> RunResult:
        """One run; `stepping()` is called once the FMUs are initialised, just before they step (where
        cosim.run starts its background imports: the C loop leaves the GIL to them, the set-up does not)."""
        with phases.span("setup"):
            loop = self.prepare(scenario)
        if stepping is not None:
            stepping()
        fmus = dict(zip(scenario.system.components, loop.fmus))
        n = scenario.steps
        record = _Record(n + 1, len(loop.columns))
        args = (scenario.start_time, scenario.step, n, scenario.coupling == "jacobi", record, progress)
        with phases.span("stepping"):
            if self.native is not None:
                rows, status, who, function = loop.run_native(self.native, *args)
            else:
                rows, status, who, function = loop.run(*args)
        message, terminated, source = "", False, None
        if status:
            source = fmus.get(who)
            if source is not None:
                source.failed(status)
            said = source.take_messages() if source else [m for f in loop.fmus for m in f.take_messages()]
            message = " ".join(said) or f"{who}: {function} returned {STATUS_NAMES[status]}"
            terminated = source is not None and source.terminated(status)
        for fmu in loop.fmus:
            if not _may_terminate(fmu, source, status):
                continue
            ended = fmu.terminate()
            if ended > 1 and not status:   # a run that ended well must also terminate well
                status, message = ended, " ".join(fmu.take_messages()) or f"{fmu.name}: Terminate failed"
        data = record.array()[:rows]   # NumPy from here: cosim.run imported it while the FMUs stepped
        end_time = float(data[-1, 0]) if rows else scenario.start_time
        parameters = {name: fmu.parameter_values(scenario.parameters(name)) for name, fmu in fmus.items()}
        name = "OK" if not status else STATUS_NAMES[status]
        if name == "OK" and rows < n + 1:   # stopped early without an FMU's word: Ctrl-C
            name, message = interrupt.INTERRUPTED, "stopped by Ctrl-C"
        return RunResult(scenario, loop.columns, data, name, message, end_time, parameters, who if status else "",
                         terminated)
