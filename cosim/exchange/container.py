"""ClosedLoop.fmu: a system's components (cosim/system.py; the paper's plant and controller by
default) wired in one FMI 2.0 Co-Simulation FMU.

The stepping code is fmpy's container FMU (the `container_fmu` binary that
fmpy 0.3.32 ships, fmpy/container_fmu/binaries): it reads
resources/container.json, instantiates the nested FMUs from resources/<name>/,
and in each fixed step calls fmi2DoStep on every component, then copies the
connections in the order they are listed (get from the source, set on the
destination). We list them by the gauss-seidel position of their source
component (system.order): plant -> controller before controller -> plant, so
after each step the controller sees x(t_k+1) before its u is read: u(t_k+1) is
computed from x(t_k+1), which is cosim's "gauss-seidel" coupling (no delay).

We write container.json and the modelDescription ourselves rather than with
fmpy.container_fmu.cli.create_container_fmu, which for FMI 2 components writes
connection types as "Real" where the binary expects "Float64" and leaves
outputs and ModelStructure out of the modelDescription. Every connection and
every exposed variable is checked against the components' modelDescriptions
first: a missing FMU, an unknown variable or mismatched types is a
ContainerError that names it, before anything is written.

Value references of the container: 0 is the time (the binary answers it), the
exposed variables are 1..n in document order.
"""
from __future__ import annotations

import json
import math
import shutil
import uuid
import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import escape

from .. import interface
from ..errors import SystemDescriptionError
from ..system import PAPER_WIRING, Connection, System, check, expand_wiring

CONTAINER_VERSION = "0.1.0"      # the configuration version fmpy 0.3.32's binary accepts
JSON_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
GUID_NAMESPACE = uuid.UUID("0b7d6a52-5a43-4f0e-8d0e-3b1c6f2a9e11")

# The parameters exposed on ClosedLoop.fmu when its system has them (besides any the scenario sets)
KEY_PARAMETERS = [f"plant.{p}[{i}]" for p in ("b", "x0", "sigma_d") for i in range(1, 5)] + \
    ["plant.T_d", "plant.seed"] + \
    [f"controller.{p}[{i}]" for p in ("k1", "beta", "alpha1", "alpha2") for i in range(1, 5)]


class ContainerError(SystemDescriptionError):
    """A container that cannot be built; the message names the component or variable."""


def _system(fmus: dict[str, Path], connections: list[tuple[str, str, str, str]] | None) -> System:
    for name, path in fmus.items():
        if not Path(path).is_file():
            raise ContainerError(f"ClosedLoop: component {name!r}: FMU {path} does not exist")
    fmus = {n: Path(p) for n, p in fmus.items()}
    wiring = expand_wiring(fmus, PAPER_WIRING, "ClosedLoop") if connections is None else \
        tuple(Connection(f"{a}.{b}", f"{c}.{d}") for a, b, c, d in connections)
    return System("ClosedLoop", fmus, wiring)


def variable(system: System, qualified: str, where: str) -> interface.Variable:
    """'plant.b[1]' -> its Variable; a ContainerError names what is missing."""
    cname, _, vname = qualified.partition(".")
    if cname not in system.components:
        raise ContainerError(f"{where}: {qualified}: there is no component {cname!r} "
                             f"(components: {', '.join(system.components)})")
    found = system.interface(cname).variables.get(vname)
    if found is None:
        raise ContainerError(f"{where}: {qualified}: {system.components[cname].name} has no variable {vname!r}")
    return found


def _unit_definitions(system: System) -> str:
    units: dict[str, interface.Unit] = {}
    for name in system.components:
        for u in system.interface(name).units:
            units.setdefault(u.name, u)
    lines = []
    for u in units.values():
        lines.append(f'    <Unit name="{escape(u.name)}">')
        if u.base:
            lines.append(f"      <BaseUnit {' '.join(f'{k}={chr(34)}{e}{chr(34)}' for k, e in u.base)}/>")
        for d in u.display:
            lines.append(f'      <DisplayUnit name="{escape(d.name)}" factor="{d.factor!r}" offset="{d.offset!r}"/>')
        lines.append("    </Unit>")
    return "\n".join(lines)


def _attributes(v: interface.Variable, value: object) -> list[str]:
    attrs = []
    if v.type == "Real":
        attrs += [f'unit="{escape(v.unit)}"'] if v.unit else []
        attrs += [f'displayUnit="{escape(v.display_unit)}"'] if v.display_unit else []
    if v.type in ("Real", "Integer"):
        attrs += [f'min="{interface.text(v.type, v.min)}"'] if math.isfinite(v.min) else []
        attrs += [f'max="{interface.text(v.type, v.max)}"'] if math.isfinite(v.max) else []
    if value is not None:
        attrs.append(f'start="{interface.text(v.type, value)}"')
    return attrs


def model_description(system: System, exposed: list[tuple[str, str, object]],
                      guid: str, start: float, stop: float, step: float, description: str) -> str:
    """exposed: (qualified name, causality, start value or None) in value-reference order 1..n."""
    rows, outputs = [], []
    for index, (qualified, causality, value) in enumerate(exposed, 1):
        v = variable(system, qualified, "ClosedLoop")
        kind = "variability=\"fixed\"" if causality == "parameter" else \
            f'variability="{"discrete" if v.type != "Real" else "continuous"}"'
        init = ' initial="exact"' if causality == "parameter" else ""
        rows.append(f'    <ScalarVariable name="{escape(qualified)}" valueReference="{index}" causality="{causality}" '
                    f'{kind}{init} description="{escape(v.description or qualified)}">\n'
                    f'      <{v.type} {" ".join(_attributes(v, value))}/>\n    </ScalarVariable>')
        if causality == "output":
            outputs.append(index)
    unknowns = "\n".join(f'      <Unknown index="{i}" dependencies=""/>' for i in outputs)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ClosedLoop" guid="{guid}"
  description="{escape(description)}"
  generationTool="cosim.exchange.container (fmpy {CONTAINER_VERSION} container binary)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="container_fmu" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
{_unit_definitions(system)}
  </UnitDefinitions>
  <DefaultExperiment startTime="{start!r}" stopTime="{stop!r}" stepSize="{step!r}"/>
  <ModelVariables>
{chr(10).join(rows)}
  </ModelVariables>
  <ModelStructure>
    <Outputs>
{unknowns}
    </Outputs>
    <InitialUnknowns>
{unknowns}
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


def _ordered(system: System) -> list[Connection]:
    """The connections in the gauss-seidel position of their source: each source's inputs are set before
    its outputs are read (see the module's docstring)."""
    try:
        position = {c: i for i, c in enumerate(check(system, "ClosedLoop"))}
    except SystemDescriptionError as error:
        raise ContainerError(str(error)) from None
    return sorted(system.connections, key=lambda c: position[c.parts[0]])


def configuration(system: System, exposed: list[tuple[str, str, object]], guid: str, step: float) -> dict:
    index = {c: i for i, c in enumerate(system.components)}
    conns = []
    for c in _ordered(system):
        sv, dv = variable(system, c.start, "ClosedLoop"), variable(system, c.end, "ClosedLoop")
        conns.append({"variableType": JSON_TYPES[sv.type], "srcComponent": index[c.parts[0]],
                      "srcValueReferences": [sv.vr], "dstComponent": index[c.parts[2]],
                      "dstValueReferences": [dv.vr], "size": 1})
    variables = []
    for qualified, _, value in exposed:
        v = variable(system, qualified, "ClosedLoop")
        entry = {"variableType": JSON_TYPES[v.type],
                 "mappings": [{"component": index[qualified.partition(".")[0]], "valueReference": v.vr}]}
        if value is not None:
            entry["start"] = [interface.text(v.type, value)]
        variables.append(entry)
    return {"containerVersion": CONTAINER_VERSION, "instantiationToken": guid, "fixedStepSize": step,
            "parallelDoStep": False, "variables": variables,
            "components": [{"fmiMajorVersion": "2", "name": name, "instantiationToken": system.interface(name).guid,
                            "modelIdentifier": system.interface(name).model_identifier, "path": name}
                           for name in system.components],
            "connections": conns}


def container_binary() -> Path:
    import fmpy
    path = Path(fmpy.__file__).parent / "container_fmu" / "binaries" / "x86_64-linux" / "container_fmu.so"
    if not path.is_file():
        raise ContainerError(f"fmpy's container binary {path} is missing (fmpy==0.3.32 ships it)")
    return path


def _parameters(system: System, parameters: dict[str, object]) -> list[tuple[str, str, object]]:
    exposed = []
    existing = [k for k in KEY_PARAMETERS if k.partition(".")[0] in system.components]
    for qualified in existing + [k for k in parameters if k not in KEY_PARAMETERS]:
        v = variable(system, qualified, "ClosedLoop")
        if v.causality != "parameter":
            raise ContainerError(f"ClosedLoop: {qualified} is not a parameter (its causality is {v.causality})")
        value = parameters.get(qualified, v.start)
        if isinstance(value, str):
            value = interface.typed(v.type, value)
        if value is not None and not isinstance(value, bool) and not math.isfinite(float(value)):
            raise ContainerError(f"ClosedLoop: {qualified}: start value {value} is not finite")
        exposed.append((qualified, "parameter", value))
    return exposed


def build_system_fmu(system: System, target: Path, parameters: dict[str, object] | None = None,
                     start: float = 0.0, stop: float = 40.0, step: float = 1e-3, description: str = "") -> Path:
    """Write target: the system as one FMU; parameters: 'plant.b[1]' -> start value. Its outputs are every
    component's Real outputs."""
    exposed = _parameters(system, dict(parameters or {}))
    exposed += [(f"{c}.{n}", "output", None) for c in system.components for n in system.interface(c).names(("output",))]
    config = configuration(system, exposed, "", step)
    text = json.dumps(config, sort_keys=True)
    guid = "{" + str(uuid.uuid5(GUID_NAMESPACE, text + repr((start, stop, step, description)))) + "}"
    config["instantiationToken"] = guid
    xml = model_description(system, exposed, guid, start, stop, step, description)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_suffix(".fmu.part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("modelDescription.xml", xml)
        archive.writestr("resources/container.json", json.dumps(config, indent=2))
        archive.write(container_binary(), "binaries/linux64/container_fmu.so")
        for name, path in system.components.items():
            with zipfile.ZipFile(path) as nested:
                for info in nested.infolist():
                    if not info.is_dir():
                        archive.writestr(f"resources/{name}/{info.filename}", nested.read(info))
    shutil.move(tmp, target)
    return target


def build_closed_loop(fmus: dict[str, Path], target: Path, parameters: dict[str, object] | None = None,
                      start: float = 0.0, stop: float = 40.0, step: float = 1e-3,
                      connections: list[tuple[str, str, str, str]] | None = None,
                      description: str = "") -> Path:
    """Write target (ClosedLoop.fmu). fmus: component name -> .fmu; connections (start component, output,
    end component, input), the paper's loop by default."""
    return build_system_fmu(_system(fmus, connections), target, parameters, start, stop, step, description)


def build_paper_closed_loop(fmu_dir: Path, scenario_path: Path, target: Path) -> Path:
    """ClosedLoop.fmu of the scenario's system, with its values as the defaults (build.py calls this)."""
    from ..scenario import load
    scenario = load(scenario_path, fmu_dir=fmu_dir)
    parameters = {f"{c}.{k}": v for c in scenario.system.components for k, v in scenario.parameters(c).items()}
    return build_system_fmu(scenario.system, target, parameters, scenario.start_time, scenario.stop_time,
                            scenario.step, description=f"Plant and RISE controller in closed loop (gauss-seidel); "
                                                       f"defaults: scenario {scenario.name}: {scenario.description}")
