"""The terms of the plant's d(t) beyond the sum of sinusoids, and what each does to Theorem 1.

Assumption 2 asks |d|, |d_dot|, |d_ddot| <= zeta_1, zeta_2, zeta_3; the bounds zeta_Nd,
zeta_Nddot of (15) are computed (cosim.theory.theorem) for the sum of sinusoids alone. Each
other term the plant can add to d (SPEC section 4) is listed here once, with the parameters
that switch it on (as the plant's model.c reads them) and its effect, so that the Assumption 2
condition, the per-channel bounds and verify's table all read one list:

- Gaussian noise (sigma_d > 0): a held random sample, d jumps at every sample: Assumption 2 fails;
- step gusts (gust_step_amp != 0, gust_step_duration > 0): d jumps twice: Assumption 2 fails;
- 1-cos gusts (gust_cos_amp != 0, gust_cos_duration > 0): d = A/2 (1 - cos(2 pi (t - t0)/T)) over
  (t0, t0 + T) (the plant's cosGust in fmu/plant/model.c), so d and d_dot are continuous, d_ddot jumps
  at the ends, and sup |d_dot| = |A| pi / T, sup |d_ddot| = 2 pi^2 |A| / T^2: Assumption 2 holds, and
  since d enters Nd (13) as d_dot, zeta_Nd and zeta_Nddot are the sinusoids' bounds plus these
  (triangle inequality; cos_gust_sup).

A gust that is over before the run starts (t0 + T <= start_time) is not on: the plant's gust is 0
for every t >= start_time.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass

import numpy as np

from cosim.theory import symbolic as sym

Values = Mapping[str, object]


@dataclass(frozen=True)
class Kind:
    """One kind of term: its name, which channels have it on, what it does to d, whether Assumption 2 survives."""

    name: str
    on: Callable[[Values, float], np.ndarray]   # per channel, from the plant's parameters and the start time
    effect: str
    assumption_2: bool

    @property
    def bound_reason(self) -> str:
        """Why a channel with this term has no zeta_Nd, zeta_Nddot ("" where it has them)."""
        return "" if self.assumption_2 else f"no bound exists: {self.effect}; Assumption 2 fails and (15) has no zeta"


def _vector(plant: Values, base: str) -> np.ndarray:
    return sym.channel_vector(plant, base, "QuadrotorPlant")


def _gust(kind: str) -> Callable[[Values, float], np.ndarray]:
    """On as the plant's gustOn has it (a nonzero amplitude over a positive duration), and not over before
    the run starts."""
    def on(p: Values, start_time: float) -> np.ndarray:
        duration = _vector(p, f"gust_{kind}_duration")
        return ((_vector(p, f"gust_{kind}_amp") != 0) & (duration > 0)
                & (_vector(p, f"gust_{kind}_start") + duration > start_time))
    return on


def cos_gust_sup(plant: Values, start_time: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Per channel, sup |d_dot| = |A| pi / T and sup |d_ddot| = 2 pi^2 |A| / T^2 of the 1-cos gust
    (0 where it is off): what it adds to zeta_Nd and zeta_Nddot."""
    on = _gust("cos")(plant, start_time)
    amp, duration = np.abs(_vector(plant, "gust_cos_amp")), np.where(on, _vector(plant, "gust_cos_duration"), 1.0)
    return np.where(on, amp * np.pi / duration, 0.0), np.where(on, 2 * np.pi ** 2 * amp / duration ** 2, 0.0)


def cos_gust_rates(plant: Values, t: np.ndarray, start_time: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """d_dot and d_ddot of the 1-cos gust at the times t, shape (len(t), 4) each, as cosGust makes them."""
    on = _gust("cos")(plant, start_time)
    amp, start = _vector(plant, "gust_cos_amp"), _vector(plant, "gust_cos_start")
    duration = np.where(on, _vector(plant, "gust_cos_duration"), 1.0)
    t = np.asarray(t, dtype=float)[:, None]
    inside = on & (t > start) & (t < start + duration)
    phase = 2 * np.pi * (t - start) / duration
    return (np.where(inside, 0.5 * amp * (2 * np.pi / duration) * np.sin(phase), 0.0),
            np.where(inside, 0.5 * amp * (2 * np.pi / duration) ** 2 * np.cos(phase), 0.0))


KINDS = (
    Kind("Gaussian noise", lambda p, _start: _vector(p, "sigma_d") > 0,
         "Gaussian noise (sigma_d > 0) is a held random sample, so d(t) is not differentiable and its "
         "derivative is unbounded", False),
    Kind("step gusts", _gust("step"),
         "a step gust makes d(t) jump at its start and end, so its derivative is unbounded", False),
    Kind("1-cos gusts", _gust("cos"),
         "a 1-cos gust keeps d, d_dot and d_ddot bounded: only d_ddot jumps, at its start and end; zeta_Nd and "
         "zeta_Nddot add its sup |d_dot| = |A| pi / T and sup |d_ddot| = 2 pi^2 |A| / T^2", True),
)


@dataclass(frozen=True)
class Term:
    """A kind of term that is on in the given channels."""

    name: str
    channels: tuple[str, ...]
    effect: str
    assumption_2: bool
    bound_reason: str

    def to_dict(self) -> dict:
        return asdict(self)


def terms(plant: Values, start_time: float = 0.0) -> list[Term]:
    """The kinds of term on in this plant over t >= start_time, each with its channels, in the order of KINDS."""
    out = []
    for kind in KINDS:
        channels = tuple(c for c, on in zip(sym.CHANNELS, kind.on(plant, start_time)) if on)
        if channels:
            out.append(Term(kind.name, channels, kind.effect, kind.assumption_2, kind.bound_reason))
    return out


def channel_reasons(found: list[Term]) -> list[str | None]:
    """Per channel, why it has no zeta (the first term on in it that breaks Assumption 2), or None: a 1-cos
    gust adds its closed-form bounds instead (cos_gust_sup)."""
    broken = [t for t in found if not t.assumption_2]
    return [next((t.bound_reason for t in broken if c in t.channels), None) for c in sym.CHANNELS]


def assumption_2(found: list[Term]) -> tuple[bool, str]:
    """Assumption 2 over d(t) = the sum of sinusoids plus the terms found: holds, and the sentence."""
    broken = [t for t in found if not t.assumption_2]
    if broken:
        return False, "; ".join(f"{', '.join(t.channels)}: {t.effect}" for t in broken)
    extra = "".join(f" plus {t.name} in {', '.join(t.channels)}" for t in found)
    tail = "".join(f"; {t.effect}" for t in found)
    return True, f"d is a sum of sinusoids{extra}: bounded, with bounded derivatives{tail}"
