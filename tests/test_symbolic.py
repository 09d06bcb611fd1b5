"""The C FMUs checked against the CasADi statement of SPEC sections 1-2 (cosim.theory.symbolic).

Real FMUs through fmpy's FMU2Slave, real CasADi: the plant's accelerations and
trajectory, the controller's integral-form law, the equivalence of that form
with the paper's udot form (16) along a closed-loop run, and CasADi's own
derivatives against finite differences.
"""
from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from collections.abc import Iterator, Mapping
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave

from cosim.theory import symbolic as sym
from cosim.theory import theorem

ROOT = Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "build" / "fmus"
PLANT, CONTROLLER = "QuadrotorPlant", "RiseController"
PAPER_B = {"b[1]": 0.8, "b[2]": 0.5, "b[3]": 0.7, "b[4]": 0.6}


class Slave:
    """One FMU2Slave instance addressed by modelDescription names."""

    def __init__(self, unzipdir: Path, name: str) -> None:
        md = read_model_description(str(unzipdir))
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def vr(self, names: list[str]) -> list[int]:
        return [self.vars[n].valueReference for n in names]

    def set(self, values: Mapping[str, object]) -> None:
        """Set Reals, Integers and Booleans by name, each through its own fmi2Set call."""
        for type_, setter in (("Real", self.fmu.setReal), ("Integer", self.fmu.setInteger),
                              ("Boolean", self.fmu.setBoolean)):
            names = [n for n in values if self.vars[n].type == type_]
            if names:
                setter(self.vr(names), [values[n] for n in names])

    def get(self, base: str) -> np.ndarray:
        """base[1..4] as an array."""
        return np.array(self.fmu.getReal(self.vr([f"{base}[{i + 1}]" for i in range(sym.N_DOF)])))

    def start(self, values: Mapping[str, object], start_time: float = 0.0) -> None:
        """fmi2Reset, then setup and initialization mode with the given values."""
        self.fmu.reset()
        self.fmu.setupExperiment(startTime=start_time)
        self.fmu.enterInitializationMode()
        self.set(values)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def channels(base: str, values) -> dict[str, float]:
    return {f"{base}[{i + 1}]": float(v) for i, v in enumerate(values)}


def sinusoids(amp: np.ndarray, freq: np.ndarray, phase: np.ndarray) -> dict[str, float]:
    out = {}
    for base, arr in (("sin_amp", amp), ("sin_freq", freq), ("sin_phase", phase)):
        out.update({f"{base}[{i + 1},{j + 1}]": float(arr[i, j]) for i in range(sym.N_DOF) for j in range(sym.N_SIN)})
    return out


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Both FMUs extracted once; build.py runs only if a .fmu is missing."""
    paths = {name: FMU_DIR / f"{name}.fmu" for name in (PLANT, CONTROLLER)}
    if not all(p.exists() for p in paths.values()):
        result = subprocess.run([sys.executable, str(ROOT / "build.py")], cwd=ROOT, capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
    root = tmp_path_factory.mktemp("symbolic_fmus")
    out = {}
    for name, path in paths.items():
        with zipfile.ZipFile(path) as archive:
            archive.extractall(root / name)
        out[name] = root / name
    return out


@pytest.fixture(scope="module")
def plant(unzipped: dict[str, Path]) -> Iterator[Slave]:
    slave = Slave(unzipped[PLANT], "plant")
    yield slave
    slave.fmu.freeInstance()


@pytest.fixture(scope="module")
def controller(unzipped: dict[str, Path]) -> Iterator[Slave]:
    slave = Slave(unzipped[CONTROLLER], "controller")
    yield slave
    slave.fmu.freeInstance()


# ----------------------------------------------------------------- (1) accelerations

def random_plant(rng: np.random.Generator) -> dict[str, object]:
    """Random physical parameters, state inside Assumption 1, input and smooth disturbance."""
    values: dict[str, object] = {
        "m": rng.uniform(1, 10), "l": rng.uniform(0.2, 1), "Jx": rng.uniform(0.005, 1),
        "Jy": rng.uniform(0.005, 1), "Jz": rng.uniform(0.005, 1), "g_grav": rng.uniform(9, 10),
        "yaw_uses_l": bool(rng.integers(2)),
    }
    x = np.array([rng.uniform(-10, 10), *rng.uniform(-1.55, 1.55, 2), rng.uniform(-3, 3)])
    values |= channels("b", rng.uniform(0.2, 1.5, 4)) | channels("x0", x) | channels("xdot0", rng.uniform(-5, 5, 4))
    values |= channels("u", [rng.uniform(0, 200), *rng.uniform(-20, 20, 3)])
    values |= sinusoids(rng.uniform(-2, 2, (4, 2)), rng.uniform(0, 5, (4, 2)), rng.uniform(-math.pi, math.pi, (4, 2)))
    return values


def test_plant_accelerations_equal_casadi(plant: Slave) -> None:
    rng = np.random.default_rng(1)
    for _ in range(1000):
        values = random_plant(rng)
        t = rng.uniform(0, 100)
        plant.start(values, start_time=t)
        xddot, d = plant.get("xddot"), plant.get("d")
        p = sym.physical_vector(values)
        b = sym.channel_vector(values, "b", PLANT)
        x, xdot = sym.channel_vector(values, "x0", PLANT), sym.channel_vector(values, "xdot0", PLANT)
        u = np.array([values[f"u[{i + 1}]"] for i in range(4)])
        dist = sym.disturbance_vector(values)
        expected = np.asarray(sym.accelerations(t, x, xdot, u, p, b, dist)).ravel()
        d_expected = np.asarray(sym.disturbance(t, dist)[0]).ravel()
        f = np.asarray(sym.f(x, xdot, p)).ravel()
        gu = np.asarray(sym.g(x, p, b) @ u).ravel()
        scale = np.abs(f) + np.abs(gu) + np.abs(d_expected)  # the sum cancels: relative to its terms
        np.testing.assert_allclose(d, d_expected, rtol=0, atol=1e-12 * np.abs(dist[:8]).sum() + 1e-300)
        err = np.abs(xddot - expected)
        assert np.all(err <= 1e-12 * scale), f"xddot off by {err} on term scales {scale}"


# ----------------------------------------------------------------- (2) trajectory

def cvodes_step(hold: float) -> ca.Function:
    """One zero-order-hold interval of Eq. (1) by CVODES at tight tolerances; the
    interval's start time is a parameter so the disturbance sees absolute time."""
    tau, X = ca.SX.sym("tau"), ca.SX.sym("X", 8)
    u, t0 = ca.SX.sym("u", 4), ca.SX.sym("t0")
    p, b, dist = ca.SX.sym("p", 7), ca.SX.sym("b", 4), ca.SX.sym("dist", 24)
    rhs = sym.plant_ode(t0 + tau, X, u, p, b, dist)
    dae = {"t": tau, "x": X, "p": ca.vertcat(u, t0, p, b, dist), "ode": rhs}
    return ca.integrator("zoh", "cvodes", dae, 0.0, hold, {"abstol": 1e-13, "reltol": 1e-13, "max_num_steps": 100000})


def paper_disturbance() -> dict[str, float]:
    amp = np.array([[0.5, 0.2], [0.05, 0.02], [0.05, 0.03], [0.01, 0.005]])
    freq = np.array([[0.3, 1.1], [0.2, 0.7], [0.25, 0.9], [0.15, 0.5]])
    phase = np.array([[0.0, 1.0], [0.5, -0.3], [1.2, 0.2], [-0.7, 2.0]])
    return sinusoids(amp, freq, phase)


def test_plant_trajectory_equals_cvodes(plant: Slave) -> None:
    hold, t_end = 0.05, 40.0
    values: dict[str, object] = {**PAPER_B, **paper_disturbance(), "h_int": 1e-3}
    plant.start(values)
    plant.fmu.exitInitializationMode()
    p, b = sym.physical_vector(values), sym.channel_vector(values, "b", PLANT)
    dist = sym.disturbance_vector(values)
    step = cvodes_step(hold)
    X = np.concatenate([plant.get("x"), plant.get("xdot")])
    m, grav = float(p[0]), float(p[5])
    worst, scale = np.zeros(8), np.ones(8)
    for k in range(int(round(t_end / hold))):
        t = k * hold
        u = np.array([m * grav / 0.8 * (1 + 0.01 * math.sin(0.7 * t)), 0.02 * math.sin(0.3 * t),
                      -0.02 * math.cos(0.25 * t), 0.002 * math.sin(0.35 * t + 0.4)])
        plant.set(channels("u", u))
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=hold)
        X = np.asarray(step(x0=X, p=np.concatenate([u, [t], p, b, dist]))["xf"]).ravel()
        fmu_X = np.concatenate([plant.get("x"), plant.get("xdot")])
        scale = np.maximum(scale, np.abs(X))
        worst = np.maximum(worst, np.abs(fmu_X - X))
    # Per state, relative to its own peak (at least 1): z falls ~1 km, the angles stay < 1 rad.
    assert np.all(worst / scale <= 1e-8), f"max deviation {worst} on scales {scale}"


# ----------------------------------------------------------------- (3) the integral-form law

def random_controller(rng: np.random.Generator, reference: int) -> dict[str, object]:
    values: dict[str, object] = {
        "m": rng.uniform(1, 10), "l": rng.uniform(0.2, 1), "Jx": rng.uniform(0.005, 1),
        "Jy": rng.uniform(0.005, 1), "Jz": rng.uniform(0.005, 1), "yaw_uses_l": bool(rng.integers(2)),
        "reference": reference, "h_int": float(10 ** rng.uniform(-3, -1.5)),
    }
    for base, lo, hi in (("k1", 0.1, 10), ("beta", 0, 5), ("alpha1", 0.1, 5), ("alpha2", 0.1, 5), ("v0", -50, 50)):
        values |= channels(base, rng.uniform(lo, hi, 4))
    for base, lo, hi in (("ref_offset", -5, 5), ("ref_rate", -1, 1), ("ref_amp", -1, 1),
                         ("ref_omega", 0, 3), ("ref_phase", -3, 3)):
        values |= channels(base, rng.uniform(lo, hi, 4))
    return values


def random_inputs(rng: np.random.Generator) -> dict[str, float]:
    x = [rng.uniform(-10, 10), *rng.uniform(-1.5, 1.5, 2), rng.uniform(-3, 3)]
    return (channels("x", x) | channels("xdot", rng.uniform(-3, 3, 4))
            | channels("x_d_in", rng.uniform(-3, 3, 4)) | channels("x_d_dot_in", rng.uniform(-3, 3, 4)))


def law_reference(values: Mapping[str, object], inputs: Mapping[str, float]) -> np.ndarray:
    """The reference vector CasADi sees: the parametric one, or for reference = 1 the
    inputs as a constant-rate reference evaluated at t = 0 (x_d = offset, x_d_dot = rate)."""
    if values["reference"] == 0:
        return sym.reference_vector(values)
    return np.concatenate([[inputs[f"x_d_in[{i + 1}]"] for i in range(4)],
                           [inputs[f"x_d_dot_in[{i + 1}]"] for i in range(4)], np.zeros(12)])


def internal_grid(t0: float, big_h: float, h: float) -> list[float]:
    """The FMI layer's internal step points of one doStep: t0 + k h, last step partial."""
    points, k, t = [t0], 0, t0
    while t < t0 + big_h:
        target = t0 + (k + 1) * h
        if target > t0 + big_h - 1e-9 * h:
            target = t0 + big_h
        k += 1
        points.append(target)
        t = target
    return points


def test_controller_u_equals_integral_law(controller: Slave) -> None:
    rng = np.random.default_rng(3)
    for n in range(400):
        values = random_controller(rng, reference=n % 2)
        t0 = float(rng.uniform(0, 50))
        p, gains = sym.physical_vector(values, CONTROLLER), sym.gains_vector(values)
        v0 = sym.channel_vector(values, "v0", CONTROLLER)
        inputs = random_inputs(rng)
        controller.start({**values, **inputs}, start_time=t0)
        controller.fmu.exitInitializationMode()

        def state(t: float, inp: Mapping[str, float]) -> tuple[np.ndarray, ...]:
            x = np.array([inp[f"x[{i + 1}]"] for i in range(4)])
            xdot = np.array([inp[f"xdot[{i + 1}]"] for i in range(4)])
            tt = t if values["reference"] == 0 else 0.0
            return tt, x, xdot, law_reference(values, inp)

        tt, x, xdot, ref = state(t0, inputs)
        e2_0 = np.asarray(sym.e2_of(tt, x, xdot, ref, gains)).ravel()
        integral, t = np.zeros(4), t0
        for _ in range(int(rng.integers(1, 6))):
            big_h = float(rng.uniform(1e-3, 0.05))
            grid = internal_grid(t, big_h, float(values["h_int"]))
            for a, c in zip(grid[:-1], grid[1:]):  # left rectangle with the held inputs
                tt, x, xdot, ref = state(a, inputs)
                integral += (c - a) * np.asarray(sym.integrand(tt, x, xdot, ref, gains)).ravel()
            controller.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=big_h)
            t += big_h
            inputs = random_inputs(rng)
            controller.set(inputs)
        tt, x, xdot, ref = state(t, inputs)
        u, v, e2 = (np.asarray(a).ravel() for a in sym.integral_law(tt, x, xdot, p, ref, gains, v0, e2_0, integral))
        k1 = sym.channel_vector(values, "k1", CONTROLLER)
        scale = np.abs(v0) + (k1 + 1) * (np.abs(e2) + np.abs(e2_0)) + np.abs(integral) + 1.0
        np.testing.assert_allclose(controller.get("e2"), e2, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(controller.get("v"), v, rtol=0, atol=1e-12 * scale.max())
        go = np.diag(np.asarray(sym.g_o(x, p)))
        np.testing.assert_allclose(controller.get("u"), u, rtol=0, atol=1e-12 * (scale / go).max())


# ----------------------------------------------------------------- (4) udot form (16) vs integral form

def closed_loop(plant: Slave, controller: Slave, dt: float, t_end: float) -> dict[str, np.ndarray]:
    """The paper's run (b of Section V, no noise, reference (39)) with the two FMUs,
    Gauss-Seidel at step dt: plant outputs -> controller -> u -> plant."""
    plant_values = {**PAPER_B, "h_int": dt}
    controller_values = {"h_int": dt}
    plant.start(plant_values)
    plant.fmu.exitInitializationMode()
    x, xdot = plant.get("x"), plant.get("xdot")
    controller.start(controller_values | channels("x", x) | channels("xdot", xdot))
    controller.fmu.exitInitializationMode()
    n = int(round(t_end / dt))
    rec = {k: np.zeros((n + 1, 4)) for k in ("x", "xdot", "u")}
    vr_in = controller.vr([f"x[{i + 1}]" for i in range(4)] + [f"xdot[{i + 1}]" for i in range(4)])
    vr_u_c, vr_u_p = controller.vr([f"u[{i + 1}]" for i in range(4)]), plant.vr([f"u[{i + 1}]" for i in range(4)])
    vr_out = plant.vr([f"x[{i + 1}]" for i in range(4)] + [f"xdot[{i + 1}]" for i in range(4)])
    for k in range(n + 1):
        y = plant.fmu.getReal(vr_out)
        controller.fmu.setReal(vr_in, y)
        u = controller.fmu.getReal(vr_u_c)
        plant.fmu.setReal(vr_u_p, u)
        rec["x"][k], rec["xdot"][k], rec["u"][k] = y[:4], y[4:], u
        if k < n:
            plant.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
            controller.fmu.doStep(currentCommunicationPoint=k * dt, communicationStepSize=dt)
    rec["t"] = np.arange(n + 1) * dt
    return rec


def udot_along(rec: dict[str, np.ndarray], dt: float) -> np.ndarray:
    """u of the udot form (16), integrated by CVODES interval by interval along the
    recorded run: each interval starts from the FMU's recorded x, xdot under the held
    u the plant received, so r uses the plant's true xddot; u of (16) is carried over."""
    plant_values = dict(PAPER_B)
    p_true, b = sym.physical_vector(plant_values), sym.channel_vector(plant_values, "b", PLANT)
    p_nom, ref, gains = sym.physical_vector({}, CONTROLLER), sym.reference_vector({}), sym.gains_vector({})
    dist = np.zeros(24)
    tau, X, uc = ca.SX.sym("tau"), ca.SX.sym("X", 8), ca.SX.sym("uc", 4)
    held, t0 = ca.SX.sym("held", 4), ca.SX.sym("t0")
    t = t0 + tau
    x, xdot = X[:4], X[4:]
    xddot = sym.accelerations(t, x, xdot, held, p_true, b, dist)
    ode = ca.vertcat(xdot, xddot, sym.udot_law(t, x, xdot, xddot, uc, p_nom, ref, gains))
    dae = {"t": tau, "x": ca.vertcat(X, uc), "p": ca.vertcat(held, t0), "ode": ode}
    step = ca.integrator("udot16", "cvodes", dae, 0.0, dt, {"abstol": 1e-11, "reltol": 1e-10,
                                                            "max_num_steps": 100000})
    Xk, uk, heldk, tk = ca.MX.sym("X", 8), ca.MX.sym("u", 4), ca.MX.sym("held", 4), ca.MX.sym("t0")
    nxt = step(x0=ca.vertcat(Xk, uk), p=ca.vertcat(heldk, tk))["xf"][8:]
    one = ca.Function("one", [uk, Xk, heldk, tk], [nxt])
    n = len(rec["t"]) - 1
    acc = one.mapaccum("acc", n)
    states = np.hstack([rec["x"], rec["xdot"]])[:n].T
    out = acc(rec["u"][0], states, rec["u"][:n].T, rec["t"][:n].reshape(1, -1))
    return np.vstack([rec["u"][0], np.asarray(out).T])


def quadrature_bound(rec: dict[str, np.ndarray], dt: float) -> np.ndarray:
    """First-order bound on |v of (16) - v of the FMU| along the run, shape (N, 4).

    Both forms share v0 - (k1+1)(e2 - e2_0); they differ only in how the
    integral of F = (k1+1) alpha2 e2 + beta sgn(e2) is taken: exactly in (16),
    by the FMU's left rectangle rule. Per interval that error is at most
    h |e2_{k+1} - e2_k| (k1+1) alpha2 on a monotone piece of e2, plus 2 beta h
    where e2 changes sign (the sgn term is exact on the other intervals).
    """
    gains = sym.gains_vector({})
    k1, alpha2, beta = gains[:4], gains[8:12], gains[12:]
    n = len(rec["t"])
    e2 = np.asarray(sym.e2_of.map(n)(rec["t"].reshape(1, -1), rec["x"].T, rec["xdot"].T,
                                     sym.reference_vector({}), gains)).T
    crossings = np.sign(e2[1:]) != np.sign(e2[:-1])
    per_step = (k1 + 1) * alpha2 * np.abs(np.diff(e2, axis=0)) + 2 * beta * crossings
    return np.vstack([np.zeros(4), dt * np.cumsum(per_step, axis=0)])


def test_udot_form_matches_integral_form(plant: Slave, controller: Slave) -> None:
    """Both forms are one law: along the paper's 40 s run, u of (16) integrated by
    CVODES and u of the FMU's integral form differ by no more than the FMU's
    first-order quadrature error (quadrature_bound), at every sample."""
    dt = 1e-3
    rec = closed_loop(plant, controller, dt, 40.0)
    u16 = udot_along(rec, dt)
    p_nom = sym.physical_vector({}, CONTROLLER)
    g_o = np.array([np.diag(np.asarray(sym.g_o(x, p_nom))) for x in rec["x"]])
    dv = np.abs(u16 - rec["u"]) * g_o
    bound = quadrature_bound(rec, dt)
    excess = dv - (bound + 1e-6)  # 1e-6: CVODES' tolerance over the run
    assert np.all(excess <= 0), f"worst excess {excess.max():.3e} at sample {np.unravel_index(excess.argmax(), dv.shape)}"
    # The bound is O(h) and not vacuous: at 1 ms the forms agree to a few percent of each input's peak.
    assert np.all(np.max(dv / g_o, axis=0) <= 0.1 * np.max(np.abs(rec["u"]), axis=0))


# ----------------------------------------------------------------- (5) CasADi's derivatives

def test_g_o_dot_agrees_with_finite_differences() -> None:
    rng = np.random.default_rng(5)
    for _ in range(200):
        values = random_plant(rng)
        p = sym.physical_vector(values)
        x = sym.channel_vector(values, "x0", PLANT)
        xdot = sym.channel_vector(values, "xdot0", PLANT)
        h = 1e-6
        fd = (np.asarray(sym.g_o(x + h * xdot, p)) - np.asarray(sym.g_o(x - h * xdot, p))) / (2 * h)
        np.testing.assert_allclose(np.asarray(sym.g_o_dot(x, xdot, p)), fd, rtol=1e-6, atol=1e-8)


def test_fdot_and_reference_derivatives_agree_with_finite_differences() -> None:
    rng = np.random.default_rng(6)
    for _ in range(100):
        values = random_plant(rng)
        p = sym.physical_vector(values)
        x, xdot = sym.channel_vector(values, "x0", PLANT), sym.channel_vector(values, "xdot0", PLANT)
        xddot = rng.uniform(-5, 5, 4)
        h = 1e-6
        fd = (np.asarray(sym.f(x + h * xdot, xdot + h * xddot, p))
              - np.asarray(sym.f(x - h * xdot, xdot - h * xddot, p))) / (2 * h)
        np.testing.assert_allclose(np.asarray(sym.fdot(x, xdot, xddot, p)), fd, rtol=1e-6, atol=1e-7)
        ref, t = sym.reference_vector(random_controller(rng, 0)), float(rng.uniform(0, 50))
        derivs = [np.asarray(a).ravel() for a in sym.reference(t, ref)]
        plus, minus = sym.reference(t + h, ref), sym.reference(t - h, ref)
        for k in range(3):
            fd_k = (np.asarray(plus[k]).ravel() - np.asarray(minus[k]).ravel()) / (2 * h)
            np.testing.assert_allclose(derivs[k + 1], fd_k, rtol=1e-6, atol=1e-7)


def test_open_loop_error_system_12_splits_rdot_exactly() -> None:
    """(12) with Nd of (13) and N-tilde of (14) equals r's derivative straight from
    its definition (6) along Eq. (1): the split of the paper's error system is exact."""
    rng = np.random.default_rng(7)
    for _ in range(200):
        pv, cv = random_plant(rng), random_controller(rng, 0)
        p, b, dist = sym.physical_vector(pv), sym.channel_vector(pv, "b", PLANT), sym.disturbance_vector(pv)
        ref, gains = sym.reference_vector(cv), sym.gains_vector(cv)
        x, xdot = sym.channel_vector(pv, "x0", PLANT), sym.channel_vector(pv, "xdot0", PLANT)
        u, udot, t = rng.uniform(-20, 20, 4), rng.uniform(-20, 20, 4), float(rng.uniform(0, 50))
        xddot = sym.accelerations(t, x, xdot, u, p, b, dist)
        split = np.asarray(sym.rdot_open_loop(t, x, xdot, xddot, u, udot, p, b, ref, dist, gains)).ravel()
        direct = np.asarray(sym.rdot_definition(t, x, xdot, u, udot, p, b, ref, dist, gains)).ravel()
        np.testing.assert_allclose(split, direct, rtol=1e-9, atol=1e-9 * (1 + np.abs(direct).max()))


# ----------------------------------------------------------------- theorem quantities

def test_theorem_on_the_paper_parameters() -> None:
    report = theorem.verify(PAPER_B, {}, 40.0)
    assert report.epsilon.eps_norm == pytest.approx(0.2)
    assert report.epsilon.eps_proof == pytest.approx(0.5)
    assert report.holds
    # psi: f_psi = 0 for Jx = Jy, so Nd = -x_d''' and its sup is amp omega^3.
    psi = report.bounds[3]
    for sup, exact in ((psi.zeta_Nd, math.radians(20) * 0.1 ** 3), (psi.zeta_Nd_dot, math.radians(20) * 0.1 ** 4)):
        assert sup.lower <= exact * (1 + 1e-12) and sup.upper >= exact
        assert sup.lower == pytest.approx(exact, rel=1e-4) and sup.upper == pytest.approx(exact, rel=1e-4)


def test_theorem_refuses_a_bound_for_gaussian_noise() -> None:
    report = theorem.verify({**PAPER_B, "sigma_d[2]": 0.7}, {}, 40.0)
    assert report.bounds[1].zeta_Nd is None and "not differentiable" in report.bounds[1].reason
    assert not report.beta[1].holds and not report.holds
    assert report.euclidean_bound.zeta_Nd is None and not report.euclidean.holds
    assert [c.status for c in report.conditions if c.name == "Assumption 2"] == ["fails"]
    assert report.bounds[0].zeta_Nd is not None


def test_theorem_beta_too_small_fails() -> None:
    dist = {"sin_amp[2,1]": 1.0, "sin_freq[2,1]": 1.0}
    report = theorem.verify({**PAPER_B, **dist}, {}, 40.0)
    # Nd_phi ~ d_dot = 2 pi, Nd_dot ~ (2 pi)^2: (19) needs beta ~ 2 (2 pi + 4 pi^2) >> 1.
    assert not report.beta[1].holds and report.beta[1].margin < 0
    assert report.beta[1].rhs == pytest.approx(2 * (2 * math.pi + 4 * math.pi ** 2), rel=1e-2)


def test_assumption_checks_on_a_trajectory() -> None:
    t = np.linspace(0, 10, 101)
    x = np.zeros((101, 4))
    x[:, 1] = np.linspace(0, 1.6, 101)
    a1, a3 = theorem.check_assumptions(t, x, {})
    assert not a1.holds and a3.holds and "unbounded" in a3.note and a3.on_run_only
