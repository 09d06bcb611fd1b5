"""The plant against an independent integration of SPEC section 1's equations,
and its seeded Gaussian disturbance (issue 2, Tests)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fmu_support import named, vector

M, L, JX, JY, JZ, G = 6.804, 0.6768, 0.6768, 0.8, 0.3, 9.81
B = np.array([0.8, 0.5, 0.7, 0.6])
X0 = np.array([0.0, 0.1, 0.1, 0.1])
XDOT0 = np.array([0.5, 0.2, -0.15, 0.6])
AMP = np.array([[0.3, 0.1], [0.2, 0.05], [0.25, 0.1], [0.1, 0.2]])
FREQ = np.array([[0.5, 1.3], [0.4, 1.1], [0.7, 0.9], [0.3, 1.7]])
PHASE = np.array([[0.2, 1.0], [0.0, 2.0], [1.5, 0.3], [0.7, 0.1]])
SEGMENT, SEGMENTS = 0.1, 40


def plant_parameters() -> dict[str, float]:
    p = {"m": M, "l": L, "Jx": JX, "Jy": JY, "Jz": JZ, "g_grav": G, "h_int": 0.001}
    p |= named("b", B) | named("x0", X0) | named("xdot0", XDOT0)
    for i in range(4):
        for j in range(2):
            p[f"sin_amp[{i + 1},{j + 1}]"] = AMP[i, j]
            p[f"sin_freq[{i + 1},{j + 1}]"] = FREQ[i, j]
            p[f"sin_phase[{i + 1},{j + 1}]"] = PHASE[i, j]
    return p


def rhs(t: float, s: np.ndarray, u: np.ndarray) -> np.ndarray:
    """SPEC eqs. (1), (3), (4), (10) with the sum-of-sinusoids disturbance, written afresh."""
    z, phi, theta, psi, zd, phid, thetad, psid = s
    d = (AMP * np.sin(2 * np.pi * FREQ * t + PHASE)).sum(axis=1)
    f = np.array([-G, thetad * psid * (JY - JZ) / JX, phid * psid * (JZ - JX) / JY, thetad * phid * (JX - JY) / JZ])
    g = np.array([np.cos(theta) * np.cos(phi) / M, L / JX, L / JY, L / JZ]) * B
    return np.concatenate([s[4:], f + g * u + d])


def input_sequence() -> np.ndarray:
    """Piecewise constant u, a new value every SEGMENT s: hover thrust and small torques."""
    rng = np.random.default_rng(12)
    hover = M * G / (B[0] * np.cos(0.1) ** 2)
    u = rng.uniform(-0.4, 0.4, size=(SEGMENTS, 4))
    u[:, 0] = hover + rng.uniform(-5.0, 5.0, size=SEGMENTS)
    return u


def test_plant_matches_solve_ivp(plant, new):
    inst = new(plant, plant_parameters() | named("u", input_sequence()[0]))
    u_vr = [plant.vr(n) for n in vector("u")]
    y_vr = [plant.vr(n) for n in vector("x") + vector("xdot")]
    s = np.concatenate([X0, XDOT0])
    worst = 0.0
    for k, u in enumerate(input_sequence()):
        t0 = k * SEGMENT
        inst.slave.setReal(u_vr, list(u))
        inst.slave.doStep(t0, SEGMENT)
        sol = solve_ivp(rhs, (t0, t0 + SEGMENT), s, method="DOP853", rtol=1e-12, atol=1e-12, args=(u,))
        s = sol.y[:, -1]
        worst = max(worst, float(np.max(np.abs(inst.reals(y_vr) - s))))
    assert np.max(np.abs(s[1:3])) > 0.2 and np.min(np.abs(s[5:])) > 0.05    # a run where f and g_o(x) matter
    assert worst < 1e-9, worst


NOISE = {"sigma_d[1]": 1.0, "sigma_d[2]": 0.5, "sigma_d[3]": 0.7, "sigma_d[4]": 0.3,
         "x0[2]": 0.0, "x0[3]": 0.0}


def noise_samples(new, plant, seed: int, n: int, t_d: float, step: float | None = None) -> np.ndarray:
    """d(t) read at n communication points `step` apart (default: one per noise sample)."""
    step = step or t_d
    inst = new(plant, NOISE | {"seed": seed, "T_d": t_d, "h_int": min(t_d, 0.001)})
    d_vr = [plant.vr(name) for name in vector("d")]
    rows = [inst.reals(d_vr)]
    for k in range(n - 1):
        inst.slave.doStep(k * step, step)
        rows.append(inst.reals(d_vr))
    return np.array(rows)


def test_same_seed_same_noise_other_seed_other_noise(plant, new):
    a = noise_samples(new, plant, seed=42, n=300, t_d=0.01)
    b = noise_samples(new, plant, seed=42, n=300, t_d=0.01)
    c = noise_samples(new, plant, seed=43, n=300, t_d=0.01)
    assert np.array_equal(a, b)
    assert np.all(a != c)


def test_noise_is_held_over_its_period(plant, new):
    d = noise_samples(new, plant, seed=5, n=100, t_d=0.01, step=0.001)
    held = d.reshape(10, 10, 4)
    assert np.all(held == held[:, :1, :])                   # constant within each period of 10 ms
    assert np.all(np.diff(held[:, 0, :], axis=0) != 0)       # a new sample at every period


def test_noise_statistics_are_sane(plant, new):
    sigma = np.array([NOISE[f"sigma_d[{i}]"] for i in range(1, 5)])
    n = 20000
    d = noise_samples(new, plant, seed=2012, n=n, t_d=1e-4)
    z = d / sigma
    # 5 standard errors: this seed's first 10,000 samples of channel 2 sit at 4 (4e6 samples of
    # the generator itself, checked in C, are all within 2.6).
    assert np.all(np.abs(z.mean(axis=0)) < 5 / np.sqrt(n))
    assert np.all(np.abs(z.std(axis=0) - 1) < 0.03)
    lag1 = [np.corrcoef(z[:-1, i], z[1:, i])[0, 1] for i in range(4)]
    assert np.all(np.abs(lag1) < 0.04)
    assert np.all(np.abs(np.corrcoef(z.T) - np.eye(4)) < 0.04)
    assert 0.04 < np.mean(np.abs(z) > 2) < 0.052           # Gaussian tails: P(|z| > 2) = 0.0455
