"""The trajectories are pinned bit for bit: a digest of every recorded column
of the paper's runs and of the beyond-paper scenarios (noise, gusts, sinusoids,
rotors, sensor noise). A speed-up of the FMUs must leave every one unchanged.

    python tests/test_trajectory_digests.py     # prints the current digests
"""
from __future__ import annotations

import hashlib
import sys

import pytest

from cosim.master import RunResult, Simulator
from cosim_support import ensure_fmus, scenario

# Digests of the FMUs before the speed-ups of issue 17 (main at 2ae332c).
DIGESTS = {
    "paper": "86805aee26b08b448eb0e67f830734fe3d358030b1ffebfdd755db2191abb14c",
    "paper-noise-free": "13649f344b72e613ea270e08ec31c52e442f7bf42e7b742ee71e299ca44b7e55",
    "gust-roll": "d83134203d306cd4ecd464d70ec45586f36aafd821ba52d8dd934ab74bb93575",
    "rotor-loss": "01be6eb8905484ce70d80f98b1bd861017ff82e9aa9fc9ca011679153ae04347",
    "sensor-noise": "24ff21081cedaf1d3ec5e7bc4df6fecf7014c3dc1d03b49664f27515c91398f5",
    "smooth-disturbance": "7b80afe4017746e10822ae568a3f0a2954afb6ba6ef6fedc557c6243f2974eca",
    "altitude-step-saturation": "69e7e61c3b89cb055297345c0dd4c7046f66856e977c1c8520ba9ef6fe41bb1e",
}


def digest(result: RunResult) -> str:
    """sha256 over the status and each column's name and float64 bytes, columns by name."""
    h = hashlib.sha256(result.status.encode())
    for name in sorted(result.columns):
        h.update(name.encode() + b"\0")
        h.update(result.column(name).astype("<f8").tobytes())
    return h.hexdigest()


@pytest.fixture(scope="module")
def simulator():
    ensure_fmus()
    with Simulator() as sim:
        yield sim


@pytest.mark.parametrize("name", sorted(DIGESTS))
def test_trajectory_is_bit_identical(simulator: Simulator, name: str) -> None:
    result = simulator.run(scenario(name))
    assert digest(result) == DIGESTS[name], f"{name}: the trajectory's bits changed"


if __name__ == "__main__":
    ensure_fmus()
    with Simulator() as sim:
        for n in sys.argv[1:] or ["paper", "paper-noise-free", "gust-roll", "rotor-loss", "sensor-noise",
                                  "smooth-disturbance", "altitude-step-saturation"]:
            print(f'    "{n}": "{digest(sim.run(scenario(n)))}",')
