"""The floor program (benchmarks/floor/) is built from the models' own
sources and steps them as the FMUs do: its trajectory, every recorded column,
is the FMU's bit for bit (cosim's run of the same scenario). If model.c,
noise.c, rk4.c or the shared layer's stepping changed without the floor,
this fails."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.master import Simulator
from cosim_support import ensure_fmus, scenario

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from closed_loop_c import build_floor, read_record, seconds, write_config  # noqa: E402


@pytest.fixture(scope="module")
def floor(tmp_path_factory: pytest.TempPathFactory) -> Path:
    ensure_fmus()
    return build_floor(tmp_path_factory.mktemp("floor"))


@pytest.mark.parametrize("name", ["paper", "paper-noise-free", "sensor-noise", "rotor-loss", "gust-roll",
                                  "smooth-disturbance"])
def test_floor_trajectory_is_the_fmus_bit_for_bit(floor: Path, tmp_path: Path, name: str) -> None:
    overrides = ("simulation.stop_time=25",) if name == "rotor-loss" else ("simulation.stop_time=4",)
    s = scenario(name, *overrides)
    with Simulator() as sim:
        result = sim.run(s)
        config = write_config(sim, s, tmp_path / "config.txt")
    assert result.status == "OK"
    record = tmp_path / "record.bin"
    assert seconds(floor, config, record) > 0
    rows = read_record(record, len(result.columns))
    assert rows.shape == result.data.shape
    differ = [c for k, c in enumerate(result.columns) if rows[:, k].tobytes() != result.data[:, k].tobytes()]
    assert not differ, f"{name}: the floor's columns differ from the FMU's: {differ[:5]}"
    assert np.any(rows[-1, 1:] != rows[0, 1:])   # it did step
