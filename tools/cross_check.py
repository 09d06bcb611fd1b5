"""The FMI cross-check package of our FMUs (the rules of github.com/modelica/fmi-cross-check).

    python tools/cross_check.py [--fmu-dir build/fmus] [--out build/cross-check]
    make cross-check

For each FMU in the folder, each FMI version, interface (cs, me) and platform
its archive carries (binaries/<platform>/), it writes

    <out>/fmus/<version>/<cs|me>/<platform>/quadrotor-rise-fmu/<tool version>/<Model>/
        <Model>.fmu          the FMU as build.py built it
        <Model>_in.csv       the input signals, where the model has inputs
        <Model>_ref.csv      the reference result (under 1 MB)
        <Model>_ref.opt      StartTime, StopTime, StepSize, RelTol, OutputIntervalLength
        <Model>_cc.sh|.bat   the FMU Compliance Checker's call with these options
        ReadMe.md

The experiment is the FMU's DefaultExperiment. The inputs are linear between
the rows of _in.csv (as the rules say and fmpy applies them); the plant gets
hover thrust plus slow cosine inputs, the controller a smooth attitude
trajectory that converges to a slow sweep, any other model its input start
values. The reference is our own fixed-step run of the FMU (fmpy's FMU2Slave,
inputs set at each communication point, then doStep), computed on linux64; the
win64 folders carry the same reference, which the Wine test shows the DLLs
reproduce (tests/test_win64.py).
"""
from __future__ import annotations

import argparse
import shutil
import sys
import tomllib
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
TOOL = "quadrotor-rise-fmu"
PLATFORMS = ("c-code", "darwin64", "linux32", "linux64", "win32", "win64")   # what the rules (and fmpy's validator) know
MAX_REF_ROWS = 2001              # rows of _ref.csv at most
MAX_REF_BYTES = 900_000          # the rules allow 1 MB a CSV; a row of n columns takes at most 23 n bytes
INPUT_INTERVAL = 0.05            # s between the rows of _in.csv
CC_PROGRAM = {"linux64": "fmuCheck.linux64", "win64": "fmuCheck.win64.exe"}


def tool_version() -> str:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]


class CrossCheckError(RuntimeError):
    """A model whose package cannot be written; the message names the file."""


# ------------------------------------------------------------------ the experiments

Signals = Callable[[np.ndarray], dict[str, np.ndarray]]


def plant_inputs(t: np.ndarray) -> dict[str, np.ndarray]:
    """Hover thrust (the inputs' start value) plus slow cosines on each channel (N): a cosine
    acceleration keeps each angle bounded (within 0.25 rad of x0) over any time."""
    hover = 67.41918756365341
    return {"u[1]": hover + 5.0 * np.cos(0.5 * t), "u[2]": 0.05 * np.cos(0.7 * t),
            "u[3]": -0.01 * np.cos(0.3 * t), "u[4]": 0.001 * np.cos(0.9 * t)}


def controller_inputs(t: np.ndarray) -> dict[str, np.ndarray]:
    """A measured state that converges (time constant 2 s) to a slow sweep: x in m and rad, xdot its derivative."""
    decay = np.exp(-t / 2.0)
    x = [0.1 * t + 6.0 * (1.0 - decay)] + [0.1 * decay + 0.3 * np.sin(t / 10.0 + phase) for phase in (0.0, 1.0, 0.5)]
    xdot = [0.1 + 3.0 * decay] + [-0.05 * decay + 0.03 * np.cos(t / 10.0 + phase) for phase in (0.0, 1.0, 0.5)]
    return {f"x[{i}]": v for i, v in enumerate(x, 1)} | {f"xdot[{i}]": v for i, v in enumerate(xdot, 1)}


SIGNALS: dict[str, Signals] = {"QuadrotorPlant": plant_inputs, "RiseController": controller_inputs}


@dataclass
class Experiment:
    start: float
    stop: float
    step: float
    interval: float                  # s between the rows of _ref.csv
    inputs: list[str]                # the FMU's input names
    outputs: list[str]               # the FMU's output names: the reference's columns


def experiment(md) -> Experiment:
    default = md.defaultExperiment
    start, stop, step = float(default.startTime or 0.0), float(default.stopTime or 10.0), float(default.stepSize or 1e-3)
    variables = md.modelVariables
    outputs = [v.name for v in variables if v.causality == "output"]
    rows = min(MAX_REF_ROWS, MAX_REF_BYTES // (23 * (len(outputs) + 1)))
    every = max(1, int(np.ceil((stop - start) / step / (rows - 1))))
    return Experiment(start, stop, step, every * step, [v.name for v in variables if v.causality == "input"], outputs)


def input_table(model: str, md, exp: Experiment) -> np.ndarray | None:
    """time and the inputs, a row each INPUT_INTERVAL; an input without a signal keeps its start value
    (the controller's x_d_in, read only when reference = 1; every input of a model we have no signal for)."""
    if not exp.inputs:
        return None
    t = np.linspace(exp.start, exp.stop, int(round((exp.stop - exp.start) / INPUT_INTERVAL)) + 1)
    signals = SIGNALS[model](t) if model in SIGNALS else {}
    starts = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    return np.column_stack([t] + [signals.get(name, np.full_like(t, starts[name])) for name in exp.inputs])


# ------------------------------------------------------------------ the reference run

def reference(fmu: Path, md, exp: Experiment, inputs: np.ndarray | None) -> np.ndarray:
    """Our fixed-step run: inputs at t_k (linear in the table), doStep(t_k, step); a row every interval."""
    from fmpy import extract
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=md.modelName)
    in_vrs, out_vrs = [vrs[n] for n in exp.inputs], [vrs[n] for n in exp.outputs]

    def set_inputs(t: float) -> None:
        if inputs is not None:
            slave.setReal(in_vrs, [float(np.interp(t, inputs[:, 0], inputs[:, j])) for j in range(1, inputs.shape[1])])

    n, every = int(round((exp.stop - exp.start) / exp.step)), int(round(exp.interval / exp.step))
    rows = []
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=exp.start, stopTime=exp.stop)
        slave.enterInitializationMode()
        set_inputs(exp.start)
        slave.exitInitializationMode()
        rows.append([exp.start] + slave.getReal(out_vrs))
        for k in range(n):
            t = exp.start + k * exp.step
            set_inputs(t)
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=exp.step)
            if (k + 1) % every == 0 or k + 1 == n:
                rows.append([exp.start + (k + 1) * exp.step] + slave.getReal(out_vrs))
        slave.terminate()
    except FMICallException as error:
        raise CrossCheckError(f"{fmu}: the reference run stopped at t = {rows[-1][0] if rows else exp.start} s: {error}") from None
    finally:
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return np.array(rows)


# ------------------------------------------------------------------ the files

def write_csv(path: Path, names: list[str], table: np.ndarray) -> None:
    """The rules' CSV: quoted names, "time" first, C float literals, no trailing separator."""
    lines = [",".join(f'"{n}"' for n in ["time", *names])]
    lines += [",".join(f"{x:.15g}" for x in row) for row in table]
    path.write_text("\n".join(lines) + "\n")


# Model Exchange: the importer's solver integrates, so the reference is a Model Exchange run (CVODE with
# the input table linear in time, at ME_REF_TOL) and the .opt asks for a tolerance that reproduces it
# within the rules' band; the plant's trajectory (z falls 150 m as it tilts) is too sensitive for 1e-4.
ME_REL_TOL, ME_REF_TOL = 1e-7, 1e-10


def opt_text(exp: Experiment, kind: str = "cs") -> str:
    tol = ME_REL_TOL if kind == "me" else 0.0001
    return (f"StartTime, {exp.start!r}\nStopTime, {exp.stop!r}\nStepSize, {exp.step!r}\nRelTol, {tol!r}\n"
            f"OutputIntervalLength, {exp.interval!r}\n")


def me_reference(fmu: Path, exp: Experiment, inputs: np.ndarray | None) -> np.ndarray:
    """The Model Exchange reference: fmpy's CVODE at ME_REF_TOL, a row every interval."""
    from fmpy import simulate_fmu
    signal = None
    if inputs is not None:
        signal = np.array([tuple(r) for r in inputs], dtype=[(n, float) for n in ["time", *exp.inputs]])
    result = simulate_fmu(str(fmu), fmi_type="ModelExchange", start_time=exp.start, stop_time=exp.stop,
                          output_interval=exp.interval, input=signal, relative_tolerance=ME_REF_TOL,
                          record_events=False, output=exp.outputs)
    return np.column_stack([result[n] for n in ["time", *exp.outputs]])


def compliance_script(model: str, platform: str, exp: Experiment, has_inputs: bool) -> tuple[str, str]:
    """(file name, text) of the Compliance Checker call (fmuCheck from github.com/modelica-tools/FMUComplianceChecker)."""
    args = (f"{'-i ' + model + '_in.csv ' if has_inputs else ''}-l 3 -h {exp.step!r} -s {exp.stop!r} "
            f"-o {model}_cc.csv -e {model}_cc.log {model}.fmu")
    if platform.startswith("win"):
        return f"{model}_cc.bat", ("@echo off\r\nrem The FMU Compliance Checker on this FMU with the options of "
                                   f"{model}_ref.opt; set FMU_CHECK to its path.\r\n"
                                   f"if \"%FMU_CHECK%\"==\"\" set FMU_CHECK={CC_PROGRAM.get(platform, 'fmuCheck.win64.exe')}\r\n"
                                   f"\"%FMU_CHECK%\" {args}\r\n")
    return f"{model}_cc.sh", ("#!/bin/sh\n# The FMU Compliance Checker on this FMU with the options of "
                              f"{model}_ref.opt; set FMU_CHECK to its path.\ncd \"$(dirname \"$0\")\"\n"
                              f"\"${{FMU_CHECK:-{CC_PROGRAM.get(platform, 'fmuCheck.' + platform)}}}\" {args}\n")


def readme(model: str, md, version: str, kind: str, platform: str, exp: Experiment, has_inputs: bool) -> str:
    interface = {"cs": "Co-Simulation", "me": "Model Exchange"}[kind]
    inputs = (f"`{model}_in.csv` gives the inputs ({', '.join(exp.inputs)}), linear between its rows.\n"
              if has_inputs else "The model has no inputs.\n")
    return f"""# {model}

{md.description or model}

FMI {version} {interface}, platform {platform}, exported by {TOOL} {tool_version()}
(build.py: C sources compiled with warnings as errors; win64 cross-compiled with mingw-w64,
statically linked, importing only KERNEL32.dll and msvcrt.dll).

## Experiment

StartTime {exp.start} s, StopTime {exp.stop} s, fixed communication step {exp.step} s
(the FMU's DefaultExperiment). {inputs}
`{model}_ref.csv` holds the outputs ({', '.join(exp.outputs)}) every {exp.interval:g} s, from our own
fixed-step run on linux64 (inputs set at each communication point, then fmi2DoStep). Every parameter
keeps its start value: the paper's values (Ton and MacKunis, CDC 2012, Section V).

`{model}_cc.{'bat' if platform.startswith('win') else 'sh'}` runs the FMU Compliance Checker with these options.
"""


def variants(fmu: Path, md) -> list[tuple[str, str, str]]:
    """(FMI version, cs|me, platform) for every interface and binary platform the archive has."""
    with zipfile.ZipFile(fmu) as archive:
        found = {name.split("/")[1] for name in archive.namelist()
                 if name.startswith("binaries/") and name.count("/") >= 2 and not name.endswith("/")}
    kinds = [k for k, present in (("cs", md.coSimulation), ("me", md.modelExchange)) if present is not None]
    return [(md.fmiVersion, kind, platform) for kind in kinds for platform in PLATFORMS if platform in found]


def write_model(fmu: Path, out: Path) -> list[Path]:
    from fmpy import read_model_description
    md = read_model_description(str(fmu))
    model = fmu.stem
    exp = experiment(md)
    inputs = input_table(model, md, exp)
    refs = {"cs": reference(fmu, md, exp, inputs)}
    folders = []
    for version, kind, platform in variants(fmu, md):
        if kind not in refs:
            refs[kind] = me_reference(fmu, exp, inputs)
        ref = refs[kind]
        folder = out / "fmus" / version / kind / platform / TOOL / tool_version() / model
        if folder.exists():
            shutil.rmtree(folder)
        folder.mkdir(parents=True)
        shutil.copy(fmu, folder / f"{model}.fmu")
        if inputs is not None:
            write_csv(folder / f"{model}_in.csv", exp.inputs, inputs)
        write_csv(folder / f"{model}_ref.csv", exp.outputs, ref)
        if (folder / f"{model}_ref.csv").stat().st_size >= 1e6:
            raise CrossCheckError(f"{folder / f'{model}_ref.csv'}: 1 MB or more, which the rules do not allow")
        (folder / f"{model}_ref.opt").write_text(opt_text(exp, kind))
        name, text = compliance_script(model, platform, exp, inputs is not None)
        (folder / name).write_text(text)
        (folder / name).chmod(0o755)
        (folder / "ReadMe.md").write_text(readme(model, md, version, kind, platform, exp, inputs is not None))
        folders.append(folder)
    return folders


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu-dir", type=Path, default=ROOT / "build" / "fmus")
    parser.add_argument("--out", type=Path, default=ROOT / "build" / "cross-check")
    args = parser.parse_args(argv)
    fmus = sorted(args.fmu_dir.glob("*.fmu"))
    if not fmus:
        print(f"cross_check: error: {args.fmu_dir}: no .fmu files; build them with `python build.py`", file=sys.stderr)
        return 2
    try:
        for fmu in fmus:
            for folder in write_model(fmu, args.out):
                print(f"wrote {folder.relative_to(args.out)}")
    except CrossCheckError as error:
        print(f"cross_check: error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
