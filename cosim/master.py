"""The co-simulation master: QuadrotorPlant and RiseController at a fixed step.

Couplings (scenario [simulation] coupling):

- "gauss-seidel" (default, no step of delay): at each communication point t_k
  the plant's outputs x(t_k) go to the controller, whose output u(t_k) (it has
  direct feedthrough) goes to the plant; then both step to t_k+1. This is a
  sampled controller with a zero-order hold, as the paper's law is meant.
- "jacobi": each FMU sees the other's outputs of the previous exchange; the
  controller's u(t_k) is computed from x(t_k-1), as fmpy's container FMU and
  libcosim couple. It adds one step of delay in the loop, so its trajectory
  differs from gauss-seidel by O(step) and the difference halves with the step.

Each Simulator extracts its FMUs once and reuses their instances across runs
(fmi2Reset). Every status is checked; a Discard or an Error ends the run with
the FMU's own message, and the rows computed so far are kept.
"""
from __future__ import annotations

import ctypes
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import interrupt
from .fmu import FMU, NATIVE_LIBRARY, STATUS_NAMES, FMUError, fmu_path
from .locate import HOW_TO_BUILD
from .scenario import FMU_SECTIONS, Scenario, ScenarioError

ProgressCallback = Callable[[int, int], None]
CHUNK = 4000   # steps per call into the native loop, between progress updates


class _LoopSpec(ctypes.Structure):
    """Mirror of LoopSpec in cosim/native/cosim_loop.c."""
    _fields_ = [(name, ctypes.c_void_p) for name in (
        "plant", "controller", "plantGet", "controllerGet", "plantSet", "controllerSet", "plantStep",
        "controllerStep", "plantOutputVr", "controllerInputVr", "plantInputVr", "plantVr", "controllerVr")] + \
        [("plantN", ctypes.c_size_t), ("controllerN", ctypes.c_size_t),
         ("plantBuffer", ctypes.c_void_p), ("controllerBuffer", ctypes.c_void_p)]


def _native_loop(path: Path = NATIVE_LIBRARY):
    """The compiled loop (build.py builds it), or None when it is not built."""
    if not path.is_file():
        return None
    function = ctypes.CDLL(str(path)).cosimLoop
    function.restype = ctypes.c_long
    function.argtypes = [ctypes.POINTER(_LoopSpec), ctypes.c_double, ctypes.c_double, ctypes.c_long,
                         ctypes.c_long, ctypes.c_long, ctypes.c_int, ctypes.POINTER(ctypes.c_double),
                         ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int)]
    return function


@dataclass
class RunResult:
    scenario: Scenario
    columns: list[str]          # "time", then "plant.NAME" and "controller.NAME"
    data: np.ndarray            # one row per communication point reached
    status: str                 # "OK", "Discard" or "Error"
    message: str                # the FMU's sentence when status is not OK
    end_time: float             # the last time with valid values
    parameters: dict[str, dict[str, Any]] = field(default_factory=dict)   # "plant"/"controller" -> every parameter's value

    def column(self, name: str) -> np.ndarray:
        return self.data[:, self.columns.index(name)]

    @property
    def time(self) -> np.ndarray:
        return self.data[:, 0]


def _reals(fmu: FMU, names: list[str]) -> tuple[ctypes.Array, ctypes.Array]:
    vrs = (ctypes.c_uint * len(names))(*[fmu.variable(n).vr for n in names])
    return vrs, (ctypes.c_double * len(names))()


class Loop:
    """Preallocated buffers and raw calls for one run: no allocation per step."""

    def __init__(self, plant: FMU, controller: FMU):
        self.plant, self.controller = plant, controller
        dof = range(1, 5)
        outputs = [f"x[{i}]" for i in dof] + [f"xdot[{i}]" for i in dof]
        # Outputs first in each record buffer, so the exchange reads straight from it.
        self.plant_names = outputs + [n for n in plant.names(("input", "local")) if n not in outputs]
        self.controller_names = [f"u[{i}]" for i in dof] + \
            [n for n in controller.names(("input", "local")) if not n.startswith("u[")]
        self.p_vr, self.p_buf = _reals(plant, self.plant_names)
        self.c_vr, self.c_buf = _reals(controller, self.controller_names)
        self.p_out_vr = (ctypes.c_uint * 8)(*[plant.variable(n).vr for n in outputs])
        self.p_out = (ctypes.c_double * 8).from_buffer(self.p_buf)
        self.c_in_vr = (ctypes.c_uint * 8)(*[controller.variable(n).vr for n in outputs])
        self.c_u = (ctypes.c_double * 4).from_buffer(self.c_buf)
        self.p_u_vr = (ctypes.c_uint * 4)(*[plant.variable(f"u[{i}]").vr for i in dof])
        self.p_view = np.ctypeslib.as_array(self.p_buf)
        self.c_view = np.ctypeslib.as_array(self.c_buf)
        self.columns = ["time"] + [f"plant.{n}" for n in self.plant_names] + \
            [f"controller.{n}" for n in self.controller_names]

    def exchange_initial(self) -> None:
        """Plant outputs at t0 into the controller, in initialization mode (e2(0) is taken from them)."""
        p, c = self.plant, self.controller
        p.call("fmi2GetReal", self.p_out_vr, 8, self.p_out)
        c.call("fmi2SetReal", self.c_in_vr, 8, self.p_out)

    def spec(self) -> _LoopSpec:
        p, c = self.plant, self.controller
        address = lambda x: ctypes.cast(x, ctypes.c_void_p).value
        self._spec = _LoopSpec(
            p.component, c.component,
            address(p.raw["fmi2GetReal"]), address(c.raw["fmi2GetReal"]),
            address(p.raw["fmi2SetReal"]), address(c.raw["fmi2SetReal"]),
            address(p.raw["fmi2DoStep"]), address(c.raw["fmi2DoStep"]),
            address(self.p_out_vr), address(self.c_in_vr), address(self.p_u_vr),
            address(self.p_vr), address(self.c_vr), len(self.plant_names), len(self.controller_names),
            address(self.p_buf), address(self.c_buf))
        return self._spec

    def run_native(self, native, t0: float, h: float, n: int, jacobi: bool, record: np.ndarray,
                   progress: ProgressCallback | None) -> tuple[int, int, str, str]:
        """The same calls as run(), made by the C loop; bit-identical results."""
        assert record.flags.c_contiguous and record.dtype == np.float64
        spec, status, who = self.spec(), ctypes.c_int(0), ctypes.c_int(0)
        data = record.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        rows = 0
        for begin in range(0, n + 1, CHUNK):
            rows = native(ctypes.byref(spec), t0, h, n, begin, min(begin + CHUNK, n + 1), int(jacobi),
                          data, ctypes.byref(status), ctypes.byref(who))
            if status.value or interrupt.requested():   # Ctrl-C: keep the rows so far
                break
            if progress is not None:
                progress(min(begin + CHUNK, n), n)
        names = {0: "", 1: "exchange", 2: self.plant.name, 3: self.controller.name}
        function = "" if not status.value else "fmi2DoStep" if who.value > 1 else "an exchange"
        return rows, status.value, names[who.value], function

    def run(self, t0: float, h: float, n: int, jacobi: bool, record: np.ndarray,
            progress: ProgressCallback | None) -> tuple[int, int, str, str]:
        """The reference path in Python: rows 0..k of record filled; returns
        (rows, status, failing instance, function)."""
        p, c = self.plant, self.controller
        pc, cc = p.component, c.component
        p_get, p_set, p_step = p.raw["fmi2GetReal"], p.raw["fmi2SetReal"], p.raw["fmi2DoStep"]
        c_get, c_set, c_step = c.raw["fmi2GetReal"], c.raw["fmi2SetReal"], c.raw["fmi2DoStep"]
        p_vr, p_buf, p_n = self.p_vr, self.p_buf, len(self.plant_names)
        c_vr, c_buf, c_n = self.c_vr, self.c_buf, len(self.controller_names)
        p_out_vr, p_out, c_in_vr, c_u, p_u_vr = self.p_out_vr, self.p_out, self.c_in_vr, self.c_u, self.p_u_vr
        ps, cs = slice(1, 1 + p_n), slice(1 + p_n, 1 + p_n + c_n)
        p_view, c_view = self.p_view, self.c_view
        for k in range(n + 1):
            t = t0 + k * h
            if jacobi:   # u(t_k) from the inputs of the previous exchange, then exchange
                s = p_get(pc, p_out_vr, 8, p_out) | c_get(cc, c_vr, c_n, c_buf)
                s |= p_set(pc, p_u_vr, 4, c_u) | c_set(cc, c_in_vr, 8, p_out)
            else:        # x(t_k) -> controller -> u(t_k) -> plant
                s = p_get(pc, p_out_vr, 8, p_out) | c_set(cc, c_in_vr, 8, p_out)
                s |= c_get(cc, c_vr, c_n, c_buf) | p_set(pc, p_u_vr, 4, c_u)
            s |= p_get(pc, p_vr, p_n, p_buf)
            if s > 1:
                return k, 3, "exchange", "an exchange"   # as the C loop says: same message on both paths
            record[k, 0] = t
            record[k, ps] = p_view
            record[k, cs] = c_view
            if k == n:
                break
            sp = p_step(pc, t, h, 1)
            if sp > 1:
                return k + 1, sp, p.name, "fmi2DoStep"
            sc = c_step(cc, t, h, 1)
            if sc > 1:
                return k + 1, sc, c.name, "fmi2DoStep"
            if progress is not None and k % 2000 == 0:
                progress(k, n)
            if k % 2000 == 0 and interrupt.requested():   # Ctrl-C: keep the rows so far, as the C loop does
                return k + 1, 0, "", ""
        return n + 1, 0, "", ""


class Simulator:
    """Both FMUs, extracted and instantiated once, reused for every run."""

    def __init__(self, fmu_dir: Path | None = None, native: bool | None = None, fmus: dict[str, Path] | None = None):
        """native: step in C (True), in Python (False), or in C when build.py built the loop (None);
        fmus: "plant"/"controller" -> .fmu path, e.g. a baseline controller in RiseController's place
        (default: the built FMUs of FMU_SECTIONS in fmu_dir)."""
        self.native = _native_loop() if native is not False else None
        if native and self.native is None:
            raise FileNotFoundError(f"{NATIVE_LIBRARY}: not found; {HOW_TO_BUILD}")
        self.fmus = dict(fmus) if fmus else {s: fmu_path(m, fmu_dir) for s, m in FMU_SECTIONS.items()}
        self.plant = FMU(self.fmus["plant"], "plant")
        self.controller = FMU(self.fmus["controller"], "controller")
        self.loop = Loop(self.plant, self.controller)
        self._fresh = True

    def close(self) -> None:
        self.plant.free()
        self.controller.free()

    def __enter__(self) -> "Simulator":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def prepare(self, scenario: Scenario) -> None:
        """Reset, parameterise and initialise both FMUs; an FMU's refusal is a ScenarioError."""
        pair = (("plant", self.plant), ("controller", self.controller))
        if not self._fresh:   # whatever the last run left (a refusal mid-initialisation too)
            for _, fmu in pair:
                fmu.reset()
        self._fresh = False
        for section, fmu in pair:
            fmu.enter_initialization(scenario.start_time, scenario.stop_time)
            self._as_scenario_error(scenario, section, fmu.set_values, scenario.parameters(section))
        self.loop.exchange_initial()
        for section, fmu in pair:
            self._as_scenario_error(scenario, section, fmu.exit_initialization)

    @staticmethod
    def _as_scenario_error(scenario: Scenario, section: str, call: Callable[..., None], *args: Any) -> None:
        try:
            call(*args)
        except FMUError as error:
            raise ScenarioError(f"{scenario.source}: [{section}] {' '.join(error.messages)}") from None

    def run(self, scenario: Scenario, progress: ProgressCallback | None = None) -> RunResult:
        self.prepare(scenario)
        n = scenario.steps
        record = np.empty((n + 1, len(self.loop.columns)))
        args = (scenario.start_time, scenario.step, n, scenario.coupling == "jacobi", record, progress)
        if self.native is not None:
            rows, status, who, function = self.loop.run_native(self.native, *args)
        else:
            rows, status, who, function = self.loop.run(*args)
        message = ""
        if status:
            source = self.plant if who == "plant" else self.controller if who == "controller" else None
            said = source.take_messages() if source else self.plant.take_messages() + self.controller.take_messages()
            message = " ".join(said) or f"{who}: {function} returned {STATUS_NAMES[status]}"
        for fmu in (self.plant, self.controller):
            terminated = fmu.raw["fmi2Terminate"](fmu.component)
            if terminated > 1 and not status:   # a run that ended well must also terminate well
                status, message = terminated, " ".join(fmu.take_messages()) or f"{fmu.name}: fmi2Terminate failed"
        data = record[:rows]
        end_time = float(data[-1, 0]) if rows else scenario.start_time
        parameters = {"plant": self.plant.parameter_values(scenario.plant),
                      "controller": self.controller.parameter_values(scenario.controller)}
        name = "OK" if not status else STATUS_NAMES[status]
        if name == "OK" and rows < n + 1:   # stopped early without an FMU's word: Ctrl-C
            name, message = interrupt.INTERRUPTED, "stopped by Ctrl-C"
        return RunResult(scenario, self.loop.columns, data, name, message, end_time, parameters)

