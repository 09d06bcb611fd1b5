"""Figures of the README's "Readings of the paper": python tools/readings.py [--step-convergence].

Each figure is one run of scenarios/paper.toml (or a scenario named here) with one reading
changed; tests/test_readings.py asserts the same figures.

- u(0): v0 = 0 (the default: u(0) = 0) against u_z(0) = 20 N and a hover u(0);
- the torques against the paper's Fig. 2 axes, with l = Jx = Jy = 0.6768 (the seed) and
  Jx = Jy = 0.06768 (scenarios/paper-inertia-0.06768.toml);
- --step-convergence: the noisy run's metrics at communication steps h, h/2, h/4, h/8.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim import metrics as metrics_          # noqa: E402
from cosim.master import RunResult, Simulator  # noqa: E402
from cosim.run import load_scenario            # noqa: E402

PAPER = ROOT / "scenarios" / "paper.toml"
INERTIA = ROOT / "scenarios" / "paper-inertia-0.06768.toml"
PAPER_M, PAPER_PHI0, PAPER_THETA0, GRAV = 6.804, 0.1, 0.1, 9.81


def v0_for_u_z(u_z: float) -> float:
    """v0[1] = g_o[1,1](x(0)) u_z(0): the controller's state for a given initial thrust."""
    return math.cos(PAPER_PHI0) * math.cos(PAPER_THETA0) / PAPER_M * u_z


INITIAL_INPUTS = {"u(0) = 0 (v0 = 0, the default)": 0.0, "u_z(0) = 20 N": v0_for_u_z(20.0),
                  "hover u(0) (v0_z = g)": GRAV}


def run(sim: Simulator, path: Path, overrides: list[str]) -> RunResult:
    return sim.run(load_scenario(path, overrides))


def peak_after(result: RunResult, name: str, after: float) -> float:
    return float(np.max(np.abs(result.column(name)[result.time >= after])))


def initial_input_peaks(sim: Simulator) -> dict[str, float]:
    """Peak u_z (N) of the paper's run for each initial input."""
    return {label: float(np.max(np.abs(run(sim, PAPER, [f"controller.v0[1]={v0!r}"]).column("controller.u[1]"))))
            for label, v0 in INITIAL_INPUTS.items()}


def torque_figures(sim: Simulator, path: Path, overrides: list[str] | None = None) -> dict[str, float]:
    """Peak |u_phi|, |u_theta| over the run and after 3 s (N), and the 5 % settling times (s)."""
    result = run(sim, path, overrides or [])
    m = metrics_.compute(result)
    out = {f"peak |u_{c}|": peak_after(result, f"controller.u[{i}]", 0.0) for i, c in ((2, "phi"), (3, "theta"))}
    out |= {f"|u_{c}| after 3 s": peak_after(result, f"controller.u[{i}]", 3.0) for i, c in ((2, "phi"), (3, "theta"))}
    out |= {f"settle 5 % {ch.channel}": ch.settling_time_5pct for ch in m.channels}
    return out


def step_convergence(sim: Simulator, steps: list[float], overrides: list[str] | None = None) -> list[dict]:
    """The paper's metrics at each communication step (the controller's sample period)."""
    rows = []
    for h in steps:
        m = metrics_.compute(run(sim, PAPER, [f"simulation.step={h!r}"] + (overrides or [])))
        row = {"step": h}
        for ch in m.channels:
            row |= {f"{ch.channel}.settle5": ch.settling_time_5pct, f"{ch.channel}.settle2": ch.settling_time_2pct,
                    f"{ch.channel}.max_after": ch.max_error_after, f"{ch.channel}.peak_u": ch.peak_input}
        rows.append(row)
    return rows


def _print(title: str, values: dict[str, float | None]) -> None:
    print(title)
    for k, v in values.items():
        print(f"  {k:32} {'never' if v is None else f'{v:.4g}'}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--step-convergence", action="store_true", help="also h, h/2, h/4, h/8 (slower)")
    args = parser.parse_args()
    with Simulator() as sim:
        _print("peak u_z (N) by initial input:", initial_input_peaks(sim))
        _print("torques, l = Jx = Jy = 0.6768 (scenarios/paper.toml):", torque_figures(sim, PAPER))
        _print("torques, Jx = Jy = 0.06768 (scenarios/paper-inertia-0.06768.toml):", torque_figures(sim, INERTIA))
        if args.step_convergence:
            for label, extra in (("noisy", []), ("noise-free", ["plant.sigma_d=[0,0,0,0]"])):
                rows = step_convergence(sim, [1e-3, 5e-4, 2.5e-4, 1.25e-4], extra)
                print(f"step convergence, paper scenario, {label}:")
                for key in rows[0]:
                    print(f"  {key:16}" + "".join(f"{'never' if r[key] is None else f'{r[key]:.5g}':>12}" for r in rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
