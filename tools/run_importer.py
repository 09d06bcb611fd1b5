"""Run build/paper.ssp (or any loop SSP) in an FMI importer that we did not write, and save the trajectory.

    python tools/run_importer.py libcosim SSP STEPS OUT.npy
    python tools/run_importer.py ecos     SSP STEPS OUT.npy

OUT.npy holds one row per communication point t_1 .. t_STEPS (after each step):
time, then every component's Real outputs in the SSP's order (for build/paper.ssp:
plant x[1..4], xdot[1..4], controller u[1..4]). The components and their
interfaces are read from the SSP (cosim.exchange.ssp.read_system), nothing is listed here. The tests run this in a
subprocess, so that an importer that crashes on a bad FMU fails the test rather
than the test session. Ecos needs the tbb package's libtbb on LD_LIBRARY_PATH
(tools/importers_env() sets it).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from cosim.exchange import ssp  # noqa: E402  (the repository's own package, when run as a script)
from cosim.system import System  # noqa: E402


def outputs(system: System) -> list[tuple[str, str]]:
    """(component, variable) of every Real output, in the system's order: the columns after time."""
    return [(c, n) for c in system.components for n in system.interface(c).names(("output",))]


def value_references(system: System) -> dict[tuple[str, str], int]:
    return {(c, n): system.interface(c).variable(n).vr for c, n in outputs(system)}


def run_libcosim(path: Path, steps: int, step: float) -> np.ndarray:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    execution = CosimExecution.from_ssp_file(str(path), step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    system = ssp.read_system(path)
    columns, vrs = outputs(system), value_references(system)
    index = {c: execution.slave_index_from_instance_name(c) for c in system.components}
    rows = np.empty((steps, 1 + len(columns)))
    for k in range(steps):
        if not execution.step():
            raise SystemExit(f"libcosim: step {k + 1} failed")
        values = [x for c in system.components
                  for x in observer.last_real_values(index[c], [vrs[(c2, n)] for c2, n in columns if c2 == c])]
        rows[k, 0] = (k + 1) * step
        rows[k, 1:] = values
    return rows


def run_ecos(path: Path, steps: int, step: float) -> np.ndarray:
    from ecospy.EcosSimulation import EcosSimulation
    sim = EcosSimulation(step_size=step, ssp_path=str(path))
    if sim.init(0, ssp.PARAMETER_SET) is False:
        from ecospy.lib import EcosLib
        raise SystemExit(f"ecos: init failed: {EcosLib.get_last_error()}")
    names = [f"{c}::{n}" for c, n in outputs(ssp.read_system(path))]
    rows = np.empty((steps, 1 + len(names)))
    for k in range(steps):
        t = sim.step()
        rows[k, 0] = t
        rows[k, 1:] = [sim.get_real(n) for n in names]
    sim.terminate()
    return rows


def main(argv: list[str]) -> int:
    tool, package, steps, out = argv[0], Path(argv[1]), int(argv[2]), Path(argv[3])
    step = float(argv[4]) if len(argv) > 4 else 1e-3
    rows = {"libcosim": run_libcosim, "ecos": run_ecos}[tool](package, steps, step)
    np.save(out, rows)
    print(f"{tool}: {steps} steps, t = {rows[-1, 0]:.6f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
