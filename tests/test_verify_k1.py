"""k1 large enough: the necessary condition b_i (k1_i + 1) >= alpha1_i in a channel whose f_i is constant
(README, "k1 large enough: a necessary condition"; cosim.theory.k1). A case where it must fail, one where
it must hold, each with its run; and the Chetaev bound of the derivation at sampled states, against the
channel's right-hand side written from the paper's closed loop (17)."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.theory import k1
from cosim_support import ROOT, SCENARIOS, ensure_fmus

NOISE_FREE = str(SCENARIOS / "paper-noise-free.toml")
LONG = ["simulation.stop_time=120", "metrics.after=60"]     # the last 25 %: t >= 90 s


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


def cosim(command: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cosim", command, *args], cwd=ROOT, capture_output=True, text=True)


def sets(overrides: list[str]) -> list[str]:
    return [a for o in overrides for a in ("--set", o)]


def verify_and_run(tmp_path: Path, b_z: float) -> tuple[subprocess.CompletedProcess, dict, dict]:
    """verify and a 120 s run of paper-noise-free with the plant's b_z (Nd_z = 0 there: no disturbance, a ramp)."""
    overrides = [f"plant.b[1]={b_z}"]
    out = cosim("verify", NOISE_FREE, *sets(overrides), "--out", str(tmp_path / "v"))
    run = cosim("run", NOISE_FREE, *sets(overrides + LONG), "--out", str(tmp_path / "r"), "--quiet", "--no-plots")
    assert run.returncode == 0, run.stdout + run.stderr
    z = json.loads((tmp_path / "r" / "metrics.json").read_text())["channels"][0]
    return out, json.loads((tmp_path / "v" / "verify.json").read_text()), z


def test_below_alpha1_k1_fails_and_the_altitude_does_not_converge(tmp_path: Path):
    """b_z = 0.45: kappa = 0.45 (1 + 1) = 0.9 < alpha1 = 1, while the linear part alone is stable (kappa > 1/2):
    the sgn term's oscillation grows from e = 0 instead, and the run ends on a 31 mm cycle."""
    out, report, z = verify_and_run(tmp_path, 0.45)
    assert out.returncode == 1, out.stdout + out.stderr
    assert "k1 large enough   FAILS: z: b_i (k1_i + 1) = 0.9 < alpha1_i = 1: " in out.stdout
    [cond] = [c for c in report["conditions"] if c["name"] == "k1 large enough"]
    assert cond["status"] == "fails" and cond["decides"] and "k1 large enough" not in report["not_checked"]
    assert [(c["channel"], c["linear"], c["holds"]) for c in report["k1"]] == [
        ("z", True, False), ("phi", False, None), ("theta", False, None), ("psi", True, True)]
    assert [f.partition(": ")[0] for f in report["failures"]] == ["k1 large enough"]   # the rest holds
    assert z["max_error_final"] > 0.02                       # m: 0.031 measured, from -6 m


def test_above_alpha1_the_condition_holds_and_k1_stays_not_checked(tmp_path: Path):
    """b_z = 0.55: kappa = 1.1 >= 1: necessary only, so k1 is still not checked (and named where it held);
    the run converges to the 1 ms sampling's floor."""
    out, report, z = verify_and_run(tmp_path, 0.55)
    assert out.returncode == 0, out.stdout + out.stderr
    assert ("k1 large enough   not checked: the necessary condition b_i (k1_i + 1) >= alpha1_i holds in "
            "z (1.1 >= 1), psi (2.4 >= 1), the channels whose f_i is constant; it is not sufficient; ") in out.stdout
    assert report["not_checked"] == ["k1 large enough", "w(0) in S"]
    assert z["max_error_final"] < 0.002                      # m: 0.0010 measured


def test_the_constant_f_channels_follow_the_plants_inertias():
    """f_z = -g_grav always; f_psi = (Jx - Jy)/Jz thetadot phidot, constant when Jx = Jy (the paper's)."""
    assert k1.constant_f({}) == [True, False, False, True]
    assert k1.constant_f({"Jy": 0.7}) == [True, False, False, False]
    assert k1.constant_f({"Jy": 0.011, "Jx": 0.6768, "Jz": 0.011}) == [True, True, False, False]


def test_the_chetaev_function_grows_near_the_origin():
    """The derivation's bound W' >= (a/4) p^2 + (a c/4)|q| + (sigma alpha1/2) y^2 in the ball of radius r0,
    with the right-hand side of the channel written from (17) (not from the reduced form), at sampled states."""
    rng = np.random.default_rng(7)
    for alpha1, alpha2, kappa, c in ((1.0, 1.0, 0.9, 0.45), (1.0, 1.0, 0.6, 0.3), (2.0, 0.7, 1.3, 2.0)):
        a, k, m = alpha1 - kappa, kappa * alpha2 + alpha1 ** 2, alpha1 ** 3
        sigma = 2 * m ** 2 / (a * alpha1)
        r0 = a * c / (4 * (k + a ** 2 / 2 + a * k / 2 + a * m / 2 + sigma))
        y, q, p = rng.uniform(-r0, r0, (3, 100_000))
        # (17) with Nd = 0 and f_i constant: r' = N-tilde - c sgn(q) - kappa r - e2, N-tilde = alpha1 e1'' + alpha2 e2' + e2
        e1dot = q - alpha1 * y
        e1ddot = p - alpha1 * e1dot
        r = p + alpha2 * q
        rdot = (alpha1 * e1ddot + alpha2 * p + q) - c * np.sign(q) - kappa * r - q
        pdot = rdot - alpha2 * p                                   # r = e2' + alpha2 e2
        wdot = p * pdot + c * np.sign(q) * p - (a / 2) * (p * p + q * pdot) - sigma * y * e1dot
        bound = (a / 4) * p ** 2 + (a * c / 4) * np.abs(q) + (sigma * alpha1 / 2) * y ** 2
        assert np.all(wdot >= bound * (1 - 1e-9)) and np.all(bound > 0)
