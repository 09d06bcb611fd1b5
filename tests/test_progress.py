"""Progress in simulated seconds: shown when a run is expected to outlast SHOW_AFTER, from the part
already done; nothing for a short run; one line around the writing. The clock is ours, not the machine's."""
from __future__ import annotations

import io
from pathlib import Path

import pytest

import cosim.progress as progress
from cosim.progress import RunProgress, writing


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture
def clock(monkeypatch: pytest.MonkeyPatch) -> Clock:
    c = Clock()
    monkeypatch.setattr(progress.time, "perf_counter", c)
    return c


def test_a_long_run_shows_simulated_seconds_from_its_first_block(clock: Clock):
    out = io.StringIO()
    bar = RunProgress("paper", 0.0, 40.0, out)
    clock.now = 0.2                      # 4,000 of 40,000 steps in 0.2 s: about 2 s expected
    bar(4000, 40000)
    clock.now = 1.0
    bar(20000, 40000)
    bar.close(40.0)
    text = out.getvalue()
    assert "paper: 4.0 of 40.0 s simulated" in text and "20.0 of 40.0 s simulated" in text
    assert "40.0 of 40.0 s simulated" in text


def test_a_short_run_shows_nothing(clock: Clock):
    out = io.StringIO()
    bar = RunProgress("paper", 0.0, 4.0, out)
    clock.now = 0.01                     # 4,000 of 4,000 steps in 10 ms
    bar(4000, 4000)
    bar.close(4.0)
    assert out.getvalue() == ""


def test_writing_is_one_line_and_quiet_is_silent(clock: Clock, tmp_path: Path):
    out = io.StringIO()
    with writing(tmp_path, "the trajectory", stream=out):
        clock.now = 0.25
    assert out.getvalue() == f"writing the trajectory to {tmp_path}/ ... done in 0.25 s\n"
    quiet = io.StringIO()
    with writing(tmp_path, "the trajectory", enabled=False, stream=quiet):
        pass
    assert quiet.getvalue() == ""
