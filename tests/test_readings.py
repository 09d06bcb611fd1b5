"""The figures of the README's "Readings of the paper" (tools/readings.py prints them): u(0) and the
altitude peak, the torques against Fig. 2 with the seed's inertia and with Jx = Jy = 0.06768, and
which metrics of the noisy run converge as the controller's step shrinks."""
from __future__ import annotations

import importlib.util

import pytest

from cosim.master import Simulator

from cosim_support import ROOT, ensure_fmus

_spec = importlib.util.spec_from_file_location("readings", ROOT / "tools" / "readings.py")
readings = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(readings)


@pytest.fixture(scope="module")
def sim():
    ensure_fmus()
    with Simulator() as s:
        yield s


def test_initial_input_moves_the_altitude_peak(sim: Simulator) -> None:
    peaks = list(readings.initial_input_peaks(sim).values())
    assert [round(p, 1) for p in peaks] == [139.7, 131.5, 115.9]


def test_inertia_0_06768_shrinks_the_torques_tenfold_and_keeps_the_errors(sim: Simulator) -> None:
    seed = readings.torque_figures(sim, readings.PAPER)
    tenth = readings.torque_figures(sim, readings.INERTIA)
    assert round(seed["peak |u_phi|"], 2) == 0.27 and round(seed["peak |u_theta|"], 2) == 0.48
    assert 0.16 <= seed["|u_phi| after 3 s"] <= 0.18 and 0.17 <= seed["|u_theta| after 3 s"] <= 0.18
    # Fig. 2's ticks span -0.01..0.04 N (u_phi) and -0.02..0.03 N (u_theta)
    assert round(tenth["peak |u_phi|"], 3) == 0.027 and round(tenth["peak |u_theta|"], 3) == 0.047
    for ch in ("z", "phi", "theta", "psi"):
        assert abs(tenth[f"settle 5 % {ch}"] - seed[f"settle 5 % {ch}"]) <= 0.01


def test_noisy_metrics_that_converge_in_the_step_and_those_that_do_not(sim: Simulator) -> None:
    noisy = readings.step_convergence(sim, [1e-3, 5e-4, 1.25e-4])
    free = readings.step_convergence(sim, [1e-3, 5e-4], ["plant.sigma_d=[0,0,0,0]"])
    h, half, eighth = noisy
    for ch in ("z", "phi", "theta", "psi"):       # stable: 5 % settling times and input peaks, to 1 %
        assert abs(half[f"{ch}.settle5"] - h[f"{ch}.settle5"]) <= 0.01 * h[f"{ch}.settle5"]
        assert abs(half[f"{ch}.peak_u"] - h[f"{ch}.peak_u"]) <= 0.01 * h[f"{ch}.peak_u"]
    # not stable: the error after 20 s moves by its own size (z 4.4 -> 2.5 mm, psi 0.051 -> 0.062 deg)
    assert half["z.max_after"] < 0.6 * h["z.max_after"] and half["psi.max_after"] > 1.2 * h["psi.max_after"]
    assert eighth["psi.max_after"] > 2 * h["psi.max_after"]
    assert h["psi.settle2"] < 4.2 and eighth["psi.settle2"] > 31    # the 2 % settling time of yaw jumps
    # without noise the same metric converges: halving the step more than halves the error after 20 s
    for ch in ("z", "phi", "theta", "psi"):
        assert free[1][f"{ch}.max_after"] <= 0.51 * free[0][f"{ch}.max_after"]
