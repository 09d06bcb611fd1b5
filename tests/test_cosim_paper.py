"""The paper's Section V, reproduced by the closed loop (SPEC section 3)."""
from __future__ import annotations

import numpy as np
import pytest

from cosim import compute_metrics
from cosim.master import Simulator
from cosim.metrics import errors, inputs

from cosim_support import ensure_fmus, scenario


@pytest.fixture(scope="module")
def sim():
    ensure_fmus()
    with Simulator() as s:
        yield s


@pytest.fixture(scope="module")
def paper(sim):
    return compute_metrics(sim.run(scenario("paper")))


@pytest.fixture(scope="module")
def noise_free(sim):
    return compute_metrics(sim.run(scenario("paper-noise-free")))


def test_initial_errors_are_the_papers(paper):
    e0 = [c.initial_error for c in paper.channels]
    assert e0 == pytest.approx([-6.0, 5.73, -11.6, -4.27], abs=0.011)


@pytest.mark.parametrize("which", ["paper", "noise_free"])
def test_errors_settle_into_5_percent_before_10_s_and_stay(which, request):
    m = request.getfixturevalue(which)
    assert m.status == "OK"
    for c in m.channels:
        assert c.settling_time_5pct is not None and c.settling_time_5pct < 10.0, c


def test_altitude_input_peaks_between_100_and_152_N(paper):
    z = paper.channels[0]
    assert 100.0 < z.peak_input < 152.0
    assert z.time_above_limit == 0.0


def test_torque_inputs_bounded_and_noise_makes_them_chatter(paper, noise_free):
    for noisy, clean in zip(paper.channels[1:], noise_free.channels[1:]):
        assert noisy.peak_input < 1.0 and clean.peak_input < 1.0
        assert noisy.input_variation_per_s > clean.input_variation_per_s, noisy.channel
        # the high-frequency part: several times larger with the noise (measured 4-6x)
        assert noisy.input_roughness_after > 3.0 * clean.input_roughness_after, noisy.channel


def test_noise_free_errors_after_20_s_below_a_thousandth_of_initial(noise_free):
    for c in noise_free.channels:
        assert c.max_error_after < 1e-3 * abs(c.initial_error), c


def test_same_scenario_twice_on_one_simulator_is_bit_identical(sim):
    a = sim.run(scenario("paper", "simulation.stop_time=2.0"))
    b = sim.run(scenario("paper", "simulation.stop_time=2.0"))
    assert np.array_equal(a.data, b.data)


def test_another_seed_other_noise_same_behaviour(sim):
    a = sim.run(scenario("paper", "simulation.stop_time=2.0"))
    b = sim.run(scenario("paper", "simulation.stop_time=2.0", "plant.seed=7"))
    assert not np.array_equal(a.column("plant.d[2]"), b.column("plant.d[2]"))
    spread = np.max(np.abs(errors(a) - errors(b)), axis=0)
    assert np.all(spread < 0.05 * np.abs(errors(a)[0])), spread


def test_convergence_halving_the_step_changes_settling_and_peaks_below_1_percent(sim):
    runs = [compute_metrics(sim.run(scenario("paper-noise-free", f"simulation.step={h}")))
            for h in (1e-3, 5e-4, 2.5e-4)]
    for coarse, fine in zip(runs, runs[1:]):
        for a, b in zip(coarse.channels, fine.channels):
            for key in ("settling_time_5pct", "settling_time_2pct", "peak_input"):
                x, y = getattr(a, key), getattr(b, key)
                assert abs(x - y) <= 0.01 * abs(y), (a.channel, key, x, y)


def test_couplings_differ_by_one_step_of_delay(sim):
    """Jacobi delays u by one step: the trajectories differ by O(h), first order in h."""
    diffs = []
    for h in (1e-3, 5e-4):
        gs = sim.run(scenario("paper-noise-free", f"simulation.step={h}", "simulation.stop_time=20.0"))
        ja = sim.run(scenario("paper-noise-free", f"simulation.step={h}", "simulation.stop_time=20.0",
                              "simulation.coupling=\"jacobi\""))
        assert gs.status == ja.status == "OK"
        assert not np.array_equal(gs.data, ja.data)
        d = np.max(np.abs(errors(gs) - errors(ja)), axis=0)
        diffs.append(d)
        # one step of delay in a loop whose errors start at 6 m and 12 deg: a few per mille
        assert np.all(d < 0.01 * np.abs(errors(gs)[0])), d
    ratio = diffs[1] / diffs[0]
    assert np.all((ratio > 0.4) & (ratio < 0.6)), ratio
