"""The paper's noisy claims over seeds (README "The paper's claims over seeds"): the campaign file
scenarios/campaigns/noisy-claims.toml, run through the campaign API on a real LocalCluster, on a
subset of its runs (seeds 1-3, the 1 ms and 100 us readings that split), with the fractions the
README states for those seeds."""
from __future__ import annotations

import dataclasses
import json

import pandas as pd
import pytest

from cosim.theory import claims
from cosim.campaigns.runner import load_campaign, run_campaign

from cosim_support import SCENARIOS, ensure_fmus

CAMPAIGN = SCENARIOS / "campaigns" / "noisy-claims.toml"
VARIANCE = [1.0, 0.7071067811865476, 0.7071067811865476, 0.7071067811865476]
STD_DEV = [1.0, 0.5, 0.5, 0.5]

# README, seeds 1-3: (T_d, sigma_d) -> converges by 10 s, phi by 10 s, psi by 10 s, small after 20 s, peak
STATED = {
    (1e-3, "variance (0.707)"): ("0/3", "0/3", "0/3", "1/3", "3/3"),
    (1e-3, "std dev (0.5)"): ("0/3", "1/3", "0/3", "3/3", "3/3"),
    (1e-4, "variance (0.707)"): ("2/3", "3/3", "2/3", "3/3", "3/3"),
}


@pytest.fixture(scope="module")
def table(tmp_path_factory) -> pd.DataFrame:
    ensure_fmus()
    campaign = load_campaign(CAMPAIGN)
    keep = [r for r in campaign.runs if r.values["plant.seed"] <= 3 and r.values["plant.sigma_d"] in (VARIANCE, STD_DEV)
            and not (r.values["plant.T_d"] == 1e-4 and r.values["plant.sigma_d"] == STD_DEV)
            and r.values["plant.T_d"] in (1e-3, 1e-4)]
    subset = dataclasses.replace(campaign, runs=keep)
    result = run_campaign(subset, tmp_path_factory.mktemp("claims"), workers=1, progress=False, plots=False)
    assert result.ok and len(result.table) == 9
    return result.table


def test_the_full_campaign_has_20_seeds_per_reading() -> None:
    campaign = load_campaign(CAMPAIGN)
    readings: dict[tuple, set] = {}
    for run in campaign.runs:
        key = (run.values["plant.T_d"], json.dumps(run.values["plant.sigma_d"]))
        readings.setdefault(key, set()).add(run.values["plant.seed"])
    assert {k[0] for k in readings} == {1e-3, 1e-4, 5e-5} and len(readings) == 9
    assert all(len(seeds) >= 20 for seeds in readings.values())


def test_fractions_for_seeds_1_to_3_are_the_stated_ones(table: pd.DataFrame) -> None:
    frame = claims.fractions(table)
    assert list(frame["runs"]) == [3, 3, 3]
    for _, row in frame.iterrows():
        key = (row["plant.T_d"], claims._label("plant.sigma_d", row["plant.sigma_d"]))
        cells = [f"{round(row[c] * 3)}/3" for c in ("converges by 10 s", "phi by 10 s", "psi by 10 s",
                                                    "small after 20 s", "u_z peak 130-152 N")]
        assert tuple(cells) == STATED[key], key


def test_claims_read_the_metrics_they_name(table: pd.DataFrame) -> None:
    met = claims.claims(table)
    late = table["psi.settling_time_5pct"].isna() | (table["psi.settling_time_5pct"] > 10)
    assert (met["psi by 10 s"] == ~late).all()
    assert (met["converges by 10 s"] <= met["psi by 10 s"]).all()
    text = claims.fractions_table(claims.fractions(table), markdown=True)
    assert text.splitlines()[0].startswith("| reading | converges by 10 s |") and "1000 us, variance (0.707)" in text


def test_the_claims_command_names_a_missing_or_wrong_file(tmp_path, capsys) -> None:
    assert claims.main([str(tmp_path / "runs.csv")]) == 2
    assert "no such file" in capsys.readouterr().err
    (tmp_path / "other.csv").write_text("a,b\n1,2\n")
    assert claims.main([str(tmp_path / "other.csv")]) == 2
    assert "not a campaign table (no column status)" in capsys.readouterr().err
