#!/usr/bin/env python3
"""The FMUs against the floor of their own arithmetic, in wall time and in
instructions (callgrind: repeatable on a loaded machine).

The same closed loop (plant + RiseController, Gauss-Seidel, every output and
local recorded each step, as cosim records them) run two ways from one
configuration (closed_loop_c.py):

  FMU    closed_loop_bench.c: the loop in C over the two FMUs' shared libraries, every call through FMI
  floor  floor/floor.c: the models' own sources (model.c, noise.c, rk4.c, ...) at the FMUs' -O2 flags,
         stepped as the shared layer steps them, no FMI (tests/test_floor.py: the same bits)

    python benchmarks/bench_floor.py [--repeat 5] [--callgrind-steps 4000] [--no-callgrind]

Prints per 1 ms step: best wall time of each, instructions of each (callgrind,
the stepping loop only, the first N steps), the FMU/floor ratios against the
goals (paper <= 1.25x, noise-free with full recording <= 2x), where the FMU's
instructions go, and the machine's load next to each figure.
"""
from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from closed_loop_c import build_floor, build_fmu_loop, seconds, write_config  # noqa: E402
from cosim.master import Simulator  # noqa: E402
from cosim.run import load_scenario  # noqa: E402
from machine_load import MachineLoad  # noqa: E402

GOALS = {"paper": 1.25, "paper-noise-free": 2.0}
LOOPS = {"FMU": "fmuLoop", "floor": "floorLoop"}


def callgrind(exe: Path, config: Path, function: str, out: Path) -> tuple[int, list[tuple[int, str]]]:
    """Instructions executed inside `function` (and what it calls), and the top functions by own cost."""
    subprocess.run(["valgrind", "--tool=callgrind", f"--toggle-collect={function}", f"--callgrind-out-file={out}",
                    str(exe), str(config)], check=True, capture_output=True)
    total = int(re.search(r"^summary:\s+(\d+)", out.read_text(), re.M).group(1))
    report = subprocess.run(["callgrind_annotate", "--threshold=99", str(out)], check=True, capture_output=True,
                            text=True).stdout
    top = []
    for line in report.splitlines():
        m = re.match(r"^\s*([\d,]+)\s+\([^)]*\)\s+(?:\S+:)?(\S+)", line)
        if m and "PROGRAM TOTALS" not in line and len(top) < 8:
            top.append((int(m.group(1).replace(",", "")), m.group(2)))
    return total, top


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--callgrind-steps", type=int, default=4000, help="steps run under callgrind (default 4000)")
    parser.add_argument("--no-callgrind", action="store_true")
    parser.add_argument("--scenario", action="append", help="scenario file(s); default paper and paper-noise-free")
    args = parser.parse_args()
    use_callgrind = not args.no_callgrind and shutil.which("valgrind") is not None
    paths = args.scenario or [ROOT / "scenarios" / "paper.toml", ROOT / "scenarios" / "paper-noise-free.toml"]
    with Simulator() as sim, tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        programs = {"FMU": build_fmu_loop(work), "floor": build_floor(work)}
        for path in paths:
            scenario = load_scenario(path)
            config = write_config(sim, scenario, work / "config.txt")
            n = scenario.steps
            print(f"{scenario.name}: {n} steps of {scenario.step * 1e3:g} ms, {len(sim.loop(scenario).columns)} columns recorded "
                  f"each step; wall: best of {args.repeat}")
            wall = {}
            for name, exe in programs.items():
                with MachineLoad() as load:
                    wall[name] = min(seconds(exe, config) for _ in range(args.repeat)) / n
                print(f"  {name:5s} wall  {wall[name] * 1e6:8.3f} us/step   [{load}]")
            goal = GOALS.get(scenario.name)
            verdict = lambda r: "" if goal is None else f" (goal <= {goal:g}x: {'met' if r <= goal else 'NOT met'})"
            print(f"  FMU/floor wall         {wall['FMU'] / wall['floor']:6.2f}x{verdict(wall['FMU'] / wall['floor'])}")
            if not use_callgrind:
                continue
            short = write_config(sim, scenario, work / "config_short.txt", min(n, args.callgrind_steps))
            steps = min(n, args.callgrind_steps)
            ir, tops = {}, {}
            for name, exe in programs.items():
                total, tops[name] = callgrind(exe, short, LOOPS[name], work / f"callgrind.{name}")
                ir[name] = total / (steps + 1)
                print(f"  {name:5s} instr {ir[name]:10.0f} per step (callgrind, first {steps} steps)")
            print(f"  FMU/floor instructions {ir['FMU'] / ir['floor']:6.2f}x{verdict(ir['FMU'] / ir['floor'])}")
            total = ir["FMU"] * (steps + 1)
            print("  where the FMU's instructions go (own cost): " +
                  ", ".join(f"{fn} {cost / total * 100:.1f} %" for cost, fn in tops["FMU"][:6]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
