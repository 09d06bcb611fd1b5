"""python -m cosim verify: Theorem 1's conditions for a scenario (exit 0 holds, 1 fails, 2 bad input)."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cosim_support import ROOT, SCENARIOS, ensure_fmus


def verify(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cosim", "verify", *args], cwd=ROOT, capture_output=True, text=True)


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


def test_smooth_disturbance_satisfies_19_in_every_channel(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--out", str(tmp_path))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "verdict: every condition holds" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is True and report["failures"] == []
    assert report["epsilon"]["eps_norm"] == pytest.approx(0.2) and report["epsilon"]["eps_proof"] == pytest.approx(0.5)
    for check in report["beta"]:
        assert check["holds"] and check["margin"] == pytest.approx(check["beta"] - check["rhs"])
        assert 0 < check["rhs_norm"] < check["rhs"]      # the proof's eps (min b_i) is the stricter one
    assert [a["name"] for a in report["assumptions"]] == ["Assumption 1", "Assumption 3"]


def test_beta_too_small_fails_and_says_where(tmp_path: Path):
    out = verify(str(SCENARIOS / "beta-too-small.toml"), "--out", str(tmp_path))
    assert out.returncode == 1
    assert "(19) does not hold in z, phi, theta, psi" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is False and all(c["margin"] < 0 for c in report["beta"])


def test_gaussian_noise_has_no_bound_and_says_why(tmp_path: Path):
    out = verify(str(SCENARIOS / "paper.toml"), "--out", str(tmp_path))
    assert out.returncode == 1
    assert "no bound exists" in out.stdout and "not differentiable" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert all(b["zeta_Nd"] is None for b in report["bounds"])


def test_bad_input_exits_2(tmp_path: Path):
    out = verify(str(SCENARIOS / "paper.toml"), "--set", "plant.bx=1", "--out", str(tmp_path))
    assert out.returncode == 2 and "[plant] bx" in out.stderr
    assert not (tmp_path / "verify.json").exists()


def test_a_run_that_leaves_assumption_1_fails_the_verdict(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--set", "controller.k1=[1,30000,3,3]",
                 "--out", str(tmp_path))
    assert out.returncode == 1
    assert "Assumption 1: FAILS" in out.stdout and "simulation: Discard" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is False and report["simulation_status"] == "Discard"
    assert any("ended in Discard" in f for f in report["failures"])


@pytest.mark.parametrize("override,sentence", [
    ("plant.gust_step_amp[2]=1.0", "step gusts"),
    ("plant.gust_cos_amp[2]=1.0", "1-cos gusts"),
    ("plant.sigma_x[2]=0.001", "sensor noise"),
    ("controller.limit_u=true", "input limits"),
])
def test_additions_beyond_the_paper_are_outside_the_theorem(tmp_path: Path, override, sentence):
    args = ["--set", "simulation.stop_time=2.0", "--set", override]
    if "gust" in override:
        args += ["--set", "plant.gust_step_start[2]=1.0", "--set", "plant.gust_step_duration[2]=0.5",
                 "--set", "plant.gust_cos_start[2]=1.0", "--set", "plant.gust_cos_duration[2]=0.5"]
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), *args, "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    assert f"outside the theorem's model: {sentence}" in out.stdout
