"""How busy the machine was while a figure was taken: the load averages and
the CPU time that processes other than this benchmark (and the children it
waited for, such as Dask's workers once their cluster is closed) took.

    with MachineLoad() as load:
        ...                      # the measured work
    print(figure, load)          # "load 1.93 1.71 1.60 (1/5/15 min); others took 1.42 CPU-s in 2.10 s (0.68 cores)"
"""
from __future__ import annotations

import os
import time
from pathlib import Path


def busy_seconds() -> float:
    """CPU seconds the whole machine has been busy (all processes, all cores), from /proc/stat."""
    fields = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    idle = fields[3] + fields[4]
    return (sum(fields[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def own_seconds() -> float:
    """CPU seconds of this process and of the children it has waited for."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


class MachineLoad:
    """A context manager; after it, `others` (CPU-s other processes took), `wall` and `loadavg`."""

    def __enter__(self) -> "MachineLoad":
        self._busy, self._own, self._wall = busy_seconds(), own_seconds(), time.perf_counter()
        return self

    def __exit__(self, *exc: object) -> None:
        self.wall = time.perf_counter() - self._wall
        self.others = max(0.0, (busy_seconds() - self._busy) - (own_seconds() - self._own))
        self.loadavg = os.getloadavg()

    def __str__(self) -> str:
        cores = self.others / self.wall if self.wall > 0 else 0.0
        return (f"load {self.loadavg[0]:.2f} {self.loadavg[1]:.2f} {self.loadavg[2]:.2f} (1/5/15 min); "
                f"others took {self.others:.2f} CPU-s in {self.wall:.2f} s ({cores:.2f} of {os.cpu_count()} cores)")
