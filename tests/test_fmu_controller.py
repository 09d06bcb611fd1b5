"""The controller's u against the integral RISE law of SPEC section 2,
computed here in numpy with the discretisation fmu/controller/model.c
documents: per internal step h, I += h ((k1+1) alpha2 e2 + beta sgn(e2)) with
the inputs held and the reference at the step's start (issue 2, Tests)."""
from __future__ import annotations

import numpy as np

from fmu_support import named, vector

M, L, JX, JY, JZ = 6.804, 0.6768, 0.6768, 0.6768, 0.011
K1 = np.array([1.0, 6.0, 3.0, 3.0])
BETA = np.array([1.0, 1.0, 1.0, 1.0])
ALPHA1 = np.array([1.0, 1.0, 1.0, 1.0])
ALPHA2 = np.array([1.0, 1.0, 1.0, 1.0])
V0 = np.array([60.0, 0.1, -0.2, 0.05])
H_INT, H_COMM, STEPS = 0.001, 0.002, 300
AMP = 20 * np.pi / 180


def reference(t: float) -> tuple[np.ndarray, np.ndarray]:
    """SPEC eq. (39) and its derivative."""
    phase = np.array([0.0, 0.0, np.pi / 3, np.pi / 6])
    xd = np.array([0.1 * t + 6, *(AMP * np.sin(t / 10 + phase[1:]))])
    xd_dot = np.array([0.1, *(AMP / 10 * np.cos(t / 10 + phase[1:]))])
    return xd, xd_dot


def e2_of(t: float, x: np.ndarray, xdot: np.ndarray) -> np.ndarray:
    xd, xd_dot = reference(t)
    return xdot - xd_dot + ALPHA1 * (x - xd)


def measurements(k: int) -> tuple[np.ndarray, np.ndarray]:
    """Inputs that vary at every communication point; e2 changes sign on some channels."""
    t = k * H_COMM
    x = np.array([0.3 * t + 5.9, 0.1 * np.sin(7 * t), 0.2 * np.cos(5 * t), 0.05 * np.sin(11 * t + 1)])
    xdot = np.array([0.3, 0.7 * np.cos(7 * t), -1.0 * np.sin(5 * t), 0.55 * np.cos(11 * t + 1)])
    return x, xdot


def expected_u() -> np.ndarray:
    x, xdot = measurements(0)
    e2_0 = e2_of(0.0, x, xdot)
    integral = np.zeros(4)
    rows = []
    for k in range(STEPS):
        t = k * H_COMM
        x, xdot = measurements(k)
        e2 = e2_of(t, x, xdot)
        v = V0 - (K1 + 1) * (e2 - e2_0) - integral
        go = np.array([np.cos(x[2]) * np.cos(x[1]) / M, L / JX, L / JY, L / JZ])
        rows.append(v / go)
        for i in range(round(H_COMM / H_INT)):
            e2_i = e2_of(t + i * H_INT, x, xdot)
            integral = integral + H_INT * ((K1 + 1) * ALPHA2 * e2_i + BETA * np.sign(e2_i))
    return np.array(rows)


def test_controller_u_matches_the_integral_law(controller, new):
    x, xdot = measurements(0)
    inst = new(controller, named("v0", V0) | {"h_int": H_INT} | named("x", x) | named("xdot", xdot))
    in_vr = [controller.vr(n) for n in vector("x") + vector("xdot")]
    u_vr = [controller.vr(n) for n in vector("u")]
    rows = []
    for k in range(STEPS):
        x, xdot = measurements(k)
        inst.slave.setReal(in_vr, list(x) + list(xdot))
        rows.append(inst.reals(u_vr))
        inst.slave.doStep(k * H_COMM, H_COMM)
    got, want = np.array(rows), expected_u()
    assert np.ptp(want, axis=0).min() > 0.05                # u really moves on every channel
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9)


def test_controller_with_the_reference_from_inputs(controller, new):
    """reference = 1: x_d and x_d_dot come from the inputs; e1 and x_d report them."""
    x, xdot = measurements(3)
    xd, xd_dot = np.array([1.0, 0.1, -0.1, 0.2]), np.array([0.0, 0.01, 0.02, -0.03])
    inst = new(controller, {"reference": 1} | named("x", x) | named("xdot", xdot)
               | named("x_d_in", xd) | named("x_d_dot_in", xd_dot))
    np.testing.assert_array_equal(inst.get(vector("x_d")), xd)
    np.testing.assert_allclose(inst.get(vector("e1")), x - xd, rtol=0, atol=1e-15)
    np.testing.assert_allclose(inst.get(vector("e2")), xdot - xd_dot + ALPHA1 * (x - xd), rtol=0, atol=1e-15)
    go = np.array([np.cos(x[2]) * np.cos(x[1]) / M, L / JX, L / JY, L / JZ])
    np.testing.assert_allclose(inst.get(vector("u")), np.zeros(4) / go, atol=1e-12)   # v(0) = 0
