"""`cosim compare` (issue 14): its rows are the runs one by one, its gain rule is the documented
one, bad input names the section, and the README's claims about RISE against PID and sliding
mode hold with the figures the README quotes."""
from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cosim import metrics as metrics_
from cosim.cli import main
from cosim.compare import Comparison, compare, parse_controllers, table
from cosim.master import Simulator
from cosim.run import load_scenario, simulate
from cosim.scenario import ScenarioError, load
from cosim_support import ROOT, SCENARIOS, ensure_fmus

SHORT = ["simulation.stop_time=4", "metrics.after=2"]


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    ensure_fmus()


@pytest.fixture(scope="module")
def short() -> Comparison:
    return compare(SCENARIOS / "paper.toml", ["rise", "pid", "smc"], SHORT)


@pytest.fixture(scope="module")
def paper() -> Comparison:
    return compare(SCENARIOS / "paper.toml")


@pytest.fixture(scope="module")
def smooth() -> Comparison:
    return compare(SCENARIOS / "smooth-disturbance.toml")


def channel(c: Comparison, name: str, field: str) -> np.ndarray:
    return np.array([getattr(ch, field) for ch in c.metrics[name].channels])


def run_alone(model: str, tmp_path: Path, controller: str) -> metrics_.RunMetrics:
    """The paper's short run with this controller, its parameters written out by hand."""
    text = (SCENARIOS / "paper.toml").read_text()
    text = text[:text.index("[controller]")] + "[controller]\n" + controller + text[text.index("\n[metrics]"):]
    path = tmp_path / f"{model}.toml"
    path.write_text(text + f'\n[system]\ncomponents = {{ controller = "{model}" }}\n')
    scenario = load(path, SHORT)
    with Simulator() as sim:
        return metrics_.compute(sim.run(scenario))


# ------------------------------------------------------------------ rows equal the runs

def test_rise_row_is_cosim_run_bit_for_bit(short):
    alone = simulate(load_scenario(SCENARIOS / "paper.toml", SHORT))
    assert np.array_equal(short.runs["rise"].data, alone.data)
    assert short.metrics["rise"].channels == metrics_.compute(alone).channels


def test_pid_and_smc_rows_are_their_runs_with_the_rule_written_out(short, tmp_path):
    # Kd = k1+1, Kp = (k1+1)(alpha1+alpha2), Ki = (k1+1) alpha1 alpha2 with the paper's k1 = (1, 6, 3, 3).
    pid = run_alone("PidController", tmp_path, "Kd = [2.0, 7.0, 4.0, 4.0]\nKp = [4.0, 14.0, 8.0, 8.0]\n"
                                               "Ki = [2.0, 7.0, 4.0, 4.0]\n")
    smc = run_alone("SmcController", tmp_path, "K = [1.0, 1.0, 1.0, 1.0]\nalpha1 = [1.0, 1.0, 1.0, 1.0]\n")
    assert short.metrics["pid"].channels == pid.channels
    assert short.metrics["smc"].channels == smc.channels


def test_the_table_has_a_row_per_controller_with_each_runs_cells(short):
    rows = [re.split(r"\s{2,}", line.strip()) for line in table(short).splitlines()[2:]]
    expected = []
    for label, _ in metrics_.metric_rows(short.metrics["rise"]):
        for k, name in enumerate(short.names):
            m = short.metrics[name]
            cell = dict(metrics_.metric_rows(m))[label]
            expected.append([label] * (k == 0) + [name, *(cell(ch) for ch in m.channels)])
    expected += [[f"status {name}: OK"] for name in short.names]
    assert rows == expected


def test_compare_json_and_plots(tmp_path):
    assert main(["compare", str(SCENARIOS / "paper.toml"), "--controllers", "pid,rise", "--out", str(tmp_path),
                 *sum((["--set", s] for s in SHORT), [])]) == 0
    data = json.loads((tmp_path / "compare.json").read_text())
    assert list(data["controllers"]) == ["pid", "rise"]
    pid = data["controllers"]["pid"]
    assert pid["model"] == "PidController" and pid["parameters"]["Kp[2]"] == 14.0
    assert pid["not_applicable"] == ["alpha1", "alpha2", "beta", "k1"]   # RISE's, not the PID's
    for name in ("errors.png", "inputs.png", "inputs-detail.png"):
        assert (tmp_path / name).stat().st_size > 10_000


def test_own_sections_and_set_reach_one_controller(tmp_path):
    text = (SCENARIOS / "paper.toml").read_text() + "\n[smc]\nphi_bl = [0.05, 0.01, 0.01, 0.01]\n"
    path = tmp_path / "bl.toml"
    path.write_text(text)
    c = compare(path, ["smc", "pid"], SHORT + ["pid.Kp[1]=5"])
    assert c.parameters["smc"]["phi_bl[1]"] == 0.05 and "phi_bl[1]" not in c.parameters["pid"]
    assert c.parameters["pid"]["Kp[1]"] == 5.0 and c.parameters["pid"]["Kp[2]"] == 14.0


def test_rise_gains_carry_over_to_the_baselines():
    c = compare(SCENARIOS / "paper.toml", ["pid", "smc"], SHORT + ["controller.k1=[2,20,20,20]", "controller.beta[3]=2"])
    assert [c.parameters["pid"][f"Kd[{i}]"] for i in range(1, 5)] == [3.0, 21.0, 21.0, 21.0]
    assert [c.parameters["pid"][f"Ki[{i}]"] for i in range(1, 5)] == [3.0, 21.0, 21.0, 21.0]
    assert [c.parameters["smc"][f"K[{i}]"] for i in range(1, 5)] == [1.0, 1.0, 2.0, 1.0]


@pytest.mark.parametrize("args, words", [
    (["--controllers", "rise,lqr"], "'lqr' is not a controller; allowed: rise, pid, smc"),
    (["--controllers", "pid,pid"], "name each controller once"),
    (["--set", "pid.Kq=3"], "[pid] Kq: unknown key; allowed: Jx, Jy, Jz, Kd[..], Ki[..], Kp[..]"),
    (["--set", "controller.k2=3"], "[controller] k2: unknown key"),
])
def test_bad_input_exits_2_naming_the_fault(capsys, tmp_path, args, words):
    assert main(["compare", str(SCENARIOS / "paper.toml"), "--out", str(tmp_path), *args]) == 2
    err = capsys.readouterr().err
    assert words in err and err.count("\n") == 1
    assert not (tmp_path / "compare.json").exists()


@pytest.mark.parametrize("model,missing", [("PidController", "k1, alpha1, alpha2, beta"),
                                           ("SmcController", "k1, alpha2, beta")])
def test_a_scenario_whose_controller_is_not_rise_is_refused_not_run_with_rises_defaults(capsys, tmp_path,
                                                                                        model, missing):
    """The baselines' gains come from RISE's [controller]: a loop without RISE has none, and compare used to
    drop its [system] silently and derive them from RiseController's defaults."""
    text = (SCENARIOS / "paper.toml").read_text()
    path = tmp_path / "other.toml"
    path.write_text(text[:text.index("[controller]")] + text[text.index("[metrics]"):]
                    + f'\n[system]\ncomponents = {{ controller = "{model}" }}\n')
    assert main(["compare", str(path), "--out", str(tmp_path / "out"), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert err == (f"error: {path}: [system] components: controller = {model}.fmu is not a RISE controller (it "
                   f"has no {missing}): compare puts rise, pid and smc in its place and derives the baselines' "
                   f"gains from RISE's [controller]; compare a scenario whose controller is RiseController\n")
    assert not (tmp_path / "out").exists()


def test_a_scenarios_own_loop_is_the_one_compared(tmp_path):
    """A RISE controller at a path of the user's: compare keeps the scenario's [system] and puts each
    controller in its place (rise is RiseController.fmu, bit for bit the paper's short run)."""
    own = tmp_path / "my" / "MyController.fmu"
    own.parent.mkdir()
    own.write_bytes((ROOT / "build" / "fmus" / "RiseController.fmu").read_bytes())
    path = tmp_path / "own.toml"
    path.write_text((SCENARIOS / "paper.toml").read_text() + '\n[system]\ncomponents = { controller = "my/MyController.fmu" }\n')
    c = compare(path, ["rise", "pid"], SHORT)
    assert c.runs["rise"].scenario.system.components["controller"].name == "RiseController.fmu"
    paper = compare(SCENARIOS / "paper.toml", ["rise", "pid"], SHORT)
    for name in ("rise", "pid"):
        assert np.array_equal(c.runs[name].data, paper.runs[name].data, equal_nan=True)


def test_parse_controllers():
    assert parse_controllers(" smc , rise") == ["smc", "rise"]
    with pytest.raises(ScenarioError):
        parse_controllers("")


# ------------------------------------------------------------------ the README's claims

def readme_block(heading: str) -> str:
    """The first fenced block after a line of the README that starts with heading."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start = text.index(heading)
    body = text.index("```\n", start) + 4
    return text[body:text.index("```\n", body)]


def test_the_readmes_paper_table_is_what_compare_prints_every_row(paper):
    """README "The paper's scenario": the table of `cosim compare scenarios/paper.toml` as the command prints
    it, row for row and digit for digit (review finding 18: the README lacked the initial error and the
    last-25 % rows the command prints)."""
    assert readme_block("**The paper's scenario** (`.venv/bin/cosim compare scenarios/paper.toml`") == table(paper) + "\n"


def test_paper_smc_chatters_thousands_of_times_more_than_rise(paper):
    ratio = channel(paper, "smc", "input_roughness_after") / channel(paper, "rise", "input_roughness_after")
    assert ratio.min() > 1000                        # README: 4,800-60,000x
    tv = channel(paper, "smc", "input_variation_per_s") / channel(paper, "rise", "input_variation_per_s")
    assert tv.min() > 1000
    assert channel(paper, "smc", "time_above_limit")[0] > 15   # u_z above 152 N about half the time
    run = paper.runs["smc"]
    u_z = run.column("controller.u[1]")[run.time >= 20]
    assert u_z.min() < -10 and u_z.max() > 152                 # README: between about -14 N and 155 N
    assert channel(paper, "rise", "time_above_limit")[0] == 0


def test_paper_smc_tracks_tighter_in_attitude_but_not_in_altitude(paper):
    rms = channel(paper, "smc", "rms_error_after") / channel(paper, "rise", "rms_error_after")
    assert (rms[1:] < 0.1).all()                     # angles: 10-20x smaller errors
    assert rms[0] > 1.5                              # z: a sampled-chattering offset, 2 mm


def test_paper_pid_errors_and_its_initial_kick(paper):
    rms = channel(paper, "pid", "rms_error_after") / channel(paper, "rise", "rms_error_after")
    assert rms.min() > 1.8                           # README: 2.1-4.0x RISE's after 20 s
    settle_2 = channel(paper, "pid", "settling_time_2pct")
    assert settle_2[1] > 25 and settle_2[3] > 35                # roll and yaw: 28.7 s and 40.0 s
    assert channel(paper, "pid", "peak_input")[0] > 200 > 152 > channel(paper, "rise", "peak_input")[0]
    rough = channel(paper, "pid", "input_roughness_after") / channel(paper, "rise", "input_roughness_after")
    assert np.all(np.abs(rough - 1) < 0.1)           # both continuous: same noise-driven roughness


def test_smooth_disturbance_pid_keeps_an_error_rise_removes(smooth):
    rms = channel(smooth, "pid", "rms_error_after") / channel(smooth, "rise", "rms_error_after")
    assert rms.min() > 50                            # README: 115-305x
    assert all(s is None for s in channel(smooth, "pid", "settling_time_5pct")[1:])
    assert channel(smooth, "pid", "max_error_after")[1:].min() > 0.5        # deg
    assert channel(smooth, "rise", "max_error_after")[1:].max() < 0.01      # deg


def test_rotor_loss_smc_leaves_the_model_rise_and_pid_hold(tmp_path):
    c = compare(SCENARIOS / "rotor-loss.toml")
    assert c.metrics["rise"].status == c.metrics["pid"].status == "OK"
    assert c.metrics["smc"].status == "Discard" and "Assumption 1" in c.metrics["smc"].message
    assert 20 < c.metrics["smc"].end_time < 25                            # after the failure at 20 s
    run = c.runs["smc"]
    before = run.time <= 20.0
    assert np.abs(metrics_.errors(run)[before, 2]).max() > 20              # theta off by 26 deg already
    command, _ = metrics_.rotor_thrusts(run)
    all_off = np.all(command[(run.time > 10) & before] <= 0, axis=1).mean()
    assert 0.4 < all_off < 0.6                                            # README: 48 % of the steps
    assert channel(c, "rise", "max_error_after")[2] < channel(c, "pid", "max_error_after")[2]   # theta
    # Review finding #16: the sliding mode's blow-up before its Discard (9e6 N) set the axes and flattened
    # RISE and the PID; each panel now spans the runs that ended OK and names the one that leaves it.
    from cosim.compare_plots import _grid
    from cosim.plots import INPUT_LABELS
    path = tmp_path / "inputs.png"
    panels = _grid(c, metrics_.inputs, INPUT_LABELS, "Control inputs u", path, limits=[152.0] + [np.inf] * 3)
    assert path.stat().st_size > 10_000
    for i, ((bottom, top), notes) in enumerate(panels):
        ok = np.concatenate([metrics_.inputs(c.runs[n])[:, i] for n in ("rise", "pid")])
        assert bottom <= ok.min() and ok.max() <= top and top - bottom < 2 * (ok.max() - ok.min()) + 160
        peak = metrics_.inputs(run)[:, i][np.argmax(np.abs(metrics_.inputs(run)[:, i]))]
        assert notes == [f"smc leaves the axes: reaches {peak:.3g} N"]
    assert panels[0][1] == ["smc leaves the axes: reaches 8.74e+06 N"]


def test_saturation_with_anti_windup_all_three_settle():
    c = compare(SCENARIOS / "altitude-step-antiwindup.toml")
    settle = {n: channel(c, n, "settling_time_band")[0] for n in c.names}
    assert all(m.status == "OK" for m in c.metrics.values())
    assert settle["rise"] < settle["smc"] < settle["pid"] < 20              # README: 10.7, 12.7, 16.0 s
    assert channel(c, "smc", "input_roughness_after")[0] > 1e4 * channel(c, "rise", "input_roughness_after")[0]


def test_boundary_layer_trades_chattering_for_an_offset():
    c = compare(SCENARIOS / "paper.toml", ["rise", "smc"], ["smc.phi_bl=[0.05,0.01,0.01,0.01]"])
    rough = channel(c, "smc", "input_roughness_after") / channel(c, "rise", "input_roughness_after")
    assert 10 < rough.min() and rough.max() < 200    # README: 30-130x RISE's (4,800-60,000x without)
    assert channel(c, "smc", "rms_error_after")[0] > 5 * channel(c, "rise", "rms_error_after")[0]
    assert not math.isnan(rough.sum())


# ------------------------------------------------------------------ --campaign

CAMPAIGN = f"""name = "b-grid"
base = "{SCENARIOS / 'paper.toml'}"
set = {{ "simulation.stop_time" = 3.0, "metrics.after" = 1.5 }}
grid = {{ "plant.b[2]" = [0.3, 1.0], "plant.b[3]" = [0.3, 1.0] }}
"""


def test_campaign_per_controller_rows_equal_compare_runs(tmp_path):
    path = tmp_path / "b-grid.toml"
    path.write_text(CAMPAIGN)
    out = tmp_path / "out"
    assert main(["compare", "--campaign", str(path), "--controllers", "rise,smc", "--out", str(out),
                 "--workers", "1"]) == 0
    assert (out / "outcome_maps.png").stat().st_size > 10_000
    for name in ("rise", "smc"):
        runs = pd.read_csv(out / name / "runs.csv")
        assert len(runs) == 4 and set(runs["status"]) == {"OK"}
        row = runs[(runs["plant.b[2]"] == 0.3) & (runs["plant.b[3]"] == 1.0)].iloc[0]
        alone = compare(SCENARIOS / "paper.toml", [name], ["simulation.stop_time=3", "metrics.after=1.5",
                                                            "plant.b[2]=0.3", "plant.b[3]=1.0"])
        for ch in alone.metrics[name].channels:
            assert row[f"{ch.channel}.rms_error_after"] == pytest.approx(ch.rms_error_after, rel=1e-15)
            assert row[f"{ch.channel}.input_roughness_after"] == pytest.approx(ch.input_roughness_after, rel=1e-15)


def test_scenario_and_campaign_are_exclusive(capsys, tmp_path):
    assert main(["compare", str(SCENARIOS / "paper.toml"), "--campaign", "x.toml"]) == 2
    assert "give a SCENARIO or --campaign FILE" in capsys.readouterr().err
    assert main(["compare"]) == 2


@pytest.mark.parametrize("b3, outcomes", [
    (0.1, {"rise": "Discard", "pid": "not settled", "smc": "holds"}),
    (0.2, {"rise": "not settled", "pid": "holds", "smc": "holds"}),
])
def test_robustness_b_lower_edge(b3, outcomes):
    """The README's outcome maps at b2 = 0.5 (robustness-b.toml: b1 = 0.8, b4 = 0.6, the paper's noise)."""
    c = compare(SCENARIOS / "paper.toml", overrides=["plant.b[2]=0.5", f"plant.b[3]={b3}"])
    for name, want in outcomes.items():
        m = c.metrics[name]
        settled = all(ch.settling_time_band is not None for ch in m.channels)
        got = m.status if m.status != "OK" else "holds" if settled else "not settled"
        assert got == want, (name, m.status, m.message)
