"""One FMU's interface, read once: the one reader of a modelDescription in cosim.

`read(path)` takes a built .fmu, an unpacked FMU folder or a bare
modelDescription .xml (modelDescription/<Name>.xml) and returns its variables
(value reference, type, causality, variability, typed start value, unit,
display unit, range, description), its ModelStructure (which inputs each output
depends on at communication points) and its unit definitions. One cache per
process, keyed on the resolved path and its mtime_ns: a campaign parses a
scenario per run, and a rebuilt FMU is read again.

`text(type, value)` is the one writer of a value as FMI/SSP text, `typed(type,
text)` its inverse.
"""
from __future__ import annotations

import functools
import math
import os
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import archive as archive_

TYPES = ("Real", "Integer", "Boolean")   # the FMI 2.0 types the project's FMUs use (no String, no Enumeration)


class InterfaceError(ValueError):
    """A file that is not a readable FMI 2.0 interface; the message names the file."""


@dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str                  # "Real", "Integer", "Boolean"
    causality: str             # "parameter", "input", "output", "local", ...
    variability: str
    initial: str | None
    start: Any                 # float, int or bool; None for a calculated variable
    unit: str
    display_unit: str
    min: float
    max: float
    description: str
    index: int                 # 1-based position in ModelVariables (what ModelStructure counts)
    derivative: int | None = None   # Model Exchange: the index of the state this is the derivative of
    element: int = 0           # FMI 3.0: this element's place in its array (row-major); vr is the array's
    size: int = 1              # FMI 3.0: the number of values of its array (1 for a scalar)


@dataclass(frozen=True)
class DisplayUnit:
    name: str
    factor: float
    offset: float


@dataclass(frozen=True)
class Unit:
    name: str
    base: tuple[tuple[str, int], ...]            # SI exponents that are not zero, e.g. (("m", 1), ("s", -2))
    display: tuple[DisplayUnit, ...]
    factor: float = 1.0                          # BaseUnit: SI value = factor * value + offset
    offset: float = 0.0


@dataclass(frozen=True)
class Interface:
    path: Path
    model_name: str
    model_identifier: str      # CoSimulation/@modelIdentifier
    guid: str
    description: str
    fmi_version: str
    variables: dict[str, Variable]                     # by name, in document order
    dependencies: dict[str, tuple[str, ...] | None]    # output -> inputs it depends on (None: on all of them)
    units: tuple[Unit, ...]
    once_per_process: bool = False   # CoSimulation/@canBeInstantiatedOnlyOncePerProcess

    def variable(self, name: str) -> Variable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.path.name} has no variable {name!r}") from None

    def names(self, causalities: tuple[str, ...], type_: str | None = "Real") -> list[str]:
        """Variable names of these causalities (and this type; None: any), in document order."""
        return [v.name for v in self.variables.values()
                if v.causality in causalities and (type_ is None or v.type == type_)]

    def feedthrough(self, output: str) -> tuple[str, ...]:
        """The inputs this output depends on directly (at the same communication point)."""
        deps = self.dependencies.get(output, ())
        inputs = tuple(self.names(("input",), None))
        return inputs if deps is None else tuple(d for d in deps if d in inputs)   # its states are not feedthrough

    def parameter_starts(self) -> dict[str, Any]:
        """Every parameter's start value, typed."""
        return {v.name: v.start for v in self.variables.values() if v.causality == "parameter"}


def typed(type_: str, raw: str | None) -> Any:
    """An FMI start/value text as a Python value of the variable's type."""
    if raw is None:
        return None
    if type_ == "Boolean":
        if raw not in ("true", "false", "1", "0"):
            raise ValueError(f"{raw!r} is not a Boolean (true or false)")
        return raw in ("true", "1")
    try:
        return int(raw) if type_ == "Integer" else float(raw)
    except ValueError:
        raise ValueError(f"{raw!r} is not {'an Integer' if type_ == 'Integer' else 'a Real'}") from None


def text(type_: str, value: Any) -> str:
    """A value as FMI/SSP text: true/false, an integer, or the shortest repr that reads back the same double."""
    if type_ == "Boolean":
        return "true" if value else "false"
    return str(int(value)) if type_ == "Integer" else repr(float(value))


def read(path: str | Path) -> Interface:
    """The interface of an .fmu, an unpacked FMU folder or a modelDescription .xml, cached per (path, mtime_ns)."""
    path = Path(path)
    try:
        resolved, mtime = path.resolve(), os.stat(path).st_mtime_ns
    except FileNotFoundError:
        raise InterfaceError(f"{path}: no such FMU or modelDescription") from None
    return _read(str(resolved), mtime)


@functools.cache
def _read(path: str, mtime_ns: int) -> Interface:
    del mtime_ns  # part of the cache key only
    return _parse(Path(path), _xml_text(Path(path)))


def parse(path: Path, xml: bytes) -> Interface:
    """The interface in a modelDescription's text (build.py reads its source XML this way), not cached."""
    return _parse(path, xml)


def _xml_text(path: Path) -> bytes:
    if path.is_dir():
        path = path / "modelDescription.xml"
    if path.suffix == ".xml":
        return path.read_bytes()
    try:
        archive = zipfile.ZipFile(path)
    except archive_.DAMAGE:
        raise InterfaceError(archive_.unreadable(path)) from None
    with archive:
        try:
            return archive.read("modelDescription.xml")
        except KeyError:
            raise InterfaceError(f"{path}: not an FMU (no modelDescription.xml in its zip archive)") from None
        except archive_.DAMAGE as error:
            raise InterfaceError(archive_.damaged(path, "modelDescription.xml", error)) from None


def _parse(path: Path, xml: bytes) -> Interface:
    try:
        root = ET.fromstring(xml)
    except ET.ParseError as error:
        raise InterfaceError(f"{path}: the modelDescription is not well-formed XML: {error}") from None
    if root.tag != "fmiModelDescription":
        raise InterfaceError(f"{path}: not an FMI modelDescription (root element {root.tag!r})")
    if root.get("fmiVersion", "").startswith("3."):
        from . import interface3   # FMI 3.0: its arrays as FMI 2.0-style elements
        return interface3.parse(path, root)
    cs = root.find("CoSimulation")
    variables: dict[str, Variable] = {}
    for index, sv in enumerate(root.iterfind("ModelVariables/ScalarVariable"), 1):
        v = _variable(path, index, sv)
        variables[v.name] = v
    by_index = {v.index: v.name for v in variables.values()}
    dependencies: dict[str, tuple[str, ...] | None] = {}
    for unknown in root.iterfind("ModelStructure/Outputs/Unknown"):
        name = by_index.get(int(unknown.get("index", "0")))
        if name is None:
            raise InterfaceError(f"{path}: ModelStructure/Outputs: index {unknown.get('index')} is not a variable")
        deps = unknown.get("dependencies")
        dependencies[name] = None if deps is None else tuple(by_index[int(d)] for d in deps.split())
    units = tuple(_unit(u) for u in root.iterfind("UnitDefinitions/Unit"))
    return Interface(path, root.get("modelName", ""), cs.get("modelIdentifier", "") if cs is not None else "",
                     root.get("guid", ""), root.get("description", ""), root.get("fmiVersion", ""),
                     variables, dependencies, units, once_per_process(cs))


def once_per_process(cs: ET.Element | None) -> bool:
    """canBeInstantiatedOnlyOncePerProcess of a CoSimulation element (FMI 2.0 and 3.0; false by default)."""
    return cs is not None and cs.get("canBeInstantiatedOnlyOncePerProcess", "false") in ("true", "1")


def _variable(path: Path, index: int, sv: ET.Element) -> Variable:
    name = sv.get("name", "")
    kinds = [child for child in sv if child.tag in TYPES]
    if len(kinds) != 1:
        raise InterfaceError(f"{path}: variable {name or index}: one Real, Integer or Boolean element expected")
    t = kinds[0]

    def bound(key: str, default: float) -> float:
        return float(t.get(key)) if t.get(key) is not None else default
    try:
        start = typed(t.tag, t.get("start"))
    except ValueError as error:
        raise InterfaceError(f"{path}: variable {name}: start {error}") from None
    return Variable(name, int(sv.get("valueReference", "-1")), t.tag, sv.get("causality", "local"),
                    sv.get("variability", "continuous"), sv.get("initial"), start, t.get("unit", ""),
                    t.get("displayUnit", ""), bound("min", -math.inf), bound("max", math.inf),
                    sv.get("description", ""), index,
                    int(t.get("derivative")) if t.get("derivative") is not None else None)


def _unit(u: ET.Element) -> Unit:
    base = u.find("BaseUnit")
    exponents = tuple((k, int(base.get(k))) for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
                      if base is not None and int(base.get(k, "0"))) if base is not None else ()
    display = tuple(DisplayUnit(d.get("name", ""), float(d.get("factor", "1")), float(d.get("offset", "0")))
                    for d in u.findall("DisplayUnit"))
    factor, offset = (float(base.get("factor", "1")), float(base.get("offset", "0"))) if base is not None else (1.0, 0.0)
    return Unit(u.get("name", ""), exponents, display, factor, offset)
