"""Run build/paper.ssp (or any loop SSP) in an FMI importer that we did not write, and save the trajectory.

    python tools/run_importer.py libcosim SSP STEPS OUT.npy
    python tools/run_importer.py ecos     SSP STEPS OUT.npy

OUT.npy holds one row per communication point t_1 .. t_STEPS (after each step):
time, plant x[1..4], xdot[1..4], controller u[1..4]. The tests run this in a
subprocess, so that an importer that crashes on a bad FMU fails the test rather
than the test session. Ecos needs the tbb package's libtbb on LD_LIBRARY_PATH
(tools/importers_env() sets it).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description

OUTPUTS = [("plant", f"{v}[{i}]") for v in ("x", "xdot") for i in range(1, 5)] + \
    [("controller", f"u[{i}]") for i in range(1, 5)]
MODELS = {"plant": "QuadrotorPlant", "controller": "RiseController"}


def value_references(ssp: Path) -> dict[tuple[str, str], int]:
    import tempfile
    import zipfile
    out = {}
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(ssp) as archive:
        for section, model in MODELS.items():
            archive.extract(f"resources/{model}.fmu", tmp)
            md = read_model_description(str(Path(tmp) / "resources" / f"{model}.fmu"))
            vrs = {v.name: v.valueReference for v in md.modelVariables}
            for s, name in OUTPUTS:
                if s == section:
                    out[(s, name)] = vrs[name]
    return out


def run_libcosim(ssp: Path, steps: int, step: float) -> np.ndarray:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {s: execution.slave_index_from_instance_name(s) for s in MODELS}
    vrs = value_references(ssp)
    rows = np.empty((steps, 1 + len(OUTPUTS)))
    for k in range(steps):
        if not execution.step():
            raise SystemExit(f"libcosim: step {k + 1} failed")
        values = {s: observer.last_real_values(index[s], [vrs[(s, n)] for s2, n in OUTPUTS if s2 == s])
                  for s in MODELS}
        rows[k, 0] = (k + 1) * step
        rows[k, 1:] = values["plant"] + values["controller"]
    return rows


def run_ecos(ssp: Path, steps: int, step: float) -> np.ndarray:
    from ecospy.EcosSimulation import EcosSimulation
    sim = EcosSimulation(step_size=step, ssp_path=str(ssp))
    if sim.init(0, "paper") is False:
        from ecospy.lib import EcosLib
        raise SystemExit(f"ecos: init failed: {EcosLib.get_last_error()}")
    names = [f"{s}::{n}" for s, n in OUTPUTS]
    rows = np.empty((steps, 1 + len(OUTPUTS)))
    for k in range(steps):
        t = sim.step()
        rows[k, 0] = t
        rows[k, 1:] = [sim.get_real(n) for n in names]
    sim.terminate()
    return rows


def main(argv: list[str]) -> int:
    tool, ssp, steps, out = argv[0], Path(argv[1]), int(argv[2]), Path(argv[3])
    step = float(argv[4]) if len(argv) > 4 else 1e-3
    rows = {"libcosim": run_libcosim, "ecos": run_ecos}[tool](ssp, steps, step)
    np.save(out, rows)
    print(f"{tool}: {steps} steps, t = {rows[-1, 0]:.6f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
