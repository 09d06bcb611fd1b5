"""Inputs the FMUs accept must never hang or corrupt them (review findings, each reproduced first)."""
from __future__ import annotations

import ctypes

import numpy as np
import pytest

from fmu_support import CONTROLLER, DISCARD, ERROR, OK, PLANT, initialize, instantiate

fmi2FMUstate = ctypes.c_void_p


@pytest.mark.parametrize("t0,T_d", [(256.0 - 1e-3, 1e-5), (32.0 - 1e-3, 1e-6)])
def test_noise_sample_times_far_from_zero_do_not_stall_the_step(plant, new, t0, T_d):
    """t / T_d can round below an event the loop just landed on; the index must still advance."""
    inst = instantiate(plant, "far")
    try:
        inst.slave.setupExperiment(startTime=t0)
        inst.slave.enterInitializationMode()
        inst.set({"sigma_d[1]": 1.0, "T_d": T_d})
        inst.slave.exitInitializationMode()
        assert inst.raw("fmi2DoStep", inst.slave.component, t0, 2e-3, 1) == OK
        t = ctypes.c_double()
        inst.raw("fmi2GetRealStatus", inst.slave.component, 2, ctypes.byref(t))
        assert t.value == pytest.approx(t0 + 2e-3, abs=1e-12)
    finally:
        inst.free()


@pytest.mark.parametrize("name", ["h_int", "T_d", "T_n"])
def test_periods_too_short_to_run_are_refused(plant, new, name):
    inst = new(plant, init=False)
    inst.slave.setupExperiment(startTime=0.0)
    inst.slave.enterInitializationMode()
    inst.set({name: 1e-300})
    assert inst.status_of(inst.slave.exitInitializationMode) == ERROR
    assert f"Parameter {name} = 1e-300 s is not allowed: it must be >= 1e-09 s." in inst.messages()


def test_a_step_of_too_many_internal_steps_is_an_error_not_a_hang(plant, new):
    inst = new(plant, {"h_int": 1e-9})
    assert inst.raw("fmi2DoStep", inst.slave.component, 0.0, 1.0, 1) == ERROR
    assert "would take 1e+09 internal steps" in inst.last()


def test_a_motor_lag_too_fast_for_the_step_is_refused(plant, new):
    inst = new(plant, init=False)
    inst.slave.setupExperiment(startTime=0.0)
    inst.slave.enterInitializationMode()
    inst.set({"actuator": 1, "tau_m": 1e-4})
    assert inst.status_of(inst.slave.exitInitializationMode) == ERROR
    assert "Parameter tau_m = 0.0001 s is not allowed with h_int = 0.001 s" in inst.messages()


def _image(inst) -> bytes:
    state = inst.slave.getFMUstate()
    data = inst.slave.serializeFMUstate(state)
    inst.slave.freeFMUstate(state)
    return bytes(data)


def _deserialize(inst, data: bytes) -> int:
    state = fmi2FMUstate()
    buffer = ctypes.create_string_buffer(data, len(data))
    return inst.raw("fmi2DeSerializeFMUstate", inst.slave.component, buffer, len(data), ctypes.byref(state))


def test_a_serialized_state_with_a_non_physical_parameter_is_refused(plant, new):
    """Find h_int's bytes by difference of two images, then write 0 there."""
    a, b = new(plant, {"h_int": 1e-3}), new(plant, {"h_int": 2e-3})
    img_a, img_b = _image(a), _image(b)
    diff = [i for i, (x, y) in enumerate(zip(img_a, img_b)) if x != y]
    start = diff[0] - diff[0] % 8
    assert np.frombuffer(img_a[start:start + 8], dtype="<f8")[0] == 1e-3
    corrupt = img_a[:start] + np.float64(0.0).tobytes() + img_a[start + 8:]
    assert _deserialize(a, corrupt) == ERROR
    assert "Parameter h_int = 0 s is not allowed" in a.messages()
    assert a.last() == "fmi2DeSerializeFMUstate: The serialized state is corrupt (see above)."
    nan = img_a[:start] + np.float64(np.nan).tobytes() + img_a[start + 8:]
    assert _deserialize(a, nan) == ERROR and "h_int = nan is not finite" in a.last()
    assert _deserialize(a, img_a) == OK


def test_a_state_of_the_other_fmu_is_refused_by_set_fmu_state(fmus, new):
    plant, controller = new(fmus[PLANT]), new(fmus[CONTROLLER])
    state = controller.slave.getFMUstate()
    try:
        assert plant.raw("fmi2SetFMUstate", plant.slave.component, state) == ERROR
        assert plant.last().startswith("fmi2SetFMUstate: The FMUstate was not made by QuadrotorPlant")
    finally:
        controller.slave.freeFMUstate(state)


@pytest.mark.parametrize("function,kind,ctype", [
    ("fmi2GetStatus", 0, ctypes.c_int), ("fmi2GetRealStatus", 3, ctypes.c_double),
    ("fmi2GetIntegerStatus", 0, ctypes.c_int), ("fmi2GetBooleanStatus", 2, ctypes.c_int),
    ("fmi2GetStringStatus", 0, ctypes.c_char_p),
])
def test_status_information_it_cannot_give_is_a_discard(plant, new, function, kind, ctype):
    """FMI 2.0.2, 2.1.3: fmi2Discard when the slave cannot return the status asked for."""
    inst = new(plant)
    value = ctype()
    assert inst.raw(function, inst.slave.component, kind, ctypes.byref(value)) == DISCARD
    assert inst.log[-1][1] == "logStatusDiscard"


def test_noise_samples_are_the_known_bits(plant, new):
    """Known answers of the deterministic generator (seed 2012, sigma 1): any change of its bits shows here."""
    inst = new(plant, {f"sigma_d[{i}]": 1.0 for i in range(1, 5)} | {"seed": 2012, "T_d": 1e-3})
    rows = []
    for k in range(3):
        rows.append(inst.get([f"d[{i}]" for i in range(1, 5)]))
        inst.slave.doStep(k * 1e-3, 1e-3)
    assert [v.hex() for v in np.array(rows).ravel()] == KNOWN_BITS


KNOWN_BITS = [
    "-0x1.04032d842c99bp-1", "-0x1.77d23ce5738adp-3", "0x1.0d0a6e89c0d19p-2", "0x1.c21bc5362b6efp-1",
    "0x1.340dbf10af9f7p-2", "-0x1.484a1ab135e15p-1", "-0x1.23bc0b51d407fp+0", "0x1.1aecf2cf4aae0p+0",
    "-0x1.2ecf6d25cf04cp+0", "-0x1.2f878f840883bp-1", "0x1.df77bf594e192p-1", "0x1.01e73458d510bp+0",
]
