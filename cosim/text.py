"""The plain-text numbers and tables every report prints (run metrics, campaign summary, verify).

One place, so a run's table, a campaign's summary and Theorem 1's check show
the same value the same way.
"""
from __future__ import annotations

import math


def number(x: float | None, missing: str = "-", nan: str = "nan") -> str:
    """x to 4 significant digits; `missing` for None (never settles, does not apply) and `nan` for
    NaN, which callers name themselves: a metric's NaN means "not measured", a table cell's "empty"."""
    if x is None:
        return missing
    if isinstance(x, float) and math.isnan(x):
        return nan
    return f"{x:.4g}"


def table(rows: list[list[str]]) -> list[str]:
    """Rows of cells as aligned lines: the first column (the labels) to the left, the numbers to
    the right, two spaces between columns; the first row is the header."""
    widths = [max(len(r[k]) for r in rows) for k in range(len(rows[0]))]
    return ["  ".join(x.ljust(w) if k == 0 else x.rjust(w) for k, (x, w) in enumerate(zip(r, widths)))
            for r in rows]
