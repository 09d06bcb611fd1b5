#!/usr/bin/env python3
"""Cost of one 1 ms doStep of each FMU, called from C (benchmarks/dostep_bench.c).

    .venv/bin/python benchmarks/bench_dostep.py [--steps 40000] [--fmus build/fmus]

Compiles dostep_bench.c with the system C compiler and fmpy's FMI 2.0 headers,
extracts each FMU's linux64 binary, and runs the program on it: the plant with
its inputs u set and its outputs x, xdot read at every step, the controller
with its inputs x, xdot set and its outputs u read. Build the FMUs first
(python build.py). Goal: under 1 microsecond per step each.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import fmpy
from fmpy.model_description import read_model_description

ROOT = Path(__file__).resolve().parent.parent
HERE = Path(__file__).resolve().parent
MODELS = ("QuadrotorPlant", "RiseController")


def compile_bench(work: Path) -> Path:
    exe = work / "dostep_bench"
    headers = Path(fmpy.__file__).parent / "c-code"
    command = ["cc", "-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(headers),
               "-o", str(exe), str(HERE / "dostep_bench.c"), "-ldl", "-lm"]
    subprocess.run(command, check=True)
    return exe


def vrs(fmu: Path, causality: str) -> str:
    md = read_model_description(str(fmu))
    return ",".join(str(v.valueReference) for v in md.modelVariables if v.causality == causality)


def run(exe: Path, fmu: Path, work: Path, steps: int) -> str:
    md = read_model_description(str(fmu))
    identifier = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu) as archive:
        binary = Path(archive.extract(f"binaries/linux64/{identifier}.so", work / identifier))
    result = subprocess.run([str(exe), str(binary), md.guid, vrs(fmu, "input"), vrs(fmu, "output"), str(steps)],
                            capture_output=True, text=True, check=True)
    return result.stdout.strip()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=40000)
    parser.add_argument("--fmus", type=Path, default=ROOT / "build" / "fmus")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        exe = compile_bench(work)
        for model in MODELS:
            print(f"{model:15s} {run(exe, args.fmus / f'{model}.fmu', work, args.steps)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
