"""Scenario files (TOML): what one closed-loop run sets, checked before anything runs.

A scenario runs a system (cosim/system.py: the paper's plant and controller
unless its [system] table names another). Each component has a table of its
own, named after the component, in which the scenario sets that FMU's
parameters (and inputs that no connection feeds) by their modelDescription
names, either one element (``"b[2]" = 0.5``) or a whole array
(``b = [0.8, 0.5, 0.7, 0.6]``).
Every fault is one ScenarioError that names the file, the key and what is
allowed. The physical checks (m > 0, ...) belong to the FMUs themselves: the
master runs their initialisation before the first step and reports their
sentence with the file and the section (see master.Simulator.prepare).
"""
from __future__ import annotations

import copy
import difflib
import math
import os
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import interface as interface_
from . import system as system_
from .channels import N_DOF, READ_PER_CHANNEL, elements
from .errors import ScenarioError, SystemDescriptionError
from .system import System

COUPLINGS = ("gauss-seidel", "jacobi")
TOP_KEYS = {"name", "description", "simulation", "system", "metrics", "output"}   # and one table per component
SIMULATION_KEYS = {"start_time", "stop_time", "step", "coupling"}
METRICS_KEYS = {"after", "band", "input_limit"}
OUTPUT_KEYS = {"variables"}
RECORDED = ("input", "output", "local")   # what the master records at each communication point
ELEMENT_RE = re.compile(r"^(\w+)\[(\d+)(?:,(\d+))?\]$")


@dataclass
class MetricsConfig:
    after: float = 20.0                                            # s: RMS and max |e| after this time
    band: list[float] = field(default_factory=lambda: [0.05, 0.5, 0.5, 0.5])   # m, deg, deg, deg
    input_limit: list[float] = field(default_factory=lambda: [152.0, math.inf, math.inf, math.inf])  # N


@dataclass
class Scenario:
    name: str
    description: str
    source: str                      # the file, or "<string>"
    start_time: float
    stop_time: float
    step: float
    coupling: str
    values: dict[str, dict[str, Any]]    # component -> {modelDescription element name: value}
    metrics: MetricsConfig
    variables: list[str] | None      # None: record every variable
    system: System = field(default_factory=system_.paper_system)
    order: list[str] = field(default_factory=list)   # the components in gauss-seidel order (system.order)

    @property
    def steps(self) -> int:
        return int(round((self.stop_time - self.start_time) / self.step))

    def parameters(self, component: str) -> dict[str, Any]:
        return self.values.get(component, {})

    @property
    def plant(self) -> dict[str, Any]:
        """The values of the component in the plant's role (metrics and Theorem 1 read it by this name)."""
        return self.parameters("plant")

    @property
    def controller(self) -> dict[str, Any]:
        return self.parameters("controller")


@dataclass(frozen=True)
class ParameterInfo:
    name: str
    type: str
    min: float
    max: float


def _settable(path: Path) -> dict[str, ParameterInfo]:
    """What a scenario may set on this FMU: its parameters and its inputs (those no connection feeds)."""
    return {v.name: ParameterInfo(v.name, v.type, v.min, v.max)
            for v in interface_.read(path).variables.values() if v.causality in ("parameter", "input")}


def _fail(source: str, key: str, message: str) -> None:
    raise ScenarioError(f"{source}: {key}: {message}")


def _allowed(key: str, choices: set[str] | list[str], shown: set[str] | None = None) -> str:
    close = difflib.get_close_matches(key, list(choices), n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return f"unknown key; {hint}allowed: {', '.join(sorted(shown or choices))}"


def _check_keys(source: str, where: str, table: dict[str, Any], allowed: set[str]) -> None:
    for key in table:
        if key not in allowed:
            _fail(source, f"{where}{key}", _allowed(key, allowed))


def _number(source: str, key: str, value: Any, minimum: float | None = None, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(source, key, f"must be a number, not {value!r}")
    value = float(value)
    if not math.isfinite(value):
        _fail(source, key, f"must be finite, not {value}")
    if positive and value <= 0:
        _fail(source, key, f"must be > 0, not {value}")
    if minimum is not None and value < minimum:
        _fail(source, key, f"must be >= {minimum}, not {value}")
    return value


def _typed(source: str, key: str, info: ParameterInfo, value: Any) -> Any:
    if info.type == "Boolean":
        if not isinstance(value, bool):
            _fail(source, key, f"is a Boolean: true or false, not {value!r}")
        return value
    if info.type == "Integer":
        if isinstance(value, bool) or not isinstance(value, int):
            _fail(source, key, f"is an Integer, not {value!r}")
    elif isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(source, key, f"is a Real (a number), not {value!r}")
    if not math.isfinite(value):
        _fail(source, key, f"must be finite, not {value}")
    if not info.min <= value <= info.max:
        _fail(source, key, f"{value} is outside the allowed range [{info.min:g}, {info.max:g}]")
    return float(value) if info.type == "Real" else int(value)


def _elements(base: str, params: dict[str, ParameterInfo]) -> list[str]:
    """The element names of array `base` in document order (b -> b[1], ..., b[4])."""
    return [name for name in params if (m := ELEMENT_RE.match(name)) and m.group(1) == base]


def _flatten(source: str, section: str, table: dict[str, Any], params: dict[str, ParameterInfo]) -> dict[str, Any]:
    """Scenario keys (elements or whole arrays) -> {element name: typed value}."""
    flat: dict[str, Any] = {}
    bases = {m.group(1) for name in params if (m := ELEMENT_RE.match(name))}
    for key, value in table.items():
        where = f"[{section}] {key}"
        if key in params:
            flat[key] = _typed(source, where, params[key], value)
        elif key in bases:
            names = _elements(key, params)
            shape_2d = bool(ELEMENT_RE.match(names[0]).group(3))
            values = [x for row in value for x in row] if shape_2d and isinstance(value, list) and \
                all(isinstance(row, list) for row in value) else value
            if not isinstance(values, list) or len(values) != len(names):
                _fail(source, where, f"is an array of {len(names)} values ({names[0]} .. {names[-1]}), "
                                     f"not {value!r}")
            for name, item in zip(names, values):
                flat[name] = _typed(source, f"[{section}] {name}", params[name], item)
        else:
            scalars = {n for n in params if not ELEMENT_RE.match(n)}
            _fail(source, where, _allowed(key, scalars | bases, scalars | {f"{b}[..]" for b in bases}))
    return flat


def _metrics(source: str, table: dict[str, Any]) -> MetricsConfig:
    _check_keys(source, "[metrics] ", table, METRICS_KEYS)
    config = MetricsConfig()
    if "after" in table:
        config.after = _number(source, "[metrics] after", table["after"], minimum=0.0)
    for key in ("band", "input_limit"):
        if key in table:
            value = table[key]
            if not isinstance(value, list) or len(value) != 4:
                _fail(source, f"[metrics] {key}", f"must be a list of 4 numbers (z, phi, theta, psi), not {value!r}")
            numbers = []
            for i, x in enumerate(value):
                if isinstance(x, bool) or not isinstance(x, (int, float)) or not x > 0:
                    _fail(source, f"[metrics] {key}[{i + 1}]", f"must be a number > 0 (inf allowed), not {x!r}")
                numbers.append(float(x))
            setattr(config, key, numbers)
    return config


def _variables(source: str, table: dict[str, Any], system: System) -> list[str] | None:
    _check_keys(source, "[output] ", table, OUTPUT_KEYS)
    value = table.get("variables", "all")
    if value == "all":
        return None
    if not isinstance(value, list) or not all(isinstance(x, str) for x in value):
        _fail(source, "[output] variables", f"must be \"all\" or a list of \"COMPONENT.NAME\", not {value!r}")
    known = {f"{c}.{name}" for c in system.components for name in system.interface(c).names(RECORDED)}
    for name in value:
        if name not in known:
            _fail(source, "[output] variables", f"{name!r} is not a recorded variable (the Real inputs, outputs "
                                                f"and locals of a component); {_allowed(name, known)}")
    return value


def _check_recorded(source: str, system: System) -> None:
    """The metrics and plots read plant.x, controller.x_d and controller.u: a system without them cannot be
    measured, which is said here, before any step, rather than after the run."""
    for base in READ_PER_CHANNEL:
        for name in elements(base):
            component, _, variable = name.partition(".")
            if component not in system.components or variable not in system.interface(component).names(RECORDED):
                _fail(source, "[system]", f"{name} is not recorded: the metrics and plots read "
                                          f"{', '.join(f'{b}[1..{N_DOF}]' for b in READ_PER_CHANNEL)} (a controller "
                                          f"FMU records its reference x_d as a local or an output)")


def _system(data: dict[str, Any], source: str, fmu_dir: Path | None) -> System:
    if "system" not in data:
        return system_.paper_system(fmu_dir)
    return system_.from_table(data["system"], source, fmu_dir)


def parse(data: dict[str, Any], source: str, fmu_dir: Path | None = None, system: System | None = None) -> Scenario:
    """A checked Scenario from the TOML's tables. The system is `system`, or the one the tables name, or the
    paper's; its model names are looked up in fmu_dir (build/fmus by default)."""
    try:
        system = system or _system(data, source, fmu_dir)
        for component in system.components:
            if not isinstance(data.get(component, {}), dict):
                _fail(source, f"[{component}]", "must be a table")
        values = {c: _flatten(source, c, data.get(c, {}), _settable(path)) for c, path in system.components.items()}
        order = system_.check(system, source, values)
        _check_recorded(source, system)
        _check_keys(source, "", data, TOP_KEYS | set(system.components))
    except (SystemDescriptionError, interface_.InterfaceError) as error:
        raise ScenarioError(str(error)) from None
    sim = data.get("simulation", {})
    for table_name in ("simulation", "metrics", "output"):
        if not isinstance(data.get(table_name, {}), dict):
            _fail(source, f"[{table_name}]", "must be a table")
    _check_keys(source, "[simulation] ", sim, SIMULATION_KEYS)
    start = _number(source, "[simulation] start_time", sim.get("start_time", 0.0))
    stop = _number(source, "[simulation] stop_time", sim.get("stop_time", 40.0))
    step = _number(source, "[simulation] step", sim.get("step", 1e-3), positive=True)
    if stop <= start:
        _fail(source, "[simulation] stop_time", f"{stop} must be after start_time {start}")
    if abs((stop - start) / step - round((stop - start) / step)) > 1e-6:
        _fail(source, "[simulation] step", f"{step} s must divide stop_time - start_time = {stop - start} s")
    coupling = sim.get("coupling", "gauss-seidel")
    if coupling not in COUPLINGS:
        _fail(source, "[simulation] coupling", f"{coupling!r} is not one of {', '.join(COUPLINGS)}")
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not re.fullmatch(r"[\w.-]+", name):
        _fail(source, "name", f"must be a word (letters, digits, . _ -), not {name!r}")
    description = data.get("description", "")
    if not isinstance(description, str):
        _fail(source, "description", "must be a string")
    return Scenario(name=name, description=description, source=source, start_time=start, stop_time=stop,
                    step=step, coupling=coupling, values=values,
                    metrics=_metrics(source, data.get("metrics", {})),
                    variables=_variables(source, data.get("output", {}), system), system=system, order=order)


def parse_override(text: str) -> tuple[str, Any]:
    """'plant.b[2]=0.3' -> ('plant.b[2]', 0.3); the value is read as TOML (numbers, true, [lists])."""
    if "=" not in text:
        raise ScenarioError(f"--set {text!r}: expected NAME=VALUE, e.g. plant.b[2]=0.3")
    key, raw = (s.strip() for s in text.split("=", 1))
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    return key, value


def apply_overrides(data: dict[str, Any], overrides: list[str]) -> dict[str, Any]:
    """A copy of the TOML tables with each --set applied to its section (a component's, simulation or
    metrics; whether a component of that name exists is parse's check, which knows the system)."""
    data = copy.deepcopy(data)
    for text in overrides:
        key, value = parse_override(text)
        section, _, name = key.partition(".")
        if not name:
            raise ScenarioError(f"--set {text!r}: name the section: COMPONENT.NAME (plant.NAME, "
                                f"controller.NAME, ...), simulation.NAME or metrics.NAME")
        if section in ("system", "output", "name", "description") or not re.fullmatch(r"[A-Za-z_]\w*", section):
            raise ScenarioError(f"--set {text!r}: {section!r} is not a component, simulation or metrics")
        if not isinstance(data.setdefault(section, {}), dict):
            raise ScenarioError(f"--set {text!r}: [{section}] is not a table")
        data[section][name] = value
    return data


def read_toml(path: Path, what: str, error: type[ScenarioError] = ScenarioError) -> dict[str, Any]:
    """The file's tables; a missing file or bad TOML is one error naming the file."""
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{path}: no such {what} file") from None
    except tomllib.TOMLDecodeError as problem:
        raise error(f"{path}: not valid TOML: {problem}") from None


def load(path: str | Path, overrides: list[str] | None = None, fmu_dir: Path | None = None) -> Scenario:
    path = Path(path)
    return parse(apply_overrides(read_toml(path, "scenario"), overrides or []), str(path), fmu_dir)
