"""Writing one run to disk: trajectory.csv (FMI cross-check style) and metrics.json."""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from .master import RunResult
from .metrics import RunMetrics


def selected_columns(result: RunResult) -> list[int]:
    """Time first, then the scenario's [output] variables (all when none are named)."""
    wanted = result.scenario.variables
    if wanted is None:
        return list(range(len(result.columns)))
    return [0] + [result.columns.index(name) for name in wanted]


def write_trajectory(result: RunResult, path: Path) -> None:
    """Time first, names quoted, full precision: any tool reads it back bit for bit."""
    cols = selected_columns(result)
    header = ",".join(f'"{result.columns[k]}"' for k in cols)
    np.savetxt(path, result.data[:, cols], delimiter=",", header=header, comments="", fmt="%.17g")


def read_trajectory(path: Path) -> tuple[list[str], np.ndarray]:
    with open(path, encoding="utf-8") as f:
        names = [n.strip().strip('"') for n in f.readline().strip().split(",")]
    return names, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def _json_safe(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else ("inf" if x > 0 else "-inf")
    if isinstance(x, dict):
        return {k: _json_safe(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_json_safe(v) for v in x]
    return x


def write_metrics(metrics: RunMetrics, path: Path) -> None:
    path.write_text(json.dumps(_json_safe(metrics.to_dict()), indent=2) + "\n", encoding="utf-8")
