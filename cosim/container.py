"""ClosedLoop.fmu: QuadrotorPlant and RiseController wired in one FMI 2.0 Co-Simulation FMU.

The stepping code is fmpy's container FMU (the `container_fmu` binary that
fmpy 0.3.32 ships, fmpy/container_fmu/binaries): it reads
resources/container.json, instantiates the nested FMUs from resources/<name>/,
and in each fixed step calls fmi2DoStep on every component, then copies the
connections in the order they are listed (get from the source, set on the
destination). We list plant -> controller before controller -> plant, so after
each step the controller sees x(t_k+1) before its u is read: u(t_k+1) is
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

from fmpy import read_model_description

CONTAINER_VERSION = "0.1.0"      # the configuration version fmpy 0.3.32's binary accepts
JSON_TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
GUID_NAMESPACE = uuid.UUID("0b7d6a52-5a43-4f0e-8d0e-3b1c6f2a9e11")

# Each element of the plant's outputs to the controller's input of the same name, then u back.
LOOP_CONNECTIONS = [("plant", f"{v}[{i}]", "controller", f"{v}[{i}]") for v in ("x", "xdot") for i in range(1, 5)] + \
    [("controller", f"u[{i}]", "plant", f"u[{i}]") for i in range(1, 5)]
# The parameters exposed on ClosedLoop.fmu (besides any the scenario sets), as component.name
KEY_PARAMETERS = [f"plant.{p}[{i}]" for p in ("b", "x0", "sigma_d") for i in range(1, 5)] + \
    ["plant.T_d", "plant.seed"] + \
    [f"controller.{p}[{i}]" for p in ("k1", "beta", "alpha1", "alpha2") for i in range(1, 5)]
OUTPUTS = [f"plant.{v}[{i}]" for v in ("x", "xdot") for i in range(1, 5)] + [f"controller.u[{i}]" for i in range(1, 5)]


class ContainerError(ValueError):
    """A container (or SSP) that cannot be built; the message names the component or variable."""


@dataclass
class Component:
    name: str
    path: Path
    md: object                      # fmpy ModelDescription

    @property
    def variables(self) -> dict:
        return {v.name: v for v in self.md.modelVariables}


def load_components(fmus: dict[str, Path], where: str) -> dict[str, Component]:
    out = {}
    for name, path in fmus.items():
        path = Path(path)
        if not path.is_file():
            raise ContainerError(f"{where}: component {name!r}: FMU {path} does not exist")
        try:
            md = read_model_description(str(path))
        except Exception as error:          # fmpy raises several kinds for a bad archive
            raise ContainerError(f"{where}: component {name!r}: {path} is not a readable FMU: {error}") from None
        if md.fmiVersion != "2.0" or md.coSimulation is None:
            raise ContainerError(f"{where}: component {name!r}: {path.name} is not an FMI 2.0 Co-Simulation FMU")
        out[name] = Component(name, path, md)
    return out


def variable(components: dict[str, Component], qualified: str, where: str):
    """'plant.b[1]' -> (component, ModelVariable); a ContainerError names what is missing."""
    cname, _, vname = qualified.partition(".")
    if cname not in components:
        raise ContainerError(f"{where}: {qualified}: there is no component {cname!r} "
                             f"(components: {', '.join(components)})")
    found = components[cname].variables.get(vname)
    if found is None:
        raise ContainerError(f"{where}: {qualified}: {components[cname].path.name} has no variable {vname!r}")
    return components[cname], found


def check_connection(components: dict[str, Component], start: str, end: str, where: str):
    """One connection start -> end: both exist, an output (or parameter) to an input, one type."""
    sc, sv = variable(components, start, where)
    dc, dv = variable(components, end, where)
    if sv.causality != "output":
        raise ContainerError(f"{where}: connection {start} -> {end}: {start} is not an output "
                             f"(its causality is {sv.causality})")
    if dv.causality != "input":
        raise ContainerError(f"{where}: connection {start} -> {end}: {end} is not an input "
                             f"(its causality is {dv.causality})")
    if sv.type != dv.type:
        raise ContainerError(f"{where}: connection {start} -> {end}: mismatched types, "
                             f"{start} is {sv.type} and {end} is {dv.type}")
    return sc, sv, dc, dv


def _literal(v, value) -> str:
    if v.type == "Boolean":
        return "true" if value else "false"
    if v.type == "Integer":
        return str(int(value))
    return repr(float(value))


def _unit_definitions(components: dict[str, Component]) -> str:
    units, lines = {}, []
    for c in components.values():
        for u in c.md.unitDefinitions:
            units.setdefault(u.name, u)
    for u in units.values():
        lines.append(f'    <Unit name="{escape(u.name)}">')
        if u.baseUnit is not None:
            attrs = " ".join(f'{k}="{getattr(u.baseUnit, k)}"' for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
                             if getattr(u.baseUnit, k))
            lines.append(f"      <BaseUnit {attrs}/>")
        for d in u.displayUnits:
            lines.append(f'      <DisplayUnit name="{escape(d.name)}" factor="{d.factor!r}" offset="{d.offset!r}"/>')
        lines.append("    </Unit>")
    return "\n".join(lines)


def model_description(components: dict[str, Component], exposed: list[tuple[str, str, object]],
                      guid: str, start: float, stop: float, step: float, description: str) -> str:
    """exposed: (qualified name, causality, start value or None) in value-reference order 1..n."""
    rows, outputs = [], []
    for index, (qualified, causality, value) in enumerate(exposed, 1):
        _, v = variable(components, qualified, "ClosedLoop")
        attrs = []
        if v.type == "Real":
            if v.unit:
                attrs.append(f'unit="{escape(v.unit)}"')
            if v.displayUnit:
                attrs.append(f'displayUnit="{escape(v.displayUnit)}"')
        if v.type in ("Real", "Integer"):
            if v.min is not None:
                attrs.append(f'min="{v.min}"')
            if v.max is not None:
                attrs.append(f'max="{v.max}"')
        if value is not None:
            attrs.append(f'start="{_literal(v, value)}"')
        kind = "variability=\"fixed\"" if causality == "parameter" else \
            f'variability="{"discrete" if v.type != "Real" else "continuous"}"'
        init = ' initial="exact"' if causality == "parameter" else ""
        rows.append(f'    <ScalarVariable name="{escape(qualified)}" valueReference="{index}" causality="{causality}" '
                    f'{kind}{init} description="{escape(v.description or qualified)}">\n'
                    f'      <{v.type} {" ".join(attrs)}/>\n    </ScalarVariable>')
        if causality == "output":
            outputs.append(index)
    unknowns = "\n".join(f'      <Unknown index="{i}" dependencies=""/>' for i in outputs)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ClosedLoop" guid="{guid}"
  description="{escape(description)}"
  generationTool="cosim.container (fmpy {CONTAINER_VERSION} container binary)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="container_fmu" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
{_unit_definitions(components)}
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


def configuration(components: dict[str, Component], connections: list[tuple[str, str, str, str]],
                  exposed: list[tuple[str, str, object]], guid: str, step: float) -> dict:
    order = list(components)
    conns = []
    for sc_name, sv_name, dc_name, dv_name in connections:
        sc, sv, dc, dv = check_connection(components, f"{sc_name}.{sv_name}", f"{dc_name}.{dv_name}", "ClosedLoop")
        conns.append({"variableType": JSON_TYPES[sv.type], "srcComponent": order.index(sc.name),
                      "srcValueReferences": [sv.valueReference], "dstComponent": order.index(dc.name),
                      "dstValueReferences": [dv.valueReference], "size": 1})
    variables = []
    for qualified, _, value in exposed:
        c, v = variable(components, qualified, "ClosedLoop")
        entry = {"variableType": JSON_TYPES[v.type],
                 "mappings": [{"component": order.index(c.name), "valueReference": v.valueReference}]}
        if value is not None:
            entry["start"] = [_literal(v, value)]
        variables.append(entry)
    return {"containerVersion": CONTAINER_VERSION, "instantiationToken": guid, "fixedStepSize": step,
            "parallelDoStep": False, "variables": variables,
            "components": [{"fmiMajorVersion": "2", "name": c.name, "instantiationToken": c.md.guid,
                            "modelIdentifier": c.md.coSimulation.modelIdentifier, "path": c.name}
                           for c in components.values()],
            "connections": conns}


def container_binary() -> Path:
    import fmpy
    path = Path(fmpy.__file__).parent / "container_fmu" / "binaries" / "x86_64-linux" / "container_fmu.so"
    if not path.is_file():
        raise ContainerError(f"fmpy's container binary {path} is missing (fmpy==0.3.32 ships it)")
    return path


def build_closed_loop(fmus: dict[str, Path], target: Path, parameters: dict[str, object] | None = None,
                      start: float = 0.0, stop: float = 40.0, step: float = 1e-3,
                      connections: list[tuple[str, str, str, str]] | None = None,
                      description: str = "") -> Path:
    """Write target (ClosedLoop.fmu). fmus: component name -> .fmu; parameters: 'plant.b[1]' -> start value."""
    components = load_components(fmus, "ClosedLoop")
    connections = LOOP_CONNECTIONS if connections is None else connections
    parameters = dict(parameters or {})
    exposed: list[tuple[str, str, object]] = []
    names = KEY_PARAMETERS + [k for k in parameters if k not in KEY_PARAMETERS]
    for qualified in names:
        c, v = variable(components, qualified, "ClosedLoop")
        if v.causality != "parameter":
            raise ContainerError(f"ClosedLoop: {qualified} is not a parameter (its causality is {v.causality})")
        value = parameters.get(qualified, v.start)
        if value is not None and not isinstance(value, (bool, str)) and not math.isfinite(float(value)):
            raise ContainerError(f"ClosedLoop: {qualified}: start value {value} is not finite")
        if isinstance(value, str):
            value = {"true": True, "false": False}.get(value, value)
            value = int(value) if v.type == "Integer" else value if v.type == "Boolean" else float(value)
        exposed.append((qualified, "parameter", value))
    exposed += [(name, "output", None) for name in OUTPUTS]
    for qualified, _, _ in exposed:
        variable(components, qualified, "ClosedLoop")
    config = configuration(components, connections, exposed, "", step)
    text = json.dumps(config, sort_keys=True)
    guid = "{" + str(uuid.uuid5(GUID_NAMESPACE, text + repr((start, stop, step, description)))) + "}"
    config["instantiationToken"] = guid
    xml = model_description(components, exposed, guid, start, stop, step, description)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_suffix(".fmu.part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("modelDescription.xml", xml)
        archive.writestr("resources/container.json", json.dumps(config, indent=2))
        archive.write(container_binary(), "binaries/linux64/container_fmu.so")
        for c in components.values():
            with zipfile.ZipFile(c.path) as nested:
                for info in nested.infolist():
                    if not info.is_dir():
                        archive.writestr(f"resources/{c.name}/{info.filename}", nested.read(info))
    shutil.move(tmp, target)
    return target


def build_paper_closed_loop(fmu_dir: Path, scenario_path: Path, target: Path) -> Path:
    """ClosedLoop.fmu with the scenario's parameters as its defaults (build.py calls this)."""
    from .scenario import FMU_SECTIONS, load
    fmus = {s: fmu_dir / f"{m}.fmu" for s, m in FMU_SECTIONS.items()}
    scenario = load(scenario_path, fmus)
    parameters = {f"{s}.{k}": v for s in FMU_SECTIONS for k, v in scenario.parameters(s).items()}
    return build_closed_loop(fmus, target, parameters, scenario.start_time, scenario.stop_time, scenario.step,
                             description=f"Plant and RISE controller in closed loop (gauss-seidel); defaults: "
                                         f"scenario {scenario.name}: {scenario.description}")
