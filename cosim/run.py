"""One scenario, end to end: load, simulate, measure, write, plot (the library API the CLI calls)."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from . import metrics as metrics_
from .master import RunResult, Simulator
from .plots import plot_errors, plot_inputs, plot_rotors
from .results import write_metrics, write_trajectory
from .scenario import Scenario, load


@dataclass
class RunOutput:
    result: RunResult
    metrics: metrics_.RunMetrics
    out_dir: Path | None


def load_scenario(path: str | Path, overrides: list[str] | None = None, fmu_dir: Path | None = None) -> Scenario:
    """A checked scenario: a TOML file, or an SSP package (.ssp) or SystemStructureDescription (.ssd);
    its system and parameter names are checked against the FMUs' interfaces."""
    if Path(path).suffix in (".ssp", ".ssd"):   # SSP 1.0 (cosim.ssp)
        from . import ssp
        return ssp.load(path, overrides, fmu_dir)
    return load(path, overrides, fmu_dir)


def simulate(scenario: Scenario, simulator: Simulator | None = None, progress: bool = False) -> RunResult:
    """Run one scenario; a progress bar appears when the run lasts longer than a second."""
    own = simulator is None
    sim = simulator or Simulator()
    try:
        if not progress:
            return sim.run(scenario)
        with tqdm(total=scenario.steps, unit="step", delay=1.0, leave=False, desc=scenario.name) as bar:
            def advance(k: int, n: int) -> None:
                bar.update(k - bar.n)
            return sim.run(scenario, advance)
    finally:
        if own:
            sim.close()


def write_outputs(result: RunResult, m: metrics_.RunMetrics, out_dir: Path, plots: bool = True) -> None:
    """Everything computed is written, also for a run that ended in Discard."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_trajectory(result, out_dir / "trajectory.csv")
    write_metrics(m, out_dir / "metrics.json")
    if plots and len(result.data) > 1:
        plot_errors(result, out_dir / "errors.png")
        plot_inputs(result, out_dir / "inputs.png")
        if m.rotors:    # the plant ran in rotor mode
            plot_rotors(result, out_dir / "rotors.png", m.rotors[0].F_max)


def run_scenario(path: str | Path, out_dir: Path | None = None, overrides: list[str] | None = None,
                 simulator: Simulator | None = None, progress: bool = False, plots: bool = True) -> RunOutput:
    scenario = load_scenario(path, overrides)
    result = simulate(scenario, simulator, progress)
    m = metrics_.compute(result)
    if out_dir is not None:
        write_outputs(result, m, out_dir, plots)
    return RunOutput(result, m, out_dir)
