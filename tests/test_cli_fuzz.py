"""The command line under a seeded fuzzer (tests/cli_fuzz.py): mutated scenario and campaign files,
random --set values, outputs that cannot be written. No case may let a traceback or a Python warning reach the user,
end with an exit status the README does not list, or say an error in more than one line.

The budget is a fixed number of cases (COSIM_FUZZ_CASES, default 300: about 20 s here);
COSIM_FUZZ_SEED picks another sequence and COSIM_FUZZ_ONLY=i replays case i alone.
`make fuzz-cli` runs a longer budget (COSIM_FUZZ_CASES=3000 by default).
"""
from __future__ import annotations

import os
from collections import Counter
from pathlib import Path

import pytest

import cosim.campaigns.spec
import cosim.scenario
from cosim.campaigns.runner import _connect
from cosim.exits import EXIT_BUG, EXIT_CODES

from cli_fuzz import case, describe, problems, run, seed_files
from cosim_support import ensure_fmus

SEED = int(os.environ.get("COSIM_FUZZ_SEED", "0"))
CASES = int(os.environ.get("COSIM_FUZZ_CASES", "300"))
ONLY = os.environ.get("COSIM_FUZZ_ONLY")
README_CODES = tuple(c for c in EXIT_CODES if c != EXIT_BUG)   # 3 is listed as a bug: never acceptable


@pytest.fixture(scope="module")
def scheduler():
    ensure_fmus()
    client, cluster = _connect(1, None)
    yield client.scheduler.address
    client.close()
    cluster.close()


def test_no_input_lets_a_traceback_reach_the_user(tmp_path: Path, scheduler: str,
                                                   monkeypatch: pytest.MonkeyPatch, capsys):
    # Short runs and small campaigns, so that a case costs well under a second (the bounds themselves
    # are tested in test_cli_hardening.py).
    monkeypatch.setattr(cosim.scenario, "MAX_STEPS", 20_000)
    monkeypatch.setattr(cosim.campaigns.spec, "MAX_RUNS", 20)
    seeds = seed_files(tmp_path)
    indices = [int(ONLY)] if ONLY is not None else range(CASES)
    failures, codes = [], Counter()
    for i in indices:
        c = case(SEED, i, tmp_path, seeds, scheduler)
        outcome = run(c.argv)
        codes[outcome.code] += 1
        found = problems(outcome, README_CODES)
        if found:
            failures.append(describe(SEED, i, c, outcome, found))
    with capsys.disabled():
        print(f"\ncli fuzz: seed {SEED}, {len(indices)} cases, exit statuses {dict(sorted(codes.items()))}, "
              f"{len(failures)} failing")
    assert not failures, "\n".join(failures[:10])
    if ONLY is None:   # the mutations reach both the runs and the refusals
        assert codes[0] + codes[1] > 0 and codes[2] > 0, codes
