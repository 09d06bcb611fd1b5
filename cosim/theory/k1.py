""""k1 large enough": what the proof's condition (32) decides per channel (README, "k1 large enough").

(32) reads V' <= -(lambda0 - rho^2 / (4 eps0 k1)) |z|^2 with lambda0 = min(alpha1 - 1/2, alpha2 - 1/2, eps0);
per channel (beta, alpha1, alpha2, Delta_g diagonal) eps0_i = b_i. Three things follow:

- lambda0_i <= 0 (alpha1_i or alpha2_i <= 1/2): no k1, however large, meets (32): fails, in every channel;
- where f_i of (3) is constant (z always; phi when Jy = Jz, theta when Jz = Jx, psi when Jx = Jy),
  N-tilde_i of (14) is alpha1 e1'' + alpha2 e2' + e2 = (a1 + a2) r + (1 - a1^2 - a1 a2 - a2^2) e2 + a1^3 e1,
  so rho_i of (15) is the constant sqrt((a1 + a2)^2 + (1 - a1^2 - a1 a2 - a2^2)^2 + a1^6), D of (34) is
  the whole space, and k1_i > rho_i^2 / (4 eps0_i lambda0_i) is the proof's sufficient threshold: met,
  it holds in that channel; not met, it is not established (sufficient only);
- a necessary condition kappa = b_i (k1_i + 1) >= alpha1_i: where it fails, the error system (17) has
  an unstable origin (a Chetaev function), which the proof's condition, independent of d, would make
  stable. It is derived where channel i's error system is linear plus sgn: f_i constant, or at a set
  point of the other attitude channels (their desired rates zero, so that tracking them exactly is
  invariant and makes f_i(x) = f_i(x_d) there). Elsewhere a failing kappa is reported as a doubt, not a
  failure: the derivation does not cover it.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from cosim.theory import symbolic as sym

Values = Mapping[str, object]

# Each attitude f_i is c_i times the product of the other two attitude rates (symbolic._f_expr).
_PARTNERS = {1: (2, 3), 2: (1, 3), 3: (1, 2)}
_C_TEXT = {1: "(Jy - Jz)/Jx", 2: "(Jz - Jx)/Jy", 3: "(Jx - Jy)/Jz"}


@dataclass(frozen=True)
class ChannelGain:
    """What (32) and the necessary condition say about k1 in one channel."""

    channel: str
    linear: bool          # f_i is constant (c_i = 0): rho_i is explicit
    coupling: float       # c_i of f_i = c_i (product of the other two rates); 0 in z
    applies: bool         # the necessary condition is derived here (linear, or the partners at a set point)
    loop_gain: float      # kappa = b_i (k1_i + 1), b_i the Delta_g the law sees
    b: float              # eps0_i of (32) in the per-channel reading
    alpha1: float
    alpha2: float
    holds: bool | None    # kappa >= alpha1 where it applies, else None
    k1: float
    lambda0: float        # min(alpha1 - 1/2, alpha2 - 1/2, eps0), eps0 = b_i
    rho: float | None     # rho_i of (15), where f_i is constant
    threshold: float | None   # rho^2 / (4 eps0 lambda0): (32)'s k1 where rho is explicit and lambda0 > 0
    sufficient: bool | None   # k1 > threshold
    why_not: str = ""     # where the necessary condition does not apply: why

    @property
    def k1_needed(self) -> float:
        """The smallest k1_i the necessary condition admits: alpha1_i / b_i - 1."""
        return self.alpha1 / self.b - 1.0 if self.b > 0 else math.inf

    def to_dict(self) -> dict:
        return {**asdict(self), "k1_needed": self.k1_needed}


def couplings(plant: Values) -> list[float]:
    """c_i of f_i = c_i (product of the other two attitude rates), 0 in z, from sym.f itself: f_i at unit
    rates minus f_i at rest (the plant's own parameters)."""
    p = sym.physical_vector(plant, "QuadrotorPlant")
    x = np.zeros(sym.N_DOF)
    rest, moving = (np.asarray(sym.f(x, rates, p)).ravel() for rates in (np.zeros(sym.N_DOF), np.ones(sym.N_DOF)))
    return [float(b - a) for a, b in zip(rest, moving)]


def constant_f(plant: Values) -> list[bool]:
    """Which f_i of (3) are constant for the plant's parameters (c_i = 0 exactly: a difference of inertias)."""
    return [c == 0.0 for c in couplings(plant)]


def resting(controller: Values) -> list[bool]:
    """Per channel, x_d_dot = 0 for all t: ref_rate = 0 and no sinusoid (amplitude or omega 0); none when the
    reference comes from the controller's inputs (unknown here)."""
    ref = sym.reference_vector(controller).reshape(len(sym.REFERENCE), sym.N_DOF)
    external = sym._lookup(controller, sym.start_values("RiseController"), "reference") == 1
    rate, amp, omega = (ref[sym.REFERENCE.index(n)] for n in ("ref_rate", "ref_amp", "ref_omega"))
    return [not external and rate[i] == 0 and (amp[i] == 0 or omega[i] == 0) for i in range(sym.N_DOF)]


def _why_not(i: int, c: Sequence[float], rest: Sequence[bool]) -> str:
    """Why channel i's error system is not linear plus sgn on an invariant set, or "" when it is. Tracking
    channels j and k exactly stays invariant when f_j(x) - f_j(x_d) = c_j x_d,k' (w_i - x_d,i') and the same
    for k vanish there, i.e. c_j = 0 or x_d,k' = 0, and c_k = 0 or x_d,j' = 0; then f_i(x) = f_i(x_d)."""
    if c[i] == 0.0:
        return ""
    j, k = _PARTNERS[i]
    if (c[j] == 0.0 or rest[k]) and (c[k] == 0.0 or rest[j]):
        return ""
    name = sym.CHANNELS[i]
    return (f"f_{name} = c ({' '.join(sym.CHANNELS[n] + 'dot' for n in _PARTNERS[i])}) varies, "
            f"c = {_C_TEXT[i]} = {c[i]:.3g}, and the desired {sym.CHANNELS[j]} and {sym.CHANNELS[k]} rates "
            f"are not both 0 (a set point)")


def _rho(alpha1: float, alpha2: float) -> float:
    """rho_i of (15) where f_i is constant: |N-tilde_i| <= rho_i |(e1, e2, r)| by Cauchy-Schwarz."""
    return math.sqrt((alpha1 + alpha2) ** 2 + (1 - alpha1 ** 2 - alpha1 * alpha2 - alpha2 ** 2) ** 2 + alpha1 ** 6)


def necessary(plant: Values, controller: Values, b: Sequence[float]) -> list[ChannelGain]:
    """Per channel: lambda0, the necessary condition, and (32)'s threshold where rho is explicit;
    b the diagonal of Delta_g (cosim.theory.theorem.Epsilon.b)."""
    k1 = sym.channel_vector(controller, "k1", "RiseController")
    alpha1 = sym.channel_vector(controller, "alpha1", "RiseController")
    alpha2 = sym.channel_vector(controller, "alpha2", "RiseController")
    c, rest = couplings(plant), resting(controller)
    out = []
    for i, channel in enumerate(sym.CHANNELS):
        kappa = float(b[i] * (k1[i] + 1.0))
        why = _why_not(i, c, rest)
        lambda0 = float(min(alpha1[i] - 0.5, alpha2[i] - 0.5, b[i]))
        rho = _rho(float(alpha1[i]), float(alpha2[i])) if c[i] == 0.0 else None
        threshold = rho ** 2 / (4 * b[i] * lambda0) if rho is not None and lambda0 > 0 else None
        out.append(ChannelGain(channel, c[i] == 0.0, c[i], not why, kappa, float(b[i]), float(alpha1[i]), float(alpha2[i]),
                               None if why else bool(kappa >= alpha1[i]), float(k1[i]), lambda0, rho,
                               None if threshold is None else float(threshold),
                               None if threshold is None else bool(k1[i] > threshold), why))
    return out


def failures(checks: Sequence[ChannelGain]) -> str | None:
    """The sentence of the channels where no k1 the proof admits can be this one, or None."""
    low = [c for c in checks if c.lambda0 <= 0]
    parts = [("lambda0 = min(alpha1_i - 1/2, alpha2_i - 1/2, eps0_i) <= 0 in "
              + ", ".join(f"{c.channel} ({c.lambda0:.4g}: {_smallest(c)})" for c in low)
              + ", so (32) V' <= -(lambda0 - rho^2/(4 eps0 k1)) |z|^2 is negative for no k1")] if low else []
    parts += [f"{c.channel}: b_i (k1_i + 1) = {c.loop_gain:.4g} < alpha1_i = {c.alpha1:g}: k1_i = {c.k1:g} is below "
              f"what the proof admits (at least alpha1_i / b_i - 1 = {c.k1_needed:.4g}; the error system's origin is "
              f"unstable)" for c in checks if c.holds is False]
    return "; ".join(parts) or None


def _smallest(c: ChannelGain) -> str:
    """The gains that make lambda0 <= 0."""
    names = [f"{n} = {v:g}" for n, v in (("alpha1_i", c.alpha1), ("alpha2_i", c.alpha2)) if v <= 0.5]
    return ", ".join(names + ([f"eps0_i = b_i = {c.b:g}"] if c.b <= 0 else []))


def doubts(checks: Sequence[ChannelGain]) -> str | None:
    """Channels where b_i (k1_i + 1) < alpha1_i but the derivation does not cover them: not a failure, yet the
    same gains fail where it does (f_i constant), so a verdict must not read as all clear."""
    parts = [f"{c.channel}: b_i (k1_i + 1) = {c.loop_gain:.4g} < alpha1_i = {c.alpha1:g} (k1_i needs "
             f"{c.k1_needed:.4g} where f_i is constant), not proven here: {c.why_not}"
             for c in checks if not c.applies and c.loop_gain < c.alpha1]
    return "; ".join(parts) or None


def established(checks: Sequence[ChannelGain]) -> bool:
    """(32) holds in every channel: only when every f_i is constant and k1_i exceeds each threshold."""
    return all(c.sufficient for c in checks)


def summary(checks: Sequence[ChannelGain]) -> str:
    """Per channel, (32)'s threshold where it is explicit, else why none is, and the necessary condition."""
    parts = []
    for c in checks:
        if c.threshold is not None:
            verdict = "holds" if c.sufficient else "not established"
            parts.append(f"{c.channel}: (32) needs k1 > rho^2/(4 eps0 lambda0) = {c.threshold:.4g} (rho {c.rho:.4g}, "
                         f"eps0 = b_i {c.b:.4g}, lambda0 {c.lambda0:.4g}), k1 = {c.k1:g}: {verdict}")
        else:
            parts.append(f"{c.channel}: no threshold (f_{c.channel} varies, c = {c.coupling:.3g}: rho of (15) is "
                         f"not computed)")
    held = [c for c in checks if c.holds]
    tail = ("; the necessary condition b_i (k1_i + 1) >= alpha1_i holds in "
            + ", ".join(f"{c.channel} ({c.loop_gain:.4g} >= {c.alpha1:g})" for c in held)) if held else ""
    return "; ".join(parts) + tail
