"""What `cosim run` does off its critical path, and that it changes nothing a user sees: the
metrics and the files computed and written in a thread while the figures are drawn (complete
when the command returns, a write error reported as before), the writer's and renderer's modules imported while the FMUs
step, the extracted FMUs removed at exit, the phases recorded for the benchmark on request, and
the process's own settings (one OpenBLAS thread, the exit status through the frozen teardown)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cosim.results import read_trajectory
from cosim.run import load_scenario, run_scenario

from cli_support import assert_clean
from cosim_support import ROOT, SCENARIOS, ensure_fmus

PAPER = str(SCENARIOS / "paper.toml")
SHORT = ["--set", "simulation.stop_time=0.5", "--set", "metrics.after=0.25"]


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


def cosim(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cosim", *args], cwd=ROOT, capture_output=True, text=True,
                          env={**os.environ, **(env or {})}, timeout=300)


def test_every_file_is_complete_and_the_exit_status_right_when_the_command_returns(tmp_path: Path):
    out = cosim("run", PAPER, "--out", str(tmp_path), "--quiet", *SHORT)
    assert_clean(out, 0)
    names, data = read_trajectory(tmp_path / "trajectory.csv")
    assert data.shape == (501, len(names)) and data[-1, 0] == 0.5
    assert json.loads((tmp_path / "metrics.json").read_text())["status"] == "OK"
    for png in ("errors.png", "inputs.png"):
        assert (tmp_path / png).read_bytes()[-8:] == b"IEND\xaeB`\x82"   # the PNG's last chunk: written to the end
    discard = cosim("run", str(SCENARIOS / "paper-noise-free.toml"), "--out", str(tmp_path / "d"), "--quiet",
                    "--set", "controller.k1=[1,30000,3,3]")
    assert_clean(discard, 1)
    assert json.loads((tmp_path / "d" / "metrics.json").read_text())["status"] == "Discard"


def test_a_trajectory_that_cannot_be_written_in_its_thread_is_one_line_and_exit_1(tmp_path: Path):
    (tmp_path / "trajectory.csv").mkdir()   # the writer's file is a folder: it fails while the figures are drawn
    out = cosim("run", PAPER, "--out", str(tmp_path), "--quiet", *SHORT)
    assert_clean(out, 1, "trajectory.csv", "the run was computed but its results could not all be written")
    assert json.loads((tmp_path / "metrics.json").read_text())["status"] == "OK"   # what could be written, was


def test_the_library_runs_a_loaded_scenario_and_refuses_overrides_beside_it(tmp_path: Path):
    scenario = load_scenario(PAPER, SHORT[1::2])
    output = run_scenario(scenario, tmp_path, plots=False)
    assert [f.name for f in output.files] == ["trajectory.csv", "metrics.json"]
    assert output.result.end_time == 0.5
    with pytest.raises(ValueError, match="overrides"):
        run_scenario(scenario, tmp_path, ["plant.m=7"])


def test_the_extracted_fmus_are_removed_when_the_command_exits(tmp_path: Path):
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    out = cosim("run", PAPER, "--out", str(tmp_path / "o"), "--quiet", "--no-plots", *SHORT,
                env={"TMPDIR": str(temporary)})
    assert_clean(out, 0)
    assert list(temporary.iterdir()) == []


def test_phases_are_recorded_only_on_request_each_on_its_thread(tmp_path: Path):
    record = tmp_path / "phases.jsonl"
    out = cosim("run", PAPER, "--out", str(tmp_path / "o"), "--quiet", *SHORT, env={"COSIM_PHASES": str(record)})
    assert_clean(out, 0)
    spans = [json.loads(line) for line in record.read_text().splitlines()]
    by_name = {s["phase"]: s for s in spans}
    assert {"import", "setup", "output folder", "preload", "stepping", "metrics", "trajectory", "metrics.json",
            "plots", "exit"} <= set(by_name)
    assert all(s["start"] <= s["end"] and s["cpu"] >= 0 for s in spans)
    assert by_name["preload"]["thread"] == "cosim-preload"
    assert by_name["trajectory"]["thread"] == "cosim-files"
    assert by_name["stepping"]["thread"] == by_name["plots"]["thread"] == by_name["metrics"]["thread"] == "MainThread"
    # the metrics (and their table) before any file, metrics.json before the trajectory and the figures
    assert by_name["metrics"]["end"] <= by_name["metrics.json"]["start"]
    drawn = [s for s in spans if s["phase"] == "plots"]
    assert len(drawn) == 2 and {s["thread"] for s in drawn} == {"MainThread"}
    assert by_name["metrics.json"]["end"] <= min(by_name["trajectory"]["start"], *(s["start"] for s in drawn))
    # the preload starts once the FMUs are set up (the set-up holds the GIL, the C loop does not) and is
    # collected before the files are made, the files before the command's end
    assert by_name["setup"]["end"] <= by_name["preload"]["start"] <= by_name["stepping"]["start"]
    assert by_name["preload"]["end"] <= by_name["metrics"]["start"]
    assert by_name["stepping"]["end"] <= by_name["metrics"]["start"]
    assert by_name["trajectory"]["end"] <= by_name["exit"]["start"]
    unrecorded = cosim("run", PAPER, "--out", str(tmp_path / "o2"), "--quiet", *SHORT)
    assert_clean(unrecorded, 0)
    assert len(record.read_text().splitlines()) == len(spans)


PROBE = """
import atexit, os, sys
atexit.register(lambda: print("OPENBLAS_NUM_THREADS", os.environ.get("OPENBLAS_NUM_THREADS")))
sys.argv = ["cosim", *sys.argv[1:]]
from cosim.__main__ import command
command()
"""


@pytest.mark.parametrize("given,expected", [(None, "1"), ("2", "2")])
def test_the_command_asks_openblas_for_one_thread_unless_told_otherwise(tmp_path: Path, given, expected):
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    out = subprocess.run([sys.executable, "-c", PROBE, "run", PAPER, "--out", str(tmp_path), "--quiet", "--no-plots",
                          *SHORT], cwd=ROOT, capture_output=True, text=True, env=env, timeout=300)
    assert out.returncode == 0, out.stderr
    assert f"OPENBLAS_NUM_THREADS {expected}" in out.stdout   # atexit handlers still run after the frozen teardown


def test_the_exit_status_of_a_failed_run_survives_the_teardown(tmp_path: Path):
    out = subprocess.run([sys.executable, "-c", PROBE, "run", PAPER, "--out", str(tmp_path), "--quiet",
                          "--set", "plant.m=0"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 2 and "plant.m" in out.stderr and "OPENBLAS_NUM_THREADS" in out.stdout


THREADED = """
import sys, threading, time
import cosim.cli
done, main = threading.Event(), cosim.cli.main
def late():
    done.wait()   # alive when the command's main() has returned: the exit must wait for it
    time.sleep(0.3)
    print("the other thread finished", flush=True)
def main_then_done(*args):
    try:
        return main(*args)
    finally:
        done.set()
cosim.cli.main = main_then_done
threading.Thread(target=late).start()
sys.argv = ["cosim", *sys.argv[1:]]
from cosim.__main__ import command
command()
"""


def test_the_exit_skips_the_teardown_only_when_no_other_thread_is_left(tmp_path: Path):
    # Alone, the command leaves by os._exit after the atexit handlers (the probe's line above is printed
    # by one); with a thread still running it leaves as Python does, which waits for that thread.
    out = subprocess.run([sys.executable, "-c", THREADED, "run", PAPER, "--out", str(tmp_path), "--quiet",
                          "--no-plots", *SHORT], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.rstrip().endswith("the other thread finished")
    refused = subprocess.run([sys.executable, "-c", THREADED, "run", PAPER, "--set", "plant.m=0"], cwd=ROOT,
                             capture_output=True, text=True, timeout=300)
    assert refused.returncode == 2 and "the other thread finished" in refused.stdout


def test_everything_printed_reaches_a_file_or_a_pipe_before_the_fast_exit(tmp_path: Path):
    # stdout to a file is block-buffered: without the flush before os._exit, the table and the wrote-line
    # would be lost.
    log = tmp_path / "out.txt"
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    with log.open("w") as handle:
        code = subprocess.run([sys.executable, "-m", "cosim", "run", PAPER, "--out", str(tmp_path / "o"), "--quiet",
                               "--no-plots", *SHORT], cwd=ROOT, stdout=handle, stderr=subprocess.PIPE, text=True,
                              env=buffered, timeout=300).returncode
    text = log.read_text()
    assert code == 0 and "status: OK" in text and text.rstrip().endswith(f"to {tmp_path / 'o'}/")


@pytest.mark.parametrize("closed", [">&-", "2>&-"])
def test_a_command_started_with_stdout_or_stderr_closed_keeps_its_exit_status(tmp_path: Path, closed: str):
    # Python then has sys.stdout (or sys.stderr) None: nothing to flush, and the status is the command's.
    command = f"{sys.executable} -m cosim run {PAPER} --out {tmp_path} --quiet --no-plots {' '.join(SHORT)}"
    ok = subprocess.run(["bash", "-c", f"{command} {closed}"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    refused = subprocess.run(["bash", "-c", f"{command} --set plant.m=0 {closed}"], cwd=ROOT, capture_output=True,
                             text=True, timeout=300)
    assert (ok.returncode, refused.returncode) == (0, 2), ok.stderr + refused.stderr
    assert "Traceback" not in ok.stderr + refused.stderr
    assert json.loads((tmp_path / "metrics.json").read_text())["status"] == "OK"


C_PRINT = """
import ctypes, sys
ctypes.CDLL(None).printf(b"a line an FMU printed with printf\\n")   # C stdio, which Python does not flush
sys.argv = ["cosim", *sys.argv[1:]]
from cosim.__main__ import command
command()
"""


def test_what_an_fmu_printed_with_c_stdio_reaches_a_file(tmp_path: Path):
    log = tmp_path / "out.txt"
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    with log.open("w") as handle:
        code = subprocess.run([sys.executable, "-c", C_PRINT, "run", PAPER, "--out", str(tmp_path / "o"), "--quiet",
                               "--no-plots", *SHORT], cwd=ROOT, stdout=handle, stderr=subprocess.PIPE, env=buffered,
                              timeout=300).returncode
    assert code == 0 and "a line an FMU printed with printf" in log.read_text()


def test_a_record_larger_than_the_memory_allowed_is_out_of_memory_before_anything_runs(tmp_path: Path):
    import resource

    def limited() -> None:   # 3 GB of address space; the record of 5,000 s at 1 ms needs 3.4 GB
        resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, 3 * 2**30))

    out = subprocess.run([sys.executable, "-m", "cosim", "run", PAPER, "--out", str(tmp_path / "o"), "--quiet",
                          "--no-plots", "--set", "simulation.stop_time=5000", "--set", "metrics.after=1"], cwd=ROOT,
                         capture_output=True, text=True, preexec_fn=limited, timeout=300)
    assert out.returncode == 1 and out.stderr.startswith("error: out of memory"), out.stderr
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())
