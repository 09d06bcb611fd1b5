#!/usr/bin/env python3
"""Run the FMI fuzzer against every FMU in a folder.

tests/fuzz/fmi_fuzz.c (built with ASan and UBSan by `python build.py --fuzz`)
drives one FMI 2.0 Co-Simulation binary through dlopen. This script extracts
each .fmu of the folder (by default build/fuzz/fmus/, the sanitizer build),
writes the fuzzer's descriptor from its modelDescription.xml (fmpy reads it:
any FMU works, not only ours), runs the fuzzer over a fixed number of seeds
or for a time, and prints its counts. A failing seed is printed with the one
line that replays it; the exit code is 1 if any seed failed.

    python tests/fuzz/fuzz.py --seeds 300          # seeds 1..300 against each FMU
    python tests/fuzz/fuzz.py --seconds 600        # as many seeds as fit in 10 minutes per FMU
"""
from __future__ import annotations

import argparse
import math
import os
import re
import subprocess
import sys
import zipfile
from dataclasses import dataclass
from pathlib import Path

from fmpy.model_description import read_model_description

ROOT = Path(__file__).resolve().parent.parent.parent
SUMMARY = re.compile(r"fmi_fuzz (\S+): (\d+) sequences \(seeds \d+\.\.\d+\), (\d+) calls, (\d+) checks, (\d+) failures")
TYPES = {"Real": "R", "Integer": "I", "Enumeration": "I", "Boolean": "B", "String": "S"}
# Leaks too: an FMU that allocates past its callbacks and never frees shows at exit.
SANITIZER_OPTIONS = {"ASAN_OPTIONS": "detect_leaks=1:halt_on_error=1",
                     "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1"}


@dataclass
class Counts:
    sequences: int = 0
    calls: int = 0
    checks: int = 0
    failures: int = 0

    def add(self, other: "Counts") -> None:
        self.sequences += other.sequences
        self.calls += other.calls
        self.checks += other.checks
        self.failures += other.failures


def number(value: float | None) -> str:
    if value is None:
        return "nan"
    return "inf" if value == math.inf else "-inf" if value == -math.inf else repr(float(value))


def describe(fmu: Path, work: Path) -> Path | None:
    """Extract fmu into work/<name>/ and write work/<name>.fuzz; None if it is not FMI 2.0 Co-Simulation."""
    md = read_model_description(str(fmu))
    if md.fmiVersion != "2.0" or md.coSimulation is None:
        print(f"fuzz.py: {fmu.name}: skipped, fmi_fuzz drives FMI 2.0 Co-Simulation only "
              f"(this is FMI {md.fmiVersion})")
        return None
    folder = work / fmu.stem
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(folder)
    identifier = md.coSimulation.modelIdentifier
    lines = [f"model {identifier}", f"guid {md.guid}",
             f"library {(folder / 'binaries' / 'linux64' / f'{identifier}.so').resolve()}",
             f"resources {(folder / 'resources').resolve().as_uri()}"]
    for v in md.modelVariables:
        start = float(v.start) if v.start not in (None, "") and v.type != "String" and v.type != "Boolean" else \
            (1.0 if v.start in ("true", "1") else 0.0) if v.type == "Boolean" and v.start is not None else None
        lines.append(f"var {v.valueReference} {TYPES[v.type]} {v.causality} {number(bound(v.min, -math.inf))} "
                     f"{number(bound(v.max, math.inf))} {number(start)} {v.name}")
    descriptor = work / f"{fmu.stem}.fuzz"
    descriptor.write_text("\n".join(lines) + "\n")
    return descriptor


def bound(value: str | float | None, default: float) -> float:
    return default if value in (None, "") else float(value)


def fuzz(fuzzer: Path, descriptor: Path, args: argparse.Namespace) -> Counts:
    command = [str(fuzzer), str(descriptor.resolve()), "--seed", str(args.seed), "--calls", str(args.calls),
               "--call-limit", str(args.call_limit)]
    command += ["--seconds", str(args.seconds)] if args.seconds else ["--seeds", str(args.seeds)]
    run = subprocess.run(command, capture_output=True, text=True, env=os.environ | SANITIZER_OPTIONS)
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr[-20000:])
    match = SUMMARY.search(run.stdout)
    if not match:   # a sanitizer report or the alarm ended it: the replay line is in stderr
        print(f"fuzz.py: {descriptor.stem}: the fuzzer ended with exit code {run.returncode} before its summary")
        return Counts(failures=1)
    counts = Counts(*(int(g) for g in match.groups()[1:]))
    if run.returncode != 0 and counts.failures == 0:
        print(f"fuzz.py: {descriptor.stem}: exit code {run.returncode} after the summary (a leak report?)")
        counts.failures = 1
    return counts


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmus", type=Path, default=ROOT / "build" / "fuzz" / "fmus", help="folder of .fmu files")
    parser.add_argument("--fuzzer", type=Path, default=ROOT / "build" / "fuzz" / "fmi_fuzz")
    parser.add_argument("--work", type=Path, default=ROOT / "build" / "fuzz" / "work", help="where FMUs are extracted")
    parser.add_argument("--seed", type=int, default=1, help="first seed")
    budget = parser.add_mutually_exclusive_group()
    budget.add_argument("--seeds", type=int, default=100, help="seeds per FMU (default 100)")
    budget.add_argument("--seconds", type=float, help="run seeds for this long per FMU instead")
    parser.add_argument("--calls", type=int, default=200, help="calls per sequence")
    parser.add_argument("--call-limit", type=int, default=60, help="seconds one call may take (alarm)")
    args = parser.parse_args(argv)
    if not args.fuzzer.exists():
        print(f"fuzz.py: {args.fuzzer} does not exist: run python build.py --fuzz first", file=sys.stderr)
        return 2
    fmus = sorted(args.fmus.glob("*.fmu"))
    if not fmus:
        print(f"fuzz.py: no .fmu files in {args.fmus}", file=sys.stderr)
        return 2
    args.work.mkdir(parents=True, exist_ok=True)
    total = Counts()
    for fmu in fmus:
        descriptor = describe(fmu, args.work)
        if descriptor is not None:
            total.add(fuzz(args.fuzzer, descriptor, args))
    print(f"fuzz.py: {len(fmus)} FMUs, {total.sequences} sequences, {total.calls} calls, {total.checks} checks, "
          f"{total.failures} failures")
    return 1 if total.failures else 0


if __name__ == "__main__":
    sys.exit(main())
