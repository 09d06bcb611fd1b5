"""Commands import only what they use: the CLI module and --help pull in no
matplotlib, CasADi or Dask (nor fmpy and NumPy for --help, nor multiprocessing,
which only a campaign's workers need, nor logging), and a run pulls in no
matplotlib, with or without its figures (cosim/render/ draws them on Pillow),
nor multiprocessing, nor fmpy (cosim/fmu.py instantiates FMI 2.0 FMUs through
their C API); nor does compare. Each check runs in a fresh interpreter
and reads its sys.modules."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from cosim_support import ensure_fmus

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("matplotlib", "casadi", "dask", "distributed")


def loaded_after(code: str) -> set[str]:
    """Top-level modules in sys.modules after `code` runs in a new interpreter."""
    probe = code + "\nimport json, sys\nprint(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))"
    out = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, check=True)
    return set(json.loads(out.stdout.strip().splitlines()[-1]))


def test_import_cosim_cli_pulls_in_no_plotting_symbolic_or_cluster_library() -> None:
    loaded = loaded_after("import cosim.cli")
    assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))
    assert not loaded & {"multiprocessing", "logging"}, sorted(loaded & {"multiprocessing", "logging"})


def test_help_pulls_in_no_fmpy_or_numpy() -> None:
    code = ("import contextlib, io, cosim.cli\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        cosim.cli.main(['--help'])\n    except SystemExit:\n        pass")
    loaded = loaded_after(code)
    assert not loaded & {"fmpy", "numpy", *HEAVY}, sorted(loaded & {"fmpy", "numpy", *HEAVY})


def test_run_without_plots_pulls_in_no_matplotlib(tmp_path: Path) -> None:
    ensure_fmus()
    argv = ["run", "scenarios/paper.toml", "--out", str(tmp_path), "--no-plots", "--quiet",
            "--set", "simulation.stop_time=0.1", "--set", "metrics.after=0.05"]
    loaded = loaded_after(f"import cosim.cli\nassert cosim.cli.main({json.dumps(argv)}) == 0")
    assert not loaded & {"multiprocessing", "fmpy", *HEAVY}, sorted(loaded & {"multiprocessing", "fmpy", *HEAVY})
    assert (tmp_path / "metrics.json").is_file()


def test_run_with_plots_pulls_in_no_matplotlib(tmp_path: Path) -> None:
    ensure_fmus()
    argv = ["run", "scenarios/rotor-loss.toml", "--out", str(tmp_path), "--quiet",
            "--set", "simulation.stop_time=0.1", "--set", "metrics.after=0.05"]
    loaded = loaded_after(f"import cosim.cli\nassert cosim.cli.main({json.dumps(argv)}) == 0")
    assert not loaded & {"fmpy", *HEAVY}, sorted(loaded & {"fmpy", *HEAVY})
    assert "PIL" in loaded
    assert {p.name for p in tmp_path.glob("*.png")} == {"errors.png", "inputs.png", "rotors.png"}


def test_compare_with_plots_pulls_in_no_matplotlib(tmp_path: Path) -> None:
    ensure_fmus()
    argv = ["compare", "scenarios/paper.toml", "--controllers", "pid,rise", "--out", str(tmp_path),
            "--set", "simulation.stop_time=0.2", "--set", "metrics.after=0.1"]
    loaded = loaded_after(f"import cosim.cli\nassert cosim.cli.main({json.dumps(argv)}) == 0")
    assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))
    assert {p.name for p in tmp_path.glob("*.png")} == {"errors.png", "inputs.png", "inputs-detail.png"}


def test_lazy_package_names_resolve() -> None:
    import cosim
    assert cosim.Simulator.__name__ == "Simulator" and callable(cosim.compute_metrics)
    assert set(cosim.__all__) >= {"run_scenario", "Scenario", "read_trajectory"}


def test_the_fmus_step_before_numpy_is_needed() -> None:
    # Up to the first step (load, check, extract, instantiate, initialise) a run of the paper needs
    # neither NumPy nor fmpy: cosim.run imports NumPy in a thread while the C loop steps (cosim/master.py).
    ensure_fmus()
    code = ("import sys\nfrom cosim.run import load_scenario\nfrom cosim.master import Simulator\n"
            "seen = []\nscenario = load_scenario('scenarios/paper.toml', ['simulation.stop_time=0.1'])\n"
            "with Simulator() as sim:\n"
            "    result = sim.run(scenario, stepping=lambda: seen.append(sorted(\n"
            "        {m.split('.')[0] for m in sys.modules} & {'numpy', 'fmpy', 'attrs'})))\n"
            "print(seen[0], result.status, len(result.data), type(result.data).__module__)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["[]", "OK", "101", "numpy"], out.stdout   # and the record is NumPy's afterwards
