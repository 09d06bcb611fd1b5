"""Beyond the paper (SPEC section 4, issue 5): rotors that saturate, lag and fail, gusts,
sensor noise, model mismatch and the controller's anti-windup. Each scenario is checked
through what a user reads off cosim's metrics; the bad-input tests through the FMUs and
the scenario loader."""
from __future__ import annotations

import numpy as np
import pytest

from cosim import compute_metrics
from cosim.master import Simulator
from cosim.metrics import errors
from cosim.run import write_outputs
from cosim.scenario import ScenarioError

from cosim_support import ensure_fmus, scenario
from fmu_support import CONTROLLER, ERROR, OK, PLANT, named

PAPER_K1 = "controller.k1=[1.0, 6.0, 3.0, 3.0]"


@pytest.fixture(scope="module")
def run():
    """run(name, *overrides) -> (RunResult, RunMetrics), each run once per module."""
    ensure_fmus()
    done = {}
    with Simulator() as sim:
        def get(name: str, *overrides: str):
            if (name, overrides) not in done:
                result = sim.run(scenario(name, *overrides))
                done[name, overrides] = (result, compute_metrics(result))
            return done[name, overrides]
        yield get


def channel(m, name):
    return next(c for c in m.channels if c.channel == name)


# ---------------------------------------------------------------- rotor 1 at 70 % from 20 s

def test_rotor_loss_is_absorbed_with_attitude_gains_of_20(run):
    result, m = run("rotor-loss")
    assert m.status == "OK"
    theta, psi = channel(m, "theta"), channel(m, "psi")
    # The loss kicks pitch and yaw out of their 0.5 deg band; both are back within 5 s.
    assert 20.0 < theta.settling_time_band < 24.5
    assert 20.0 < psi.settling_time_band < 25.5
    assert theta.max_error_after < 0.1 and psi.max_error_after < 0.3          # deg, t >= 30 s
    assert channel(m, "z").max_error_after < 0.01                             # m
    # Rotor 1 delivers 70 % of its (saturated, lagged) command; no rotor reaches 38 N.
    late = result.time > 25.0
    ratio = result.column("plant.F_rotor[1]")[late] / result.column("plant.F_cmd[1]")[late]
    assert ratio == pytest.approx(0.7, abs=0.01)
    assert [r.time_at_max for r in m.rotors] == [0.0] * 4
    assert m.rotors[0].peak_command > m.rotors[1].peak_command * 0.95


def test_rotor_loss_tips_the_papers_gains_over_pi_2(run):
    _, m = run("rotor-loss", PAPER_K1)
    assert m.status == "Discard"
    assert 21.0 < m.end_time < 22.0
    assert "Assumption 1 violated: |theta| reached pi/2" in m.message


# ---------------------------------------------------------------- saturation and anti-windup

def test_altitude_step_without_anti_windup_winds_up_and_diverges(run):
    _, m = run("altitude-step-saturation")
    z = channel(m, "z")
    assert z.settling_time_band is None
    assert z.max_error_after > 100.0                                     # m: a growing bang-bang swing
    assert all(r.time_at_max > 10.0 and r.time_at_zero > 10.0 for r in m.rotors)


@pytest.mark.parametrize("overrides", [(), ("controller.anti_windup=2",)], ids=["conditional", "back-calculation"])
def test_altitude_step_with_anti_windup_settles(run, overrides):
    _, m = run("altitude-step-antiwindup", *overrides)
    _, wound = run("altitude-step-saturation")
    z = channel(m, "z")
    assert m.status == "OK"
    assert z.settling_time_band < 11.0                                   # s, into 5 cm
    assert z.max_error_after < 0.01                                      # m, t >= 30 s
    assert all(r.time_at_max < 5.0 for r in m.rotors)                    # s at 38 N (17.6 s without)
    assert channel(wound, "z").max_error_after > 1e4 * z.max_error_after


def test_clamped_time_is_reported(run):
    _, m = run("altitude-step-antiwindup")
    assert 1.0 < channel(m, "z").time_clamped < 5.0
    assert channel(m, "phi").time_clamped == 0.0


# ---------------------------------------------------------------- gust, noise, uncertainty

def test_roll_gust_is_rejected_within_5_s(run):
    result, m = run("gust-roll")
    _, paper = run("paper")
    phi = channel(m, "phi")
    during = (result.time >= 20.0) & (result.time <= 25.0)
    peak = float(np.max(np.abs(errors(result)[during, 1])))
    assert 15.0 < peak < 25.0                                            # deg (20.5)
    assert 20.0 < phi.settling_time_band < 26.0
    assert phi.max_error_after < 1.0                                     # deg, t >= 25 s
    assert channel(m, "theta").max_error_after < 2 * channel(paper, "theta").max_error_after + 0.05
    assert phi.peak_input > 10 * channel(paper, "phi").peak_input


def test_sensor_noise_degrades_tracking_within_bounds(run):
    result, m = run("sensor-noise")
    clean, paper = run("paper")
    assert m.status == "OK"
    assert channel(m, "z").rms_error_after < 0.01                        # m, true error (3 mm; 1 mm clean)
    for name in ("phi", "theta", "psi"):
        assert channel(m, name).rms_error_after < 0.05                   # deg (0.03; 0.015 clean)
        assert channel(m, name).max_error_after < 0.15
    # The RISE law passes the noise to u: chattering grows by an order of magnitude or more.
    assert channel(m, "z").input_variation_per_s > 20 * channel(paper, "z").input_variation_per_s
    noise = result.column("plant.x[2]") - result.column("plant.x_true[2]")
    assert np.std(noise) == pytest.approx(np.radians(0.1), rel=0.05)
    # Its own seed and stream: the disturbance is the paper's, bit for bit.
    for i in range(1, 5):
        assert np.array_equal(result.column(f"plant.d[{i}]"), clean.column(f"plant.d[{i}]"))


def test_b_of_0_3_loses_altitude_tracking_but_keeps_attitude(run):
    _, m = run("b-0.3")
    z = channel(m, "z")
    assert m.status == "OK"
    assert z.settling_time_band is None
    assert 1.0 < z.rms_error_after < 5.0                                 # m
    assert z.time_above_limit > 25.0                                     # s above 152 N
    for name in ("phi", "theta", "psi"):
        assert channel(m, name).max_error_after < 0.5                    # deg


def test_thirty_percent_mass_and_inertia_mismatch_still_tracks(run):
    _, m = run("model-mismatch")
    assert m.status == "OK"
    assert all(c.settling_time_5pct < 10.0 for c in m.channels)
    assert channel(m, "z").max_error_after < 0.01
    assert all(channel(m, n).max_error_after < 0.1 for n in ("phi", "theta", "psi"))


# ---------------------------------------------------------------- metrics and plots

def test_rotor_metrics_and_plot_only_in_rotor_mode(run, tmp_path):
    result, m = run("rotor-loss")
    paper_result, paper = run("paper")
    assert paper.rotors == [] and len(m.rotors) == 4
    assert [r.rotor for r in m.rotors] == [1, 2, 3, 4] and m.rotors[0].F_max == 38.0
    write_outputs(result, m, tmp_path / "rotors")
    write_outputs(paper_result, paper, tmp_path / "paper")
    assert (tmp_path / "rotors" / "rotors.png").stat().st_size > 10_000
    assert not (tmp_path / "paper" / "rotors.png").exists()
    assert '"time_saturated"' in (tmp_path / "rotors" / "metrics.json").read_text()


# ---------------------------------------------------------------- events and the mixer

def _plant_state(fmus, new, values, h_int, stop=0.02):
    inst = new(fmus[PLANT], {**values, "h_int": h_int})
    inst.slave.doStep(0.0, stop)
    return inst.get(["x[2]", "x[3]", "x[4]", "xdot[2]", "xdot[3]", "xdot[4]", "xdot[1]"])


@pytest.mark.parametrize("values", [
    {"actuator": 1, "fail_rotor": 2, "t_fail": 0.01037, "fail_eta": 0.0, "tau_m": 0.0},
    {"gust_step_start[3]": 0.00413, "gust_step_duration[3]": 0.00911, "gust_step_amp[3]": 50.0},
], ids=["failure", "step-gust"])
def test_no_rk4_step_straddles_a_jump(fmus, new, values):
    """At h_int = 1 ms the jumps fall inside steps; ending steps there keeps RK4's accuracy."""
    coarse = _plant_state(fmus, new, values, 1e-3)
    fine = _plant_state(fmus, new, values, 1e-5)
    assert np.max(np.abs(coarse - fine)) < 1e-9


def test_hover_thrust_is_split_evenly_and_mapped_back(fmus, new):
    inst = new(fmus[PLANT], {"actuator": 1, "tau_m": 0.0, "u[1]": 80.0, "u[2]": 2.0, "u[3]": -1.0, "u[4]": 0.01})
    F = inst.get([f"F_cmd[{i}]" for i in range(1, 5)])
    kappa = 0.02 / 0.6768
    yaw = 0.01 / kappa / 4
    assert F == pytest.approx([20 + yaw + 0.5, 20 - yaw + 1.0, 20 + yaw - 0.5, 20 - yaw - 1.0], rel=1e-12)
    assert inst.get([f"u_act[{i}]" for i in range(1, 5)]) == pytest.approx([80.0, 2.0, -1.0, 0.01], rel=1e-12)
    clipped = new(fmus[PLANT], {"actuator": 1, "tau_m": 0.0, "u[1]": 200.0})
    assert clipped.get(["F_rotor[1]", "u_act[1]"]) == pytest.approx([38.0, 152.0])


# ---------------------------------------------------------------- bad input

@pytest.mark.parametrize("model, values, sentence", [
    (PLANT, {"F_max": 0.0}, "Parameter F_max = 0 N is not physical: it must be > 0."),
    (PLANT, {"eta[2]": 1.2}, "Parameter eta[2] = 1.2 is not allowed: it must be in [0, 1]."),
    (PLANT, {"eta[4]": -0.1}, "Parameter eta[4] = -0.1 is not allowed: it must be in [0, 1]."),
    (PLANT, {"fail_eta": 1.5}, "Parameter fail_eta = 1.5 is not allowed: it must be in [0, 1]."),
    (PLANT, {"c_yaw": 0.0}, "Parameter c_yaw = 0 m is not physical: it must be > 0."),
    (PLANT, {"T_n": 0.0}, "Parameter T_n = 0 s is not allowed: it must be >= 1e-09 s."),
    (CONTROLLER, named("u_min", [200.0, 0, 0, 0]),
     "Parameters u_min[1] = 200 N and u_max[1] = 152 N are not allowed: u_min must be <= u_max."),
])
def test_bad_parameters_fail_initialization_with_a_sentence(fmus, new, model, values, sentence):
    inst = new(fmus[model], init=False)
    inst.slave.setupExperiment(startTime=0.0)
    inst.slave.enterInitializationMode()
    inst.set(values)
    assert inst.status_of(inst.slave.exitInitializationMode) == ERROR
    assert sentence in inst.messages()


@pytest.mark.parametrize("model, name, value, allowed", [
    (PLANT, "tau_m", -0.01, "[0, inf] s"),
    (PLANT, "fail_rotor", 5, "[0, 4]"),
    (PLANT, "actuator", 2, "[0, 1]"),
    (PLANT, "gust_cos_duration[2]", -1.0, "[0, inf] s"),
    (PLANT, "gust_step_duration[1]", -1.0, "[0, inf] s"),
    (PLANT, "sigma_x[1]", -0.1, "[0, inf] m"),
    (CONTROLLER, "anti_windup", 3, "[0, 2]"),
])
def test_out_of_range_parameters_are_refused_naming_the_range(fmus, new, model, name, value, allowed):
    inst = new(fmus[model], init=False)
    inst.slave.setupExperiment(startTime=0.0)
    inst.slave.enterInitializationMode()
    setter = inst.slave.setInteger if isinstance(value, int) else inst.slave.setReal
    assert inst.status_of(setter, [fmus[model].var(name).vr], [value]) == ERROR
    assert f"Variable {name} = " in inst.last() and f"is outside its range {allowed}" in inst.last()


@pytest.mark.parametrize("override, message", [
    ("plant.fail_rotor=5", "[plant] fail_rotor: 5 is outside the allowed range [0, 4]"),
    ("plant.tau_m=-0.02", "[plant] tau_m: -0.02 is outside the allowed range [0, inf]"),
    ("plant.gust_cos_duration=[0.0, -1.0, 0.0, 0.0]",
     "[plant] gust_cos_duration[2]: -1.0 is outside the allowed range [0, inf]"),
])
def test_scenario_loader_reports_the_xml_range(override, message):
    with pytest.raises(ScenarioError, match=message.replace("[", r"\[").replace("]", r"\]")):
        scenario("rotor-loss", override)


def test_scenario_reports_the_models_check():
    # A fresh Simulator: fmpy's logger proxy is per process, and the FMU2Slave tests above take it over.
    with Simulator() as sim, pytest.raises(
            ScenarioError, match=r"\[plant\] Parameter eta\[1\] = 1.5 is not allowed: it must be in \[0, 1\]"):
        sim.run(scenario("rotor-loss", "plant.eta=[1.5, 1.0, 1.0, 1.0]"))


def test_everything_is_off_by_default(fmus, new):
    inst = new(fmus[PLANT])
    assert inst.get1("actuator") == 0 and inst.get1("fail_rotor") == 0
    assert inst.get(["F_cmd[1]", "F_rotor[1]"]).tolist() == [0.0, 0.0]
    assert inst.get(["x[1]", "x[2]"]).tolist() == inst.get(["x_true[1]", "x_true[2]"]).tolist()
    assert new(fmus[CONTROLLER]).get1("limit_u") == 0.0
    assert OK == 0
