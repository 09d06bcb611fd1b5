"""The quantities of Theorem 1 (Ton and MacKunis, CDC 2012) for one scenario.

Given the plant's and the controller's parameters as plain dicts of
modelDescription names -> values, this module computes

- epsilon of Assumption 4 from b, both ways the paper can be read (SPEC section 3);
- zeta_Nd and zeta_Nd_dot per channel, the bounds of Eq. (15) on Nd of Eq. (13),
  over the controller's parametric reference and the plant's smooth disturbance;
- the right-hand side of the gain condition (19) against beta, per channel;
- Assumptions 1 and 3 over a simulated trajectory.

Everything is returned as plain dataclasses whose ``to_dict()`` is JSON-ready;
nothing is printed here, a CLI formats the table.

Reading of the seed's garbled text (SPEC section 3):
(11) reads 1 - eps <= ||Delta_g||_i_inf <= 1 + eps; for the diagonal Delta_g the
induced infinity norm is max_i |b_i|. The proof's step r' Delta_g r >=
(1 - eps)|r|^2 needs instead min_i b_i >= 1 - eps. (19) reads
beta > (zeta_Nd + zeta_Nd_dot / alpha2) / (1 - eps), applied per channel since
beta and alpha2 are diagonal. The verdict uses the proof's epsilon.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np

from cosim import symbolic as sym

Values = Mapping[str, object]

# Points per period of the fastest component, so that a sampled sup of a
# sinusoid is below the true sup by at most 1 - cos(pi / 200) ~ 1.2e-4 relative.
SAMPLES_PER_PERIOD = 200
NO_NOISE_BOUND = ("no bound exists: Gaussian noise (sigma_d > 0) is a held random sample, so d(t) is not "
                  "differentiable and its derivative is unbounded; Assumption 2 fails and (15) has no zeta")


@dataclass(frozen=True)
class Epsilon:
    """Assumption 4's epsilon from b, both readings; each eps is the smallest admissible value."""

    b: tuple[float, ...]
    eps_norm: float            # (11) as written: 1 - eps <= max b_i <= 1 + eps
    eps_proof: float           # the proof's need: 1 - eps <= min b_i, max b_i <= 1 + eps
    norm_holds: bool           # some eps in (0, 1) satisfies the reading
    proof_holds: bool
    note: str

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class ChannelBound:
    """zeta_Nd and zeta_Nd_dot of one channel; None with a reason when no bound exists."""

    channel: str
    zeta_Nd: float | None
    zeta_Nd_dot: float | None
    reason: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class BetaCheck:
    """(19) for one channel: beta > (zeta_Nd + zeta_Nd_dot / alpha2) / (1 - eps)."""

    channel: str
    beta: float
    alpha2: float
    rhs: float | None          # with the proof's eps (the verdict)
    rhs_norm: float | None     # with the eps of (11) as written, for comparison
    margin: float | None       # beta - rhs
    holds: bool
    reason: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class AssumptionCheck:
    """One assumption over a run: the worst value seen against its limit."""

    name: str
    holds: bool
    value: float
    limit: float | None
    note: str

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Report:
    """All of Theorem 1's conditions for one scenario; ``holds`` iff each one does."""

    epsilon: Epsilon
    bounds: list[ChannelBound]
    beta: list[BetaCheck]
    assumptions: list[AssumptionCheck] = field(default_factory=list)
    horizon: float = 0.0
    note: str = ""

    @property
    def failures(self) -> list[str]:
        """One sentence per condition that fails, for the exit status and the table."""
        out = []
        if not self.epsilon.proof_holds:
            out.append(f"Assumption 4: no eps in (0, 1) with 1 - eps <= min b_i ({min(self.epsilon.b):g}).")
        out += [f"(19) {c.channel}: " + (c.reason or f"beta = {c.beta:g} <= {c.rhs:g}")
                for c in self.beta if not c.holds]
        out += [f"{a.name}: {a.note}" for a in self.assumptions if not a.holds]
        return out

    @property
    def holds(self) -> bool:
        return not self.failures

    def to_dict(self) -> dict:
        return {"holds": self.holds, "failures": self.failures, "horizon": self.horizon, "note": self.note,
                "epsilon": self.epsilon.to_dict(), "bounds": [c.to_dict() for c in self.bounds],
                "beta": [c.to_dict() for c in self.beta],
                "assumptions": [a.to_dict() for a in self.assumptions]}


# ----------------------------------------------------------------- Assumption 4

def _smallest_eps(lower: float, upper: float) -> float:
    """Smallest eps >= 0 with 1 - eps <= lower and upper <= 1 + eps."""
    return max(0.0, 1.0 - lower, upper - 1.0)


def epsilon_from_b(b: Sequence[float]) -> Epsilon:
    """epsilon of Assumption 4 both ways (SPEC section 3).

    eps in (0, 1) is open: an infimum of 0 (b = 1) still holds, since any small
    eps > 0 is admissible; an infimum >= 1 means no eps in (0, 1) exists.
    """
    b = tuple(float(v) for v in b)
    eps_norm = _smallest_eps(max(abs(v) for v in b), max(abs(v) for v in b))
    eps_proof = _smallest_eps(min(b), max(b))
    note = ("(11) bounds ||Delta_g||_i_inf = max b_i; the proof's r' Delta_g r >= (1 - eps)|r|^2 needs "
            "min b_i >= 1 - eps. The verdict uses the proof's eps.")
    return Epsilon(b, eps_norm, eps_proof, eps_norm < 1.0, eps_proof < 1.0 and min(b) > 0, note)


# ----------------------------------------------------------------- zeta_Nd, zeta_Nd_dot

def time_grid(controller: Values, plant: Values, horizon: float) -> np.ndarray:
    """A grid over [0, horizon] fine enough for the fastest reference or disturbance component."""
    ref = sym.reference_vector(controller)
    dist = sym.disturbance_vector(plant)
    n = sym.N_DOF * sym.N_SIN
    omegas = [abs(w) for w in ref[3 * sym.N_DOF:4 * sym.N_DOF]]
    omegas += [2 * math.pi * abs(fq) for a, fq in zip(dist[:n], dist[n:2 * n]) if a != 0]
    fastest = max(omegas + [2 * math.pi / max(horizon, 1e-9)])
    step = 2 * math.pi / fastest / SAMPLES_PER_PERIOD
    return np.linspace(0.0, horizon, max(2001, int(math.ceil(horizon / step)) + 1))


def bound_window(plant: Values, controller: Values, horizon: float) -> float:
    """The window of the sampled sup: the run's horizon, or two periods of the
    slowest reference or disturbance component if that is longer, since (15)
    bounds Nd for all t >= 0, not over the run only (the paper's attitude
    reference has a 62.8 s period, longer than its 40 s run)."""
    ref = sym.reference_vector(controller)
    dist = sym.disturbance_vector(plant)
    n = sym.N_DOF * sym.N_SIN
    amps = list(ref[2 * sym.N_DOF:3 * sym.N_DOF]) + list(dist[:n])
    omegas = list(ref[3 * sym.N_DOF:4 * sym.N_DOF]) + [2 * math.pi * fq for fq in dist[n:2 * n]]
    periods = [2 * math.pi / abs(w) for a, w in zip(amps, omegas) if a != 0 and w != 0]
    return max([float(horizon)] + [2 * p for p in periods])


def nd_samples(plant: Values, controller: Values, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nd (13) and its time derivative on a time grid, shape (len(t), 4) each.

    f is the plant's true f (Nd is a property of the plant along the desired
    motion); the reference is the controller's; d is the plant's sum of sinusoids.
    """
    p = sym.physical_vector(plant, "QuadrotorPlant")
    ref = sym.reference_vector(controller)
    dist = sym.disturbance_vector(plant)
    nd_map = sym.Nd.map(len(t))
    nd, nd_dot = nd_map(t.reshape(1, -1), p, ref, dist)
    return np.asarray(nd).T, np.asarray(nd_dot).T


def noisy_channels(plant: Values) -> list[bool]:
    """Which channels carry Gaussian noise (sigma_d > 0)."""
    return [s > 0 for s in sym.channel_vector(plant, "sigma_d", "QuadrotorPlant")]


def nd_bounds(plant: Values, controller: Values, horizon: float = 40.0) -> list[ChannelBound]:
    """zeta_Nd, zeta_Nd_dot per channel as sampled sups of |Nd_i|, |Nd_dot_i| over bound_window().

    A sampled sup is a lower estimate of the true sup (by ~1e-4 relative at the
    grid's 200 points per period); with periodic terms a window of two slowest
    periods gives the sup over all t >= 0 (approached, not attained, when the
    periods are incommensurate). Channels with Gaussian noise
    get no number: the bound does not exist.
    """
    if _reference_from_inputs(controller):
        reason = "the reference comes from the controller's inputs (reference = 1): its derivatives are unknown here"
        return [ChannelBound(c, None, None, reason) for c in sym.CHANNELS]
    t = time_grid(controller, plant, bound_window(plant, controller, horizon))
    nd, nd_dot = nd_samples(plant, controller, t)
    out = []
    for i, (channel, noisy) in enumerate(zip(sym.CHANNELS, noisy_channels(plant))):
        if noisy:
            out.append(ChannelBound(channel, None, None, NO_NOISE_BOUND))
        else:
            out.append(ChannelBound(channel, float(np.max(np.abs(nd[:, i]))), float(np.max(np.abs(nd_dot[:, i])))))
    return out


def _reference_from_inputs(controller: Values) -> bool:
    return sym._lookup(controller, sym.start_values("RiseController"), "reference") == 1


# ----------------------------------------------------------------- (19)

def _rhs(bound: ChannelBound, alpha2: float, eps: float) -> float | None:
    if bound.zeta_Nd is None or bound.zeta_Nd_dot is None or eps >= 1.0:
        return None
    return float((bound.zeta_Nd + bound.zeta_Nd_dot / alpha2) / (1.0 - eps))


def beta_condition(bounds: Sequence[ChannelBound], epsilon: Epsilon, controller: Values) -> list[BetaCheck]:
    """(19) per channel with the proof's eps (verdict) and with (11)'s eps (comparison)."""
    beta = sym.channel_vector(controller, "beta", "RiseController")
    alpha2 = sym.channel_vector(controller, "alpha2", "RiseController")
    out = []
    for i, bound in enumerate(bounds):
        rhs = _rhs(bound, alpha2[i], epsilon.eps_proof)
        rhs_norm = _rhs(bound, alpha2[i], epsilon.eps_norm)
        if rhs is None:
            reason = bound.reason or "no eps in (0, 1): 1 - eps would be <= 0"
            out.append(BetaCheck(bound.channel, float(beta[i]), float(alpha2[i]), None, rhs_norm, None, False,
                                 "cannot be established: " + reason))
        else:
            out.append(BetaCheck(bound.channel, float(beta[i]), float(alpha2[i]), rhs, rhs_norm,
                                 float(beta[i] - rhs), bool(beta[i] > rhs)))
    return out


# ----------------------------------------------------------------- Assumptions 1 and 3

def check_assumptions(t: np.ndarray, x: np.ndarray, controller: Values,
                      x_d: np.ndarray | None = None, x_d_dot: np.ndarray | None = None) -> list[AssumptionCheck]:
    """Assumptions 1 and 3 over a run: t shape (N,), x shape (N, 4) (the plant's x).

    Assumption 3 asks |x_d|, |x_d_dot|, |x_d_ddot| <= zeta_4; over a finite run
    that is finiteness, so the check reports the sampled zeta_4 and says when a
    ramp makes the reference unbounded as t -> infinity. x_d, x_d_dot (N, 4)
    are needed only when the reference comes from inputs; x_d_ddot is then a
    finite difference.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float).reshape(len(t), sym.N_DOF)
    return [_assumption_1(x), _assumption_3(t, controller, x_d, x_d_dot)]


def _assumption_1(x: np.ndarray) -> AssumptionCheck:
    worst = float(np.max(np.abs(x[:, 1:3]))) if len(x) else 0.0
    finite = bool(np.all(np.isfinite(x)))
    holds = finite and worst < math.pi / 2
    note = (f"max(|phi|, |theta|) = {math.degrees(worst):.3f} deg over the run; needs < 90 deg"
            if finite else "the run has non-finite states")
    return AssumptionCheck("Assumption 1", holds, worst, math.pi / 2, note)


def _assumption_3(t: np.ndarray, controller: Values, x_d: np.ndarray | None,
                  x_d_dot: np.ndarray | None) -> AssumptionCheck:
    if x_d is None or x_d_dot is None:
        if _reference_from_inputs(controller):
            return AssumptionCheck("Assumption 3", False, math.nan, None,
                                   "the reference comes from inputs and no x_d, x_d_dot were given")
        ref = sym.reference_vector(controller)
        xd, xd_dot, xd_ddot, _ = (np.asarray(a).T for a in sym.reference.map(len(t))(t.reshape(1, -1), ref))
        rates = ref[sym.N_DOF:2 * sym.N_DOF]
    else:
        xd, xd_dot = np.asarray(x_d, float), np.asarray(x_d_dot, float)
        xd_ddot = np.gradient(xd_dot, t, axis=0) if len(t) > 1 else np.zeros_like(xd_dot)
        rates = np.zeros(sym.N_DOF)
    norms = [np.linalg.norm(a, axis=1) for a in (xd, xd_dot, xd_ddot)]
    zeta4 = float(max(np.max(n) for n in norms)) if len(t) else 0.0
    holds = bool(np.isfinite(zeta4))
    note = f"zeta_4 = {zeta4:.4g} (sampled sup of |x_d|, |x_d_dot|, |x_d_ddot| over the run)"
    ramps = [c for c, r in zip(sym.CHANNELS, rates) if r != 0]
    if ramps:
        note += f"; the ramp in {', '.join(ramps)} makes x_d unbounded as t -> infinity, so it holds on the run only"
    return AssumptionCheck("Assumption 3", holds, zeta4, None, note)


# ----------------------------------------------------------------- everything

def verify(plant: Values, controller: Values, horizon: float = 40.0,
           t: np.ndarray | None = None, x: np.ndarray | None = None,
           x_d: np.ndarray | None = None, x_d_dot: np.ndarray | None = None) -> Report:
    """Theorem 1's conditions for one scenario; pass a simulated run (t, x) to add Assumptions 1 and 3.

    k1 "large enough" has no computable threshold in the paper (it depends on
    the unknown rho of (15)), so it is not checked.
    """
    epsilon = epsilon_from_b(sym.channel_vector(plant, "b", "QuadrotorPlant"))
    bounds = nd_bounds(plant, controller, horizon)
    checks = beta_condition(bounds, epsilon, controller)
    assumptions = check_assumptions(t, x, controller, x_d, x_d_dot) if t is not None and x is not None else []
    note = (f"zeta values are sampled sups over [0, {bound_window(plant, controller, horizon):g} s] on a grid of at least "
            f"{SAMPLES_PER_PERIOD} points per period; k1 'large enough' is not checkable (rho of (15) unknown).")
    return Report(epsilon, bounds, checks, assumptions, float(horizon), note)
