"""A campaign's table on disk: runs.csv grows one line per finished run, runs.parquet at the end.

The CSV is appended and flushed run by run, so an interrupted campaign (Ctrl-C,
a lost client, a machine going down) keeps every run that finished, and
--resume reads the ids back. Each line is written by one write() call; a line
cut short by a kill is dropped on resume. Floats are written by repr and read
back by pandas (>= 3 parses them exactly): the numbers come back bit for bit.
"""
from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path
from typing import Any

import pandas as pd

from .spec import Campaign, CampaignError
from .tasks import METRIC_COLUMNS, VOLATILE_COLUMNS, columns
from ..channels import CHANNELS, ERROR_UNITS
from ..metrics import FINAL_FRACTION
from ..text import number, table as aligned


def _line(values: list[Any]) -> str:
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow(
        ["" if v is None or (isinstance(v, float) and math.isnan(v)) else v for v in values])
    return buffer.getvalue()


class RowWriter:
    """Appends rows to runs.csv as they arrive; writes the header into a new file."""

    def __init__(self, path: Path, header: list[str]):
        self.path, self.header = path, header
        path.parent.mkdir(parents=True, exist_ok=True)
        fresh = not path.exists() or path.stat().st_size == 0
        self.file = path.open("a", encoding="utf-8", newline="")
        if fresh:
            self.file.write(_line(header))
            self.file.flush()

    def write(self, row: dict[str, Any]) -> None:
        self.file.write(_line([row.get(k) for k in self.header]))
        self.file.flush()

    def close(self) -> None:
        try:
            self.file.close()
        except OSError:   # the flush of a line a full disk refused: write() has raised it already
            pass


def drop_partial_line(path: Path) -> None:
    """Cut a last line that a kill left without its newline."""
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        with path.open("r+b") as f:
            f.truncate(data.rfind(b"\n") + 1)


def read_rows(path: Path, header: list[str]) -> pd.DataFrame:
    """The rows written so far; an output of another campaign (other columns) is refused."""
    if not path.exists() or path.stat().st_size == 0:
        return pd.DataFrame(columns=header)
    drop_partial_line(path)
    with path.open(encoding="utf-8") as f:
        found = next(csv.reader(f), [])
    if found != header:
        raise CampaignError(f"{path}: its columns are not this campaign's ({len(found)} vs {len(header)}); "
                            f"choose another --out or pass --overwrite")
    text = {c: str for c in ("run_id", "status", "message", "worker")}
    table = pd.read_csv(path, dtype=text)   # pandas 3 parses floats exactly (round trip)
    table["message"] = table["message"].fillna("")
    return table


def final_table(campaign: Campaign, path: Path) -> pd.DataFrame:
    """This campaign's runs found in runs.csv, each once, in grid order."""
    table = read_rows(path, columns(campaign.parameters))
    wanted = {r.run_id for r in campaign.runs}
    table = table[table["run_id"].astype(str).isin(wanted)].drop_duplicates("run_id", keep="first")
    order = {r.run_id: r.index for r in campaign.runs}
    table = table.assign(index=table["run_id"].map(order)).sort_values("index", kind="stable")
    table["message"] = table["message"].fillna("").astype(str)
    return table.reset_index(drop=True)


def write_final(table: pd.DataFrame, out_dir: Path) -> None:
    """runs.csv rewritten in grid order (atomically) and runs.parquet beside it."""
    csv_path = out_dir / "runs.csv"
    tmp = csv_path.with_suffix(".csv.tmp")
    try:
        with tmp.open("w", encoding="utf-8", newline="") as f:
            f.write(_line(list(table.columns)))
            for values in table.itertuples(index=False):
                f.write(_line(list(values)))
        os.replace(tmp, csv_path)
    except BaseException:   # a full disk, Ctrl-C: runs.csv stays as it was, and no .tmp is left
        tmp.unlink(missing_ok=True)
        raise
    table.to_parquet(out_dir / "runs.parquet", engine="pyarrow", index=False)


def comparable(table: pd.DataFrame) -> pd.DataFrame:
    """The table without what changes from one execution to the next (wall and CPU time, worker)."""
    return table.drop(columns=[c for c in VOLATILE_COLUMNS if c in table.columns])


HOLDS = (f"OK, and every channel inside its band over the last {100 * FINAL_FRACTION:g} % of the run "
         f"with its RMS error after t = {{after}} inside the band too")


def seconds(table: pd.DataFrame, column: str) -> str:
    """A per-run time (after, final_window) as a report says it: "20 s", or a range when runs differ."""
    values = table[column].dropna().unique() if column in table else []
    if len(values) == 0:
        return "`after`"
    if len(values) == 1:
        return f"{number(float(values[0]))} s"
    return f"{number(float(min(values)))}-{number(float(max(values)))} s (per run)"


def holds_definition(table: pd.DataFrame) -> str:
    """What "holds" means, with this table's `after`."""
    return HOLDS.format(after=seconds(table, "after"))
VERDICTS = ("holds", "not settled", "Discard", "Error")


def settled(table: pd.DataFrame, channel: str) -> pd.Series:
    """The channel's |e| stays inside its band over the final window, and its RMS after `after` too."""
    band = table[f"{channel}.band"]
    return (table[f"{channel}.max_error_final"] <= band) & (table[f"{channel}.rms_error_after"] <= band)


def holds(table: pd.DataFrame) -> pd.Series:
    """A run holds when it ended OK and every channel settled (see HOLDS)."""
    every = pd.concat([settled(table, c) for c in CHANNELS], axis=1).all(axis=1)
    return (table["status"] == "OK") & every


def verdicts(table: pd.DataFrame) -> pd.Series:
    """Each run's verdict: "holds", "not settled" (OK but a channel is not), "Discard" or "Error"."""
    verdict = pd.Series("not settled", index=table.index, dtype=object)
    verdict[holds(table)] = "holds"
    for status in ("Discard", "Error"):
        verdict[table["status"] == status] = status
    return verdict


def unsettled_channels(table: pd.DataFrame) -> dict[str, int]:
    """Over the OK runs, how many leave each channel unsettled."""
    ok = table[table["status"] == "OK"]
    return {c: int((~settled(ok, c)).sum()) for c in CHANNELS}


def _fmt(x: float | None) -> str:
    """A table cell: NaN is pandas' empty cell, shown as nothing was measured."""
    return number(x, nan="-")


def summary(campaign: Campaign, table: pd.DataFrame, width: int = 100) -> str:
    """Counts by outcome, per-channel statistics over the OK runs, and the first failures."""
    n = len(campaign.runs)
    counts = table["status"].value_counts()
    ok = table[table["status"] == "OK"]
    held = int(holds(table).sum())
    lines = [f"campaign {campaign.name}: {len(table)} of {n} runs in the table"
             + (f" ({n - len(table)} missing: --resume completes it)" if len(table) < n else ""),
             "outcome: " + ", ".join(f"{counts.get(s, 0)} {s}" for s in ("OK", "Discard", "Error"))
             + f"; {held} hold ({holds_definition(table)})"]
    unsettled = {c: k for c, k in unsettled_channels(table).items() if k}
    if unsettled:
        lines.append(f"not settled ({len(ok) - held} OK runs): " + ", ".join(f"{c} in {k}" for c, k in unsettled.items()))
    lines.append(f"RMS and max |e| after t = {seconds(table, 'after')}; the last {100 * FINAL_FRACTION:g} % "
                 f"from t = {seconds(table, 'final_window')}")
    rows = [("settling band (s) median", "settling_time_band", "median"),
            ("settling band (s) max", "settling_time_band", "max"),
            ("never settles (runs)", "settling_time_band", "never"),
            ("RMS |e| after, median", "rms_error_after", "median"),
            ("RMS |e| after, max", "rms_error_after", "max"),
            ("max |e| after, max", "max_error_after", "max"),
            (f"max |e| last {100 * FINAL_FRACTION:g} %, max", "max_error_final", "max"),
            ("peak |u| (N), max", "peak_input", "max"),
            ("t above limit (s), max", "time_above_limit", "max")]
    header = ["over the OK runs", *(f"{c} ({u})" for c, u in zip(CHANNELS, ERROR_UNITS))]
    body = []
    for label, metric, how in rows:
        cells = []
        for c in CHANNELS:
            s = ok[f"{c}.{metric}"]
            cells.append(str(int(s.isna().sum())) if how == "never" else _fmt(getattr(s, how)()) if len(s) else "-")
        body.append([label, *cells])
    lines += aligned([header, *body])
    failed = table[table["status"] != "OK"]
    if len(failed):
        lines.append(f"failed runs ({len(failed)}; first 10):")
        for _, r in failed.head(10).iterrows():
            values = ", ".join(f"{k}={r[k]}" for k in campaign.parameters)
            for text in (f"  {r['run_id']}: {r['status']} at t = {_fmt(r['end_time'])} s: {r['message']}",
                         f"      {values}"):
                lines.append(text if len(text) <= width else text[:width - 3] + "...")
    return "\n".join(lines)


__all__ = ["RowWriter", "read_rows", "final_table", "write_final", "comparable", "holds", "verdicts", "summary",
           "METRIC_COLUMNS"]
