"""A stdout that cannot be written (redirected to a full disk) is blamed on stdout, not on the output
folder, and the run's files are written all the same."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

from cli_support import PYTHON, ROOT, assert_clean
from cosim_support import SCENARIOS


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full here")
def test_a_full_stdout_is_named_and_the_results_are_still_written(tmp_path: Path):
    out_dir = tmp_path / "o"
    with open("/dev/full", "w") as full:
        out = subprocess.run([PYTHON, "-m", "cosim", "run", str(SCENARIOS / "paper.toml"), "--out", str(out_dir),
                              "--no-plots", "--quiet", "--set", "simulation.stop_time=0.5",
                              "--set", "metrics.after=0.25"], cwd=ROOT, stdout=full, stderr=subprocess.PIPE,
                             text=True, timeout=300)
    out.stdout = ""
    assert_clean(out, 1, "stdout: No space left on device", "the table could not be printed",
                 f"wrote trajectory.csv, metrics.json to {out_dir}/")
    assert str(out_dir) not in out.stderr.split("could not be printed")[0]   # the folder is not blamed
    assert json.loads((out_dir / "metrics.json").read_text())["status"] == "OK"
    rows = (out_dir / "trajectory.csv").read_text().splitlines()
    assert len(rows) > 400 and rows[-1].startswith("0.5")
