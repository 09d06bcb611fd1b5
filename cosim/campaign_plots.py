"""Where the controller holds and where it fails: a campaign's table as pictures.

Over the first two grid axes (b2 x b3 in robustness-b): heatmaps of the
settling time into the band and of the RMS error after `metrics.after`, one
panel per channel, and a map of outcomes; runs that share a cell (other grid
axes, random samples) are summarised by their median over OK runs, and the
outcome map shows the worst outcome in the cell with the share of runs that
hold. For random samples (Monte Carlo) or a grid of fewer than two axes:
histograms of the same metrics over the OK runs.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

from .campaign_spec import Campaign  # noqa: E402
from .campaign_table import holds  # noqa: E402
from .channels import CHANNELS, ERROR_UNITS  # noqa: E402

OUTCOMES = ("holds", "OK, not settled", "Discard", "Error")
OUTCOME_COLOURS = ListedColormap(["#4caf50", "#ffc107", "#e53935", "#212121"])
METRICS = (("settling_time_band", "settling time into the band (s)", "settling"),
           ("rms_error_after", "RMS error after t = {after} s", "rms"))


def outcome_codes(table: pd.DataFrame) -> pd.Series:
    """0 holds, 1 OK but some channel not in its band at the end, 2 Discard, 3 Error."""
    code = pd.Series(1, index=table.index)
    code[holds(table)] = 0
    code[table["status"] == "Discard"] = 2
    code[table["status"] == "Error"] = 3
    return code


def _label(value: object) -> str:
    return f"{value:.3g}" if isinstance(value, float) else str(value)


def _cells(campaign: Campaign, table: pd.DataFrame, x: str, y: str, values: pd.Series, how: str) -> np.ndarray:
    """A (len(y values), len(x values)) array of `values` aggregated per cell (NaN: none)."""
    xs, ys = campaign.grid[x], campaign.grid[y]
    frame = pd.DataFrame({"x": table[x].map(_label), "y": table[y].map(_label), "v": values})
    agg = frame.groupby(["y", "x"])["v"].agg(how)
    out = np.full((len(ys), len(xs)), np.nan)
    for i, yv in enumerate(map(_label, ys)):
        for j, xv in enumerate(map(_label, xs)):
            if (yv, xv) in agg.index:
                out[i, j] = agg[(yv, xv)]
    return out


def _axes_ticks(ax, campaign: Campaign, x: str, y: str) -> None:
    xs, ys = campaign.grid[x], campaign.grid[y]
    ax.set_xticks(range(len(xs)), [_label(v) for v in xs], fontsize=7, rotation=90 if len(xs) > 12 else 0)
    ax.set_yticks(range(len(ys)), [_label(v) for v in ys], fontsize=7)
    ax.set_xlabel(x)
    ax.set_ylabel(y)


def _annotate(ax, grid: np.ndarray, text: np.ndarray | None = None) -> None:
    if grid.size > 400:
        return
    for (i, j), v in np.ndenumerate(grid):
        label = text[i, j] if text is not None else ("" if np.isnan(v) else f"{v:.2g}")
        ax.text(j, i, label, ha="center", va="center", fontsize=6)


def heatmaps(campaign: Campaign, table: pd.DataFrame, out_dir: Path) -> list[Path]:
    x, y = list(campaign.grid)[:2]
    ok = table["status"] == "OK"
    written = []
    for metric, title, stem in METRICS:
        fig, axes = plt.subplots(2, 2, figsize=(11, 9))
        for ax, channel, unit in zip(axes.flat, CHANNELS, ERROR_UNITS):
            values = table[f"{channel}.{metric}"].where(ok)
            grid = _cells(campaign, table, x, y, values, "median")
            image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
            ax.set_facecolor("#bdbdbd")   # grey: no OK run in the cell, or it never settles
            fig.colorbar(image, ax=ax, label=("s" if stem == "settling" else unit))
            _annotate(ax, grid)
            _axes_ticks(ax, campaign, x, y)
            ax.set_title(channel, fontsize=9)
        fig.suptitle(f"{campaign.name}: {title.format(after='metrics.after')}; grey: failed or never settles")
        fig.tight_layout()
        path = out_dir / f"heatmap_{stem}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


def outcome_map(campaign: Campaign, table: pd.DataFrame, out_dir: Path) -> Path:
    x, y = list(campaign.grid)[:2]
    codes = outcome_codes(table)
    worst = _cells(campaign, table, x, y, codes, "max")
    share = _cells(campaign, table, x, y, (codes == 0).astype(float), "mean")
    counts = _cells(campaign, table, x, y, codes, "count")
    fig, ax = plt.subplots(figsize=(8, 7))
    ax.imshow(worst, origin="lower", aspect="auto", cmap=OUTCOME_COLOURS, vmin=-0.5, vmax=3.5)
    if np.nanmax(counts) > 1:
        text = np.vectorize(lambda s: "" if np.isnan(s) else f"{100 * s:.0f}%")(share)
        _annotate(ax, worst, text)
    _axes_ticks(ax, campaign, x, y)
    handles = [plt.Rectangle((0, 0), 1, 1, color=OUTCOME_COLOURS(k)) for k in range(4)]
    ax.legend(handles, OUTCOMES, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    held = int((codes == 0).sum())
    ax.set_title(f"{campaign.name}: worst outcome per cell ({held} of {len(table)} runs hold)", fontsize=10)
    fig.tight_layout()
    path = out_dir / "outcome_map.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def histograms(campaign: Campaign, table: pd.DataFrame, out_dir: Path) -> list[Path]:
    ok = table[table["status"] == "OK"]
    failed = len(table) - len(ok)
    written = []
    for metric, title, stem in METRICS + (("peak_input", "peak |u| (N)", "peak_input"),):
        fig, axes = plt.subplots(2, 2, figsize=(10, 7))
        for ax, channel, unit in zip(axes.flat, CHANNELS, ERROR_UNITS):
            values = ok[f"{channel}.{metric}"]
            finite = values[np.isfinite(values)]
            if len(finite):
                ax.hist(finite, bins=min(50, max(5, len(finite) // 10)), color="tab:blue")
            never = int(values.isna().sum())
            ax.set_title(f"{channel}" + (f" ({never} never settle)" if never and stem == "settling" else ""),
                         fontsize=9)
            ax.set_xlabel("s" if stem == "settling" else "N" if stem == "peak_input" else unit)
            ax.set_ylabel("runs")
        fig.suptitle(f"{campaign.name}: {title.format(after='metrics.after')} over {len(ok)} OK runs"
                     + (f" ({failed} failed)" if failed else ""))
        fig.tight_layout()
        path = out_dir / f"histogram_{stem}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


def plot_campaign(campaign: Campaign, table: pd.DataFrame, out_dir: Path) -> list[Path]:
    """The pictures that fit this campaign's shape; returns the files written."""
    written = []
    two_axes = len(campaign.grid) >= 2 and all(
        all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in campaign.grid[k])
        for k in list(campaign.grid)[:2])
    if two_axes:
        written += heatmaps(campaign, table, out_dir)
        written.append(outcome_map(campaign, table, out_dir))
    if campaign.random or not two_axes:
        written += histograms(campaign, table, out_dir)
    return written
