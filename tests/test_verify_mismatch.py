"""Theorem 1 under model mismatch (review finding 2): the input gain the RISE law sees is the plant's b
times g_o(x; plant's m, l, J) / g_o(x; controller's nominal), and verify decides (19) with it."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.theory import symbolic as sym
from cosim.theory import theorem
from cosim_support import ROOT, SCENARIOS, ensure_fmus

SMOOTH = str(SCENARIOS / "smooth-disturbance.toml")
PAPER_B = [0.8, 0.5, 0.7, 0.6]
B = {f"b[{i + 1}]": b for i, b in enumerate(PAPER_B)}
PLUS_30 = ["plant.m=8.8452", "plant.Jx=0.87984", "plant.Jy=0.87984", "plant.Jz=0.0143"]   # model-mismatch.toml's plant


def cosim(command: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cosim", command, *args], cwd=ROOT, capture_output=True, text=True)


def sets(overrides: list[str]) -> list[str]:
    return [a for o in overrides for a in ("--set", o)]


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


# ----------------------------------------------------------------- the symbolic input gain

def test_the_input_gain_is_the_uncancelled_ratio_at_any_state_of_assumption_1():
    """input_gain (s(x) cancelled) against diag(g(x; p, b) g_o(x; p_o)^-1) at random states, parameters and
    both readings of the yaw entry, each side its own; with p = p_o it is b, bit for bit."""
    rng = np.random.default_rng(2)
    for _ in range(200):
        p, p_o = (sym.physical_vector({"m": rng.uniform(1, 20), "l": rng.uniform(0.1, 1), "Jx": rng.uniform(0.01, 1),
                                       "Jy": rng.uniform(0.01, 1), "Jz": rng.uniform(0.005, 1),
                                       "yaw_uses_l": float(rng.integers(0, 2))}) for _ in range(2))
        b = rng.uniform(0.1, 1.5, 4)
        x = np.array([rng.uniform(-10, 10), *rng.uniform(-0.49 * math.pi, 0.49 * math.pi, 2), rng.uniform(-4, 4)])
        delta_g, ratio = (np.asarray(a).ravel() for a in sym.input_gain(p, p_o, b))
        np.testing.assert_allclose(delta_g, np.asarray(sym.input_gain_at(x, p, p_o, b)).ravel(), rtol=1e-12)
        np.testing.assert_allclose(delta_g, b * ratio, rtol=1e-15)
        same, one = (np.asarray(a).ravel() for a in sym.input_gain(p, p, b))
        assert same.tolist() == b.tolist() and one.tolist() == [1.0] * 4


def test_a_matched_loop_keeps_the_plants_b_and_a_mismatched_one_scales_it():
    matched = theorem.epsilon_of_loop(B, {})
    assert matched.b == tuple(PAPER_B) == matched.b_plant and matched.gain_ratio == (1.0,) * 4 and not matched.mismatch
    assert matched.to_dict() == {**theorem.epsilon_from_b(PAPER_B).to_dict(), "b_plant": matched.b, "gain_ratio": (1.0,) * 4}
    yaw = theorem.epsilon_of_loop({**B, "Jz": 0.05}, {})
    assert yaw.mismatch and yaw.b_plant == tuple(PAPER_B)
    assert yaw.gain_ratio[:3] == (1.0, 1.0, 1.0) and yaw.gain_ratio[3] == pytest.approx(0.011 / 0.05, rel=1e-15)
    assert yaw.b[3] == pytest.approx(0.6 * 0.22, rel=1e-15) and yaw.eps_proof == pytest.approx(1 - 0.132)
    # the controller's nominal values are its own: a controller that knows the plant's Jz has no mismatch
    assert theorem.epsilon_of_loop({**B, "Jz": 0.05}, {"Jz": 0.05}).b == tuple(PAPER_B)
    # m divides the altitude entry, l multiplies the attitude ones, and yaw's arm follows each side's yaw_uses_l
    other = theorem.epsilon_of_loop({"m": 13.0, "l": 0.5, "yaw_uses_l": False}, {})
    assert other.gain_ratio == pytest.approx((6.804 / 13, 0.5 / 0.6768, 0.5 / 0.6768, 1 / 0.6768), rel=1e-15)


def test_a_rise_controller_without_its_nominal_airframe_is_not_the_theorems():
    """No default of RiseController's may stand in for the m, l, J its g_o inverts."""
    names = [n for n in theorem.NEEDS["controller"] if n not in ("m", "Jz")]
    assert theorem.undeclared("controller", names) == ["m", "Jz"]


# ----------------------------------------------------------------- verify on the review's cases

@pytest.mark.parametrize("overrides,b_psi,rhs_psi", [
    (["plant.Jz=0.05"], 0.132, 2.727),
    (["plant.m=13", "plant.Jx=0.5", "plant.Jy=0.5", "plant.Jz=0.5"], 0.0132, 27.27),
])
def test_the_reviews_mismatch_is_not_certified(tmp_path: Path, overrides, b_psi, rhs_psi):
    """Before: b = 0.8, 0.5, 0.7, 0.6, "every checked condition holds", exit 0, while the run's yaw error
    is 35.41 deg (2661 deg for the second). Now Delta_g's psi entry is 0.6 Jz_nominal / Jz and (19) fails."""
    out = cosim("verify", SMOOTH, *sets(overrides), "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    # and psi's loop gain (k1 + 1) b_psi is below alpha1 (z's too in the second case: b_z = 0.8 x 6.804 / 13)
    assert "verdict: FAILS: (19) (per-channel) does not hold in psi. k1 large enough: " in out.stdout
    assert f"psi: b_i (k1_i + 1) = {4 * b_psi:.4g} < alpha1_i = 1" in out.stdout
    assert "(model mismatch): z 0.8 x " in out.stdout
    if b_psi == 0.132:
        assert "  b = 0.8, 0.5, 0.7, 0.132\n" in out.stdout and "psi 0.6 x 0.22 = 0.132" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    eps = report["epsilon"]
    assert eps["b_plant"] == PAPER_B and eps["b"][3] == pytest.approx(b_psi, rel=1e-12)
    assert eps["b"] == pytest.approx([b * r for b, r in zip(PAPER_B, eps["gain_ratio"])], rel=1e-15)
    psi = report["beta"][3]
    assert psi["lower_gain"] == eps["b"][3] and not psi["holds"] and round(psi["rhs"], 2) == round(rhs_psi, 2)
    bound = report["bounds"][3]
    assert psi["rhs"] == pytest.approx((bound["zeta_Nd"]["upper"] + bound["zeta_Nd_dot"]["upper"]) / b_psi, rel=1e-12)
    assert report["holds"] is False and report["outside_the_model"] == []


def test_the_reviews_first_case_does_not_converge(tmp_path: Path):
    """What the verdict no longer hides: with Jz = 0.05 the yaw error over the last 25 % is tens of degrees."""
    out = cosim("run", SMOOTH, "--set", "plant.Jz=0.05", "--out", str(tmp_path), "--quiet", "--no-plots")
    assert out.returncode == 0, out.stdout + out.stderr
    psi = json.loads((tmp_path / "metrics.json").read_text())["channels"][3]
    assert psi["max_error_final"] > 10.0          # deg; 35.41 measured, against 0.007 without mismatch


def test_the_model_mismatch_scenario_fails_on_its_noise_with_the_scaled_b(tmp_path: Path):
    out = cosim("verify", str(SCENARIOS / "model-mismatch.toml"), "--set", "simulation.stop_time=2", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["epsilon"]["b"] == pytest.approx([1 / 1.3] * 4, rel=1e-12) and report["epsilon"]["b_plant"] == [1.0] * 4
    assert [c["status"] for c in report["conditions"] if c["name"] in ("Assumption 2", "Assumption 4")] == ["fails", "holds"]


def test_a_small_effective_yaw_gain_fails_the_necessary_condition_on_k1(tmp_path: Path):
    """README: with Jz = 0.05 and beta_psi = 3, (19) holds, yet yaw does not converge, as for the matched plant
    with b_psi = 0.132: (k1 + 1) b_psi = 0.528 < alpha1 = 1 fails k1's necessary condition (cosim.theory.k1;
    psi's f is 0 since Jx = Jy), exit 1 (verify exited 0 here while k1 was only 'not checked')."""
    out = cosim("verify", SMOOTH, "--set", "plant.Jz=0.05", "--set", "controller.beta[4]=3", "--out", str(tmp_path / "v"))
    assert out.returncode == 1, out.stdout + out.stderr
    assert "k1 large enough   FAILS: psi: b_i (k1_i + 1) = 0.528 < alpha1_i = 1: " in out.stdout
    report = json.loads((tmp_path / "v" / "verify.json").read_text())
    assert all(c["holds"] for c in report["beta"])                   # (19) holds: k1 alone fails
    assert [f.partition(": ")[0] for f in report["failures"]] == ["k1 large enough"]
    for overrides in (["plant.Jz=0.05"], ["plant.b[4]=0.132"]):
        run = cosim("run", SMOOTH, *sets(overrides + ["controller.beta[4]=3"]), "--out", str(tmp_path / "r"),
                    "--quiet", "--no-plots")
        assert run.returncode == 0, run.stdout + run.stderr
        psi = json.loads((tmp_path / "r" / "metrics.json").read_text())["channels"][3]
        assert psi["max_error_final"] > 10.0, overrides      # deg: 86.7 measured for both


@pytest.mark.parametrize("overrides", [
    PLUS_30,                                                                     # eps 0.615, phi's margin 0.088
    ["plant.Jz=0.05", "controller.beta[4]=3", "controller.k1[4]=20"],           # psi: rhs 2.727 < beta 3
    ["plant.Jz=0.05", "controller.Jz=0.05"],                                     # the controller knows Jz
], ids=["plus-30-percent", "yaw-gains-raised", "nominal-follows"])
def test_a_mismatch_the_theorem_covers_is_certified_and_the_run_converges(tmp_path: Path, overrides):
    out = cosim("verify", SMOOTH, *sets(overrides), "--out", str(tmp_path / "v"))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "verdict: every checked condition holds, with (19) read per-channel" in out.stdout
    report = json.loads((tmp_path / "v" / "verify.json").read_text())
    assert all(c["holds"] for c in report["beta"])
    if overrides == PLUS_30:
        assert round(report["beta"][1]["margin"], 3) == 0.088
    if "controller.Jz=0.05" in overrides:
        assert report["epsilon"]["gain_ratio"] == [1.0] * 4 and "model mismatch" not in out.stdout
    else:
        assert report["epsilon"]["b"] != report["epsilon"]["b_plant"] and "(model mismatch)" in out.stdout
    run = cosim("run", SMOOTH, *sets(overrides), "--out", str(tmp_path / "r"), "--quiet", "--no-plots")
    assert run.returncode == 0, run.stdout + run.stderr
    for channel in json.loads((tmp_path / "r" / "metrics.json").read_text())["channels"]:
        assert channel["max_error_final"] < channel["band"] / 15, channel  # band 0.05 m, 0.5 deg; last 25 %
