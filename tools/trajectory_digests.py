"""The sha256 of every scenario's trajectory, the pins of tests/test_trajectory_digests.py.

    python tools/trajectory_digests.py          # prints one line per case

A digest covers every recorded column by name (so the column order may change,
never a bit of a value), the run's status and its end time. The cases are every
scenario of scenarios/ as it is, and the paper's in jacobi coupling.
"""
from __future__ import annotations

import hashlib
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

SCENARIOS = ROOT / "scenarios"
CASES: dict[str, tuple[str, tuple[str, ...]]] = {
    path.stem: (path.stem, ()) for path in sorted(SCENARIOS.glob("*.toml"))}
CASES["paper+jacobi"] = ("paper", ('simulation.coupling="jacobi"',))


def digest(result) -> str:
    """sha256 over (name, float64 bytes) of every column in name order, then status and end time."""
    h = hashlib.sha256()
    for name in sorted(result.columns):
        h.update(name.encode() + b"\0" + result.column(name).astype("<f8").tobytes())
    h.update(f"{result.status}\0{result.end_time!r}".encode())
    return h.hexdigest()


def main() -> int:
    from cosim.master import Simulator
    from cosim.run import load_scenario
    with Simulator() as sim:
        for case, (name, overrides) in CASES.items():
            result = sim.run(load_scenario(SCENARIOS / f"{name}.toml", list(overrides)))
            print(f'    "{case}": "{digest(result)}",')
    return 0


if __name__ == "__main__":
    sys.exit(main())
