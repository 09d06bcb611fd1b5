"""The metrics on hand-made signals whose answers are known."""
from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.metrics import channel_metrics, settling_time

T = np.round(np.arange(0, 10.0001, 0.1), 10)     # 0, 0.1, ..., 10 s


def test_settling_is_the_last_exit_from_the_band_not_the_first_entry():
    e = np.exp(-T)                  # inside 0.05 from t = 3.0 on...
    e[T == 6.0] = 0.2               # ...but out again at 6 s
    assert settling_time(T, e, 0.05) == pytest.approx(6.1)


def test_settling_none_when_outside_at_the_end_and_start_when_never_outside():
    e = np.exp(-T)
    e[-1] = 1.0
    assert settling_time(T, e, 0.05) is None
    assert settling_time(T, np.zeros_like(T), 0.05) == 0.0


def test_settling_uses_magnitude():
    e = -np.exp(-T)
    assert settling_time(T, e, 0.05) == pytest.approx(3.0)    # e^-3 = 0.0498


def test_rms_max_after_peak_total_variation_and_time_above_limit():
    e = np.where(T >= 5.0, 0.1 * np.sin(T), 1.0)
    u = np.zeros_like(T)
    u[(T >= 2.0) & (T < 3.0)] = 200.0           # 1 s above a 152 N limit (10 held samples)
    m = channel_metrics(0, T, e, u, after=5.0, band=0.5, limit=152.0)
    late = e[T >= 5.0]
    assert m.rms_error_after == pytest.approx(math.sqrt(np.mean(late ** 2)))
    assert m.max_error_after == pytest.approx(np.max(np.abs(late)))
    assert m.peak_input == 200.0
    assert m.input_variation_per_s == pytest.approx(400.0 / 10.0)   # up 200 and down 200 over 10 s
    assert m.time_above_limit == pytest.approx(1.0)
    assert m.initial_error == 1.0 and m.settling_time_band == pytest.approx(5.0)


def test_time_above_limit_counts_held_inputs_not_the_last_sample():
    u = np.zeros_like(T)
    u[-1] = 500.0                   # held over no step: the run ends there
    m = channel_metrics(0, T, np.zeros_like(T), u, after=5.0, band=0.5, limit=152.0)
    assert m.time_above_limit == 0.0 and m.peak_input == 500.0


def test_a_single_row_gives_defined_values():
    t, e, u = np.array([0.0]), np.array([2.0]), np.array([1.0])
    m = channel_metrics(1, t, e, u, after=5.0, band=0.5, limit=math.inf)
    assert m.settling_time_5pct is None and m.input_variation_per_s == 0.0
    assert math.isnan(m.rms_error_after) and m.time_above_limit == 0.0


def test_roughness_ignores_a_ramp_and_sees_a_flipping_sign():
    ramp = channel_metrics(0, T, np.zeros_like(T), 3.0 * T, after=0.0, band=0.5, limit=math.inf)
    flip = channel_metrics(0, T, np.zeros_like(T), 3.0 * T + 0.01 * (-1.0) ** np.arange(len(T)),
                           after=0.0, band=0.5, limit=math.inf)
    assert ramp.input_roughness_after == pytest.approx(0.0, abs=1e-12)
    assert flip.input_roughness_after == pytest.approx(0.04, rel=1e-9)   # |d2| = 4 * 0.01 every step
