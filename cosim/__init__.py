"""Closed-loop co-simulation of the QuadrotorPlant and RiseController FMUs on fmpy.

The names below are imported on first use (PEP 562): `import cosim` and the
CLI's --help cost no fmpy, NumPy or matplotlib."""
from __future__ import annotations

import importlib
from typing import Any

_HOME = {"Simulator": "master", "RunResult": "master", "RunMetrics": "metrics", "compute_metrics": "metrics",
         "read_trajectory": "results", "read_units": "results", "load_scenario": "run", "run_scenario": "run",
         "simulate": "run", "Scenario": "scenario", "ScenarioError": "scenario"}
_RENAMED = {"compute_metrics": "compute"}

__all__ = sorted(_HOME)


def __getattr__(name: str) -> Any:
    if name not in _HOME:
        raise AttributeError(f"module 'cosim' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_HOME[name]}", __name__), _RENAMED.get(name, name))
    globals()[name] = value
    return value
