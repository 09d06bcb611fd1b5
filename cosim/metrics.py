"""What a control engineer reads off one run, per channel (z, phi, theta, psi).

Errors are e1 = plant.x - controller.x_d at each communication point (the
same in both couplings); altitude in m, angles in deg. Inputs in N.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from .master import RunResult

CHANNELS = ("z", "phi", "theta", "psi")
ERROR_UNITS = ("m", "deg", "deg", "deg")
TO_DISPLAY = (1.0, 180.0 / math.pi, 180.0 / math.pi, 180.0 / math.pi)


@dataclass
class ChannelMetrics:
    channel: str
    unit: str                       # of the errors
    initial_error: float
    settling_time_5pct: float | None    # s: from then on |e| <= 5 % of |e(0)|; None: never settles
    settling_time_2pct: float | None
    settling_time_band: float | None    # s: from then on |e| <= the absolute band
    band: float
    rms_error_after: float          # over t >= after
    max_error_after: float
    peak_input: float               # N, max |u|
    input_variation_per_s: float    # N/s: total variation of u over the run, per second (chattering)
    time_above_limit: float         # s with |u| > input_limit
    input_limit: float


@dataclass
class RunMetrics:
    scenario: str
    status: str
    message: str
    end_time: float
    after: float
    channels: list[ChannelMetrics]

    def to_dict(self) -> dict:
        return asdict(self)


def errors(result: RunResult) -> np.ndarray:
    """e1 per channel in display units (m, deg), shape (rows, 4)."""
    e = np.column_stack([result.column(f"plant.x[{i}]") - result.column(f"controller.x_d[{i}]") for i in range(1, 5)])
    return e * np.array(TO_DISPLAY)


def inputs(result: RunResult) -> np.ndarray:
    return np.column_stack([result.column(f"controller.u[{i}]") for i in range(1, 5)])


def settling_time(t: np.ndarray, e: np.ndarray, band: float) -> float | None:
    """The first time after which |e| stays within band; None if it is outside at the end."""
    outside = np.flatnonzero(np.abs(e) > band)
    if outside.size == 0:
        return float(t[0])
    last = outside[-1]
    return None if last == len(t) - 1 else float(t[last + 1])


def channel_metrics(i: int, t: np.ndarray, e: np.ndarray, u: np.ndarray, after: float,
                    band: float, limit: float) -> ChannelMetrics:
    e0 = float(e[0])
    late = t >= after
    dt = np.diff(t)
    duration = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    above = np.abs(u[:-1]) > limit
    return ChannelMetrics(
        channel=CHANNELS[i], unit=ERROR_UNITS[i], initial_error=e0,
        settling_time_5pct=settling_time(t, e, 0.05 * abs(e0)),
        settling_time_2pct=settling_time(t, e, 0.02 * abs(e0)),
        settling_time_band=settling_time(t, e, band), band=band,
        rms_error_after=float(np.sqrt(np.mean(e[late] ** 2))) if late.any() else math.nan,
        max_error_after=float(np.max(np.abs(e[late]))) if late.any() else math.nan,
        peak_input=float(np.max(np.abs(u))),
        input_variation_per_s=float(np.sum(np.abs(np.diff(u))) / duration) if duration > 0 else 0.0,
        time_above_limit=float(np.sum(dt[above])), input_limit=limit)


def compute(result: RunResult) -> RunMetrics:
    cfg = result.scenario.metrics
    t, e, u = result.time, errors(result), inputs(result)
    channels = [channel_metrics(i, t, e[:, i], u[:, i], cfg.after, cfg.band[i], cfg.input_limit[i])
                for i in range(4)]
    return RunMetrics(result.scenario.name, result.status, result.message, result.end_time, cfg.after, channels)


def _fmt(x: float | None, digits: int = 4) -> str:
    if x is None:
        return "never"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return f"{x:.{digits}g}"


def table(metrics: RunMetrics) -> str:
    """The metrics as a plain-text table, one column per channel."""
    rows = [
        ("initial error", lambda c: f"{_fmt(c.initial_error)} {c.unit}"),
        ("settling 5 % (s)", lambda c: _fmt(c.settling_time_5pct)),
        ("settling 2 % (s)", lambda c: _fmt(c.settling_time_2pct)),
        ("settling band (s)", lambda c: f"{_fmt(c.settling_time_band)} [{_fmt(c.band)} {c.unit}]"),
        (f"RMS |e| t>={_fmt(metrics.after)} s", lambda c: f"{_fmt(c.rms_error_after)} {c.unit}"),
        (f"max |e| t>={_fmt(metrics.after)} s", lambda c: f"{_fmt(c.max_error_after)} {c.unit}"),
        ("peak |u| (N)", lambda c: _fmt(c.peak_input)),
        ("TV(u)/s (N/s)", lambda c: _fmt(c.input_variation_per_s)),
        ("t above limit (s)", lambda c: f"{_fmt(c.time_above_limit)} [{_fmt(c.input_limit)} N]"),
    ]
    header = ["", *CHANNELS]
    body = [[label, *(f(c) for c in metrics.channels)] for label, f in rows]
    widths = [max(len(r[k]) for r in [header, *body]) for k in range(len(header))]
    line = lambda r: "  ".join(x.ljust(w) if k == 0 else x.rjust(w) for k, (x, w) in enumerate(zip(r, widths)))
    status = f"status: {metrics.status}" + (f" at t = {metrics.end_time:.4f} s: {metrics.message}" if metrics.message else "")
    return "\n".join([f"scenario {metrics.scenario}", line(header), *(line(r) for r in body), status])
