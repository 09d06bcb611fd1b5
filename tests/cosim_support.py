"""Shared by the cosim tests: one Simulator per test module, scenarios by name."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from cosim.run import load_scenario
from cosim.scenario import Scenario
from cosim.system import paper_system

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"


def ensure_fmus() -> None:
    if not all(path.is_file() for path in paper_system().components.values()):
        subprocess.run([sys.executable, str(ROOT / "build.py")], check=True)


def scenario(name: str, *overrides: str) -> Scenario:
    return load_scenario(SCENARIOS / f"{name}.toml", list(overrides))
