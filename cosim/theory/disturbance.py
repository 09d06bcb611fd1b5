"""The terms of the plant's d(t) beyond the sum of sinusoids, and what each does to Theorem 1.

Assumption 2 asks |d|, |d_dot|, |d_ddot| <= zeta_1, zeta_2, zeta_3; the bounds zeta_Nd,
zeta_Nddot of (15) are computed (cosim.theory.theorem) for the sum of sinusoids alone. Each
other term the plant can add to d (SPEC section 4) is listed here once, with the parameters
that switch it on (as the plant's model.c reads them) and its effect, so that the Assumption 2
condition, the per-channel bounds and verify's table all read one list:

- Gaussian noise (sigma_d > 0): a held random sample, d jumps at every sample: Assumption 2 fails;
- step gusts (gust_step_amp != 0, gust_step_duration > 0): d jumps twice: Assumption 2 fails;
- 1-cos gusts (gust_cos_amp != 0, gust_cos_duration > 0): d and d_dot continuous, d_ddot jumps
  by |amp| 2 pi^2 / duration^2 at the gust's ends, still bounded: Assumption 2 holds, but the
  bounds of (15) do not include it, so (19) is not established with it.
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
    on: Callable[[Values], np.ndarray]       # per channel, from the plant's parameters
    effect: str
    assumption_2: bool

    @property
    def bound_reason(self) -> str:
        """Why a channel with this term has no zeta_Nd, zeta_Nddot."""
        if not self.assumption_2:
            return f"no bound exists: {self.effect}; Assumption 2 fails and (15) has no zeta"
        return (f"not computed: zeta_Nd and zeta_Nddot are bounded over the sum of sinusoids only, without the "
                f"{self.name} (Assumption 2 holds with them), so (19) is not established with them")


def _vector(plant: Values, base: str) -> np.ndarray:
    return sym.channel_vector(plant, base, "QuadrotorPlant")


def _gust(kind: str) -> Callable[[Values], np.ndarray]:
    """On as the plant's gustOn has it: a nonzero amplitude over a positive duration."""
    return lambda p: (_vector(p, f"gust_{kind}_amp") != 0) & (_vector(p, f"gust_{kind}_duration") > 0)


KINDS = (
    Kind("Gaussian noise", lambda p: _vector(p, "sigma_d") > 0,
         "Gaussian noise (sigma_d > 0) is a held random sample, so d(t) is not differentiable and its "
         "derivative is unbounded", False),
    Kind("step gusts", _gust("step"),
         "a step gust makes d(t) jump at its start and end, so its derivative is unbounded", False),
    Kind("1-cos gusts", _gust("cos"),
         "a 1-cos gust keeps d, d_dot and d_ddot bounded: only d_ddot jumps, at its start and end", True),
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


def terms(plant: Values) -> list[Term]:
    """The kinds of term on in this plant, each with its channels, in the order of KINDS."""
    out = []
    for kind in KINDS:
        channels = tuple(c for c, on in zip(sym.CHANNELS, kind.on(plant)) if on)
        if channels:
            out.append(Term(kind.name, channels, kind.effect, kind.assumption_2, kind.bound_reason))
    return out


def channel_reasons(found: list[Term]) -> list[str | None]:
    """Per channel, why it has no zeta (the first term on in it that breaks Assumption 2, else the first), or None."""
    ranked = sorted(found, key=lambda t: t.assumption_2)     # a term that breaks Assumption 2 says more
    return [next((t.bound_reason for t in ranked if c in t.channels), None) for c in sym.CHANNELS]


def assumption_2(found: list[Term]) -> tuple[bool, str]:
    """Assumption 2 over d(t) = the sum of sinusoids plus the terms found: holds, and the sentence."""
    broken = [t for t in found if not t.assumption_2]
    if broken:
        return False, "; ".join(f"{', '.join(t.channels)}: {t.effect}" for t in broken)
    extra = "".join(f" plus {t.name} in {', '.join(t.channels)}" for t in found)
    tail = "".join(f"; {t.effect}" for t in found)
    return True, f"d is a sum of sinusoids{extra}: bounded, with bounded derivatives{tail}"
