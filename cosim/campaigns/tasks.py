"""What a Dask worker does for one campaign run: a plain dict row for every outcome of the run.

Each worker process (each thread, if a worker was started with several)
builds one Simulator on its first run and reuses it, through fmi2Reset, for
every later one: extracting and instantiating the FMUs costs more than a
short run. The row holds the run's values, every metric of every channel,
its status and the FMU's message. Only the run's own outcomes are rows: a
Discard or an Error the FMUs returned (Simulator.run's status), an FMI call
that failed (cosim.fmu.FMUError) and a refused scenario (ScenarioError: bad
values) are rows like any other and the campaign goes on. Anything else (no
build/fmus on that worker, MemoryError, OSError, ...) is the worker's fault,
not the run's: execute raises it, Dask retries the task (on another worker if
one died), and a task that still fails is reported lost, is not written, and
--resume runs it again.
"""
from __future__ import annotations

import dataclasses
import json
import math
import os
import socket
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import metrics as metrics_
from ..fmu import FMUError
from ..master import Simulator
from ..channels import CHANNELS
from ..metrics import ChannelMetrics, compute
from ..compare import scenario_with
from ..scenario import Scenario, ScenarioError, apply_overrides, parse

# ChannelMetrics' numbers, in their order; channel and unit are the column's name. Rotor metrics
# (rotor mode) as rotor1.* .. rotor4.*, NaN when the plant is not in rotor mode.
METRIC_FIELDS = tuple(f.name for f in dataclasses.fields(ChannelMetrics) if f.name not in ("channel", "unit"))
_ROTOR = getattr(metrics_, "RotorMetrics", None)
ROTOR_FIELDS = tuple(f.name for f in dataclasses.fields(_ROTOR) if f.name != "rotor") if _ROTOR else ()
RUN_FIELDS = ("after", "final_window")   # s: where the RMS window and the final window (the verdict's) begin
METRIC_COLUMNS = RUN_FIELDS + tuple(f"{c}.{m}" for c in CHANNELS for m in METRIC_FIELDS) + \
    tuple(f"rotor{k}.{m}" for k in range(1, 5) for m in ROTOR_FIELDS)
VOLATILE_COLUMNS = ("wall_time", "cpu_time", "worker")   # differ from one execution to the next

_SIMULATORS: dict[tuple[str, int], Simulator] = {}

# What a run itself can end in besides a RunResult: values the scenario parser or the FMUs refuse,
# and an FMI call the FMU failed. Everything else is not the run's and is retried, never written.
RUN_OUTCOMES: tuple[type[Exception], ...] = (ScenarioError, FMUError)


@dataclass(frozen=True)
class Task:
    index: int
    run_id: str
    values: dict[str, Any]
    overrides: tuple[str, ...]
    base_data: dict[str, Any]        # the base scenario's TOML tables (no file read on the worker)
    base_source: str                 # named in the scenario's error messages
    fmu_dir: str | None
    controller: str = "rise"         # the controller in the loop (cosim.compare.CONTROLLERS)


def columns(parameters: list[str]) -> list[str]:
    """The table's columns: order, parameters, outcome, metrics, then what varies per execution."""
    return ["index", "run_id", *parameters, "status", "message", "end_time", *METRIC_COLUMNS, *VOLATILE_COLUMNS]


def simulator(fmu_dir: str | None, controller: str = "rise") -> Simulator:
    """This process's (and thread's) Simulator for these FMUs, built on first use."""
    key = (fmu_dir or "", controller, threading.get_ident())
    sim = _SIMULATORS.get(key)
    if sim is None:
        folder = Path(fmu_dir) if fmu_dir else None
        sim = _SIMULATORS[key] = Simulator(folder)
    return sim


def run_scenario(data: dict[str, Any], overrides: list[str], source: str, controller: str,
                 fmu_dir: Path | None = None) -> Scenario:
    """One run's checked scenario: the base tables with its overrides, `controller` in the loop."""
    data = apply_overrides(data, overrides)
    return parse(data, source, fmu_dir) if controller == "rise" else scenario_with(controller, data, source, fmu_dir)


def forget_simulator(fmu_dir: str | None, controller: str = "rise") -> None:
    """Drop a Simulator whose run raised, so the next run starts from fresh instances."""
    sim = _SIMULATORS.pop((fmu_dir or "", controller, threading.get_ident()), None)
    if sim is not None:
        try:
            sim.close()
        except Exception:   # noqa: BLE001 - it is being thrown away
            pass


def cell(value: Any) -> Any:
    """A parameter value as a table cell: arrays as JSON text, numbers as they are."""
    return json.dumps(value) if isinstance(value, list) else value


def execute(task: Task) -> dict[str, Any]:
    """Run one campaign run on this process's Simulator; the run's outcome is the row, and any other
    exception (an infrastructure fault) propagates so that Dask retries the task instead of recording it."""
    start, cpu = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {"index": task.index, "run_id": task.run_id,
                           **{k: cell(v) for k, v in task.values.items()}}
    metrics = dict.fromkeys(METRIC_COLUMNS, math.nan)
    try:
        sim = simulator(task.fmu_dir, task.controller)
        scenario = run_scenario(task.base_data, list(task.overrides), task.base_source, task.controller, sim.fmu_dir)
        m = compute(sim.run(scenario))
        row.update(status=m.status, message=m.message, end_time=m.end_time)
        metrics.update({name: float(getattr(m, name)) for name in RUN_FIELDS})
        for ch in m.channels:
            for name in METRIC_FIELDS:
                value = getattr(ch, name)
                metrics[f"{ch.channel}.{name}"] = math.nan if value is None else float(value)
        for rotor in getattr(m, "rotors", []):
            for name in ROTOR_FIELDS:
                value = getattr(rotor, name)
                metrics[f"rotor{rotor.rotor}.{name}"] = math.nan if value is None else float(value)
    except RUN_OUTCOMES as error:   # the run's own outcome: a row
        forget_simulator(task.fmu_dir, task.controller)
        row.update(status="Error", message=str(error) or type(error).__name__, end_time=math.nan)
    except BaseException:           # the worker's fault: Dask retries the task, no row
        forget_simulator(task.fmu_dir, task.controller)
        raise
    row.update(metrics)
    row["wall_time"] = time.perf_counter() - start
    row["cpu_time"] = time.process_time() - cpu     # wall_time minus this: waiting for a core
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row
