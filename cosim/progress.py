"""What a user sees while a run goes on: simulated seconds, and a line for writing the results.

The bar counts simulated time (t of t_stop, in s) on stderr. It is shown when
the run is expected to last longer than SHOW_AFTER seconds of wall time: the
master reports after its first block of steps, the rest is extrapolated from
that block, and the bar starts with the part already done; a short run shows
nothing. The bar stays on screen at the end.
"""
from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Iterator, TextIO

if TYPE_CHECKING:
    from tqdm import tqdm

SHOW_AFTER = 1.0   # s of expected wall time
BAR_FORMAT = "{desc}: {n:.1f} of {total:.1f} s simulated |{bar}| {elapsed} elapsed, {remaining} left"


class RunProgress:
    """A progress callback (k, n) for Simulator.run, in simulated seconds."""

    def __init__(self, name: str, start_time: float, stop_time: float, stream: TextIO | None = None):
        self.name, self.t0, self.duration = name, start_time, stop_time - start_time
        self.stream = stream or sys.stderr
        self.started = time.perf_counter()
        self.bar: tqdm | None = None

    def __call__(self, k: int, n: int) -> None:
        done = self.duration * k / n if n else self.duration
        if self.bar is None:
            elapsed = time.perf_counter() - self.started
            if k == 0 or elapsed * n / k <= SHOW_AFTER:
                return
            from tqdm import tqdm   # only once a bar is shown: a quiet or short run does not import it
            # updates come once per block of steps (tens of ms): each is drawn
            self.bar = tqdm(total=self.duration, desc=self.name, bar_format=BAR_FORMAT, file=self.stream,
                            initial=done, dynamic_ncols=True, mininterval=0.0, miniters=1)
            return
        self.bar.update(done - self.bar.n)

    def close(self, end_time: float | None = None) -> None:
        if self.bar is not None:
            if end_time is not None:
                self.bar.update(end_time - self.t0 - self.bar.n)
            self.bar.close()


@contextmanager
def writing(out_dir: Path, what: str, enabled: bool = True, stream: TextIO | None = None) -> Iterator[None]:
    """One line on stderr: 'writing ... to DIR/ ... done in 0.42 s'."""
    stream = stream or sys.stderr
    if enabled:
        print(f"writing {what} to {out_dir}/ ...", end="", file=stream, flush=True)
    started = time.perf_counter()
    try:
        yield
    except BaseException:
        if enabled:
            print(" failed", file=stream, flush=True)
        raise
    if enabled:
        print(f" done in {time.perf_counter() - started:.2f} s", file=stream, flush=True)
