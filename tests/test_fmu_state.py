"""Instances own their data, FMU states continue bit for bit, and variable
communication steps land exactly (issue 2, Tests)."""
from __future__ import annotations

import threading

import numpy as np
import pytest

from fmu_support import CONTROLLERS, LAST_SUCCESSFUL_TIME, Fmu, Instance, instantiate, initialize, vector

H = 0.001
# The paper's case: uncertain b and the Gaussian disturbance, so every bit of the state matters.
PAPER = {"b[1]": 0.8, "b[2]": 0.5, "b[3]": 0.7, "b[4]": 0.6, "sigma_d[1]": 1.0, "sigma_d[2]": 0.5 ** 0.5,
         "sigma_d[3]": 0.5 ** 0.5, "sigma_d[4]": 0.5 ** 0.5, "seed": 3}


class Loop:
    """A plant and a controller in closed loop, exchanging at every step of H."""

    def __init__(self, plant: Fmu, controller: Fmu, tag: str):
        self.plant = initialize(instantiate(plant, f"plant{tag}"), PAPER)
        self.controller = initialize(instantiate(controller, f"controller{tag}"))
        self.y = [plant.vr(n) for n in vector("x") + vector("xdot")]
        self.c_in = [controller.vr(n) for n in vector("x") + vector("xdot")]
        self.c_u = [controller.vr(n) for n in vector("u")]
        self.p_u = [plant.vr(n) for n in vector("u")]
        self.k = 0

    def run(self, n: int) -> np.ndarray:
        rows = []
        for _ in range(n):
            y = self.plant.slave.getReal(self.y)
            self.controller.slave.setReal(self.c_in, y)
            u = self.controller.slave.getReal(self.c_u)
            self.plant.slave.setReal(self.p_u, u)
            t = self.k * H
            self.plant.slave.doStep(t, H)
            self.controller.slave.doStep(t, H)
            self.k += 1
            rows.append(y + u)
        return np.array(rows)

    def free(self) -> None:
        for inst in (self.plant, self.controller):
            inst.free()


@pytest.fixture(params=CONTROLLERS)
def loops(request, fmus, plant):
    """Loops with each controller FMU in turn: every one of them owns its data and its state."""
    made: list[Loop] = []

    def make() -> Loop:
        made.append(Loop(plant, fmus[request.param], str(len(made))))
        return made[-1]

    yield make
    for loop in made:
        loop.free()


N = 600


@pytest.fixture
def alone(loops) -> np.ndarray:
    return loops().run(N)


def test_two_instances_interleaved_equal_one_alone(loops, alone):
    a, b = loops(), loops()
    parts_a, parts_b = [], []
    for _ in range(N // 50):
        parts_a.append(a.run(50))
        parts_b.append(b.run(50))
    assert np.array_equal(np.vstack(parts_a), alone)
    assert np.array_equal(np.vstack(parts_b), alone)


def test_two_instances_in_two_threads_equal_one_alone(loops, alone):
    pairs = [loops(), loops()]
    results: dict[int, np.ndarray] = {}
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, pairs[i].run(N))) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert np.array_equal(results[0], alone) and np.array_equal(results[1], alone)


def test_get_and_set_fmu_state_continue_bit_for_bit(loops):
    loop = loops()
    loop.run(200)
    saved = [inst.slave.getFMUstate() for inst in (loop.plant, loop.controller)]
    first = loop.run(300)
    for inst, state in zip((loop.plant, loop.controller), saved):
        inst.slave.setFMUstate(state)
        inst.slave.freeFMUstate(state)
    loop.k = 200
    assert np.array_equal(loop.run(300), first)


def test_serialized_state_continues_bit_for_bit_in_another_instance(loops):
    loop = loops()
    loop.run(200)
    images = []
    for inst in (loop.plant, loop.controller):
        state = inst.slave.getFMUstate()
        images.append(inst.slave.serializeFMUstate(state))
        inst.slave.freeFMUstate(state)
    first = loop.run(300)
    other = loops()      # a fresh pair, at t = 0, restored from the bytes alone
    for inst, image in zip((other.plant, other.controller), images):
        state = inst.slave.deSerializeFMUstate(image)
        inst.slave.setFMUstate(state)
        inst.slave.freeFMUstate(state)
    other.k = 200
    assert np.array_equal(other.run(300), first)


def _plant_run(plant: Fmu, steps: list[float]) -> tuple[Instance, np.ndarray]:
    inst = initialize(instantiate(plant, "variable"), {"h_int": H, "xdot0[2]": 0.3, "xdot0[3]": -0.2,
                                                       "xdot0[4]": 0.5, "u[2]": 0.2, "u[1]": 70.0})
    t = 0.0
    for h in steps:
        inst.slave.doStep(t, h)
        t = t + h
    return inst, inst.reals([plant.vr(n) for n in vector("x") + vector("xdot")])


def test_variable_communication_steps_land_exactly(plant):
    long, y_long = _plant_run(plant, [0.15, 0.1])
    short, y_short = _plant_run(plant, [H] * 250)
    try:
        assert long.slave.getRealStatus(LAST_SUCCESSFUL_TIME) == 0.25
        long.slave.doStep(0.25, 0.0)      # the FMU's time is exactly 0.25
        np.testing.assert_allclose(y_long, y_short, rtol=0, atol=1e-12)
    finally:
        long.free()
        short.free()


def test_a_last_partial_internal_step_is_taken(plant):
    """0.0105 s = 10 steps of 1 ms and one of 0.5 ms; 21 steps of 0.5 ms agree to RK4 accuracy."""
    part, y_part = _plant_run(plant, [0.0105])
    ref, y_ref = _plant_run(plant, [0.0005] * 21)
    try:
        assert part.slave.getRealStatus(LAST_SUCCESSFUL_TIME) == 0.0105
        assert not np.allclose(y_part, _plant_run_free(plant, [0.010]), atol=1e-6)
        np.testing.assert_allclose(y_part, y_ref, rtol=0, atol=1e-10)
    finally:
        part.free()
        ref.free()


def _plant_run_free(plant: Fmu, steps: list[float]) -> np.ndarray:
    inst, y = _plant_run(plant, steps)
    inst.free()
    return y
