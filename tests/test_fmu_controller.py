"""Each controller FMU's u against its law computed here in numpy, independently
of the C code (issues 2 and 14, Tests): RiseController's integral form of
Eq. (16), PidController's PID on e1 and SmcController's sliding mode on e2.
The discretisation is the one each model.c documents: per internal step h the
integral advances by the left rectangle rule with the inputs held and the
reference at the step's start. Random parameters and inputs, 300 communication
points per case, 1e-12."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import pytest

from fmu_support import CONTROLLER, CONTROLLERS, PID, SMC, named, vector

M, L, JX, JY, JZ = 6.804, 0.6768, 0.6768, 0.6768, 0.011
K1 = np.array([1.0, 6.0, 3.0, 3.0])
BETA = np.array([1.0, 1.0, 1.0, 1.0])
ALPHA1 = np.array([1.0, 1.0, 1.0, 1.0])
ALPHA2 = np.array([1.0, 1.0, 1.0, 1.0])
V0 = np.array([60.0, 0.1, -0.2, 0.05])
H_INT, H_COMM, STEPS = 0.001, 0.002, 300
AMP = 20 * np.pi / 180
REF = ("ref_offset", "ref_rate", "ref_amp", "ref_omega", "ref_phase")


# ------------------------------------------------------------------ the laws, in numpy

def reference(p: dict, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (39) with the parameters p, its first and second derivative."""
    off, rate, amp, om, ph = (np.array([p[f"{b}[{i}]"] for i in range(1, 5)]) for b in REF)
    arg = om * t + ph
    return off + rate * t + amp * np.sin(arg), rate + amp * om * np.cos(arg), -amp * om ** 2 * np.sin(arg)


def arr(p: dict, base: str) -> np.ndarray:
    return np.array([p[f"{base}[{i}]"] for i in range(1, 5)])


def g_o(p: dict, x: np.ndarray) -> np.ndarray:
    """The diagonal of Eq. (4) with the nominal parameters."""
    yaw = p["l"] if p["yaw_uses_l"] else 1.0
    return np.array([np.cos(x[2]) * np.cos(x[1]) / p["m"], p["l"] / p["Jx"], p["l"] / p["Jy"], yaw / p["Jz"]])


def f_o(p: dict, xdot: np.ndarray) -> np.ndarray:
    """Eq. (3) with the nominal inertias."""
    _, phid, thd, psid = xdot
    return np.array([-p["g_grav"], thd * psid * (p["Jy"] - p["Jz"]) / p["Jx"],
                     phid * psid * (p["Jz"] - p["Jx"]) / p["Jy"], thd * phid * (p["Jx"] - p["Jy"]) / p["Jz"]])


def clamp(p: dict, u: np.ndarray) -> np.ndarray:
    return np.clip(u, arr(p, "u_min"), arr(p, "u_max")) if p.get("limit_u") else u


def anti_windup(p: dict, q: np.ndarray, v: np.ndarray, go: np.ndarray) -> np.ndarray:
    """The integrand of an integral that enters v with a minus, while u is clamped."""
    if not p.get("limit_u") or p.get("anti_windup", 0) == 0:
        return q
    u = v / go
    if p["anti_windup"] == 1:
        out = ((u > arr(p, "u_max")) & (q < 0)) | ((u < arr(p, "u_min")) & (q > 0))
        return np.where(out, 0.0, q)
    return q + p["k_aw"] * (v - go * clamp(p, u))


Inputs = list[tuple[np.ndarray, np.ndarray]]   # (x, xdot) held over each communication step


def rise_u(p: dict, inputs: Inputs) -> np.ndarray:
    k1, beta, a1, a2, v0 = (arr(p, b) for b in ("k1", "beta", "alpha1", "alpha2", "v0"))

    def e2_of(t, x, xdot):
        xd, xd_dot, _ = reference(p, t)
        return xdot - xd_dot + a1 * (x - xd)

    e2_0, integral, rows = e2_of(0.0, *inputs[0]), np.zeros(4), []
    for k, (x, xdot) in enumerate(inputs):
        t = k * H_COMM
        go = g_o(p, x)
        v_of = lambda e2: v0 - (k1 + 1) * (e2 - e2_0) - integral  # noqa: E731
        rows.append(clamp(p, v_of(e2_of(t, x, xdot)) / go))
        for i in range(round(H_COMM / H_INT)):
            e2 = e2_of(t + i * H_INT, x, xdot)
            q = (k1 + 1) * a2 * e2 + beta * np.sign(e2)
            integral = integral + H_INT * anti_windup(p, q, v_of(e2), go)
    return np.array(rows)


def pid_u(p: dict, inputs: Inputs) -> np.ndarray:
    kp, ki, kd = (arr(p, b) for b in ("Kp", "Ki", "Kd"))
    ff = np.array([p["g_grav"], 0.0, 0.0, 0.0])
    integral, rows = np.zeros(4), []
    for k, (x, xdot) in enumerate(inputs):
        t = k * H_COMM
        go = g_o(p, x)

        def errors(time):
            xd, xd_dot, _ = reference(p, time)
            return x - xd, xdot - xd_dot          # e1 and e1dot from the measured rate

        v_of = lambda e1, e1dot: ff - kp * e1 - integral - kd * e1dot  # noqa: E731
        rows.append(clamp(p, v_of(*errors(t)) / go))
        for i in range(round(H_COMM / H_INT)):
            e1, e1dot = errors(t + i * H_INT)
            integral = integral + H_INT * anti_windup(p, ki * e1, v_of(e1, e1dot), go)
    return np.array(rows)


def smc_u(p: dict, inputs: Inputs) -> np.ndarray:
    a1, gain, phi = arr(p, "alpha1"), arr(p, "K"), arr(p, "phi_bl")
    rows = []
    for k, (x, xdot) in enumerate(inputs):
        xd, xd_dot, xd_ddot = reference(p, k * H_COMM)
        xd_ddot = p.get("x_d_ddot (test)", xd_ddot)      # the input x_d_ddot_in, when given
        e1dot = xdot - xd_dot
        s = e1dot + a1 * (x - xd)
        v_eq = xd_ddot - f_o(p, xdot) - a1 * e1dot
        k_s = (gain + p["epsilon"] * np.abs(v_eq)) / (1 - p["epsilon"])
        switch = np.where(phi > 0, np.clip(s / np.where(phi > 0, phi, 1.0), -1, 1), np.sign(s))
        rows.append(clamp(p, (v_eq - k_s * switch) / g_o(p, x)))
    return np.array(rows)


# ------------------------------------------------------------------ random cases

def common_parameters(rng: np.random.Generator) -> dict:
    p = {"m": rng.uniform(3, 10), "l": rng.uniform(0.2, 1), "Jx": rng.uniform(0.2, 1), "Jy": rng.uniform(0.2, 1),
         "Jz": rng.uniform(0.005, 0.05), "yaw_uses_l": bool(rng.integers(2)), "h_int": H_INT}
    for base, lo, hi in (("ref_offset", -1, 6), ("ref_rate", -0.2, 0.2), ("ref_amp", 0, 0.4),
                         ("ref_omega", 0, 2), ("ref_phase", -np.pi, np.pi)):
        p |= named(base, rng.uniform(lo, hi, 4))
    return p


def rise_parameters(rng: np.random.Generator) -> dict:
    return (named("k1", rng.uniform(0.5, 10, 4)) | named("beta", rng.uniform(0, 2, 4))
            | named("alpha1", rng.uniform(0.5, 3, 4)) | named("alpha2", rng.uniform(0.5, 3, 4))
            | named("v0", rng.uniform(-1, 1, 4)))


def pid_parameters(rng: np.random.Generator) -> dict:
    return ({"g_grav": rng.uniform(9, 10)} | named("Kp", rng.uniform(0, 20, 4)) | named("Ki", rng.uniform(0, 10, 4))
            | named("Kd", rng.uniform(0, 10, 4)))


def smc_parameters(rng: np.random.Generator) -> dict:
    phi = np.where(rng.integers(2, size=4) == 1, rng.uniform(0.01, 1, 4), 0.0)   # sgn and sat both
    return ({"g_grav": rng.uniform(9, 10), "epsilon": rng.uniform(0, 0.9)} | named("alpha1", rng.uniform(0.5, 3, 4))
            | named("K", rng.uniform(0, 3, 4)) | named("phi_bl", phi))


def limits(rng: np.random.Generator, free: np.ndarray, anti: int | None) -> dict:
    """Limits at the 20th and 80th percentile of the unclamped u (free), so that the clamp (and
    the anti-windup) acts on some steps, not on all."""
    lo, hi = np.percentile(free, 20, axis=0), np.percentile(free, 80, axis=0)
    p = {"limit_u": True} | named("u_min", lo) | named("u_max", hi)
    return p if anti is None else p | {"anti_windup": anti, "k_aw": rng.uniform(0, 50)}


def random_inputs(rng: np.random.Generator) -> Inputs:
    x = np.column_stack([rng.uniform(-1, 7, STEPS), rng.uniform(-1.2, 1.2, (STEPS, 3))])
    return [(x[k], rng.normal(0, 1, 4)) for k in range(STEPS)]


@dataclass(frozen=True)
class Law:
    u: Callable[[dict, Inputs], np.ndarray]
    parameters: Callable[[np.random.Generator], dict]
    integral: bool     # has anti_windup


LAWS = {CONTROLLER: Law(rise_u, rise_parameters, True), PID: Law(pid_u, pid_parameters, True),
        SMC: Law(smc_u, smc_parameters, False)}


def run_fmu(fmu, new, p: dict, inputs: Inputs) -> np.ndarray:
    x, xdot = inputs[0]
    inst = new(fmu, p | named("x", x) | named("xdot", xdot))
    in_vr = [fmu.vr(n) for n in vector("x") + vector("xdot")]
    u_vr = [fmu.vr(n) for n in vector("u")]
    rows = []
    for k, (x, xdot) in enumerate(inputs):
        inst.slave.setReal(in_vr, list(x) + list(xdot))
        rows.append(inst.reals(u_vr))
        inst.slave.doStep(k * H_COMM, H_COMM)
    return np.array(rows)


CASES = [(model, case, anti) for model in CONTROLLERS for case in range(3)
         for anti in ([None, 0, 1, 2] if LAWS[model].integral else [None, "clamp"])]


@pytest.mark.parametrize("model, case, anti", CASES)
def test_u_matches_the_law_in_numpy(fmus, new, model, case, anti):
    law = LAWS[model]
    rng = np.random.default_rng([14, CONTROLLERS.index(model), case, [None, 0, 1, 2, "clamp"].index(anti)])
    p = common_parameters(rng) | law.parameters(rng)
    inputs = random_inputs(rng)
    if anti is not None:
        p |= limits(rng, law.u(p, inputs), anti if law.integral else None)
    got, want = run_fmu(fmus[model], new, p, inputs), law.u(p, inputs)
    assert np.ptp(want, axis=0).min() > 1e-3                      # u really moves on every channel
    if anti is not None:
        clamped = (want == arr(p, "u_max")) | (want == arr(p, "u_min"))
        assert 0.1 < clamped.mean() < 0.9                         # the limits act, not always
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())


def test_rise_u_with_the_paper_gains(controller, new):
    """The paper's gains and reference, smooth inputs on which e2 changes sign."""
    def measurements(k):
        t = k * H_COMM
        x = np.array([0.3 * t + 5.9, 0.1 * np.sin(7 * t), 0.2 * np.cos(5 * t), 0.05 * np.sin(11 * t + 1)])
        xdot = np.array([0.3, 0.7 * np.cos(7 * t), -1.0 * np.sin(5 * t), 0.55 * np.cos(11 * t + 1)])
        return x, xdot
    p = {"m": M, "l": L, "Jx": JX, "Jy": JY, "Jz": JZ, "yaw_uses_l": True} | named("k1", K1) | named("beta", BETA) \
        | named("alpha1", ALPHA1) | named("alpha2", ALPHA2) | named("v0", V0) | {"h_int": H_INT} \
        | named("ref_offset", [6, 0, 0, 0]) | named("ref_rate", [0.1, 0, 0, 0]) | named("ref_amp", [0, AMP, AMP, AMP]) \
        | named("ref_omega", [0, 0.1, 0.1, 0.1]) | named("ref_phase", [0, 0, np.pi / 3, np.pi / 6])
    inputs = [measurements(k) for k in range(STEPS)]
    inst_p = {k: v for k, v in p.items() if not k.startswith("ref_") and k not in ("m", "l", "Jx", "Jy", "Jz", "yaw_uses_l")}
    got, want = run_fmu(controller, new, inst_p, inputs), rise_u(p, inputs)   # the FMU's defaults are (39)
    assert np.ptp(want, axis=0).min() > 0.05
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9)


def test_pid_default_gains_are_rises_linear_part(pid, controller):
    """Kd = k1+1, Kp = (k1+1)(alpha1+alpha2), Ki = (k1+1) alpha1 alpha2 with RISE's defaults."""
    start = lambda fmu, base: np.array([float(fmu.var(n).start) for n in vector(base)])  # noqa: E731
    k1, a1, a2 = (start(controller, b) for b in ("k1", "alpha1", "alpha2"))
    np.testing.assert_array_equal(start(pid, "Kd"), k1 + 1)
    np.testing.assert_array_equal(start(pid, "Kp"), (k1 + 1) * (a1 + a2))
    np.testing.assert_array_equal(start(pid, "Ki"), (k1 + 1) * a1 * a2)


def test_smc_default_gain_is_rises_beta_on_rises_surface(smc, controller):
    for base in ("alpha1",):
        assert [smc.var(n).start for n in vector(base)] == [controller.var(n).start for n in vector(base)]
    assert [smc.var(n).start for n in vector("K")] == [controller.var(n).start for n in vector("beta")]
    assert float(smc.var("epsilon").start) == 0.5 and all(float(smc.var(n).start) == 0 for n in vector("phi_bl"))


@pytest.mark.parametrize("model", CONTROLLERS)
def test_the_reference_from_inputs(fmus, new, model):
    """reference = 1: x_d and x_d_dot (and SMC's x_d_ddot) come from the inputs; e1, x_d report them."""
    fmu, law = fmus[model], LAWS[model]
    rng = np.random.default_rng(39)
    p = common_parameters(rng) | law.parameters(rng)
    x, xdot = np.array([5.0, 0.1, -0.2, 0.3]), np.array([0.2, -0.1, 0.3, 0.05])
    xd, xd_dot, xd_ddot = np.array([1.0, 0.1, -0.1, 0.2]), np.array([0.0, 0.01, 0.02, -0.03]), np.array([0.1, -2, 3, 1])
    extra = named("x_d_ddot_in", xd_ddot) if model == SMC else {}
    inst = new(fmu, p | {"reference": 1} | named("x", x) | named("xdot", xdot) | named("x_d_in", xd)
               | named("x_d_dot_in", xd_dot) | extra)
    np.testing.assert_array_equal(inst.get(vector("x_d")), xd)
    np.testing.assert_array_equal(inst.get(vector("x_d_dot")), xd_dot)
    np.testing.assert_allclose(inst.get(vector("e1")), x - xd, rtol=0, atol=1e-15)
    # The law with a reference (39) that is the constant inputs at t = 0.
    as39 = p | named("ref_offset", xd) | named("ref_rate", xd_dot) | named("ref_amp", [0] * 4) \
        | {"x_d_ddot (test)": xd_ddot}
    want = law.u(as39, [(x, xdot)])[0]
    np.testing.assert_allclose(inst.get(vector("u")), want, rtol=1e-12)
