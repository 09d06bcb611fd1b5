"""The closed loop as an SSP 1.0 package: write one (build.py: build/paper.ssp) and read one into a Scenario.

The package holds resources/QuadrotorPlant.fmu and resources/RiseController.fmu,
SystemStructure.ssd with the components "plant" and "controller", the twelve
connections (x, xdot to the controller; u back), one inline parameter set per
component (name "paper") and DefaultExperiment start and stop times. libcosim
(CosimExecution.from_ssp_file) and Ecos (EcosSimulation(ssp_path=...)) load it
as it is; `python -m cosim run build/paper.ssp` reads it here. Reading checks
every component, connection and parameter against the FMUs' modelDescriptions
and raises a ScenarioError naming the first fault, before any step.
"""
from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from typing import Any
from xml.sax.saxutils import escape

from fmpy import read_model_description

from .container import LOOP_CONNECTIONS, ContainerError, check_connection, load_components
from .scenario import FMU_SECTIONS, Scenario, ScenarioError, apply_overrides, parse

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
SSC_TYPES = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean"}
PARAMETER_SET = "paper"


def _value(v, value) -> str:
    if v.type == "Boolean":
        return "true" if value else "false"
    return str(int(value)) if v.type == "Integer" else repr(float(value))


def system_structure(scenario: Scenario, fmus: dict[str, Path], step: float | None = None) -> str:
    components = load_components(fmus, "SSP")
    for start_c, start_v, end_c, end_v in LOOP_CONNECTIONS:
        check_connection(components, f"{start_c}.{start_v}", f"{end_c}.{end_v}", "SSP")
    blocks = []
    for section, model in FMU_SECTIONS.items():
        variables = components[section].variables
        connectors = []
        for v in variables.values():
            if v.causality in ("input", "output"):
                connectors.append(f'          <ssd:Connector name="{escape(v.name)}" kind="{v.causality}">'
                                  f'<ssc:{SSC_TYPES[v.type]}/></ssd:Connector>')
        parameters = []
        for name, value in scenario.parameters(section).items():
            v = variables[name]
            parameters.append(f'                  <ssv:Parameter name="{escape(name)}">'
                              f'<ssv:{SSC_TYPES[v.type]} value="{_value(v, value)}"/></ssv:Parameter>')
        blocks.append(f"""      <ssd:Component name="{section}" type="application/x-fmu-sharedlibrary" source="resources/{model}.fmu">
        <ssd:Connectors>
{chr(10).join(connectors)}
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">
                <ssv:Parameters>
{chr(10).join(parameters)}
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>""")
    connections = "\n".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
        for a, b, c, d in LOOP_CONNECTIONS)
    step = scenario.step if step is None else step
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{NS['ssd']}" xmlns:ssc="{NS['ssc']}" xmlns:ssv="{NS['ssv']}"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"
    version="1.0" name="{escape(scenario.name)}" description="{escape(scenario.description)}">
  <ssd:System name="ClosedLoop" description="QuadrotorPlant and RiseController in closed loop">
    <ssd:Elements>
{chr(10).join(blocks)}
    </ssd:Elements>
    <ssd:Connections>
{connections}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="{scenario.start_time!r}" stopTime="{scenario.stop_time!r}">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step!r}"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


def write_ssp(scenario: Scenario, fmus: dict[str, Path], target: Path) -> Path:
    """target.ssp with both FMUs inside, the loop's connections and the scenario's parameters."""
    ssd = system_structure(scenario, fmus)
    target.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("SystemStructure.ssd", ssd)
        for section, model in FMU_SECTIONS.items():
            archive.write(fmus[section], f"resources/{model}.fmu")
    return target


def build_paper_ssp(fmu_dir: Path, scenario_path: Path, target: Path) -> Path:
    """build.py: the paper's scenario as an SSP."""
    from .scenario import load
    fmus = {s: fmu_dir / f"{m}.fmu" for s, m in FMU_SECTIONS.items()}
    return write_ssp(load(scenario_path, fmus), fmus, target)


# ------------------------------------------------------------------ reading

def _fail(source: str, message: str) -> None:
    raise ScenarioError(f"{source}: {message}")


def _typed_value(element: ET.Element) -> Any:
    for kind in ("Real", "Integer", "Boolean"):
        node = element.find(f"ssv:{kind}", NS)
        if node is not None:
            text = node.get("value", "")
            return kind, (float(text) if kind == "Real" else int(text) if kind == "Integer" else text == "true")
    return None, None


def read_ssd(source: str, root: ET.Element, folder: Path, fmu_dir: Path | None = None) -> tuple[dict, dict]:
    """(TOML-like scenario tables, {section: fmu path}) from a parsed SystemStructure.ssd."""
    system = root.find("ssd:System", NS)
    if system is None:
        _fail(source, "SystemStructure.ssd has no ssd:System")
    elements = system.findall("ssd:Elements/ssd:Component", NS)
    by_name = {c.get("name"): c for c in elements}
    for section in FMU_SECTIONS:
        if section not in by_name:
            _fail(source, f"component {section!r} is missing (components: {', '.join(by_name) or 'none'})")
    for name in by_name:
        if name not in FMU_SECTIONS:
            _fail(source, f"component {name!r}: only 'plant' and 'controller' are supported")
    fmus = {}
    for section, element in by_name.items():
        relative = element.get("source", "")
        path = (folder / relative).resolve()
        if not relative or not path.is_file():
            _fail(source, f"component {section!r}: its FMU {relative!r} is not in the package")
        fmus[section] = path
    try:
        components = load_components(fmus, source)
        for c in system.findall("ssd:Connections/ssd:Connection", NS):
            start = f"{c.get('startElement')}.{c.get('startConnector')}"
            end = f"{c.get('endElement')}.{c.get('endConnector')}"
            check_connection(components, start, end, source)
    except ContainerError as error:
        raise ScenarioError(str(error)) from None
    found = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in system.findall("ssd:Connections/ssd:Connection", NS)}
    missing = [f"{a}.{b} -> {c}.{d}" for a, b, c, d in LOOP_CONNECTIONS if (a, b, c, d) not in found]
    if missing:
        _fail(source, f"the loop needs the connection {missing[0]} (cosim couples only the closed loop)")
    data: dict[str, Any] = {"name": Path(source).stem, "description": root.get("description", ""),
                            "simulation": {}, "plant": {}, "controller": {}}
    for section, element in by_name.items():
        variables = components[section].variables
        for p in element.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/"
                                 "ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            name = p.get("name")
            kind, value = _typed_value(p)
            if name not in variables:
                _fail(source, f"component {section!r}: parameter {name!r}: "
                              f"{fmus[section].name} has no variable of that name")
            if kind != variables[name].type:
                _fail(source, f"component {section!r}: parameter {name!r}: mismatched types, the SSP gives "
                              f"{kind} and {fmus[section].name} declares {variables[name].type}")
            data[section][name] = value
    experiment = root.find("ssd:DefaultExperiment", NS)
    if experiment is not None:
        for key, attr in (("start_time", "startTime"), ("stop_time", "stopTime")):
            if experiment.get(attr) is not None:
                data["simulation"][key] = float(experiment.get(attr))
        fixed = experiment.find(".//{http://opensimulationplatform.com/SSP/OSPAnnotations}FixedStepAlgorithm")
        if fixed is not None and fixed.get("baseStepSize"):
            data["simulation"]["step"] = float(fixed.get("baseStepSize"))
    return data, fmus


def _same_fmu(a: Path, b: Path) -> bool:
    return read_model_description(str(a)).guid == read_model_description(str(b)).guid


def load(path: str | Path, overrides: list[str] | None = None, fmu_dir: Path | None = None) -> Scenario:
    """A checked Scenario from an .ssp (or an unpacked SSP folder) for cosim's master.

    The master steps the FMUs of fmu_dir (build/fmus); each FMU in the package
    must be the same build (same GUID), or the run would not be the SSP's."""
    from .fmu import fmu_path
    path = Path(path)
    source = str(path)
    if not path.exists():
        raise ScenarioError(f"{path}: no such SSP file")
    with tempfile.TemporaryDirectory(prefix="cosim-ssp-") as tmp:
        folder = Path(tmp)
        if path.is_dir():
            folder = path
        else:
            try:
                with zipfile.ZipFile(path) as archive:
                    archive.extractall(folder)
            except zipfile.BadZipFile:
                raise ScenarioError(f"{path}: not an SSP package (not a zip archive)") from None
        ssd = folder / "SystemStructure.ssd"
        if not ssd.is_file():
            raise ScenarioError(f"{path}: SystemStructure.ssd is missing")
        try:
            root = ET.parse(ssd).getroot()
        except ET.ParseError as error:
            raise ScenarioError(f"{path}: SystemStructure.ssd is not well-formed XML: {error}") from None
        data, fmus = read_ssd(source, root, folder)
        ours = {s: fmu_path(m, fmu_dir) for s, m in FMU_SECTIONS.items()}
        for section in FMU_SECTIONS:
            if not _same_fmu(fmus[section], ours[section]):
                raise ScenarioError(f"{path}: component {section!r}: its FMU is not the build in "
                                    f"{ours[section].parent} (another GUID); rebuild both with build.py")
        return parse(apply_overrides(data, overrides or []), source, ours)
