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
    "altitude-step-antiwindup": "91881f1548955bdf32934022ca99b3bad6005e1197315d3e0ad78c060051b975",
    "altitude-step-saturation": "e0c1db13735d05740301d076a2168edc2b53007c23d1774b89a1cab7f9cf9a08",
    "b-0.3": "68aeb8b2ec283c77f376bf7da83eb1c40c67cb3badf75f35e52a8e97a2483032",
    "beta-too-small": "432f78bfb7a9574a694a6395afa2e68f4dd8aada525f9f2634dcb74023d5d6c4",
    "gust-roll": "95cc070cfa2dd46f2c38bf0bb68aaf74a255ab64301a23657993a60223c416f4",
    "model-mismatch": "97ec70d31cec892d8782c4357238206580c57016d56ed2b6dd5013455dea6005",
    "nominal": "5193eab7d9815b1c2f2ae76abed851da379fff112ee686b3d20ddb96911f91ce",
    "paper-noise-free": "e7c86d7b4af495b6cff5a91ccd27e2a9ce1826ad3c3b99f5c059e094eccd123c",
    "paper-inertia-0.06768": "9d280302ce3075f6a7123377b30582d9760fb688bf2817de810502b94c5821b0",
    "paper": "f9325b01ca29ac060a79e808c2235af22f75e204d7c7425b295fe8120ec1519a",
    "rotor-loss": "209af124138fd8b99be1cfe47efceeb26d616f442fa306a1513191b58163a07c",
    "sensor-noise": "59af60d207c2c19c8e71dd6ef851c44128d6f93bbc087c65513093355e2751f0",
    "smooth-disturbance": "aad43c58afbab90f4a349682b664672a608c73def4e3e4f5d43337050441b8d4",
    "paper+jacobi": "30bec5883daab72ddcab34d60aa6464791acb69ebb3493e1da5a6d026e68890a",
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
