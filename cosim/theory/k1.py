""""k1 large enough": a necessary condition, in the channels whose error system is linear.

Theorem 1 asks k1 "sufficiently large" without a number: the proof's threshold depends on rho of
(15), which is not computed. What can be derived (README, "k1 large enough: a necessary
condition"): in a channel i whose f_i of (3) is constant (z always; phi when the plant's Jy = Jz,
theta when Jz = Jx, psi when Jx = Jy), the closed loop (17) with Nd_i = 0 is, in e1, e2 and p = e2_dot,

    e2_ddot = -(kappa - alpha1) p - (kappa alpha2 + alpha1^2) e2 + alpha1^3 e1 - b beta sgn(e2),
    kappa = b_i (k1_i + 1),

and for kappa < alpha1 the Chetaev function W = p^2/2 + b beta |e2| - (alpha1 - kappa) e2 p / 2 - sigma e1^2 / 2
shows its origin unstable. The proof's condition on k1 does not depend on d (rho bounds N-tilde
of (14), which has no d in it), and where it holds it makes V non-increasing, the origin stable:
so where kappa < alpha1 no k1 the proof admits exists, and "k1 large enough" fails.
Elsewhere the condition is only necessary: it holding does not make k1 large enough.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from cosim.theory import symbolic as sym

Values = Mapping[str, object]


@dataclass(frozen=True)
class ChannelGain:
    """The necessary condition b_i (k1_i + 1) >= alpha1_i in one channel; holds None where it is not derived."""

    channel: str
    linear: bool          # f_i is constant for the plant's own parameters
    loop_gain: float      # kappa = b_i (k1_i + 1), b_i the Delta_g the law sees
    alpha1: float
    holds: bool | None

    def to_dict(self) -> dict:
        return asdict(self)


def constant_f(plant: Values) -> list[bool]:
    """Which f_i of (3) are constant for the plant's parameters: f_z is -g_grav, and each attitude f_i is a
    constant times the product of the other two rates, so f_i is constant iff it is the same at rest and at
    unit rates (exactly: the constant is a difference of the plant's inertias over one of them)."""
    p = sym.physical_vector(plant, "QuadrotorPlant")
    x = np.zeros(sym.N_DOF)
    rest, moving = (np.asarray(sym.f(x, rates, p)).ravel() for rates in (np.zeros(sym.N_DOF), np.ones(sym.N_DOF)))
    return [bool(a == b) for a, b in zip(rest, moving)]


def necessary(plant: Values, controller: Values, b: Sequence[float]) -> list[ChannelGain]:
    """b_i (k1_i + 1) >= alpha1_i per channel, b the diagonal of Delta_g (cosim.theory.theorem.Epsilon.b)."""
    k1 = sym.channel_vector(controller, "k1", "RiseController")
    alpha1 = sym.channel_vector(controller, "alpha1", "RiseController")
    out = []
    for i, (channel, linear) in enumerate(zip(sym.CHANNELS, constant_f(plant))):
        kappa = float(b[i] * (k1[i] + 1.0))
        out.append(ChannelGain(channel, linear, kappa, float(alpha1[i]), bool(kappa >= alpha1[i]) if linear else None))
    return out


def failures(checks: Sequence[ChannelGain]) -> str | None:
    """The sentence of the channels where the necessary condition fails, or None."""
    failed = [c for c in checks if c.holds is False]
    if not failed:
        return None
    return ("; ".join(f"{c.channel}: b_i (k1_i + 1) = {c.loop_gain:.4g} < alpha1_i = {c.alpha1:g}" for c in failed)
            + ": in a channel whose f_i is constant this makes the error system's origin unstable, which no k1 "
              "the proof admits allows (necessary: b_i (k1_i + 1) >= alpha1_i)")


def passed(checks: Sequence[ChannelGain]) -> str:
    """What the necessary condition says where it holds, for the not-checked line."""
    held = [c for c in checks if c.holds]
    if not held:
        return "the necessary condition b_i (k1_i + 1) >= alpha1_i applies to no channel (every f_i varies)"
    return ("the necessary condition b_i (k1_i + 1) >= alpha1_i holds in "
            + ", ".join(f"{c.channel} ({c.loop_gain:.4g} >= {c.alpha1:g})" for c in held)
            + ", the channels whose f_i is constant; it is not sufficient")
