"""An FMI 3.0 modelDescription read into cosim.interface's Interface, element by element.

FMI 3.0 names an array once (`<Float64 name="x" valueReference="54"><Dimension start="4"/>`);
cosim addresses values by FMI 2.0-style element names (x[1]..x[4], sin_amp[2,1]), as the
project's FMI 2.0 builds and scenario files do. Each element is a Variable with the array's
value reference, its row-major place in the array (`element`) and the array's size, so that
a call on whole arrays (cosim.fmu3) knows which references and how many values it passes.
The independent variable (time) is not a variable a master sets or records: left out.
"""
from __future__ import annotations

import itertools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

from .interface import Interface, InterfaceError, Variable, _unit, once_per_process, typed

TYPES = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean"}   # those the project's FMUs use


def _dimensions(path: Path, element: ET.Element) -> list[int]:
    sizes = []
    for d in element.iterfind("Dimension"):
        if d.get("start") is None:
            raise InterfaceError(f"{path}: variable {element.get('name')}: only Dimensions with a fixed start are read")
        sizes.append(int(d.get("start")))
    return sizes


def _names(base: str, sizes: list[int]) -> list[str]:
    if not sizes:
        return [base]
    return [f"{base}[{','.join(str(i + 1) for i in index)}]"
            for index in itertools.product(*(range(n) for n in sizes))]


def _elements(path: Path, element: ET.Element, first_index: int) -> list[Variable]:
    name = element.get("name", "")
    if element.tag not in TYPES:
        raise InterfaceError(f"{path}: variable {name}: FMI 3.0 type {element.tag} is not one cosim reads "
                             f"({', '.join(TYPES)})")
    type_, sizes = TYPES[element.tag], _dimensions(path, element)
    names = _names(name, sizes)
    starts = element.get("start", "").split() if element.get("start") is not None else [None] * len(names)
    if len(starts) != len(names):
        raise InterfaceError(f"{path}: variable {name}: {len(starts)} start values for {len(names)} elements")

    def bound(key: str, default: float) -> float:
        return float(element.get(key)) if element.get(key) is not None else default
    try:
        values = [typed(type_, s) for s in starts]
    except ValueError as error:
        raise InterfaceError(f"{path}: variable {name}: start {error}") from None
    return [Variable(n, int(element.get("valueReference", "-1")), type_, element.get("causality", "local"),
                     element.get("variability", "continuous"), element.get("initial"), value,
                     element.get("unit", ""), element.get("displayUnit", ""), bound("min", -math.inf),
                     bound("max", math.inf), element.get("description", ""), first_index + k, None, k, len(names))
            for k, (n, value) in enumerate(zip(names, values))]


def parse(path: Path, root: ET.Element) -> Interface:
    variables: dict[str, Variable] = {}
    by_vr: dict[int, list[str]] = {}
    for element in root.iterfind("ModelVariables/*"):
        if element.get("causality") == "independent":
            continue
        for v in _elements(path, element, len(variables) + 1):
            variables[v.name] = v
            by_vr.setdefault(v.vr, []).append(v.name)
    dependencies: dict[str, tuple[str, ...] | None] = {}
    for output in root.iterfind("ModelStructure/Output"):
        names = by_vr.get(int(output.get("valueReference", "-1")))
        if names is None:
            raise InterfaceError(f"{path}: ModelStructure/Output: value reference {output.get('valueReference')} "
                                 f"is not a variable")
        deps = output.get("dependencies")
        # An element depends on the arrays it names, each as a whole (FMI 3.0 can say it element-wise; ours do not).
        resolved = None if deps is None else tuple(n for d in deps.split() for n in by_vr[int(d)])
        dependencies.update({n: resolved for n in names})
    cs = root.find("CoSimulation")
    units = tuple(_unit(u) for u in root.iterfind("UnitDefinitions/Unit"))
    return Interface(path, root.get("modelName", ""), cs.get("modelIdentifier", "") if cs is not None else "",
                     root.get("instantiationToken", ""), root.get("description", ""), root.get("fmiVersion", ""),
                     variables, dependencies, units, once_per_process(cs))
