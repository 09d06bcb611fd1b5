"""The quantities of Theorem 1 (Ton and MacKunis, CDC 2012) for one scenario.

Given the plant's and the controller's parameters as plain dicts of
modelDescription names -> values, this module computes

- Delta_g of (10) as the RISE law sees it: the plant's b times g_o(x; plant's m, l, J) over
  g_o(x; controller's nominal m, l, J), a constant (model mismatch, SPEC section 4; b alone
  without mismatch);
- epsilon of Assumption 4 from that Delta_g, both ways the paper can be read (SPEC section 3);
- zeta_Nd and zeta_Nd_dot, the bounds of Eq. (15) on Nd of Eq. (13), over the
  controller's parametric reference and the plant's smooth disturbance (sinusoids, plus a
  1-cos gust's closed-form sups), each as
  [sampled maximum, guaranteed upper bound] over the window, per channel and
  for the Euclidean norm of the 4-vector;
- the gain condition (19) in both readings of its norms;
- what (32) says about k1 (cosim.theory.k1): lambda0, the threshold where f_i is constant,
  the necessary condition b_i (k1_i + 1) >= alpha1_i;
- Assumptions 1 and 3 over a simulated trajectory;
- the list of Theorem 1's conditions, each holds / fails / holds on [0, T]
  only / not checked, which is what a verdict may claim.

Everything is returned as plain dataclasses whose ``to_dict()`` is JSON-ready;
nothing is printed here, a CLI formats the table.

Readings of the seed's garbled text (SPEC sections 3 and 3b):
(11) reads 1 - eps <= ||Delta_g||_i_inf <= 1 + eps; for the diagonal Delta_g the
induced infinity norm is max_i |b_i|. The proof's step r' Delta_g r >=
(1 - eps)|r|^2 needs instead min_i b_i >= 1 - eps. (19) reads
beta > (zeta_Nd + zeta_Nd_dot / alpha2) / (1 - eps). Its norms can be read

- per channel (READING_CHANNEL): beta, alpha2 and Delta_g are diagonal, so the
  proof's lemma goes through component by component, and channel i needs
  beta_i > (zeta_Nd,i + zeta_Nd_dot,i / alpha2_i) / b_i, the tightest form;
- Euclidean (READING_EUCLIDEAN), as the paper writes it: zeta_Nd = sup |Nd(t)|_2,
  zeta_Nd_dot = sup |Nd_dot(t)|_2, and min_i beta_i > (zeta_Nd + zeta_Nd_dot /
  min_i alpha2_i) / (1 - eps) with the proof's eps.

The verdict uses the reading it is given and reports the other.

Sound suprema: a sampled maximum of |s| can only underestimate sup |s|, the
wrong direction for a sufficient condition. Between two samples t_k, t_k+1,
|s(t)| <= (|s(t_k)| + |s(t_k+1)| + L_k (t_k+1 - t_k)) / 2 where L_k bounds |s'|
on [t_k, t_k+1]; L_k is an interval enclosure (cosim.theory.interval) of s' over
that interval, s' from CasADi (Nd_dot, and Nd_ddot = jacobian of Nd_dot), and
|s(t_k)| is enclosed the same way, rounding included. The excess over the true
sup is of order |s''| h^2.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np

from cosim.theory import disturbance, interval, k1 as k1_gain
from cosim.theory import symbolic as sym

Values = Mapping[str, object]

# Points per period of the fastest component: the gap between the sampled maximum
# and the guaranteed bound shrinks with the square of the spacing.
SAMPLES_PER_PERIOD = 200
READING_CHANNEL, READING_EUCLIDEAN = "per-channel", "euclidean"
READINGS = (READING_CHANNEL, READING_EUCLIDEAN)
EUCLIDEAN = "|.|_2"
HOLDS, FAILS, NOT_CHECKED = "holds", "fails", "not checked"
NOT_ESTABLISHED = "not established"     # (19) in a channel where beta is between the sampled rhs and the bound
ON_RUN_ONLY = "holds on [0, T] only; fails as t -> infinity"


@dataclass(frozen=True)
class Epsilon:
    """Assumption 4's epsilon from b, both readings; each eps is the smallest admissible value."""

    b: tuple[float, ...]       # the diagonal of Delta_g the law sees (the plant's b times gain_ratio)
    eps_norm: float            # (11) as written: 1 - eps <= max b_i <= 1 + eps
    eps_proof: float           # the proof's need: 1 - eps <= min b_i, max b_i <= 1 + eps
    norm_holds: bool           # some eps in (0, 1) satisfies the reading
    proof_holds: bool
    note: str
    b_plant: tuple[float, ...] | None = None     # the plant's own b
    gain_ratio: tuple[float, ...] | None = None  # g_o(x; plant's m, l, J) / g_o(x; controller's nominal), per channel

    @property
    def mismatch(self) -> bool:
        """The plant's m, l, J differ from the controller's nominal ones where g_o reads them."""
        return self.gain_ratio is not None and any(r != 1.0 for r in self.gain_ratio)

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Sup:
    """A supremum over the window: the sampled maximum (a lower bound) and a guaranteed upper bound."""

    lower: float
    upper: float


@dataclass(frozen=True)
class ChannelBound:
    """zeta_Nd and zeta_Nd_dot of one channel (or of the Euclidean norm); None with a reason when none exists."""

    channel: str
    zeta_Nd: Sup | None
    zeta_Nd_dot: Sup | None
    reason: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class BetaCheck:
    """(19) in one reading, for one channel or for the Euclidean norm.

    rhs is with the guaranteed upper bounds (the verdict), rhs_sampled with the
    sampled maxima (what a sampled sup would have decided); rhs_eps and rhs_norm
    are the per-channel figures with one eps for all channels, the proof's and
    (11)'s, for comparison."""

    channel: str
    beta: float
    alpha2: float
    lower_gain: float | None    # b_i (per channel) or 1 - eps (Euclidean): what divides
    rhs: float | None
    rhs_sampled: float | None
    margin: float | None        # beta - rhs
    holds: bool
    reason: str | None = None
    rhs_eps: float | None = None
    rhs_norm: float | None = None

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
    on_run_only: bool = False   # holds over the run, provably fails as t -> infinity

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Condition:
    """One of Theorem 1's conditions as the verdict states it. decides: counted in the exit status."""

    name: str
    status: str                 # HOLDS, FAILS, ON_RUN_ONLY, NOT_CHECKED
    detail: str
    decides: bool = True
    doubt: str | None = None    # a nearly identical case fails: the verdict must not read as all clear

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Report:
    """All of Theorem 1's conditions for one scenario; ``holds`` iff none that is checked fails."""

    epsilon: Epsilon
    bounds: list[ChannelBound]
    beta: list[BetaCheck]
    euclidean_bound: ChannelBound
    euclidean: BetaCheck
    disturbance: list[disturbance.Term]     # the terms of d(t) beyond the sinusoids: Assumption 2 reads them
    k1_checks: list[k1_gain.ChannelGain]    # the necessary condition on k1, per channel
    reading: str = READING_CHANNEL
    assumptions: list[AssumptionCheck] = field(default_factory=list)
    horizon: float = 0.0
    window: float = 0.0
    note: str = ""

    @property
    def conditions(self) -> list[Condition]:
        return conditions(self)

    @property
    def failures(self) -> list[str]:
        """One sentence per checked condition that fails, for the exit status and the table."""
        return [f"{c.name}: {c.detail}" for c in self.conditions if c.decides and c.status == FAILS]

    @property
    def not_checked(self) -> list[str]:
        return [c.name for c in self.conditions if c.status == NOT_CHECKED]

    @property
    def holds(self) -> bool:
        return not self.failures

    def to_dict(self) -> dict:
        return {"holds": self.holds, "failures": self.failures, "not_checked": self.not_checked,
                "reading": self.reading, "horizon": self.horizon, "window": self.window, "note": self.note,
                "conditions": [c.to_dict() for c in self.conditions],
                "epsilon": self.epsilon.to_dict(), "bounds": [c.to_dict() for c in self.bounds],
                "beta": [c.to_dict() for c in self.beta], "euclidean_bound": self.euclidean_bound.to_dict(),
                "euclidean": self.euclidean.to_dict(), "disturbance": [d.to_dict() for d in self.disturbance],
                "k1": [c.to_dict() for c in self.k1_checks],
                "assumptions": [a.to_dict() for a in self.assumptions]}


# ----------------------------------------------------------------- the theorem's model

def _elements(bases: Sequence[str]) -> tuple[str, ...]:
    return tuple(f"{base}[{i + 1}]" for base in bases for i in range(sym.N_DOF))


# What Theorem 1 reads from each component, by modelDescription name: the plant of (1)-(4), (10) with
# its disturbance, and the RISE law (16) with its gains and the reference (39) it tracks. A component
# that declares none of a role's names is not that part of the theorem's model; the theorem's
# functions below fill an absent key from QuadrotorPlant's or RiseController's start values, which is
# right only for those FMUs (cosim.theory.verify refuses any other before it calls them).
NEEDS = {
    "plant": sym.PHYSICAL + _elements(("b", "sigma_d"))
    + tuple(f"{base}[{i + 1},{j + 1}]" for base in sym.DISTURBANCE for i in range(sym.N_DOF) for j in range(sym.N_SIN)),
    "controller": _elements(sym.GAINS) + _elements(sym.REFERENCE) + ("reference",) + sym.G_O_PHYSICAL,
}
NEEDS_WHY = {"plant": "the plant of (1), (4) and (10) with its disturbance d(t)",
             "controller": "the RISE law (16)"}


def undeclared(role: str, names: Iterable[str]) -> list[str]:
    """The array bases (k1, beta, ...) and scalars of NEEDS[role] that a component's parameters lack."""
    have = set(names)
    return list(dict.fromkeys(n.partition("[")[0] for n in NEEDS[role] if n not in have))


# ----------------------------------------------------------------- Assumption 4

def _smallest_eps(lower: float, upper: float) -> float:
    """Smallest eps >= 0 with 1 - eps <= lower and upper <= 1 + eps."""
    return max(0.0, 1.0 - lower, upper - 1.0)


def epsilon_from_b(b: Sequence[float], b_plant: Sequence[float] | None = None,
                   gain_ratio: Sequence[float] | None = None) -> Epsilon:
    """epsilon of Assumption 4 both ways (SPEC section 3), from Delta_g = diag(b).

    eps in (0, 1) is open: an infimum of 0 (b = 1) still holds, since any small
    eps > 0 is admissible; an infimum >= 1 means no eps in (0, 1) exists.
    b_plant and gain_ratio, when given, say where b comes from (epsilon_of_loop).
    """
    b = tuple(float(v) for v in b)
    eps_norm = _smallest_eps(max(abs(v) for v in b), max(abs(v) for v in b))
    eps_proof = _smallest_eps(min(b), max(b))
    note = ("(11) bounds ||Delta_g||_i_inf = max b_i; the proof's r' Delta_g r >= (1 - eps)|r|^2 needs "
            "min b_i >= 1 - eps. The verdict uses the proof's eps.")
    own = None if b_plant is None else tuple(float(v) for v in b_plant)
    ratio = None if gain_ratio is None else tuple(float(v) for v in gain_ratio)
    if ratio is not None and any(r != 1.0 for r in ratio):
        note += (" Model mismatch: the law (16) inverts the controller's nominal g_o, the plant's g is built from "
                 "its own m, l, J, so Delta_g = g g_o^-1 = diag(b_i g_o,i(plant) / g_o,i(nominal)); the attitude "
                 "factor cos(theta) cos(phi) cancels, the ratio is constant, and b_i here is that product.")
    return Epsilon(b, eps_norm, eps_proof, eps_norm < 1.0, eps_proof < 1.0 and min(b) > 0, note, own, ratio)


def epsilon_of_loop(plant: Values, controller: Values) -> Epsilon:
    """Assumption 4's epsilon for Delta_g as the law sees it: the plant's b times
    g_o(x; plant's m, l, J) / g_o(x; controller's nominal m, l, J) (symbolic.input_gain),
    each from the component's own values. Without mismatch the ratio is 1 and b is the plant's, bit for bit."""
    b_plant = sym.channel_vector(plant, "b", "QuadrotorPlant")
    delta_g, ratio = sym.input_gain(sym.physical_vector(plant, "QuadrotorPlant"),
                                    sym.physical_vector(controller, "RiseController"), b_plant)
    return epsilon_from_b(np.asarray(delta_g).ravel(), b_plant, np.asarray(ratio).ravel())


# ----------------------------------------------------------------- zeta_Nd, zeta_Nd_dot

def time_grid(controller: Values, plant: Values, horizon: float,
              samples_per_period: int = SAMPLES_PER_PERIOD) -> np.ndarray:
    """A grid over [0, horizon] with samples_per_period points per period of the fastest
    reference or disturbance component (and at least 2001 points)."""
    ref = sym.reference_vector(controller)
    dist = sym.disturbance_vector(plant)
    n = sym.N_DOF * sym.N_SIN
    omegas = [abs(w) for w in ref[3 * sym.N_DOF:4 * sym.N_DOF]]
    omegas += [2 * math.pi * abs(fq) for a, fq in zip(dist[:n], dist[n:2 * n]) if a != 0]
    fastest = max(omegas + [2 * math.pi / max(horizon, 1e-9)])
    step = 2 * math.pi / fastest / samples_per_period
    return np.linspace(0.0, horizon, max(2001, int(math.ceil(horizon / step)) + 1))


def bound_window(plant: Values, controller: Values, horizon: float) -> float:
    """The window of the sups: the run's horizon, or two periods of the slowest
    reference or disturbance component if that is longer, since (15) bounds Nd
    for all t >= 0, not over the run only (the paper's attitude reference has a
    62.8 s period, longer than its 40 s run)."""
    ref = sym.reference_vector(controller)
    dist = sym.disturbance_vector(plant)
    n = sym.N_DOF * sym.N_SIN
    amps = list(ref[2 * sym.N_DOF:3 * sym.N_DOF]) + list(dist[:n])
    omegas = list(ref[3 * sym.N_DOF:4 * sym.N_DOF]) + [2 * math.pi * fq for fq in dist[n:2 * n]]
    periods = [2 * math.pi / abs(w) for a, w in zip(amps, omegas) if a != 0 and w != 0]
    return max([float(horizon)] + [2 * p for p in periods])


def _arguments(plant: Values, controller: Values) -> list[np.ndarray]:
    """Nd's parameters: the plant's true f (Nd is a property of the plant along the
    desired motion), the controller's reference, the plant's sum of sinusoids."""
    return [sym.physical_vector(plant, "QuadrotorPlant"), sym.reference_vector(controller),
            sym.disturbance_vector(plant)]


def nd_samples(plant: Values, controller: Values, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nd (13) and its time derivative on a time grid, shape (len(t), 4) each."""
    nd, nd_dot = sym.Nd.map(len(t))(t.reshape(1, -1), *_arguments(plant, controller))
    return np.asarray(nd).T, np.asarray(nd_dot).T


@dataclass(frozen=True)
class NdEnclosure:
    """Over K intervals [lo_k, hi_k]: |Nd| and |Nd_dot| at both ends, as (lower, upper) magnitudes of
    their enclosures, and upper bounds of |Nd_dot|, |Nd_ddot| over each interval; each (4, K)."""

    ends: list[tuple[np.ndarray, np.ndarray]]     # [Nd at lo, Nd at hi, Nd_dot at lo, Nd_dot at hi]
    slopes: list[np.ndarray]                      # [|Nd_dot|, |Nd_ddot|] over the interval


def enclose_nd(args: list[np.ndarray], lo: np.ndarray, hi: np.ndarray) -> NdEnclosure:
    """Interval enclosures of Nd, Nd_dot, Nd_ddot at the ends and over the intervals, in one pass."""
    k = len(lo)
    boxes = [(np.concatenate([lo, hi, lo])[None, :], np.concatenate([lo, hi, hi])[None, :])] + [(a, a) for a in args]
    nd, nd_dot, nd_ddot = interval.enclose(sym.Nd_rates, boxes)
    ends = [_magnitudes(e, part, k) for e in (nd, nd_dot) for part in (0, 1)]
    return NdEnclosure(ends, [interval.magnitude(e)[:, 2 * k:] for e in (nd_dot, nd_ddot)])


def _magnitudes(e: interval.Interval, part: int, k: int) -> tuple[np.ndarray, np.ndarray]:
    """(min, max) of |v| over the enclosures of one block of k boxes."""
    lo, hi = (a[:, part * k:(part + 1) * k] for a in e)
    return np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi))), interval.magnitude((lo, hi))


# A signal of the enclosure: (|s| at lo, |s| at hi, slope bound), each ((lower, upper) | upper, (K,)).
Signal = Callable[[NdEnclosure], tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray], np.ndarray]]


def channel_signal(which: int, i: int) -> Signal:
    """|Nd_i| (which = 0) or |Nd_dot_i| (which = 1)."""
    def signal(e: NdEnclosure):
        (a_lo, a_hi), (b_lo, b_hi) = e.ends[2 * which], e.ends[2 * which + 1]
        return (a_lo[i], a_hi[i]), (b_lo[i], b_hi[i]), e.slopes[which][i]
    return signal


def euclidean_signal(which: int) -> Signal:
    """|Nd|_2 (which = 0) or |Nd_dot|_2 (which = 1): norms of the componentwise magnitudes."""
    def signal(e: NdEnclosure):
        norm = lambda a: np.linalg.norm(a, axis=0)   # noqa: E731 - over the channel axis
        (a_lo, a_hi), (b_lo, b_hi) = e.ends[2 * which], e.ends[2 * which + 1]
        return (norm(a_lo), norm(a_hi)), (norm(b_lo), norm(b_hi)), norm(e.slopes[which])
    return signal


REFINE_ROUNDS = 12         # bisections of the intervals that could still hold the sup
REFINE_RTOL = 1e-6         # stop when no interval's bound exceeds the best sample by more than this
REFINE_ATOL = 1e-12        # ... or by more than this (units of the signal): a signal that is 0 needs no refining
REFINE_MAX_INTERVALS = 200_000


def sup_bound(signal: Signal, args: list[np.ndarray], t: np.ndarray, first: NdEnclosure | None = None) -> Sup:
    """[max sample, guaranteed upper bound] of sup |s| over [t_0, t_N].

    On [lo, hi], |s| <= (|s(lo)| + |s(hi)| + L (hi - lo)) / 2 with L >= |s'| there. Intervals whose
    bound exceeds the best sample by more than REFINE_RTOL are bisected (branch and bound), so the
    gap closes near the sup while elsewhere the grid stays as it is. first: enclose_nd over t's
    intervals, when the caller has it already.
    """
    lo, hi = t[:-1], t[1:]
    (a_lo, a_hi), (b_lo, b_hi), slope = signal(first or enclose_nd(args, lo, hi))
    lower = float(max(a_lo.max(), b_lo.max()))
    settled = -math.inf
    for _ in range(REFINE_ROUNDS + 1):
        bound = 0.5 * (a_hi + b_hi + slope * (hi - lo))
        open_ = bound > lower * (1 + REFINE_RTOL) + REFINE_ATOL
        settled = max([settled] + ([float(bound[~open_].max())] if (~open_).any() else []))
        if not open_.any() or 2 * open_.sum() > REFINE_MAX_INTERVALS:
            break
        lo, hi = lo[open_], hi[open_]
        mid = 0.5 * (lo + hi)
        lo, hi = np.concatenate([lo, mid]), np.concatenate([mid, hi])
        (a_lo, a_hi), (b_lo, b_hi), slope = signal(enclose_nd(args, lo, hi))
        lower = max(lower, float(max(a_lo.max(), b_lo.max())))
    upper = max(settled, float(bound[open_].max()) if open_.any() else -math.inf)
    # the rounding of the bound's sum, except when it is 0: terms >= 0 that sum to 0 are all exactly 0
    return Sup(lower, upper if upper == 0 else float(np.nextafter(upper, math.inf)))


@dataclass(frozen=True)
class NdBounds:
    channels: list[ChannelBound]
    euclidean: ChannelBound
    window: float
    disturbance: list[disturbance.Term]     # what kept a channel's bound from a number


def nd_bounds(plant: Values, controller: Values, horizon: float = 40.0,
              grid: np.ndarray | None = None, start_time: float = 0.0) -> NdBounds:
    """zeta_Nd, zeta_Nd_dot per channel and for the Euclidean norm, each [sampled max, guaranteed upper bound]
    over bound_window() (or over the given grid's span).

    With periodic terms a window of two slowest periods covers all t >= 0 when
    the periods are commensurate; when they are not, the sup over all t >= 0 is
    approached, not attained, and the bounds hold for every t in the window.
    A channel with a term of d(t) that breaks Assumption 2 (cosim.theory.disturbance: noise, step gusts)
    gets no number, with the reason; a 1-cos gust adds its closed-form sups (_CosGust). start_time: when the
    run starts, before which a gust that is over is off.
    """
    window = bound_window(plant, controller, horizon) if grid is None else float(grid[-1] - grid[0])
    terms = disturbance.terms(plant, start_time)
    if _reference_from_inputs(controller):
        reason = "the reference comes from the controller's inputs (reference = 1): its derivatives are unknown here"
        return NdBounds([ChannelBound(c, None, None, reason) for c in sym.CHANNELS],
                        ChannelBound(EUCLIDEAN, None, None, reason), window, terms)
    t = time_grid(controller, plant, window) if grid is None else np.asarray(grid, dtype=float)
    args = _arguments(plant, controller)
    reasons = disturbance.channel_reasons(terms)
    first = enclose_nd(args, t[:-1], t[1:])
    sup = lambda signal: sup_bound(signal, args, t, first)   # noqa: E731
    gust = _CosGust(plant, controller, t, start_time)
    out = [ChannelBound(c, None, None, reasons[i]) if reasons[i] else
           ChannelBound(c, gust.channel(sup(channel_signal(0, i)), 0, i), gust.channel(sup(channel_signal(1, i)), 1, i))
           for i, c in enumerate(sym.CHANNELS)]
    if any(reasons):
        euclid_reason = "; ".join(dict.fromkeys(r for r in reasons if r))
        return NdBounds(out, ChannelBound(EUCLIDEAN, None, None, euclid_reason), window, terms)
    euclid = ChannelBound(EUCLIDEAN, gust.euclidean(sup(euclidean_signal(0)), 0),
                          gust.euclidean(sup(euclidean_signal(1)), 1))
    return NdBounds(out, euclid, window, terms)


class _CosGust:
    """A 1-cos gust's share of Nd and Nd_dot (cosim.theory.disturbance): the bound is the sinusoids' bound
    plus the gust's closed-form sup (triangle inequality), the lower value the sampled max of the sum."""

    def __init__(self, plant: Values, controller: Values, t: np.ndarray, start_time: float):
        self.sups = disturbance.cos_gust_sup(plant, start_time)
        self.on = bool(np.any(self.sups[0] > 0))
        if self.on:
            rates = disturbance.cos_gust_rates(plant, t, start_time)
            self.sampled = [nd + g for nd, g in zip(nd_samples(plant, controller, t), rates)]

    def channel(self, s: Sup, which: int, i: int) -> Sup:
        if not self.on or self.sups[which][i] == 0:
            return s
        upper = float(np.nextafter(s.upper + self.sups[which][i], math.inf))
        return Sup(float(np.max(np.abs(self.sampled[which][:, i]))), upper)

    def euclidean(self, s: Sup, which: int) -> Sup:
        if not self.on:
            return s
        upper = float(np.nextafter(s.upper + np.linalg.norm(self.sups[which]) * (1 + 1e-12), math.inf))
        return Sup(float(np.max(np.linalg.norm(self.sampled[which], axis=1))), upper)


def _reference_from_inputs(controller: Values) -> bool:
    return sym._lookup(controller, sym.start_values("RiseController"), "reference") == 1


# ----------------------------------------------------------------- (19)

def _rhs(bound: ChannelBound, alpha2: float, divisor: float, which: str = "upper") -> float | None:
    if bound.zeta_Nd is None or bound.zeta_Nd_dot is None or divisor <= 0.0:
        return None
    return float((getattr(bound.zeta_Nd, which) + getattr(bound.zeta_Nd_dot, which) / alpha2) / divisor)


def _check(bound: ChannelBound, beta: float, alpha2: float, divisor: float, **extra: float | None) -> BetaCheck:
    rhs = _rhs(bound, alpha2, divisor)
    if rhs is None:
        reason = bound.reason or "no eps in (0, 1): 1 - eps would be <= 0"
        return BetaCheck(bound.channel, beta, alpha2, divisor, None, None, None, False,
                         "cannot be established: " + reason, **extra)
    sampled = _rhs(bound, alpha2, divisor, "lower")
    reason = (f"{NOT_ESTABLISHED}: beta {beta:g} lies between the sampled rhs {sampled:.4g} (a lower bound of the "
              f"true rhs) and its bound {rhs:.4g}" if sampled < beta <= rhs else None)
    return BetaCheck(bound.channel, beta, alpha2, divisor, rhs, sampled, beta - rhs, bool(beta > rhs), reason, **extra)


def beta_condition(bounds: Sequence[ChannelBound], epsilon: Epsilon, controller: Values) -> list[BetaCheck]:
    """(19) per channel, divided by each b_i (the tightest per-channel form); with one common eps,
    the proof's and (11)'s, for comparison."""
    beta = sym.channel_vector(controller, "beta", "RiseController")
    alpha2 = sym.channel_vector(controller, "alpha2", "RiseController")
    out = []
    for i, bound in enumerate(bounds):
        rhs_eps = _rhs(bound, alpha2[i], 1.0 - epsilon.eps_proof)
        rhs_norm = _rhs(bound, alpha2[i], 1.0 - epsilon.eps_norm)
        out.append(_check(bound, float(beta[i]), float(alpha2[i]), float(epsilon.b[i]),
                          rhs_eps=rhs_eps, rhs_norm=rhs_norm))
    return out


def euclidean_condition(bound: ChannelBound, epsilon: Epsilon, controller: Values) -> BetaCheck:
    """(19) as written, with vector norms: min beta_i > (zeta_Nd + zeta_Nd_dot / min alpha2_i) / (1 - eps)."""
    beta = sym.channel_vector(controller, "beta", "RiseController")
    alpha2 = sym.channel_vector(controller, "alpha2", "RiseController")
    return _check(bound, float(beta.min()), float(alpha2.min()), 1.0 - epsilon.eps_proof)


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
        note += (f"; the ramp in {', '.join(ramps)} makes x_d unbounded as t -> infinity (f and g_o do not "
                 f"depend on it, but the assumption as stated fails)")
    return AssumptionCheck("Assumption 3", holds, zeta4, None, note, on_run_only=bool(ramps) and holds)


# ----------------------------------------------------------------- the verdict's conditions

K1_NOT_CHECKED = ("(32) is sufficient only: where its threshold is not met or not computed, k1 is not "
                  "established large enough, and the simulation shows the gains at work, it does not prove them")
W0_NOT_CHECKED = ("S is defined through rho^-1 of (15), which is not computed; the paper gives no set to "
                  "check w(0) against")


def _status(ok: bool) -> str:
    return HOLDS if ok else FAILS


def _beta_detail(checks: Sequence[BetaCheck]) -> str:
    failed = [c for c in checks if not c.holds]
    if not failed:
        return "; ".join(f"{c.channel}: beta {c.beta:g} > rhs {c.rhs:.4g}" for c in checks)
    by_reason: dict[str, list[str]] = {}
    for c in failed:
        by_reason.setdefault(c.reason or f"beta {c.beta:g} <= rhs {c.rhs:.4g}", []).append(c.channel)
    return "; ".join(f"{', '.join(channels)}: {reason}" for reason, channels in by_reason.items())


def conditions(report: Report) -> list[Condition]:
    """Theorem 1's hypotheses, each as the verdict may state it: checked (holds / fails / holds on
    the run only) or not checked. The (19) reading not chosen is listed with decides = False."""
    out = [_assumption(a) for a in report.assumptions if a.name == "Assumption 1"]
    holds, detail = disturbance.assumption_2(report.disturbance)
    out.append(Condition("Assumption 2", _status(holds), detail))
    out += [_assumption(a) for a in report.assumptions if a.name == "Assumption 3"]
    e = report.epsilon
    out.append(Condition("Assumption 4", _status(e.proof_holds),
                         f"eps = {e.eps_proof:.4g} (proof: min b_i = {min(e.b):g}); "
                         f"(11) as written (max b_i): eps = {e.eps_norm:.4g} [{'holds' if e.norm_holds else 'fails'}]"
                         + (f"; {mismatch_text(e)}" if e.mismatch else "")))
    channel = Condition(f"(19) {READING_CHANNEL}", _status(all(c.holds for c in report.beta)), _beta_detail(report.beta),
                        report.reading == READING_CHANNEL)
    euclid = Condition(f"(19) {READING_EUCLIDEAN}", _status(report.euclidean.holds), _beta_detail([report.euclidean]),
                       report.reading == READING_EUCLIDEAN)
    out += [channel, euclid] if report.reading == READING_CHANNEL else [euclid, channel]
    out.append(k1_condition(report.k1_checks, report.reading))
    out.append(Condition("w(0) in S", NOT_CHECKED, W0_NOT_CHECKED, False))
    return out


def k1_condition(checks: Sequence[k1_gain.ChannelGain], reading: str = READING_CHANNEL) -> Condition:
    """Fails where no k1 the proof admits can be the given one (lambda0 <= 0, or the necessary condition
    where it is derived: cosim.theory.k1); holds where (32)'s explicit threshold is met in every channel;
    else not checked (not established), with the thresholds, and a doubt where the necessary condition
    fails outside its derivation. The thresholds are the per-channel proof's (eps0_i = b_i), so they
    establish k1 only with (19) read per channel."""
    failed = k1_gain.failures(checks)
    if failed:
        return Condition("k1 large enough", FAILS, failed)
    if k1_gain.established(checks) and reading == READING_CHANNEL:
        return Condition("k1 large enough", HOLDS, k1_gain.summary(checks))
    doubt = k1_gain.doubts(checks)
    return Condition("k1 large enough", NOT_CHECKED, f"{k1_gain.summary(checks)}; {K1_NOT_CHECKED}"
                     + (f"; doubt: {doubt}" if doubt else ""), False, doubt)


def mismatch_text(e: Epsilon) -> str:
    """Where b_i comes from under model mismatch: the plant's b_i times its gain ratio, per channel."""
    parts = [f"{c} {bp:g} x {r:.4g} = {b:.4g}" for c, bp, r, b in zip(sym.CHANNELS, e.b_plant, e.gain_ratio, e.b)]
    return ("b_i = the plant's b_i x g_o,i(plant's m, l, J) / g_o,i(controller's nominal) (model mismatch): "
            + ", ".join(parts))


def _assumption(a: AssumptionCheck) -> Condition:
    return Condition(a.name, ON_RUN_ONLY if a.on_run_only else _status(a.holds), a.note)


# ----------------------------------------------------------------- everything

def verify(plant: Values, controller: Values, horizon: float = 40.0,
           t: np.ndarray | None = None, x: np.ndarray | None = None,
           x_d: np.ndarray | None = None, x_d_dot: np.ndarray | None = None,
           reading: str = READING_CHANNEL, start_time: float = 0.0) -> Report:
    """Theorem 1's conditions for one scenario; pass a simulated run (t, x) to add Assumptions 1 and 3.

    reading chooses which reading of (19)'s norms decides (READINGS); the other is reported.
    k1 "large enough" and w(0) in S depend on rho of (15), which the paper does not give: w(0) is not
    checked, and k1 is what cosim.theory.k1 derives from (32) and from its necessary condition.
    """
    if reading not in READINGS:
        raise ValueError(f"reading {reading!r}: must be one of {', '.join(READINGS)}")
    epsilon = epsilon_of_loop(plant, controller)
    nd = nd_bounds(plant, controller, horizon, start_time=start_time)
    checks = beta_condition(nd.channels, epsilon, controller)
    euclid = euclidean_condition(nd.euclidean, epsilon, controller)
    assumptions = check_assumptions(t, x, controller, x_d, x_d_dot) if t is not None and x is not None else []
    note = (f"zeta values are [sampled max, guaranteed upper bound] over [0, {nd.window:g} s] on a grid of at least "
            f"{SAMPLES_PER_PERIOD} points per period; (19) is decided with the upper bounds.")
    gains = k1_gain.necessary(plant, controller, epsilon.b)
    return Report(epsilon, nd.channels, checks, nd.euclidean, euclid, nd.disturbance, gains, reading, assumptions,
                  float(horizon), nd.window, note)
