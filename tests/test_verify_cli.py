"""python -m cosim verify: Theorem 1's conditions for a scenario (exit 0 holds, 1 fails, 2 bad input)."""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import build
from cosim.master import Simulator
from cosim.run import load_scenario
from cosim.system import System, paper_system
from cosim.theory import disturbance, loop, verify as verify_module
from cosim_support import ROOT, SCENARIOS, ensure_fmus


def verify(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cosim", "verify", *args], cwd=ROOT, capture_output=True, text=True)


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


def test_smooth_disturbance_satisfies_19_in_every_channel(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--out", str(tmp_path))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "verdict: every checked condition holds, with (19) read per-channel" in out.stdout
    assert "Euclidean as written: fails, rhs 1.353 vs beta 1" in out.stdout
    assert "Exit status 0 reflects the checked conditions only." in out.stdout
    assert ("  plant: QuadrotorPlant {" in out.stdout and "(QuadrotorPlant.fmu); the bounds are those of its "
            "equations (cosim/theory/symbolic.py), wired as the paper's loop" in out.stdout)
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is True and report["failures"] == [] and report["reading"] == "per-channel"
    assert report["epsilon"]["eps_norm"] == pytest.approx(0.2) and report["epsilon"]["eps_proof"] == pytest.approx(0.5)
    for check in report["beta"]:
        assert check["holds"] and check["margin"] == pytest.approx(check["beta"] - check["rhs"])
        assert check["rhs_sampled"] <= check["rhs"]                 # the verdict uses the upper bound
        assert check["rhs"] <= check["rhs_eps"]                      # b_i >= min b_i: per b_i is the tightest
    assert [a["name"] for a in report["assumptions"]] == ["Assumption 1", "Assumption 3"]


def test_both_readings_give_the_reviews_figures(tmp_path: Path):
    """Per channel with each b_i: rhs 0.45, 0.70, 0.51, 0.60 (holds); Euclidean, as written:
    zeta_Nd >= 0.2226, zeta_Nddot >= 0.4541, rhs 1.35 > beta = 1 (fails); to the review's 4 digits."""
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--norm", "euclidean", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    assert "verdict: FAILS: (19) (euclidean) does not hold in |.|_2 [per channel: holds]" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["reading"] == "euclidean" and report["holds"] is False
    assert [round(c["rhs"], 2) for c in report["beta"]] == [0.45, 0.70, 0.51, 0.60]
    assert [round(c["rhs_eps"], 2) for c in report["beta"]] == [0.73, 0.70, 0.72, 0.72]   # one eps for all
    euclid = report["euclidean_bound"]
    # the review sampled 0.22257 over a longer time; the window [0, 125.7 s] holds 0.22254
    assert euclid["zeta_Nd"]["lower"] == pytest.approx(0.2226, abs=1e-4) == euclid["zeta_Nd"]["upper"]
    assert euclid["zeta_Nd_dot"]["lower"] == pytest.approx(0.4541, abs=1e-4) == euclid["zeta_Nd_dot"]["upper"]
    for sup in (euclid["zeta_Nd"], euclid["zeta_Nd_dot"]):
        assert 0 <= sup["upper"] - sup["lower"] <= 1e-6 * sup["upper"]
    assert round(report["euclidean"]["rhs"], 2) == 1.35 and report["euclidean"]["holds"] is False
    assert any(f.startswith("(19) euclidean") for f in report["failures"])


def test_verdict_lists_what_it_did_not_check(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--out", str(tmp_path))
    assert "not checked: k1 large enough, w(0) in S" in out.stdout
    assert "Assumption 3      holds on [0, T] only; fails as t -> infinity" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    status = {c["name"]: c["status"] for c in report["conditions"]}
    assert status["k1 large enough"] == status["w(0) in S"] == "not checked"
    assert status["Assumption 3"] == "holds on [0, T] only; fails as t -> infinity"
    assert report["not_checked"] == ["k1 large enough", "w(0) in S"]
    # without the ramp in z the reference is bounded for all t, and Assumption 3 simply holds
    flat = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--set", "controller.ref_rate[1]=0",
                  "--out", str(tmp_path / "flat"))
    assert flat.returncode == 0 and "Assumption 3      holds: zeta_4" in flat.stdout
    assert "holds on [0, 40 s] only" not in flat.stdout


def test_beta_sweep_finds_the_smallest_converging_beta(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--beta-sweep", "--beta-values", "0.1,0.2,0.25,0.5,1",
                 "--out", str(tmp_path))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "smallest converging beta: beta = 0.25; (19) asks beta > 0.7017 per channel" in out.stdout
    sweep = json.loads((tmp_path / "beta_sweep.json").read_text())
    assert [p["beta"] for p in sweep["points"]] == [0.1, 0.2, 0.25, 0.5, 1.0]
    assert [all(p["converged"]) for p in sweep["points"]] == [False, False, True, True, True]
    assert sweep["smallest"] == 0.25 < sweep["bound_channel"] < 1 < sweep["bound_euclidean"]
    # beta = 0.2 leaves a persistent altitude error more than 40x the converged one
    assert sweep["points"][1]["rms_after"][0] > 40 * sweep["points"][-1]["rms_after"][0]


@pytest.mark.parametrize("values", ["0.1,x", "-1", ","])
def test_bad_beta_values_exit_2_before_anything_runs(tmp_path: Path, values):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--beta-sweep", "--beta-values", values,
                 "--out", str(tmp_path))
    assert out.returncode == 2 and f"--beta-values {values}" in out.stderr
    assert not (tmp_path / "verify.json").exists()


def test_beta_too_small_fails_and_says_where(tmp_path: Path):
    out = verify(str(SCENARIOS / "beta-too-small.toml"), "--out", str(tmp_path))
    assert out.returncode == 1
    assert "(19) (per-channel) does not hold in z, phi, theta, psi" in out.stdout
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
    lines = out.stdout.splitlines()
    assert any(line.split()[:3] == ["Assumption", "1", "FAILS:"] for line in lines)
    assert any(line.split()[:2] == ["simulation", "Discard:"] for line in lines)
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is False and report["simulation_status"] == "Discard"
    assert any("ended in Discard" in f for f in report["failures"])


@pytest.mark.parametrize("override,sentence", [
    ("plant.sigma_x[2]=0.001", "sensor noise"),
    ("controller.limit_u=true", "input limits"),
])
def test_additions_beyond_the_paper_are_outside_the_theorem(tmp_path: Path, override, sentence):
    args = ["--set", "simulation.stop_time=2.0", "--set", override]
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), *args, "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    assert f"outside the theorem's model: {sentence}" in out.stdout


def _condition(stdout: str, name: str) -> str:
    """The table's line of one condition, without its indentation."""
    return next(line.strip() for line in stdout.splitlines() if line.split()[:len(name.split())] == name.split())


def test_a_step_gust_fails_assumption_2_in_the_table_and_in_verify_json(tmp_path: Path):
    """Review finding 19: the table said 'Assumption 2 holds: d is a sum of sinusoids' and, below it, that the
    step gust puts the run outside the model. Assumption 2 and the bounds read one list of d's terms now."""
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--set", "plant.gust_step_start[2]=20",
                 "--set", "plant.gust_step_duration[2]=1", "--set", "plant.gust_step_amp[2]=2", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    effect = "a step gust makes d(t) jump at its start and end, so its derivative is unbounded"
    assert _condition(out.stdout, "Assumption 2") == f"Assumption 2      FAILS: phi: {effect}"
    assert "sum of sinusoids" not in out.stdout and "outside the theorem's model" not in out.stdout
    assert f"verdict: FAILS: (19) (per-channel) does not hold in phi. Assumption 2: phi: {effect} [" in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    [a2] = [c for c in report["conditions"] if c["name"] == "Assumption 2"]
    assert a2["status"] == "fails" and a2["detail"] == f"phi: {effect}" and a2["decides"]
    assert f"Assumption 2: phi: {effect}" in report["failures"] and report["outside_the_model"] == []
    assert [(d["name"], d["channels"], d["assumption_2"]) for d in report["disturbance"]] == [("step gusts", ["phi"], False)]
    # the gust's channel has no bound (it does not exist); the others keep theirs, and (19) holds there
    assert [b["zeta_Nd"] is None for b in report["bounds"]] == [False, True, False, False]
    assert report["bounds"][1]["reason"].startswith(f"no bound exists: {effect}")
    assert [c["holds"] for c in report["beta"]] == [True, False, True, True]


def test_a_large_1_cos_gust_keeps_assumption_2_and_fails_19_in_its_channel(tmp_path: Path):
    """A 1-cos gust keeps d, d_dot, d_ddot bounded (Assumption 2 holds, and the table says why); zeta_Nd and
    zeta_Nddot add its sup |d_dot| = |A| pi / T, sup |d_ddot| = 2 pi^2 |A| / T^2. A = 1 over 0.5 s: 6.28 and
    79: (19) fails in theta, and soundly so: even the sampled rhs (a lower bound) is above beta."""
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--set", "simulation.stop_time=2",
                 "--set", "plant.gust_cos_start[3]=1", "--set", "plant.gust_cos_duration[3]=0.5",
                 "--set", "plant.gust_cos_amp[3]=1", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    assert _condition(out.stdout, "Assumption 2") == (
        "Assumption 2      holds: d is a sum of sinusoids plus 1-cos gusts in theta: bounded, with bounded "
        "derivatives; a 1-cos gust keeps d, d_dot and d_ddot bounded: only d_ddot jumps, at its start and end; "
        "zeta_Nd and zeta_Nddot add its sup |d_dot| = |A| pi / T and sup |d_ddot| = 2 pi^2 |A| / T^2")
    report = json.loads((tmp_path / "verify.json").read_text())
    assert [c["holds"] for c in report["beta"]] == [True, True, False, True]
    theta = report["beta"][2]
    assert theta["reason"] is None and theta["rhs_sampled"] > theta["beta"]
    plain = json.loads(_verify_json(tmp_path / "plain", "simulation.stop_time=2"))["bounds"][2]
    gusty = report["bounds"][2]
    assert gusty["zeta_Nd"]["upper"] == pytest.approx(plain["zeta_Nd"]["upper"] + np.pi / 0.5, rel=1e-14)
    assert gusty["zeta_Nd_dot"]["upper"] == pytest.approx(plain["zeta_Nd_dot"]["upper"] + 2 * np.pi ** 2 / 0.25,
                                                          rel=1e-14)
    assert gusty["zeta_Nd"]["lower"] <= gusty["zeta_Nd"]["upper"]


def _verify_json(out: Path, *overrides: str) -> str:
    sets = [a for o in overrides for a in ("--set", o)]
    done = verify(str(SCENARIOS / "smooth-disturbance.toml"), *sets, "--out", str(out))
    assert done.returncode == 0, done.stdout + done.stderr
    return (out / "verify.json").read_text()


def test_a_small_1_cos_gust_establishes_19_with_its_closed_form_bounds(tmp_path: Path):
    """The reviewer's case: amplitude 0.01 over 10 s in phi of paper-noise-free: sup |d_dot| = 0.00314,
    sup |d_ddot| = 0.00197, rhs (19) = 0.0113 < beta 1: (19) holds, exit 0 (it said FAILS before)."""
    out = verify(str(SCENARIOS / "paper-noise-free.toml"), "--set", "plant.gust_cos_amp[2]=0.01",
                 "--set", "plant.gust_cos_duration[2]=10", "--set", "plant.gust_cos_start[2]=5", "--out", str(tmp_path))
    assert out.returncode == 0, out.stdout + out.stderr
    report = json.loads((tmp_path / "verify.json").read_text())
    phi = report["beta"][1]
    assert phi["holds"] and 0.0110 < phi["rhs"] < 0.0116 and report["euclidean"]["holds"]
    assert report["bounds"][1]["zeta_Nd"]["upper"] > 0.01 * np.pi / 10


def test_a_step_gust_over_before_the_run_is_off(tmp_path: Path):
    """On over [-5 s, -4 s): the plant's stepGust is 0 for every t >= 0, so d is the sinusoids alone and
    Assumption 2 holds (it failed before)."""
    out = verify(str(SCENARIOS / "paper-noise-free.toml"), "--set", "plant.gust_step_amp[1]=1",
                 "--set", "plant.gust_step_duration[1]=1", "--set", "plant.gust_step_start[1]=-5", "--out", str(tmp_path))
    assert out.returncode == 0, out.stdout + out.stderr
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["disturbance"] == [] and report["bounds"][0]["zeta_Nd"] is not None
    assert disturbance.terms({"gust_step_amp[1]": 1, "gust_step_duration[1]": 1, "gust_step_start[1]": -5}, 0.0) == []
    assert [t.channels for t in disturbance.terms({"gust_step_amp[1]": 1, "gust_step_duration[1]": 1,
                                                   "gust_step_start[1]": -5}, -4.5)] == [("z",)]


def test_a_gust_is_on_for_verify_exactly_when_it_is_on_in_the_plant():
    """cosim.theory.disturbance reads a gust as the plant's model.c does: an amplitude over a positive duration.
    A step gust of zero duration leaves the plant's run bit for bit as it is, and verify sees no gust."""
    base = ["simulation.stop_time=1.5", "plant.gust_step_start[2]=0.5", "plant.gust_step_amp[2]=2"]
    with Simulator() as sim:
        runs = {d: sim.run(load_scenario(SCENARIOS / "smooth-disturbance.toml", base + [f"plant.gust_step_duration[2]={d}"]))
                for d in (0, 0.5)}
        plain = sim.run(load_scenario(SCENARIOS / "smooth-disturbance.toml", ["simulation.stop_time=1.5"]))
    assert np.array_equal(runs[0].data, plain.data) and not np.array_equal(runs[0.5].data, plain.data)
    assert disturbance.terms(runs[0].parameters["plant"]) == []
    assert [t.channels for t in disturbance.terms(runs[0.5].parameters["plant"])] == [("phi",)]


def test_beta_sweep_says_when_its_reference_is_below_19(tmp_path: Path):
    out = verify(str(SCENARIOS / "smooth-disturbance.toml"), "--set", "simulation.stop_time=25",
                 "--beta-values", "0.2,0.5", "--out", str(tmp_path))
    assert (tmp_path / "beta_sweep.json").exists()              # --beta-values implies the sweep
    assert "note: the reference c = 0.5 does not satisfy (19) per channel" in out.stdout


def _with_system(tmp_path: Path, components: str, rise_values: bool = True) -> Path:
    """smooth-disturbance.toml with a [system] table (the loop's wiring stays the paper's); without its
    [controller] table (RISE's beta) when rise_values is False."""
    path = tmp_path / "scenario.toml"
    text = (SCENARIOS / "smooth-disturbance.toml").read_text()
    path.write_text((text if rise_values else text.split("[controller]")[0]) + f"\n[system]\ncomponents = {components}\n")
    return path


@pytest.mark.parametrize("model,missing", [("PidController", "k1, alpha1, alpha2, beta"),
                                           ("SmcController", "k1, alpha2, beta")])
def test_a_controller_that_is_not_rise_is_outside_the_theorem_and_nothing_is_checked(tmp_path: Path, model, missing):
    """Review finding #3: no RISE default (beta = alpha2 = 1) may stand in for a gain the loop's controller
    lacks; the verdict is one sentence, exit 1, and verify.json holds no (19) figure at all."""
    out = verify(str(_with_system(tmp_path, f'{{ controller = "{model}" }}', False)), "--beta-sweep", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    sentence = (f"the controller is {model} ({model}.fmu), not the RISE law (16): it has no parameter {missing}, "
                f"so Theorem 1 and its conditions do not apply to this loop and none was checked.")
    assert f"verdict: outside the theorem's model: {sentence} Exit status 1." in out.stdout
    assert "(19)" not in out.stdout and "beta 1 >" not in out.stdout
    report = json.loads((tmp_path / "verify.json").read_text())
    assert report["holds"] is False and report["failures"] == [sentence]
    assert "beta" not in report and "conditions" not in report and report["simulation_status"] == "not run"
    assert not (tmp_path / "beta_sweep.json").exists()


def test_a_system_without_a_component_named_plant_is_outside_what_verify_checks(tmp_path: Path):
    """Instances named otherwise run and are measured (cosim.roles); verify reads the theorem's values by the
    names plant and controller, and says so (exit 1), where it used to fail with a KeyError (exit 3)."""
    path = tmp_path / "renamed.toml"
    path.write_text('[simulation]\nstop_time = 2.0\n[metrics]\nafter = 1.0\n[system]\ncomponents = { quad = '
                    '"QuadrotorPlant", ctrl = "RiseController" }\nconnections = ["quad.x -> ctrl.x", '
                    '"quad.xdot -> ctrl.xdot", "ctrl.u -> quad.u"]\nheld = ["ctrl.x_d_in", "ctrl.x_d_dot_in"]\n')
    out = verify(str(path), "--out", str(tmp_path / "v"))
    assert out.returncode == 1, out.stdout + out.stderr
    sentence = ("the system has no component named plant or controller (components: quad, ctrl): verify checks "
                "the instances named plant and controller, so none of Theorem 1's conditions was checked.")
    assert f"verdict: outside the theorem's model: {sentence} Exit status 1." in out.stdout
    assert json.loads((tmp_path / "v" / "verify.json").read_text())["failures"] == [sentence]


def test_own_copy_of_the_rise_controller_is_checked_with_its_own_values(tmp_path: Path):
    """A RISE controller at a path of the user's (README "Your own FMU in the loop": verify works the same
    way) declares the theorem's gains: the verdict is the shipped controller's."""
    own = tmp_path / "my" / "MyController.fmu"
    own.parent.mkdir()
    own.write_bytes((ROOT / "build" / "fmus" / "RiseController.fmu").read_bytes())
    out = verify(str(_with_system(tmp_path, '{ controller = "my/MyController.fmu" }')), "--out", str(tmp_path / "o"))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "verdict: every checked condition holds, with (19) read per-channel" in out.stdout
    assert "Euclidean as written: fails, rhs 1.353 vs beta 1" in out.stdout


SENSOR_DIR = ROOT / "tests" / "models" / "sensor"
PAPER_COMPONENTS = 'components = { plant = "QuadrotorPlant", controller = "RiseController" }\n'
PAPER_LOOP = (PAPER_COMPONENTS + 'connections = ["plant.x -> controller.x", "plant.xdot -> controller.xdot", "controller.u -> plant.u"]\n'
              'held = ["controller.x_d_in", "controller.x_d_dot_in"]\n')


@pytest.fixture(scope="module")
def sensor(tmp_path_factory) -> Path:
    """BiasSensor.fmu (tests/models/sensor), built by build.py's own function."""
    out = tmp_path_factory.mktemp("sensor")
    return build.build_fmu(SENSOR_DIR / "BiasSensor.xml", SENSOR_DIR, out / "fmus", out / "stage")


def _wired(tmp_path: Path, system: str, *extra: str) -> Path:
    """smooth-disturbance.toml (Theorem 1 holds on the paper's loop) with this [system] table."""
    path = tmp_path / "wired.toml"
    path.write_text((SCENARIOS / "smooth-disturbance.toml").read_text() + "\n[system]\n" + system + "\n".join(extra) + "\n")
    return path


def test_a_sensor_between_plant_and_controller_is_outside_the_theorem_and_nothing_is_certified(tmp_path, sensor):
    """Review finding 1: the README's own three-FMU system (a biased sensor, Assumption 2 holding) was
    certified, exit 0, while its run keeps a 0.5 m error; the controller does not measure the plant."""
    system = (f'components = {{ plant = "QuadrotorPlant", sensor = "{sensor.as_posix()}", controller = "RiseController" }}\n'
              'connections = ["plant.x -> sensor.x_in", "plant.xdot -> sensor.xdot_in", "sensor.x -> controller.x", '
              '"sensor.xdot -> controller.xdot", "controller.u -> plant.u"]\n'
              'held = ["controller.x_d_in", "controller.x_d_dot_in"]\n[sensor]\nbias = [0.5, 0.0, 0.0, 0.0]\n')
    out = verify(str(_wired(tmp_path, system)), "--out", str(tmp_path / "o"))
    assert out.returncode == 1, out.stdout + out.stderr
    sentence = ("controller.x is fed by sensor.x, not by the plant; controller.xdot is fed by sensor.xdot, not by "
                "the plant: Theorem 1's loop is plant.x -> controller.x, plant.xdot -> controller.xdot and "
                "controller.u -> plant.u, element for element, with the controller's other inputs (its reference) "
                "held, so its conditions do not apply to this loop and none was checked.")
    assert f"verdict: outside the theorem's model: {sentence} Exit status 1." in out.stdout
    report = json.loads((tmp_path / "o" / "verify.json").read_text())
    assert report["holds"] is False and report["failures"] == [sentence] and report["simulation_status"] == "not run"
    assert "beta" not in report


@pytest.mark.parametrize("connections,fault", [
    ('"plant.x[1] -> controller.x[1]", "plant.x[3] -> controller.x[2]", "plant.x[2] -> controller.x[3]", '
     '"plant.x[4] -> controller.x[4]", "plant.xdot -> controller.xdot", "controller.u -> plant.u"',
     "controller.x[2] is fed by plant.x[3], not by plant.x[2]; controller.x[3] is fed by plant.x[2], not by plant.x[3]"),
    ('"plant.x -> controller.x", "plant.xdot -> controller.xdot", "controller.u[1] -> plant.u[1]", '
     '"controller.u[2] -> plant.u[2]", "controller.u[3] -> plant.u[3]"',
     "plant.u[4] is not connected, not by controller.u[4]"),
    ('"plant.x -> controller.x", "plant.xdot -> controller.xdot", "controller.u -> plant.u", '
     '"plant.x -> controller.x_d_in"', "controller.x_d_in is fed by plant.x, not held"),
])
def test_a_wiring_other_than_the_papers_is_named_element_by_element(tmp_path, connections, fault):
    held = (["controller.x_d_in"] if "x_d_in" not in connections else []) + ["controller.x_d_dot_in"]
    held += ["plant.u[4]"] if "plant.u[4]" in fault else []
    system = PAPER_COMPONENTS + f"connections = [{connections}]\nheld = {json.dumps(held)}\n"
    why = verify_module.not_the_theorems_loop(load_scenario(_wired(tmp_path, system)))
    assert why is not None and why.startswith(fault + ": Theorem 1's loop is ")


def test_the_papers_loop_written_out_is_the_theorems(tmp_path):
    assert verify_module.not_the_theorems_loop(load_scenario(_wired(tmp_path, PAPER_LOOP))) is None
    assert verify_module.not_the_theorems_loop(load_scenario(SCENARIOS / "smooth-disturbance.toml")) is None


def _plant_copy(tmp_path: Path, model_name: str, guid: str | None) -> Path:
    """build/fmus/QuadrotorPlant.fmu with its modelDescription's modelName (and guid) changed, as a user's FMU
    that reuses QuadrotorPlant's parameter names would have them."""
    source = ROOT / "build" / "fmus" / "QuadrotorPlant.fmu"
    target = tmp_path / "my" / "MyPlant.fmu"
    target.parent.mkdir(exist_ok=True)
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                old = re.search(r'guid="([^"]+)"', text).group(1)
                text = text.replace('modelName="QuadrotorPlant"', f'modelName="{model_name}"')
                data = (text.replace(old, guid) if guid else text).encode()
            dst.writestr(item, data)
    return target


@pytest.mark.parametrize("model_name,guid", [("QuadrotorPlant", "{00000000-0000-5000-8000-000000000000}"),
                                             ("MyPlant", None)])
def test_a_plant_with_quadrotorplants_parameters_but_not_its_identity_is_outside_the_theorem(tmp_path, model_name, guid):
    _plant_copy(tmp_path, model_name, guid)
    why = verify_module.not_the_theorems_loop(load_scenario(_wired(tmp_path, 'components = { plant = "my/MyPlant.fmu" }\n')))
    assert why is not None and why.startswith(f"the plant is {model_name} ")
    assert "(MyPlant.fmu), not QuadrotorPlant {" in why
    assert "zeta_Nd and zeta_Nddot are bounds of QuadrotorPlant's equations (cosim/theory/symbolic.py)" in why


def test_a_copy_of_the_shipped_plant_at_a_users_path_is_the_theorems(tmp_path):
    own = tmp_path / "my" / "Plant.fmu"
    own.parent.mkdir()
    shutil.copy(ROOT / "build" / "fmus" / "QuadrotorPlant.fmu", own)
    assert verify_module.not_the_theorems_loop(load_scenario(_wired(tmp_path, 'components = { plant = "my/Plant.fmu" }\n'))) is None


def test_a_system_without_a_plant_or_controller_instance_is_outside_the_theorem():
    closed = System("one", {"loop": ROOT / "build" / "fmus" / "ClosedLoop.fmu"}, ())
    assert loop.missing_role(closed) == (
        "the system has no component named plant or controller (components: loop): verify checks the instances "
        "named plant and controller, so none of Theorem 1's conditions was checked.")
    assert loop.missing_role(paper_system()) is None


def test_the_1_cos_gust_bounds_are_those_of_the_plants_gust():
    """The plant FMU's d_phi (cosGust in fmu/plant/model.c) over a run: its differences are
    disturbance.cos_gust_rates, and their sups reach the closed forms |A| pi / T and 2 pi^2 |A| / T^2."""
    gust = ["simulation.stop_time=10", "plant.gust_cos_amp[2]=-0.5", "plant.gust_cos_duration[2]=2",
            "plant.gust_cos_start[2]=5"]
    with Simulator() as sim:
        run = sim.run(load_scenario(SCENARIOS / "paper-noise-free.toml", gust))
    t, d = run.time, run.column("plant.d[2]")
    d_dot, d_ddot = (a[:, 1] for a in disturbance.cos_gust_rates(run.parameters["plant"], t))
    sup_dot, sup_ddot = (a[1] for a in disturbance.cos_gust_sup(run.parameters["plant"]))
    assert (sup_dot, sup_ddot) == pytest.approx((0.5 * np.pi / 2, 2 * np.pi ** 2 * 0.5 / 4), rel=1e-15)
    inside = (t > 5.01) & (t < 6.99)                    # away from the kinks at the gust's ends
    h = t[1] - t[0]
    assert np.max(np.abs(np.gradient(d, t) - d_dot)[inside]) < 1e-5
    assert np.max(np.abs(np.gradient(np.gradient(d, t), t) - d_ddot)[inside]) < 1e-3
    assert sup_dot * (1 - h) <= np.max(np.abs(np.gradient(d, t))) <= sup_dot * (1 + 1e-6)
    assert np.max(np.abs(d_ddot)) <= sup_ddot and np.max(np.abs(d_ddot)) > sup_ddot * (1 - 1e-6)
    assert np.all(d[t <= 5] == 0) and np.all(d[t >= 7] == 0)


def test_beta_between_the_sampled_rhs_and_the_bound_is_not_established(tmp_path: Path):
    """A = 0.5 over 2 s in phi: the sampled rhs (the sum sampled, a lower bound) 6.483, the bound 6.507: beta
    6.5 is neither shown to hold nor to fail, and verify says 'not established' (still exit 1: (19) unproven)."""
    out = verify(str(SCENARIOS / "paper-noise-free.toml"), "--set", "plant.gust_cos_amp[2]=0.5",
                 "--set", "plant.gust_cos_duration[2]=2", "--set", "plant.gust_cos_start[2]=5",
                 "--set", "controller.beta[2]=6.5", "--out", str(tmp_path))
    assert out.returncode == 1, out.stdout + out.stderr
    phi = json.loads((tmp_path / "verify.json").read_text())["beta"][1]
    assert phi["rhs_sampled"] < 6.5 <= phi["rhs"] and not phi["holds"]
    assert phi["reason"].startswith("not established: beta 6.5 lies between the sampled rhs 6.483")
    assert "verdict: FAILS: (19) (per-channel) is not established in phi [" in out.stdout
    assert "does not hold in phi" not in out.stdout
