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
from cosim.theory import symbolic as sym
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
    assert ("k1 large enough   FAILS: z: b_i (k1_i + 1) = 0.9 < alpha1_i = 1: k1_i = 1 is below what the proof "
            "admits (at least alpha1_i / b_i - 1 = 1.222; ") in out.stdout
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
    assert ("the necessary condition b_i (k1_i + 1) >= alpha1_i holds in z (1.1 >= 1), psi (2.4 >= 1); "
            "(32) is sufficient only") in out.stdout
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


def verify(tmp_path: Path, scenario: str, overrides: list[str]) -> tuple[subprocess.CompletedProcess, dict]:
    out = cosim("verify", scenario, *sets(overrides), "--out", str(tmp_path / "v"))
    return out, json.loads((tmp_path / "v" / "verify.json").read_text())


def k1_condition(report: dict) -> dict:
    [cond] = [c for c in report["conditions"] if c["name"] == "k1 large enough"]
    return cond


@pytest.mark.parametrize("gain, channel, value", [("alpha1", "z", 0.4), ("alpha2", "phi", 0.3)])
def test_alpha_at_most_one_half_leaves_no_k1_in_the_proof(tmp_path: Path, gain: str, channel: str, value: float):
    """lambda0 = min(alpha1 - 1/2, alpha2 - 1/2, eps0) <= 0: (32) is negative for no k1 (the reviewer's case)."""
    index = sym.CHANNELS.index(channel) + 1
    out, report = verify(tmp_path, NOISE_FREE, [f"controller.{gain}[{index}]={value}"])
    assert out.returncode == 1, out.stdout + out.stderr
    assert (f"k1 large enough   FAILS: lambda0 = min(alpha1_i - 1/2, alpha2_i - 1/2, eps0_i) <= 0 in {channel} "
            f"({value - 0.5:.4g}: {gain}_i = {value:g}), so (32) V' <= -(lambda0 - rho^2/(4 eps0 k1)) |z|^2 is "
            f"negative for no k1") in out.stdout
    assert k1_condition(report)["status"] == "fails"
    assert [c["lambda0"] <= 0 for c in report["k1"]] == [c == channel for c in sym.CHANNELS]


def test_the_papers_gains_have_lambda0_one_half_and_the_explicit_thresholds(tmp_path: Path):
    """alpha1 = alpha2 = 1: lambda0 = 1/2 > 0 in every channel; where f_i is constant rho = 3 and (32) needs
    k1 > 9 / (4 b_i / 2): 5.625 in z (b 0.8), 7.5 in psi (b 0.6); k1 = 1 and 3 miss them: not established,
    which is not a failure (sufficient only): exit 0 as before."""
    out, report = verify(tmp_path, NOISE_FREE, [])
    assert out.returncode == 0, out.stdout + out.stderr
    k1 = {c["channel"]: c for c in report["k1"]}
    assert [k1[c]["lambda0"] for c in sym.CHANNELS] == [0.5] * 4
    assert (k1["z"]["rho"], k1["z"]["threshold"], k1["z"]["sufficient"]) == (3.0, 5.625, False)
    assert (k1["psi"]["rho"], k1["psi"]["threshold"], k1["psi"]["sufficient"]) == (3.0, 7.5, False)
    assert k1["phi"]["threshold"] is None and k1["theta"]["threshold"] is None
    assert ("z: (32) needs k1 > rho^2/(4 eps0 lambda0) = 5.625 (rho 3, eps0 = b_i 0.8, lambda0 0.5), k1 = 1: "
            "not established") in out.stdout
    assert k1_condition(report)["status"] == "not checked" and "verdict: every checked condition holds" in out.stdout


def test_k1_above_every_threshold_holds_where_every_f_is_constant(tmp_path: Path):
    """Jx = Jy = Jz (plant and controller alike: no mismatch): every f_i constant, rho = 3 everywhere; k1 = 12
    exceeds every 9 / (2 b_i), the largest 9 in phi (b 0.5), so (32) holds in every channel."""
    inertia = [f"{role}.{j}=0.6768" for role in ("plant", "controller") for j in ("Jx", "Jy", "Jz")]
    inertia.append("controller.k1=[12,12,12,12]")
    out, report = verify(tmp_path, NOISE_FREE, inertia)
    assert k1_condition(report)["status"] == "holds", out.stdout
    assert [c["threshold"] for c in report["k1"]] == pytest.approx([5.625, 9.0, 9.0 / 1.4, 7.5], rel=1e-12)
    # the thresholds are the per-channel proof's (eps0_i = b_i): with (19) read Euclidean they establish nothing
    euclid = cosim("verify", NOISE_FREE, *sets(inertia), "--norm", "euclidean", "--out", str(tmp_path / "e"))
    status = k1_condition(json.loads((tmp_path / "e" / "verify.json").read_text()))["status"]
    assert status == "not checked", euclid.stdout


def test_rho_bounds_the_casadi_n_tilde_where_f_is_constant():
    """|N-tilde_z| of (14), from CasADi, against rho |(e1, e2, r)| at random states: equal along the
    coefficient vector, never above; the closed form rho = 3 for alpha1 = alpha2 = 1."""
    rng = np.random.default_rng(3)
    for alpha1, alpha2 in ((1.0, 1.0), (0.7, 2.0), (3.0, 0.6)):
        gains = sym.gains_vector({**{f"alpha1[{i}]": alpha1 for i in range(1, 5)},
                                  **{f"alpha2[{i}]": alpha2 for i in range(1, 5)}})
        p, ref = sym.physical_vector({}), sym.reference_vector({})
        rho = k1._rho(alpha1, alpha2)
        for _ in range(200):
            t, x, xdot, xddot = rng.uniform(0, 40), rng.normal(size=4), rng.normal(size=4), rng.normal(size=4)
            n = float(np.asarray(sym.N_tilde(t, x, xdot, xddot, p, ref, gains))[0, 0])
            e1, e2, r = (float(np.asarray(v)[0, 0]) for v in sym.errors(t, x, xdot, xddot, ref, gains))
            assert abs(n) <= rho * np.linalg.norm([e1, e2, r]) * (1 + 1e-9) + 1e-12
            exact = (alpha1 + alpha2) * r + (1 - alpha1 ** 2 - alpha1 * alpha2 - alpha2 ** 2) * e2 + alpha1 ** 3 * e1
            assert n == pytest.approx(exact, rel=1e-9, abs=1e-9)
    assert k1._rho(1.0, 1.0) == 3.0


YAW = str(SCENARIOS / "smooth-disturbance.toml")
YAW_CASE = ["plant.Jz=0.05", "controller.beta[4]=3"]


def test_a_jy_1e8_away_from_jx_does_not_read_as_all_clear(tmp_path: Path):
    """The reviewer's case: Jy = Jx + 1e-8 makes f_psi vary (c = -2e-7) under the paper's sinusoidal roll and
    pitch, outside the derivation: not a failure, but named as a doubt, never 'every checked condition holds'."""
    out, report = verify(tmp_path, YAW, YAW_CASE + ["plant.Jy=0.67680001"])
    assert out.returncode == 0, out.stdout + out.stderr
    assert "every checked condition holds" not in out.stdout
    assert ("but the verdict is not robust: k1 large enough: psi: b_i (k1_i + 1) = 0.528 < alpha1_i = 1 "
            "(k1_i needs 6.576 where f_i is constant), not proven here: f_psi = c (phidot thetadot) varies, "
            "c = (Jx - Jy)/Jz = -2e-07") in out.stdout
    cond = k1_condition(report)
    assert cond["status"] == "not checked" and cond["doubt"].startswith("psi: b_i (k1_i + 1) = 0.528")
    psi = report["k1"][3]
    assert (psi["linear"], psi["applies"], psi["holds"]) == (False, False, None)


def test_at_a_roll_and_pitch_set_point_the_condition_applies_though_f_psi_varies(tmp_path: Path):
    """phi_d, theta_d constant: tracking them exactly is invariant, f_psi(x) = f_psi(x_d) there, so the
    Chetaev argument covers psi with Jx != Jy: k1 fails, and the run's yaw error does not converge."""
    overrides = YAW_CASE + ["plant.Jy=0.67680001", "controller.ref_amp[2]=0", "controller.ref_amp[3]=0"]
    out, report = verify(tmp_path, YAW, overrides)
    assert out.returncode == 1, out.stdout + out.stderr
    assert "k1 large enough   FAILS: psi: b_i (k1_i + 1) = 0.528 < alpha1_i = 1: " in out.stdout
    psi = report["k1"][3]
    assert (psi["linear"], psi["applies"], psi["holds"]) == (False, True, False)
    run = cosim("run", YAW, *sets(overrides + ["simulation.stop_time=40"]), "--out", str(tmp_path / "r"),
                "--quiet", "--no-plots")
    assert run.returncode == 0, run.stdout + run.stderr
    yaw = json.loads((tmp_path / "r" / "metrics.json").read_text())["channels"][3]
    assert yaw["max_error_final"] > 0.1                # rad: it does not converge
