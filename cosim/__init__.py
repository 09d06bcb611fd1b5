"""Closed-loop co-simulation of the QuadrotorPlant and RiseController FMUs on fmpy."""
from .master import RunResult, Simulator
from .metrics import RunMetrics, compute as compute_metrics
from .results import read_trajectory, read_units
from .run import load_scenario, run_scenario, simulate
from .scenario import Scenario, ScenarioError

__all__ = ["Simulator", "RunResult", "RunMetrics", "Scenario", "ScenarioError",
           "compute_metrics", "load_scenario", "read_trajectory", "read_units", "run_scenario", "simulate"]
