"""Every scenario of scenarios/ gives the trajectory it gave before the system became data.

The digests were recorded with tools/trajectory_digests.py from the code before
issue 10 (two FMUs written into the master); any change of a single bit of any
recorded column, of the status or of the end time changes them. A scenario
added later needs its digest added here (the test says which is missing).
"""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

from cosim.master import Simulator
from cosim.run import load_scenario

from cosim_support import ensure_fmus

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
from trajectory_digests import CASES, SCENARIOS, digest  # noqa: E402

PINNED = {
    "altitude-step-antiwindup": "fd614e2ab6fb8b3960ea94063667f43d3389f65b1ba1ab6476aa0accdd35a5c0",
    "altitude-step-saturation": "87a332e746ec0365a7d55986ae4216c7f150bee10bee3dc612b1a520fc28ff4b",
    "b-0.3": "eb01e0f220d00614f293e6a286272ef2754a09118718e327e8027427fe075b22",
    "beta-too-small": "1579ae68cfaed8a44a7c2b3f4591abd9851d70842e0436798b8a31a6cef7b703",
    "gust-roll": "dcbb613de10559aa311c9d389704fd873bcd084034116d832599041ef05d9a1e",
    "model-mismatch": "298c74f55cd57bd3e32035c35476dd17b8055b027ba85426dd53bed515e290a6",
    "nominal": "4d6ee7778154e4663010888db8da9d0c3cc1b8da856faf6b7cfbed1edde2010b",
    "paper-noise-free": "5b2120863eb01f6a157ec524e748cb89ff92a5b3ae541eca876c7fd166d79845",
    "paper-inertia-0.06768": "61f2d6e9a6f538628cf9a617f27201d8b6474b3fffe61c589dd49a96c7dd8e6e",
    "paper": "2cfd6a0cfbb26f0802c05bab3ff64363c09e981353a6e4dbe60d62f3df8c64bf",
    "rotor-loss": "f30fdcdf9d9b9592fbe3e1062741e5a83787c8fa3604bb69fe4b316c0469bbad",
    "sensor-noise": "1f51d4e9dc5e6051b029d735792138614afe0b6b0bc88bc89258fde8ec341a31",
    "smooth-disturbance": "b8bf7f1bcb68c7cade76d6f85a40a0ed47e7d3793917d5b4275e144003262c7e",
    "paper+jacobi": "37b8d40ee4929cba6cde2724efc0fb8f18224536a3ef59015473ae19e1e27905",
}


@pytest.fixture(scope="module")
def sim():
    ensure_fmus()
    with Simulator() as s:
        yield s


@pytest.mark.parametrize("case", sorted(CASES))
def test_trajectory_is_bit_identical_to_the_pinned_one(sim, case):
    assert case in PINNED, f"scenario {case} has no pinned digest: add it from tools/trajectory_digests.py"
    name, overrides = CASES[case]
    result = sim.run(load_scenario(SCENARIOS / f"{name}.toml", list(overrides)))
    assert digest(result) == PINNED[case]


@pytest.mark.parametrize("case", ["paper", "paper+jacobi"])
def test_python_loop_gives_the_pinned_trajectory_too(case):
    ensure_fmus()
    name, overrides = CASES[case]
    with Simulator(native=False) as python:
        result = python.run(load_scenario(SCENARIOS / f"{name}.toml", list(overrides)))
    assert digest(result) == PINNED[case]
