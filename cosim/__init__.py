"""Co-simulation of systems of FMUs: by default the QuadrotorPlant and RiseController FMUs in closed loop
(FMI 2.0 through the FMUs' C API, FMI 3.0 through fmpy).

The API is imported on first use (PEP 562), so that `python -m cosim` starts
its command line, and its Ctrl-C handling, before numpy and fmpy are loaded."""
from __future__ import annotations

import importlib
from typing import Any

_API = {"Simulator": "master", "RunResult": "master", "RunMetrics": "metrics", "compute_metrics": "metrics",
        "load_scenario": "run", "run_scenario": "run", "simulate": "run", "Scenario": "scenario",
        "ScenarioError": "errors", "read_trajectory": "results", "read_units": "results"}
_NAMES = {"compute_metrics": "compute"}

__all__ = ["Simulator", "RunResult", "RunMetrics", "Scenario", "ScenarioError",
           "compute_metrics", "load_scenario", "read_trajectory", "read_units", "run_scenario", "simulate"]


def __getattr__(name: str) -> Any:
    if name not in _API:
        raise AttributeError(f"module 'cosim' has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_API[name]}", __name__), _NAMES.get(name, name))
