"""Closed-loop co-simulation of the QuadrotorPlant and RiseController FMUs on fmpy.

The names below are imported on first use (PEP 562), so that `cosim.interface` and
`cosim.system`, which build.py and the FMU tests use, load without matplotlib,
CasADi or Dask.
"""
from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {"Simulator": "master", "RunResult": "master", "RunMetrics": "metrics", "compute_metrics": "metrics",
            "load_scenario": "run", "run_scenario": "run", "simulate": "run", "Scenario": "scenario",
            "ScenarioError": "errors"}
_RENAMED = {"compute_metrics": "compute"}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'cosim' has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), _RENAMED.get(name, name))
