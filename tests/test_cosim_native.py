"""The C stepping loop and the Python reference loop make the same calls: bit-identical runs."""
from __future__ import annotations

import numpy as np
import pytest

from cosim.master import Simulator

from cosim_support import ensure_fmus, scenario

CASES = [
    ("paper", ("simulation.stop_time=5.0",)),
    ("paper-noise-free", ("simulation.stop_time=5.0", 'simulation.coupling="jacobi"')),
    ("smooth-disturbance", ("simulation.stop_time=5.0", "simulation.step=5e-4")),
    ("paper-noise-free", ("controller.k1=[1,30000,3,3]",)),          # ends in Discard
]


@pytest.fixture(scope="module")
def sims():
    ensure_fmus()
    with Simulator(native=True) as native, Simulator(native=False) as python:
        yield native, python


@pytest.mark.parametrize("name,overrides", CASES, ids=[f"{n}{'+' if o else ''}{len(o)}" for n, o in CASES])
def test_native_and_python_loops_are_bit_identical(sims, name, overrides):
    native, python = sims
    a, b = native.run(scenario(name, *overrides)), python.run(scenario(name, *overrides))
    assert a.columns == b.columns
    assert a.status == b.status and a.message == b.message and a.end_time == b.end_time
    assert a.data.shape == b.data.shape and np.array_equal(a.data, b.data)


def test_default_simulator_uses_the_native_loop():
    ensure_fmus()
    with Simulator() as sim:
        assert sim.native is not None


def test_both_loops_report_progress_from_the_first_block_on(sims):
    """README "The command line": a long run shows its progress from its first block of steps on,
    not once at its end: the callback sees the steps rise while the FMUs step, on both loops."""
    for sim in sims:
        seen: list[tuple[int, int]] = []
        sim.run(scenario("paper-noise-free", "simulation.stop_time=10.0"), progress=lambda k, n: seen.append((k, n)))
        steps = [k for k, _ in seen]
        assert len(seen) >= 3 and all(n == 10000 for _, n in seen), seen
        assert steps == sorted(steps) and steps[0] < 5000 and steps[-1] >= 8000, seen
@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_step_that_divides_the_run_only_up_to_the_allowed_slack_runs_to_its_last_step(sims, version):
    """step = 0.10000001 s "divides" 0.3 s (to a millionth of a step): the last step ends at 0.30000003 s, past
    stop_time. The FMUs refuse to step past the stopTime they are given, so they are given that end."""
    for sim in sims:
        run = sim.run(scenario("paper", "simulation.stop_time=0.3", "simulation.step=0.10000001",
                               f'simulation.fmi_version="{version}"'))
        assert (run.status, run.message) == ("OK", "")
        assert run.end_time == run.scenario.end_time == pytest.approx(0.30000003, abs=1e-15)
        assert len(run.data) == 4


def _without_the_loop(tmp_path) -> dict[str, str]:
    """An environment whose COSIM_BUILD_DIR has the FMUs but no lib/ (a build folder copied without it)."""
    import os
    from cosim_support import ROOT
    (tmp_path / "bd").mkdir()
    (tmp_path / "bd" / "fmus").symlink_to(ROOT / "build" / "fmus")
    return {**os.environ, "COSIM_BUILD_DIR": str(tmp_path / "bd"), "PYTHONPATH": str(ROOT)}


def test_a_missing_native_loop_is_one_warning_line_naming_the_path(tmp_path):
    """Review finding 15: the fall-back to the Python loop (about 2x slower) was silent."""
    import subprocess
    import sys
    from cosim_support import ROOT, SCENARIOS
    env = _without_the_loop(tmp_path)
    out = subprocess.run([sys.executable, "-m", "cosim", "run", str(SCENARIOS / "paper.toml"), "--quiet", "--no-plots",
                          "--out", str(tmp_path / "o"), "--set", "simulation.stop_time=0.1", "--set", "metrics.after=0.05"],
                         cwd=ROOT, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    looked = tmp_path / "bd" / "lib" / "libcosimloop.so"
    assert out.stderr.splitlines() == [f"warning: {looked}: no native stepping loop there, so the runs step in Python "
                                       f"(bit-identical, about 2x slower); build it: run `make setup` in the repository "
                                       f"(or `.venv/bin/python build.py`), or point COSIM_BUILD_DIR at a build folder"]
    # once per process, and never when the Python loop is chosen
    code = ("from cosim.master import Simulator\nfor native in (None, None, False):\n    Simulator(native=native).close()\n")
    twice = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert twice.returncode == 0 and len(twice.stderr.splitlines()) == 1, twice.stderr
    chosen = subprocess.run([sys.executable, "-c", "from cosim.master import Simulator\nSimulator(native=False).close()"],
                            env=env, capture_output=True, text=True)
    assert chosen.returncode == 0 and chosen.stderr == ""


def test_without_the_library_an_fmus_own_sentence_still_reaches_the_user(tmp_path):
    """The logger's fall-back (fmpy's formatting proxy, when libcosimloop.so is not built): the FMU's refusal
    of fmi2Instantiate (another model's binary, so another GUID) is carried in the one line of the error."""
    import subprocess
    import sys
    import zipfile
    from cosim_support import ROOT
    env = _without_the_loop(tmp_path)
    fmus = ROOT / "build" / "fmus"
    with zipfile.ZipFile(fmus / "RiseController.fmu") as source, zipfile.ZipFile(tmp_path / "Wrong.fmu", "w") as out:
        for entry in source.infolist():
            if not entry.filename.startswith("binaries/linux64/"):
                out.writestr(entry, source.read(entry))
        with zipfile.ZipFile(fmus / "QuadrotorPlant.fmu") as plant:
            out.writestr("binaries/linux64/RiseController.so", plant.read("binaries/linux64/QuadrotorPlant.so"))
    scenario_file = tmp_path / "wrong.toml"
    scenario_file.write_text('[simulation]\nstop_time = 0.1\n[metrics]\nafter = 0.05\n'
                             '[system]\ncomponents = { controller = "Wrong.fmu" }\n')
    out = subprocess.run([sys.executable, "-m", "cosim", "run", str(scenario_file), "--quiet", "--no-plots",
                          "--out", str(tmp_path / "o")], cwd=ROOT, env=env, capture_output=True, text=True)
    assert out.returncode == 2, out.stderr
    error = out.stderr.splitlines()[-1]
    assert "Wrong.fmu: fmi2Instantiate failed" in error and "does not match" in error, out.stderr
