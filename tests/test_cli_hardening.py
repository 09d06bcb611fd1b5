"""Each input that once reached the user as a Python traceback (issue 11's fuzzing, issue 15's new
user) is now one line naming the file, the key or the option, with the README's exit status."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from cosim.campaigns.spec import MAX_RUNS
from cosim.results import read_trajectory
from cosim.scenario import MAX_STEPS

from cli_support import PYTHON, ROOT, assert_clean, cosim, namespace
from cosim_support import SCENARIOS, ensure_fmus

PAPER = str(SCENARIOS / "paper.toml")


@pytest.fixture(scope="module", autouse=True)
def fmus():
    ensure_fmus()


def campaign_file(tmp_path: Path, body: str, base: str = PAPER, name: str = "c.toml") -> Path:
    path = tmp_path / name
    path.write_text(f'base = "{base}"\n' + body)
    return path


# ---- files that are not UTF-8 TOML --------------------------------------------------------------

@pytest.mark.parametrize("content,words", [
    ('name = "x"\n'.encode("utf-16"), "UTF-16"),
    (b'name = "caf\xe9"\n', "not a UTF-8 text file"),
    (bytes(range(256)) * 4, "not a UTF-8 text file"),
    (("a = " + "[" * 3000 + "]" * 3000 + "\n").encode(), "nested too deeply"),
    (("a = " + "[" * 20 + "]" * 20 + "\n").encode(), "nested more than 16 deep"),
    (f"a = {'9' * 5000}\n".encode(), "4300 digits"),
])
def test_a_scenario_that_is_not_utf8_toml_is_one_line(tmp_path: Path, content: bytes, words: str):
    path = tmp_path / "bad.toml"
    path.write_bytes(content)
    out = cosim("run", str(path), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, str(path), words)
    assert not (tmp_path / "o").exists()


def test_a_campaign_that_is_utf16_or_whose_base_is_binary_is_one_line(tmp_path: Path):
    utf16 = tmp_path / "u.toml"
    utf16.write_bytes(f'base = "{PAPER}"\n'.encode("utf-16"))
    assert_clean(cosim("campaign", str(utf16)), 2, str(utf16), "UTF-16")
    binary = tmp_path / "scenario.bin"
    binary.write_bytes(bytes(range(256)))
    path = campaign_file(tmp_path, "[set]\n\"plant.b[1]\" = 0.9\n", base=str(binary))
    assert_clean(cosim("campaign", str(path), "--out", str(tmp_path / "o")), 2, str(path), "base", "UTF-8")


def test_a_directory_or_a_missing_file_is_one_line():
    assert_clean(cosim("run", str(SCENARIOS)), 2, "is a folder")
    assert_clean(cosim("run", str(SCENARIOS / "nope.toml")), 2, "no such scenario file")
    assert_clean(cosim("verify", str(SCENARIOS)), 2, "is a folder")
    assert_clean(cosim("campaign", str(SCENARIOS / "campaigns")), 2, "is a folder")


def test_a_section_given_as_a_number_and_a_set_into_it(tmp_path: Path):
    path = tmp_path / "num.toml"
    path.write_text("simulation = 5\n")
    assert_clean(cosim("run", str(path), "--set", "simulation.step=0.01"), 2, "--set", "not a table")
    assert_clean(cosim("run", str(path)), 2, "[simulation]", "must be a table")


# ---- campaign values that numpy or the file system refused ---------------------------------------

@pytest.mark.parametrize("body,words", [
    ('[random]\nseed = -1\nsamples = 2\n[random.parameters]\n"plant.seed" = { integers = [0, 9] }\n',
     ["[random] seed", ">= 0"]),
    ('[random]\nseed = 1\nsamples = 2\n[random.parameters]\n"plant.seed" = { integers = [0, 18446744073709551616] }\n',
     ["[random.parameters]", "64-bit"]),
    ('[grid]\n"plant.seed" = { integers = [1, 1099511627776] }\n', ["[grid]", "1,099,511,627,776 runs"]),
    ('[grid]\n"plant.b[2]" = { linspace = [0.1, 1.0, 10000000] }\n', ["[grid]", "10,000,000 runs"]),
    ('[random]\nseed = 1\nsamples = 10000000\n[random.parameters]\n"plant.b[2]" = { uniform = [0.1, 1] }\n',
     ["samples", "10,000,000 runs"]),
    ('[grid]\n"plant.b[2]" = { linspace = [0.1, 1.0, 1000] }\n"plant.b[3]" = { linspace = [0.1, 1.0, 1000] }\n',
     ["[grid]", "1,000,000 runs", f"at most {MAX_RUNS:,}"]),
    ('[grd]\n"plant.b[2]" = [0.5]\n', ["grd", "did you mean 'grid'"]),
    ('[random]\nsed = 1\n', ["[random] sed", "did you mean 'seed'"]),
])
def test_campaign_values_are_refused_before_anything_is_expanded(tmp_path: Path, body: str, words: list[str]):
    path = campaign_file(tmp_path, body)
    out = cosim("campaign", str(path), "--out", str(tmp_path / "o"), timeout=60)   # expanding first would hang
    assert_clean(out, 2, str(path), *words)
    assert not (tmp_path / "o").exists()


def test_a_nul_byte_in_base_is_one_line(tmp_path: Path):
    path = tmp_path / "c.toml"
    path.write_text('base = "../paper\\u0000.toml"\n')
    assert_clean(cosim("campaign", str(path)), 2, str(path), "base", "NUL")


# ---- runs that cannot be held in memory, values that wrap, results that are empty ----------------

@pytest.mark.parametrize("override", ["simulation.step=1e-300", "simulation.stop_time=1e300", "simulation.step=1e-12"])
def test_the_number_of_steps_is_bounded_with_a_clear_message(tmp_path: Path, override: str):
    out = cosim("run", PAPER, "--set", override, "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "--set", "[simulation] step", f"at most {MAX_STEPS:,}")


@pytest.mark.parametrize("seed", ["4294967303", "-4294967289", "2147483648"])
def test_a_seed_outside_the_fmus_integer_range_is_an_error_naming_the_key(tmp_path: Path, seed: str):
    out = cosim("run", PAPER, "--set", f"plant.seed={seed}", "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "[plant] seed", "Integer range [-2147483648, 2147483647]")


def test_a_run_that_ends_before_its_first_point_says_so(tmp_path: Path):
    out = cosim("run", PAPER, "--set", "controller.v0[1]=1e308", "--out", str(tmp_path), "--quiet")
    assert_clean(out, 1)
    assert "status: Error at t = 0.0000 s" in out.stdout and "u[1]" in out.stdout
    assert "not computed: every metric: no communication point was reached" in out.stdout
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["status"] == "Error" and metrics["channels"] == [] and "*" in metrics["not_computed"]
    assert "(no figures: no communication point was reached" in out.stdout


def test_a_run_that_ends_at_its_first_point_is_measured_as_one_that_has_none(tmp_path: Path):
    """A Discard in the first step leaves one row: no interval to measure settling, peaks or TV(u) over,
    so no number is printed or written as if measured (TV(u)/s 0 would read as a perfect controller)."""
    out = cosim("run", PAPER, "--set", "plant.x0[3]=1.57", "--set", "plant.xdot0[3]=5", "--out", str(tmp_path),
                "--quiet")
    assert_clean(out, 1)
    why = "the run ended at its first point (t = 0 s)"
    assert f"not computed: every metric: {why}" in out.stdout
    assert "never" not in out.stdout and "peak |u|" not in out.stdout
    assert f"wrote trajectory.csv, metrics.json to {tmp_path}/ (no figures: {why})" in out.stdout
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["status"] == "Discard" and metrics["channels"] == [] and metrics["not_computed"] == {"*": why}
    assert len(read_trajectory(tmp_path / "trajectory.csv")[1]) == 1
    assert not list(tmp_path.glob("*.png"))


# ---- no silent nonsense, and errors that name what is wrong --------------------------------------

def test_a_metrics_window_outside_the_run_is_refused_naming_the_key(tmp_path: Path):
    out = cosim("run", PAPER, "--set", "simulation.stop_time=10", "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "--set 'simulation.stop_time=10'", "[metrics] after", "not inside the run")
    assert not (tmp_path / "o").exists()
    path = campaign_file(tmp_path, '[set]\n"simulation.stop_time" = 5.0\n')
    assert_clean(cosim("campaign", str(path), "--out", str(tmp_path / "c")), 2, str(path), "[metrics] after")


def test_a_metric_that_cannot_be_computed_says_why_in_the_table_and_the_json(tmp_path: Path):
    out = cosim("run", str(SCENARIOS / "paper-noise-free.toml"), "--out", str(tmp_path), "--quiet",
                "--set", "controller.k1=[1,30000,3,3]")   # a Discard at 8 ms, long before after = 20 s
    assert_clean(out, 1)
    assert "RMS |e| t>=20 s" in out.stdout and "n/a" in out.stdout and "nan" not in out.stdout
    assert "not computed: RMS |e|, max |e|, rough(u) of every channel: the run ended at t = 0.008 s, " \
           "before [metrics] after = 20 s" in out.stdout
    why = json.loads((tmp_path / "metrics.json").read_text())["not_computed"]
    assert why["phi.rms_error_after"] == "the run ended at t = 0.008 s, before [metrics] after = 20 s"
    # the final window of the 40 s run is t >= 30 s: a run that ended before it says so too
    assert "max |e| last 25 % (t>=30 s)" in out.stdout
    assert "not computed: max |e| last 25 % of every channel: the run ended at t = 0.008 s, " \
           "before the final window (t >= 30 s)" in out.stdout
    assert why["psi.max_error_final"] == "the run ended at t = 0.008 s, before the final window (t >= 30 s)"
    short = cosim("run", PAPER, "--out", str(tmp_path / "s"), "--quiet", "--set", "simulation.stop_time=1",
                  "--set", "metrics.after=0.999")
    assert "not computed: rough(u) of every channel: needs 3 communication points at t >= 0.999 s, " \
           "the run has 2" in short.stdout


@pytest.mark.parametrize("override,words", [
    ("plant.bb=1", ["--set 'plant.bb=1'", "[plant] bb", "did you mean 'b'"]),
    ("plant.m=0", ["--set 'plant.m=0'", "Parameter m = 0 kg is not physical"]),
    ("plant.b=[1,1,-1,1]", ["--set 'plant.b=[1,1,-1,1]'", "b[3] = -1"]),
    ("simulation.step=0.0", ["--set 'simulation.step=0.0'", "[simulation] step"]),
    ("simulaton.step=0.1", ["--set 'simulaton.step=0.1'", "did you mean 'simulation'"]),
])
def test_a_set_error_names_the_set(tmp_path: Path, override: str, words: list[str]):
    out = cosim("run", PAPER, "--set", override, "--out", str(tmp_path / "o"))
    assert_clean(out, 2, *words)
    assert out.stderr.startswith("error: --set"), out.stderr


def test_fmu_sentences_have_single_spaces(tmp_path: Path):
    out = cosim("run", PAPER, "--set", "plant.b[1]=-1", "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "Parameter b[1] = -1 is not physical")
    assert "  " not in out.stderr


# ---- values given by options are blamed on the option ---------------------------------------------

def own_fmu(tmp_path: Path, name: str, keep=lambda entry: True, extra: dict[str, bytes] | None = None) -> Path:
    """A user's FMU: a copy of RiseController.fmu under another file name, some entries left out or added."""
    import zipfile
    from cosim.fmu import DEFAULT_FMU_DIR
    target = tmp_path / "my" / name
    target.parent.mkdir(exist_ok=True)
    with zipfile.ZipFile(DEFAULT_FMU_DIR / "RiseController.fmu") as source, \
            zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as out:
        for entry in source.infolist():
            if keep(entry.filename):
                out.writestr(entry, source.read(entry))
        for entry, data in (extra or {}).items():
            out.writestr(entry, data)
    return target


def own_scenario(tmp_path: Path, fmu: Path) -> Path:
    path = tmp_path / f"{fmu.stem}.toml"
    path.write_text(f'[simulation]\nstop_time = 1.0\n[metrics]\nafter = 0.5\n'
                    f'[system]\ncomponents = {{ controller = "my/{fmu.name}" }}\n')
    return path


@pytest.mark.parametrize("options,words", [
    (["--output-every", "0"], ["error: --output-every 0 (on", "[output] every", "whole number >= 1"]),
    (["--output-interval", "0"], ["error: --output-interval 0 (on", "[output] interval", "> 0"]),
    (["--output-interval", "5 parsec"], ["error: --output-interval 5 parsec (on", "[output] interval",
                                         "unknown unit 'parsec'"]),
    (["--fmi-version", "4"], ["error: --fmi-version 4 (on", "[simulation] fmi_version", "is not one of"]),
    (["--output-interval", "nan"], ["error: --output-interval nan (on", "not nan"]),
    (["--output-variables", "plant.nope"], ["error: --output-variables plant.nope (on", "matches no recorded"]),
])
def test_a_run_option_error_names_the_option_not_the_file(tmp_path: Path, options: list[str], words: list[str]):
    out = cosim("run", PAPER, *options, "--out", str(tmp_path / "o"))
    assert_clean(out, 2, *words)
    assert "NaN" not in out.stderr and not (tmp_path / "o").exists()


@pytest.mark.parametrize("option,key,spellings", [
    ("--output-interval", "output.interval", ["10 ms", '"10 ms"', "0.01", "1e-2"]),
    ("--fmi-version", "simulation.fmi_version", ["3", "3.0", '"3.0"']),
])
def test_a_run_option_reads_its_value_as_the_set_of_its_key_does(tmp_path: Path, option: str, key: str,
                                                                   spellings: list[str]):
    """Each spelling --set KEY=VALUE accepts, the option accepts, with the same run: one reader."""
    short = ["--set", "simulation.stop_time=0.05", "--set", "metrics.after=0.01", "--no-plots", "--quiet"]
    runs = {}
    for i, value in enumerate(spellings):
        for how, args in (("option", [option, value]), ("set", ["--set", f"{key}={value}"])):
            out = cosim("run", PAPER, *args, *short, "--out", str(tmp_path / f"{i}-{how}"))
            assert_clean(out, 0)
            runs[(i, how)] = read_trajectory(tmp_path / f"{i}-{how}" / "trajectory.csv")
    first = runs[(0, "option")]
    for (names, data) in runs.values():
        assert names == first[0] and np.array_equal(data, first[1])
    if option == "--output-interval":
        assert len(first[1]) == 6   # 0, 10, ..., 50 ms


def test_compare_refuses_cluster_options_without_a_campaign(tmp_path: Path):
    for args in (["--workers", "0"], ["--scheduler", "tcp://127.0.0.1:1"], ["--workers", "3", "--scheduler", "tcp://127.0.0.1:1"]):
        out = cosim("compare", PAPER, *args, "--out", str(tmp_path / "o"))
        assert_clean(out, 2, f"error: compare {PAPER}: {' '.join(args[:2])}", "only with --campaign")
        assert not (tmp_path / "o").exists()


def test_run_help_names_every_section_set_takes():
    said = " ".join(cosim("run", "--help").stdout.split())
    assert "COMPONENT.NAME, simulation.NAME, metrics.NAME or output.NAME" in said


def test_fmi_version_names_the_option_and_a_user_fmu_without_a_3_0_twin(tmp_path: Path):
    path = own_scenario(tmp_path, own_fmu(tmp_path, "Mine.fmu"))
    out = cosim("run", str(path), "--fmi-version", "3.0", "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "error: --fmi-version 3.0 (on", "there is no FMI 3.0 build of Mine.fmu",
                 "put the FMI 3.0 build of your FMU there")
    assert "build.py" not in out.stderr


@pytest.mark.parametrize("key", ["plant.b[x]", "plant.b[1][1]", "plant.sin_amp[1][2]", "plant.b[5]"])
def test_a_mistyped_index_in_a_set_is_blamed_on_that_set(tmp_path: Path, key: str):
    """Review finding 16: b[x], b[1][1] were blamed on the scenario file, which does not say them."""
    out = cosim("run", PAPER, "--set", f"{key}=1", "--quiet", "--no-plots", "--out", str(tmp_path / "o"))
    assert_clean(out, 2, f"error: --set '{key}=1' (on {PAPER}): [plant] {key.partition('.')[2]}: unknown key")


def test_campaign_and_compare_set_errors_name_the_set(tmp_path: Path):
    campaign = campaign_file(tmp_path, '[set]\n"simulation.stop_time" = 1.0\n"metrics.after" = 0.5\n'
                                       '[grid]\n"plant.b[2]" = [0.5, 0.8]\n')
    out = cosim("campaign", str(campaign), "--set", "plant.m=-1", "--out", str(tmp_path / "c"))
    assert_clean(out, 2, f"error: {campaign}: --set 'plant.m=-1' (on {PAPER}): [plant] Parameter m = -1")
    assert "[set]" not in out.stderr
    out = cosim("compare", PAPER, "--set", "simulation.stop_time=1", "--set", "metrics.after=0.5",
                "--set", "pid.Kp[1]=-1", "--out", str(tmp_path / "p"))
    assert_clean(out, 2, "error: --set 'pid.Kp[1]=-1' (on", "[pid] Parameter Kp[1] = -1")
    assert "[controller]" not in out.stderr and not (tmp_path / "p").exists()   # refused before any run


# ---- ordinary bad inputs: exit 2 and a sentence, not "a bug in cosim" -----------------------------

def test_a_user_fmu_without_a_linux_binary_names_the_file_and_its_binaries(tmp_path: Path):
    fmu = own_fmu(tmp_path, "WinOnly.fmu", keep=lambda entry: "linux64" not in entry)
    out = cosim("run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "WinOnly.fmu: no linux64 binary (binaries/linux64/RiseController.so)", "it has win64")


def test_a_user_fmu_that_fmi2instantiate_refuses_carries_the_fmus_sentence(tmp_path: Path):
    import zipfile
    from cosim.fmu import DEFAULT_FMU_DIR
    with zipfile.ZipFile(DEFAULT_FMU_DIR / "QuadrotorPlant.fmu") as plant:   # another model's binary
        binary = plant.read("binaries/linux64/QuadrotorPlant.so")
    fmu = own_fmu(tmp_path, "WrongBin.fmu", keep=lambda entry: not entry.startswith("binaries/linux64/"),
                  extra={"binaries/linux64/RiseController.so": binary})
    out = cosim("run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "WrongBin.fmu: fmi2Instantiate failed", "Argument fmuGUID", "does not match")


def test_a_user_fmu_whose_binary_is_not_an_fmi2_co_simulation_binary_is_refused(tmp_path: Path):
    """cosim opens the binary itself (no fmpy on an FMI 2.0 run): an FMI 3.0 build's binary in an FMI 2.0
    FMU exports no fmi2 function; fmpy's FMU2Slave refused it too, but as a bug in cosim."""
    import zipfile
    from cosim.fmu import DEFAULT_FMU_DIR
    with zipfile.ZipFile(DEFAULT_FMU_DIR / "fmi3" / "RiseController.fmu") as fmi3:
        binary = fmi3.read("binaries/x86_64-linux/RiseController.so")
    fmu = own_fmu(tmp_path, "Fmi3Bin.fmu", keep=lambda entry: not entry.startswith("binaries/linux64/"),
                  extra={"binaries/linux64/RiseController.so": binary})
    out = cosim("run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "Fmi3Bin.fmu: binaries/linux64/RiseController.so does not export fmi2GetTypesPlatform,",
                 "and 31 other fmi2 functions, which every FMI 2.0 Co-Simulation FMU does")


def test_a_user_fmu_whose_binary_does_not_load_is_refused_with_the_loaders_reason(tmp_path: Path):
    fmu = own_fmu(tmp_path, "Junk.fmu", keep=lambda entry: not entry.startswith("binaries/linux64/"),
                  extra={"binaries/linux64/RiseController.so": b"not a shared library"})
    out = cosim("run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "Junk.fmu: binaries/linux64/RiseController.so does not load:", "file too short")


@pytest.mark.parametrize("entry,words", [
    ("resources\\..\\..\\escaped.txt", "every slash must be a forward slash"),
    ("/tmp/escaped.txt", "must not have a drive or device letter, or a leading slash"),
    ("C:/escaped.txt", "must not have a drive or device letter, or a leading slash"),
])
def test_a_user_fmu_with_an_unsafe_entry_name_is_refused_before_anything_is_extracted(tmp_path: Path, entry: str,
                                                                                     words: str):
    """fmpy.extract's refusals, kept by cosim's own extraction (every entry checked, extracted or not)."""
    fmu = own_fmu(tmp_path, "Unsafe.fmu", extra={entry: b"x"})
    out = cosim("run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "Unsafe.fmu: illegal path", repr(entry), words)


def test_a_user_fmu_with_dot_dot_in_an_entry_extracts_inside_its_folder(tmp_path: Path):
    """zipfile drops the ".." parts of a name: the entry lands in the extraction folder (TMPDIR/cosim-fmus-*/
    Dots-*/, removed at exit), not two levels up in TMPDIR, and the run runs."""
    fmu = own_fmu(tmp_path, "Dots.fmu", extra={"resources/../../../escaped-dots.txt": b"x"})
    (tmp_path / "tmp").mkdir()
    out = subprocess.run([PYTHON, "-m", "cosim", "run", str(own_scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"),
                          "--quiet", "--no-plots"], cwd=ROOT, capture_output=True, text=True,
                         env={**os.environ, "TMPDIR": str(tmp_path / "tmp")})
    assert_clean(out, 0)
    assert not list(tmp_path.rglob("escaped-dots.txt")) and not list((tmp_path / "tmp").iterdir())


def test_an_ssp_value_that_is_not_a_number_names_file_component_and_parameter(tmp_path: Path):
    import re
    import zipfile
    from cosim.locate import build_dir
    bad = tmp_path / "bad.ssp"
    with zipfile.ZipFile(build_dir() / "paper.ssp") as source, zipfile.ZipFile(bad, "w") as out:
        for entry in source.infolist():
            data = source.read(entry)
            if entry.filename == "SystemStructure.ssd":
                data = re.sub(rb'(<ssv:Parameter name="b\[2\]"><ssv:Real value=")[^"]*', rb"\1abc", data, count=1)
                assert b'value="abc"' in data
            out.writestr(entry, data)
    out = cosim("run", str(bad), "--out", str(tmp_path / "o"))
    assert_clean(out, 2, "bad.ssp: SystemStructure.ssd: component 'plant': parameter 'b[2]': 'abc' is not a Real")


@pytest.mark.parametrize("address", ["notanaddress", "tcp://127.0.0.1", "tcp://127.0.0.1:0", "127.0.0.1:8786"])
def test_a_scheduler_that_is_not_an_address_is_refused(tmp_path: Path, address: str):
    target = str(SCENARIOS / "campaigns" / "robustness-b.toml")
    for command in (["campaign"], ["compare", "--campaign"]):
        out = cosim(*command, target, "--scheduler", address, "--out", str(tmp_path / "o"))
        assert_clean(out, 2, f"error: --scheduler {address}: not a scheduler address", "tcp://HOST:PORT")


def test_argparse_errors_are_one_line_and_help_is_unchanged():
    for args in (["verify", PAPER, "--norm", "foo"], ["run"], ["frob"], ["campaign", "x.toml", "--workers", "x"]):
        out = cosim(*args)
        assert_clean(out, 2, "error: ")
        assert out.stderr.startswith("error: ") and "usage" not in out.stderr, out.stderr
    assert "invalid choice: 'foo'" in cosim("verify", PAPER, "--norm", "foo").stderr
    helped = cosim("run", "--help")
    assert helped.returncode == 0 and helped.stdout.startswith("usage: cosim run") and helped.stderr == ""


def test_verify_and_compare_keep_the_rules_of_run(tmp_path: Path):
    out = cosim("verify", PAPER, "--beta-values", "", "--out", str(tmp_path / "v"))
    assert_clean(out, 2, "--beta-values '': needs one or more finite numbers")
    for command in (["verify", "--beta-sweep"], ["compare"]):   # verify's sweep measures after `after`
        out = cosim(*command, PAPER, "--set", "simulation.stop_time=2", "--set", "metrics.after=5",
                    "--out", str(tmp_path / command[0]))
        assert_clean(out, 2, "--set 'metrics.after=5'", "[metrics] after", "not inside the run")
        assert not (tmp_path / command[0]).exists()


def test_a_campaign_on_an_ssp_and_a_missing_system_file_say_the_true_reason(tmp_path: Path):
    from cosim.locate import build_dir
    campaign = campaign_file(tmp_path, "", base=str(build_dir() / "paper.ssp"))
    assert_clean(cosim("campaign", str(campaign), "--out", str(tmp_path / "c")), 2,
                 f"{campaign}: base:", "an SSP package, not a scenario file (TOML)", "[system] file = \"paper.ssp\"")
    assert_clean(cosim("compare", str(build_dir() / "paper.ssp"), "--out", str(tmp_path / "compare")), 2,
                 "paper.ssp: an SSP package, not a scenario file (TOML); `cosim run` and `cosim verify` take an SSP")
    fmu = build_dir() / "fmus" / "RiseController.fmu"
    assert_clean(cosim("run", str(fmu), "--out", str(tmp_path / "f")), 2, "RiseController.fmu: an FMU, not a scenario file")
    scenario = tmp_path / "ssdref.toml"
    scenario.write_text('[system]\nfile = "nope.ssd"\n')
    assert_clean(cosim("run", str(scenario), "--out", str(tmp_path / "o")), 2,
                 f"{scenario}: [system] file = 'nope.ssd':", "no such SSP file")


# ---- outputs that cannot be written: refused before anything is computed -------------------------

def unwritable(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    return {"existing file": (a_file, "is a file"),
            "through a file": (a_file / "out", "goes through"),
            "name over 255 bytes": (tmp_path / ("n" * 300), "300 bytes long")}


@pytest.mark.parametrize("case", ["existing file", "through a file", "name over 255 bytes"])
@pytest.mark.parametrize("command,target", [("run", PAPER), ("verify", PAPER), ("compare", PAPER),
                                            ("campaign", str(SCENARIOS / "campaigns" / "robustness-b.toml")),
                                            ("compare --campaign", str(SCENARIOS / "campaigns" / "robustness-b.toml"))])
def test_an_out_that_cannot_be_written_is_refused_first(tmp_path: Path, case: str, command: str, target: str):
    out_dir, words = unwritable(tmp_path)[case]
    out = cosim(*command.split(), target, "--out", str(out_dir))
    assert_clean(out, 2, "--out", words)
    assert "status" not in out.stdout and "verdict" not in out.stdout   # nothing was computed


def mounted(tmp_path: Path, options: str, fill: bool = False, after: str = "") -> tuple[Path, list[str]]:
    """A tmpfs of its own at tmp_path/mnt, in a namespace of its own: the prefix that runs cosim there,
    then the shell commands `after` (their output on stdout), with cosim's exit status."""
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    filler = f" && (head -c 1048576 /dev/zero > {mnt}/filler 2>/dev/null; true)" if fill else ""
    prefix = namespace(f"mount -t tmpfs -o {options} tmpfs {mnt}{filler} && "
                       f"{{ \"$0\" \"$@\"; rc=$?; {after or 'true'}; exit $rc; }}")
    if prefix is None:
        pytest.skip("no mount namespace here (unshare -rm)")
    return mnt, prefix


@pytest.mark.parametrize("options,fill,words", [("ro,size=64k", False, "Read-only file system"),
                                                ("size=16k", True, "No space left on device")])
def test_an_out_on_a_read_only_or_full_file_system_is_refused_first(tmp_path: Path, options, fill, words):
    mnt, prefix = mounted(tmp_path, options, fill)
    for command in ("run", "verify", "compare"):
        out = cosim(command, PAPER, "--out", str(mnt / "o"), prefix=prefix)
        assert_clean(out, 2, "--out", words)
        assert "status" not in out.stdout and "verdict" not in out.stdout


@pytest.mark.parametrize("plots,kept", [(False, ["metrics.json"]), (True, ["metrics.json", "errors.png", "inputs.png"])])
def test_a_disk_that_fills_up_while_a_run_is_written_is_one_line(tmp_path: Path, plots: bool, kept: list[str]):
    o = tmp_path / "mnt" / "o"   # after the failure: what is left in the folder, and the metrics kept
    mnt, prefix = mounted(tmp_path, "size=200k", after=f"echo left: $(ls {o}); cat {o}/metrics.json")
    # the probe, metrics.json (3 kB) and the figures (120 kB) fit, a 2 s trajectory (1.6 MB) does not
    out = cosim("run", PAPER, "--out", str(o), "--quiet", *([] if plots else ["--no-plots"]),
                "--set", "simulation.stop_time=2", "--set", "metrics.after=1", prefix=prefix)
    assert_clean(out, 1, "No space left on device", "the run was computed but its results could not all be written",
                 f"wrote {', '.join(kept)}; not written: trajectory.csv")
    assert "status: OK" in out.stdout and "RMS" in out.stdout   # the table, printed before any file
    left = f"left: {' '.join(sorted(kept))}\n"
    assert left in out.stdout   # kept, and no half-written trajectory beside them
    written = json.loads(out.stdout[out.stdout.index(left) + len(left):])
    assert written["status"] == "OK" and written["overrides"] == ["simulation.stop_time=2", "metrics.after=1"]


def test_a_full_disk_during_a_campaign_keeps_the_runs_and_leaves_no_tmp(tmp_path: Path):
    c = tmp_path / "mnt" / "c"
    # After the failure: what is left, then more room and --resume, which must complete the table.
    after = (f'ls -a {c}; mount -o remount,size=4m {c.parent}; "$0" "$@" --resume >/dev/null 2>&1; '
             f'echo "resumed $?"; echo "rows $(($(wc -l < {c}/runs.csv) - 1))"')
    mnt, prefix = mounted(tmp_path, "size=16k", after=after)
    path = campaign_file(tmp_path, '[set]\n"simulation.stop_time" = 0.05\n"metrics.after" = 0.02\n'
                                   '[random]\nseed = 1\nsamples = 40\n[random.parameters]\n'
                                   '"plant.seed" = { integers = [1, 1000000] }\n')
    out = cosim("campaign", str(path), "--out", str(c), "--quiet", "--no-plots", "--workers", "1", prefix=prefix)
    assert_clean(out, 1, "No space left on device", "runs.csv keeps every run written before", "--resume")
    assert "runs.csv.tmp" not in out.stdout and "runs.csv" in out.stdout
    assert "resumed 0" in out.stdout and "rows 40" in out.stdout, out.stdout


# ---- Ctrl-C --------------------------------------------------------------------------------------

def test_ctrl_c_in_a_run_writes_what_was_computed_as_interrupted(tmp_path: Path):
    from cosim.results import read_trajectory
    # 400 s with the noise held 10 us: about 20 s of simulation, far longer than the wait below.
    p = subprocess.Popen([PYTHON, "-m", "cosim", "run", PAPER, "--out", str(tmp_path), "--quiet", "--no-plots",
                          "--set", "simulation.stop_time=400", "--set", "plant.T_d=1e-5"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_library(p, "RiseController.so")   # the FMUs are loaded: the run is about to start
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=120)
    assert p.returncode == 130 and "Traceback" not in stderr, stderr
    assert "status: interrupted" in stdout and "stopped by Ctrl-C" in stdout
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["status"] == "interrupted" and 0 < metrics["end_time"] < 300
    ended = f"the run ended at t = {metrics['end_time']:g} s, before the final window (t >= 300 s)"
    assert metrics["not_computed"]["z.max_error_final"] == ended   # the table's n/a, with its reason
    assert f"not computed: max |e| last 25 % of every channel: {ended}" in stdout
    written, = [f for f in tmp_path.glob("trajectory.*") if not f.name.endswith(".units.csv")]
    _, data = read_trajectory(written)
    assert data[-1, 0] == pytest.approx(metrics["end_time"]) and len(data) == round(metrics["end_time"] / 1e-3) + 1


def test_a_second_ctrl_c_in_a_run_stops_at_once_with_one_line(tmp_path: Path):
    p = subprocess.Popen([PYTHON, "-m", "cosim", "run", PAPER, "--out", str(tmp_path), "--quiet", "--no-plots",
                          "--set", "simulation.stop_time=400", "--set", "plant.T_d=1e-5"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_library(p, "RiseController.so")
    p.send_signal(signal.SIGINT)
    time.sleep(0.05)
    p.send_signal(signal.SIGINT)   # while the first one stops the run or its results are written
    stdout, stderr = p.communicate(timeout=120)
    assert p.returncode == 130 and "Traceback" not in stdout + stderr, stderr
    assert stderr in ("", "interrupted (Ctrl-C)\n"), stderr


def test_a_ctrl_c_in_a_run_removes_the_extracted_fmus(tmp_path: Path):
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    p = subprocess.Popen([PYTHON, "-m", "cosim", "run", PAPER, "--out", str(tmp_path / "o"), "--quiet", "--no-plots",
                          "--set", "simulation.stop_time=400", "--set", "plant.T_d=1e-5"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env={**os.environ, "TMPDIR": str(temporary)})
    wait_for_library(p, "RiseController.so")
    assert extracted(temporary) != []
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=120)
    assert p.returncode == 130 and (tmp_path / "o" / "metrics.json").is_file(), stderr
    assert extracted(temporary) == []


def wait_for_library(p: subprocess.Popen, name: str, timeout: float = 120) -> None:
    """Until process p has loaded a shared library of this name (or has ended)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and p.poll() is None:
        try:
            if name in Path(f"/proc/{p.pid}/maps").read_text():
                return
        except OSError:
            pass
        time.sleep(0.2)
    pytest.fail(f"{name} never loaded (exit {p.poll()})")


# ---- Ctrl-C in a campaign: a terminal sends SIGINT to the whole process group ---------------------

CAMPAIGN = """[set]
"simulation.stop_time" = 3.0
"metrics.after" = 1.5
[random]
seed = 1
samples = 12
[random.parameters]
"plant.seed" = { integers = [1, 1000000] }
"""


def start_campaign(path: Path, out: Path, *args: str, plots: bool = False,
                   temporary: Path | None = None) -> subprocess.Popen:
    """The campaign command in a process group of its own, as a terminal runs it (TMPDIR=temporary)."""
    env = None if temporary is None else {**os.environ, "TMPDIR": str(temporary)}
    return subprocess.Popen([PYTHON, "-m", "cosim", "campaign", str(path), "--out", str(out), "--quiet",
                             *([] if plots else ["--no-plots"]), *args], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True, env=env)


def extracted(temporary: Path) -> list[str]:
    """The extraction folders cosim left in this TMPDIR."""
    return sorted(p.name for p in temporary.glob("cosim-fmus-*"))


def workers(p: subprocess.Popen) -> list[int]:
    """The pids of the local cluster's worker processes (multiprocessing spawn children of p)."""
    children = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
    found = []
    for pid in children:
        try:
            if "spawn_main" in Path(f"/proc/{pid}/cmdline").read_text():
                found.append(int(pid))
        except OSError:
            pass
    return found


def wait_until(p: subprocess.Popen, condition, timeout: float = 180) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if p.poll() is not None or time.monotonic() > deadline:
            pytest.fail(f"the campaign ended (exit {p.poll()}) or timed out before the condition held")
        time.sleep(0.1)


def rows(csv_path: Path) -> int:
    return max(0, len(csv_path.read_text().splitlines()) - 1) if csv_path.exists() else 0


def finish(p: subprocess.Popen) -> subprocess.CompletedProcess:
    stdout, stderr = p.communicate(timeout=300)
    return subprocess.CompletedProcess(p.args, p.returncode, stdout, stderr)


@pytest.fixture
def campaign(tmp_path: Path) -> Path:
    return campaign_file(tmp_path, CAMPAIGN)


def test_ctrl_c_in_a_campaign_keeps_the_finished_runs_without_a_worker_traceback(tmp_path: Path, campaign: Path):
    out, temporary = tmp_path / "c", tmp_path / "tmp"
    temporary.mkdir()
    p = start_campaign(campaign, out, temporary=temporary)
    wait_until(p, lambda: rows(out / "runs.csv") >= 1)
    os.killpg(p.pid, signal.SIGINT)
    done = finish(p)
    assert_clean(done, 130)
    assert done.stderr == "" and "interrupted" in done.stdout and "--resume" in done.stdout
    assert extracted(temporary) == []   # the interrupted command's extracted FMUs are removed too
    kept = rows(out / "runs.csv")
    assert 1 <= kept < 12
    again = cosim("campaign", str(campaign), "--out", str(out), "--quiet", "--no-plots", "--resume")
    assert_clean(again, 0)
    assert f"{12 - kept} runs done, {kept} found" in again.stdout and rows(out / "runs.csv") == 12


def test_a_second_ctrl_c_stops_at_once_with_one_line(tmp_path: Path, campaign: Path):
    out = tmp_path / "c"
    # With plots, the orderly stop that the first Ctrl-C starts takes over a second (matplotlib), so
    # the second one surely lands inside it: without them it can end in under 0.2 s (a CI failure).
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    p = start_campaign(campaign, out, plots=True, temporary=temporary)
    wait_until(p, lambda: rows(out / "runs.csv") >= 1)
    os.killpg(p.pid, signal.SIGINT)
    time.sleep(0.2)
    os.killpg(p.pid, signal.SIGINT)
    done = finish(p)
    assert_clean(done, 130)
    assert extracted(temporary) == []   # left without waiting for the cluster, but not without cleaning up
    assert done.stderr.strip().splitlines() == ["interrupted (Ctrl-C): the runs that finished are in runs.csv; "
                                                "--resume completes the campaign"], done.stderr
    again = cosim("campaign", str(campaign), "--out", str(out), "--quiet", "--no-plots", "--resume")
    assert_clean(again, 0)
    assert rows(out / "runs.csv") == 12


def test_ctrl_c_while_the_cluster_starts_stops_cleanly_and_writes_nothing(tmp_path: Path, campaign: Path):
    out = tmp_path / "c"
    p = start_campaign(campaign, out)
    wait_until(p, lambda: len(workers(p)) >= 1)   # the cluster is starting
    os.killpg(p.pid, signal.SIGINT)
    done = finish(p)
    assert_clean(done, 130)
    # review finding #16: the line pointed to a runs.csv that does not exist
    assert done.stderr == f"interrupted (Ctrl-C): no run had started; nothing was written to {out}\n", done.stderr
    assert not (out / "runs.csv").exists()   # the output is not touched before the cluster is there


def test_a_killed_worker_loses_nothing_and_prints_nothing(tmp_path: Path, campaign: Path):
    out = tmp_path / "c"
    p = start_campaign(campaign, out)
    wait_until(p, lambda: rows(out / "runs.csv") >= 1 and workers(p))
    os.kill(workers(p)[0], signal.SIGKILL)
    done = finish(p)
    assert_clean(done, 0)
    assert done.stderr == "" and rows(out / "runs.csv") == 12 and "12 of 12 runs in the table" in done.stdout


# ---- a bug is said as one, with its traceback on request -------------------------------------------

def test_an_unexpected_exception_is_exit_3_and_its_traceback_on_request(monkeypatch: pytest.MonkeyPatch, capsys):
    import cosim.cli

    def broken(args):
        raise RuntimeError("a bug")
    monkeypatch.setattr(cosim.cli, "_run", broken)
    assert cosim.cli.main(["run", PAPER]) == 3
    assert capsys.readouterr().err == ("error: internal error (a bug in cosim, please report it): RuntimeError: "
                                       "a bug; COSIM_TRACEBACK=1 shows the traceback\n")
    monkeypatch.setenv("COSIM_TRACEBACK", "1")
    with pytest.raises(RuntimeError, match="a bug"):
        cosim.cli.main(["run", PAPER])


# ---- what the CLI fuzzer found (tests/test_cli_fuzz.py), each kept as a case of its own -----------

SHORT = ["--set", "simulation.stop_time=0.05", "--set", "metrics.after=0.02"]


def test_fuzz_found_an_integer_beyond_the_doubles_given_as_a_real(tmp_path: Path):
    out = cosim("run", PAPER, "--out", str(tmp_path / "o"), "--set", f"plant.m={'9' * 400}")
    assert_clean(out, 2, "[plant] m", "400 digits", "too large for a Real")


def test_fuzz_found_nesting_that_tomllib_accepts_but_recursion_did_not(tmp_path: Path):
    path = campaign_file(tmp_path, '[set]\n"plant.b" = ' + "[" * 400 + "1" + "]" * 400 + "\n")
    assert_clean(cosim("campaign", str(path), "--out", str(tmp_path / "o")), 2, str(path), "nested more than 16")


def test_fuzz_found_a_date_in_a_campaign_set(tmp_path: Path):
    path = campaign_file(tmp_path, '[grid]\n"plant.b[2]" = [0.5, 0.6]\n')
    out = cosim("campaign", str(path), "--out", str(tmp_path / "o"), "--set", "plant.T_d=1979-05-27")
    assert_clean(out, 2, "--set 'plant.T_d=1979-05-27'", "must be a number")


def test_fuzz_found_linspace_ends_beyond_64_bits(tmp_path: Path):
    path = campaign_file(tmp_path, '[grid]\n"plant.seed" = { linspace = [0, 18446744073709551616, 3] }\n')
    assert_clean(cosim("campaign", str(path), "--out", str(tmp_path / "o")), 2, str(path), "plant.seed")


def test_fuzz_found_errors_too_large_to_square_warned_on_the_terminal(tmp_path: Path):
    out = cosim("run", PAPER, "--out", str(tmp_path), "--quiet", "--no-plots", "--set", "plant.x0[1]=1e200", *SHORT)
    assert_clean(out, 0)
    assert "Warning" not in out.stderr and out.stderr == ""
    assert json.loads((tmp_path / "metrics.json").read_text())["channels"][0]["rms_error_after"] == "inf"
