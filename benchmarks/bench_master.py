#!/usr/bin/env python3
"""The paper's closed loop (40 s at 1 ms, 40,000 steps of two FMUs, recorded) three ways, side by side:

  (a) our master: cosim.Simulator (the C stepping loop over the FMUs' fmi2 pointers),
      and its Python reference loop (ctypes on preallocated arrays)
  (b) the straightforward fmpy loop: FMU2Slave setReal/doStep/getReal each step, values into a list
  (c) the same calls written in C over the same two shared libraries (benchmarks/closed_loop_bench.c)

    python benchmarks/bench_master.py [--repeat 3] [--scenario scenarios/paper.toml]

Prints the best wall time of each and the ratios; goal: (a) >= 4x faster than (b), within 3x of (c).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fmpy.fmi2 import FMU2Slave  # noqa: E402

from closed_loop_c import build_fmu_loop, paper_loop, seconds, write_config  # noqa: E402
from cosim.master import Simulator  # noqa: E402
from cosim.run import load_scenario  # noqa: E402
from cosim.scenario import Scenario  # noqa: E402


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def fmpy_loop(sim: Simulator, scenario: Scenario) -> None:
    """What a user writes first: fmpy's FMU2Slave methods, one call per operation, a list of rows."""
    plant, controller, plant_names, controller_names = paper_loop(sim, scenario)
    p = FMU2Slave(guid=plant.interface.guid, unzipDirectory=plant.unzipdir,
                  modelIdentifier="QuadrotorPlant", instanceName="p2")
    c = FMU2Slave(guid=controller.interface.guid, unzipDirectory=controller.unzipdir,
                  modelIdentifier="RiseController", instanceName="c2")
    vr_p = {n: v.vr for n, v in plant.variables.items()}
    vr_c = {n: v.vr for n, v in controller.variables.items()}
    out = [vr_p[n] for n in plant_names[:8]]
    inp = [vr_c[n] for n in plant_names[:8]]
    u_c, u_p = [vr_c[f"u[{i}]"] for i in range(1, 5)], [vr_p[f"u[{i}]"] for i in range(1, 5)]
    rec_p, rec_c = [vr_p[n] for n in plant_names], [vr_c[n] for n in controller_names]
    for f, params, vrs in ((p, scenario.plant, vr_p), (c, scenario.controller, vr_c)):
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        for name, value in params.items():
            (f.setInteger if isinstance(value, int) and not isinstance(value, bool) else f.setReal)([vrs[name]], [value])
    c.setReal(inp, p.getReal(out))
    p.exitInitializationMode()
    c.exitInitializationMode()
    rows, h = [], scenario.step
    for k in range(scenario.steps + 1):
        t = k * h
        c.setReal(inp, p.getReal(out))
        u = c.getReal(u_c)
        p.setReal(u_p, u)
        rows.append([t] + p.getReal(rec_p) + c.getReal(rec_c))
        if k == scenario.steps:
            break
        p.doStep(t, h)
        c.doStep(t, h)
    p.freeInstance()
    c.freeInstance()


def c_loop(sim: Simulator, scenario: Scenario, work: Path) -> float:
    exe = build_fmu_loop(work)
    return seconds(exe, write_config(sim, scenario, work / "config.txt"))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scenario", action="append", help="scenario file(s); default paper and paper-noise-free")
    args = parser.parse_args()
    paths = args.scenario or [ROOT / "scenarios" / "paper.toml", ROOT / "scenarios" / "paper-noise-free.toml"]
    with Simulator(native=True) as native, Simulator(native=False) as python, \
            tempfile.TemporaryDirectory() as tmp:
        for path in paths:
            scenario = load_scenario(path)
            a = best(lambda: native.run(scenario), args.repeat)
            a_py = best(lambda: python.run(scenario), args.repeat)
            b = best(lambda: fmpy_loop(native, scenario), args.repeat)
            c = min(c_loop(native, scenario, Path(tmp)) for _ in range(args.repeat))
            print(f"{scenario.name}: {scenario.steps} steps of {scenario.step * 1e3:g} ms, best of {args.repeat}")
            print(f"  (a) cosim master, C loop       {a:8.3f} s")
            print(f"  (a) cosim master, Python loop  {a_py:8.3f} s")
            print(f"  (b) straightforward fmpy loop  {b:8.3f} s")
            print(f"  (c) loop in C, no Python       {c:8.3f} s")
            print(f"  (b)/(a) = {b / a:5.1f}x faster (goal >= 4);  (a)/(c) = {a / c:4.2f} (goal <= 3);  "
                  f"(b)/(a, Python loop) = {b / a_py:4.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
