"""Model Exchange of the plant (FMI 2.0, the same archive as its Co-Simulation):
12 continuous states (x, xdot, the four motor lag states), time events at the
disturbance's samples, the gusts' edges and the rotor failure, Assumption 1 as
event indicators. Integrated by fmpy's CVODE at tight tolerances it agrees
with the Co-Simulation RK4 plant at a small internal step; misuse gets
fmi2Error and a sentence."""
from __future__ import annotations

import ctypes
import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model

from fmu_support import ERROR, OK, PLANT, Fmu, capturing_callbacks

HOVER = 67.41918756365341     # u[1] that holds the default plant in hover (its start value)
OUTPUTS = [f"x[{i}]" for i in range(1, 5)] + [f"xdot[{i}]" for i in range(1, 5)]
NOISE = {"sigma_d[1]": 1.0, "sigma_d[2]": 0.7071067811865476, "sigma_d[3]": 0.7071067811865476,
         "sigma_d[4]": 0.7071067811865476, "T_d": 0.0037, "seed": 2012}
ROTORS = {"actuator": 1, "tau_m": 0.05, "fail_rotor": 2, "t_fail": 0.503, "fail_eta": 0.4,
          "gust_step_amp[2]": 0.3, "gust_step_start[2]": 0.3137, "gust_step_duration[2]": 0.41,
          "gust_cos_amp[1]": 1.5, "gust_cos_start[1]": 0.2, "gust_cos_duration[1]": 0.77}


def constant_input(u: list[float], stop: float) -> np.ndarray:
    dtype = [("time", float)] + [(f"u[{i}]", float) for i in range(1, 5)]
    return np.array([(0.0, *u), (stop, *u)], dtype=dtype)


def both_interfaces(path: Path, start: dict, u: list[float], stop: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """(ME by CVODE at rtol 1e-12, CS by RK4 at h_int = 1e-4), both at the same 10 ms output points."""
    signal = constant_input(u, stop)
    me = simulate_fmu(str(path), fmi_type="ModelExchange", stop_time=stop, output_interval=0.01, input=signal,
                      start_values=start, relative_tolerance=1e-12, record_events=False, output=OUTPUTS)
    cs = simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=stop, output_interval=0.01, input=signal,
                      start_values={**start, "h_int": 1e-4}, output=OUTPUTS)
    assert np.array_equal(me["time"], cs["time"])
    return me, cs


def largest_difference(me: np.ndarray, cs: np.ndarray) -> float:
    return max(float(np.max(np.abs(me[c] - cs[c]))) for c in OUTPUTS)


def test_the_plant_archive_offers_both_interfaces_with_12_states_and_2_indicators(fmu_paths):
    md = read_model_description(str(fmu_paths[PLANT]))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfEventIndicators == 2
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == [f"xdot_true[{i}]" for i in range(1, 5)] + [f"x_true[{i}]" for i in range(1, 5)] + \
        [f"F_lag[{i}]" for i in range(1, 5)]


def test_controllers_stay_co_simulation_and_say_why(fmu_paths):
    import zipfile
    for model, path in fmu_paths.items():
        with zipfile.ZipFile(path) as archive:
            doc = archive.read("documentation/index.html").decode()
        if model == PLANT:
            assert "FMI 2.0 Model Exchange and Co-Simulation in one archive" in doc
            continue
        assert read_model_description(str(path)).modelExchange is None, model
        assert "Co-Simulation only: a sampled controller" in doc, model


def test_me_by_cvode_agrees_with_cs_rk4_with_the_gaussian_disturbance(fmu_paths):
    me, cs = both_interfaces(fmu_paths[PLANT], NOISE, [HOVER, 0.3, -0.2, 0.01])
    assert largest_difference(me, cs) < 1e-8
    assert np.ptp(cs["x[1]"]) > 0.1     # the disturbance moved the plant: not a trivial agreement


def test_me_agrees_with_cs_through_a_rotor_failure_and_gusts(fmu_paths):
    me, cs = both_interfaces(fmu_paths[PLANT], ROTORS, [HOVER, 0.2, 0.1, 0.0])
    assert largest_difference(me, cs) < 1e-8
    assert np.ptp(cs["xdot[2]"]) > 0.1


def test_assumption_1_ends_the_me_run_with_its_sentence(fmu_paths):
    messages = []
    result = simulate_fmu(str(fmu_paths[PLANT]), fmi_type="ModelExchange", stop_time=5.0, output_interval=0.01,
                          input=constant_input([HOVER, 40.0, 0.0, 0.0], 5.0), relative_tolerance=1e-10,
                          output=["x[2]"], logger=lambda *args: messages.append(args[-1].decode()))
    assert result["time"][-1] < 5.0
    assert abs(result["x[2]"][-1]) == pytest.approx(math.pi / 2, abs=1e-6)
    assert any(m.startswith("Assumption 1 violated: |phi| reached pi/2 at t = ") for m in messages)


# ------------------------------------------------------------------ misuse

class MeInstance:
    """An FMU2Model instance with the capturing logger, calls by their raw status."""

    def __init__(self, fmu: Fmu):
        self.model = FMU2Model(guid=fmu.guid, unzipDirectory=str(fmu.unzipdir), modelIdentifier=fmu.name,
                               instanceName="me")
        callbacks, self.log = capturing_callbacks()
        self.model.instantiate(callbacks=callbacks)

    def raw(self, function: str, *args) -> int:
        return int(self.model._functions[function](self.model.component, *args))

    def last(self) -> str:
        return self.log[-1][2]

    def start(self) -> None:
        self.model.setupExperiment(startTime=0.0)
        self.model.enterInitializationMode()
        self.model.exitInitializationMode()


@pytest.fixture
def me(plant):
    inst = MeInstance(plant)
    yield inst
    inst.model.freeInstance()


def states(values: list[float]):
    return (ctypes.c_double * len(values))(*values)


def test_get_derivatives_before_initialisation_is_an_illegal_call(me):
    assert me.raw("fmi2GetDerivatives", states([0.0] * 12), 12) == ERROR
    assert me.last() == "fmi2GetDerivatives: Illegal call sequence: it must not be called in state Instantiated."


def test_set_continuous_states_refuses_nan_and_the_wrong_count(me):
    me.start()
    me.model.enterContinuousTimeMode()
    good = [0.0] * 12
    assert me.raw("fmi2SetContinuousStates", states(good), 8) == ERROR
    assert me.last() == "fmi2SetContinuousStates: nx = 8, but QuadrotorPlant has 12."
    bad = list(good)
    bad[5] = math.nan
    assert me.raw("fmi2SetContinuousStates", states(bad), 12) == ERROR
    assert me.last() == "fmi2SetContinuousStates: x[5] = nan (the state x_true[2]) must be finite."
    derivatives = states([0.0] * 12)
    assert me.raw("fmi2GetDerivatives", derivatives, 12) == OK   # the refused states changed nothing
    assert me.raw("fmi2GetContinuousStates", derivatives, 12) == OK and derivatives[5] == 0.1


def test_completed_integrator_step_out_of_order_and_time_going_backwards(me):
    me.start()       # in event mode after initialisation
    flags = [ctypes.c_int(), ctypes.c_int()]
    assert me.raw("fmi2CompletedIntegratorStep", 1, *[ctypes.byref(f) for f in flags]) == ERROR
    assert me.last() == "fmi2CompletedIntegratorStep: Illegal call sequence: it must not be called in state EventMode."
    me.model.enterContinuousTimeMode()
    assert me.raw("fmi2SetTime", ctypes.c_double(0.5)) == OK
    assert me.raw("fmi2CompletedIntegratorStep", 1, *[ctypes.byref(f) for f in flags]) == OK
    assert me.raw("fmi2SetTime", ctypes.c_double(0.25)) == ERROR
    assert me.last() == ("fmi2SetTime: time = 0.25 s is before 0.5 s, the last completed integrator step or event: "
                         "time must not go backwards.")
    assert me.raw("fmi2SetTime", ctypes.c_double(math.inf)) == ERROR
    assert me.last() == "fmi2SetTime: time = inf must be finite."


def test_the_readme_command_runs_the_me_plant_with_an_input_file(fmu_paths, tmp_path):
    """README, "The FMUs": fmpy simulate --interface-type ModelExchange with examples/plant_input.csv."""
    import subprocess
    import sys
    root = Path(__file__).resolve().parent.parent
    out = tmp_path / "me.csv"
    fmpy = Path(sys.executable).parent / "fmpy"
    subprocess.run([str(fmpy), "simulate", str(fmu_paths[PLANT]), "--interface-type", "ModelExchange",
                    "--input-file", str(root / "examples" / "plant_input.csv"), "--stop-time", "5",
                    "--relative-tolerance", "1e-10", "--output-file", str(out)], check=True, capture_output=True)
    rows = np.genfromtxt(out, delimiter=",", names=True)
    assert rows["time"][-1] == 5.0 and rows["x1"][-1] > 0.0      # u[1] = 70 N above hover from t = 1 s lifts it
    assert "ModelExchange" in (root / "README.md").read_text() and "--interface-type ModelExchange" in (root / "README.md").read_text()
