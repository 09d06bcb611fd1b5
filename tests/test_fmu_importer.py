"""What FMI 2.0 (and 3.0) asks of an importer, now that cosim is one: the modelIdentifier names the
binary inside the archive and must be a C name; an FMU that declares canBeInstantiatedOnlyOncePerProcess
gets one instance per process; after fmi2Error an instance is only reset or freed, after fmi2Fatal no
instance of that FMU is called again."""
from __future__ import annotations

import re
import zipfile
from pathlib import Path

import pytest

from cli_support import assert_clean, cosim
from cosim.errors import ScenarioError
from cosim.fmu import DEFAULT_FMU_DIR
from cosim.master import Simulator
from cosim.system import System


def built(version: str = "2.0") -> Path:
    return DEFAULT_FMU_DIR / ("fmi3" if version == "3.0" else "") / "RiseController.fmu"


def edited(target: Path, version: str = "2.0", **attributes: str) -> Path:
    """A copy of the built RiseController with these CoSimulation attributes in its modelDescription.xml."""
    target.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(built(version)) as source, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as out:
        for entry in source.infolist():
            data = source.read(entry)
            if entry.filename == "modelDescription.xml":
                text = data.decode()
                for key, value in attributes.items():
                    if f'{key}="' in text:
                        text = re.sub(rf'{key}="[^"]*"', f'{key}="{value}"', text, count=1)
                    else:
                        text = text.replace("<CoSimulation", f'<CoSimulation {key}="{value}"', 1)
                data = text.encode()
            out.writestr(entry, data)
    return target


def scenario(tmp_path: Path, fmu: Path) -> Path:
    path = tmp_path / f"{fmu.stem}.toml"
    path.write_text(f'[simulation]\nstop_time = 0.2\n[metrics]\nafter = 0.1\n'
                    f'[system]\ncomponents = {{ controller = "{fmu}" }}\n')
    return path


@pytest.mark.parametrize("identifier", ["/tmp/elsewhere/RiseController", "../RiseController", "sub/RiseController",
                                        "Rise-Controller", "1Rise"])
def test_a_model_identifier_that_is_not_a_c_name_is_refused_naming_the_file(tmp_path: Path, identifier: str):
    fmu = edited(tmp_path / "my" / "BadId.fmu", modelIdentifier=identifier)
    out = cosim("run", str(scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"), "--quiet", "--no-plots")
    assert_clean(out, 2, f"{fmu}: modelIdentifier {identifier!r} is not a C name", "binaries/linux64/")


def test_a_model_identifier_that_names_a_library_outside_the_archive_does_not_load_it(tmp_path: Path):
    """The reviewer's case: no binary in the archive, the identifier an absolute path to a good one."""
    library = tmp_path / "abs" / "RiseController.so"
    library.parent.mkdir()
    with zipfile.ZipFile(built()) as source:
        library.write_bytes(source.read("binaries/linux64/RiseController.so"))
    full = edited(tmp_path / "full.fmu", modelIdentifier=str(library.with_suffix("")))
    fmu = tmp_path / "my" / "AbsId.fmu"
    fmu.parent.mkdir()
    with zipfile.ZipFile(full) as source, zipfile.ZipFile(fmu, "w") as out:
        for entry in source.infolist():
            if not entry.filename.startswith("binaries/"):
                out.writestr(entry, source.read(entry))
    out = cosim("run", str(scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"), "--quiet", "--no-plots")
    assert_clean(out, 2, f"{fmu}: modelIdentifier", "is not a C name")
    assert "status" not in out.stdout


def test_an_identifier_that_is_a_c_name_other_than_the_file_name_runs(tmp_path: Path):
    fmu = edited(tmp_path / "my" / "Renamed.fmu")   # modelIdentifier RiseController, file Renamed.fmu
    out = cosim("run", str(scenario(tmp_path, fmu)), "--out", str(tmp_path / "o"), "--quiet", "--no-plots")
    assert_clean(out, 0)


def _two(fmu: Path) -> System:
    return System("two", {"controller": fmu, "controller2": fmu}, ())


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_an_fmu_instantiable_once_per_process_gets_one_instance(tmp_path: Path, version: str):
    fmu = edited(tmp_path / f"Once{version[0]}.fmu", version, canBeInstantiatedOnlyOncePerProcess="true")
    with Simulator() as sim:
        with pytest.raises(ScenarioError, match=rf"^{re.escape(str(fmu))}: declares canBeInstantiatedOnlyOncePer"
                                                rf"Process and already has an instance in this process "
                                                rf"\('controller'\), so it cannot also be 'controller2'"):
            sim.fmus(_two(fmu))
        one = System("one", {"controller": fmu}, ())
        first = sim.fmus(one)["controller"]
        with Simulator() as other, pytest.raises(ScenarioError, match="already has an instance in this process"):
            other.fmus(one)   # a second simulator in the same process
    with Simulator() as again:   # the first one closed: its instance is freed, a new one may be made
        assert again.fmus(one)["controller"] is not first


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_an_fmu_without_the_flag_has_as_many_instances_as_asked(tmp_path: Path, version: str):
    fmu = edited(tmp_path / f"Many{version[0]}.fmu", version, canBeInstantiatedOnlyOncePerProcess="false")
    with Simulator() as sim, Simulator() as other:
        fmus = sim.fmus(_two(fmu))
        assert fmus["controller"].component != fmus["controller2"].component
        assert other.fmus(_two(fmu))["controller"].component not in (fmus["controller"].component,
                                                                     fmus["controller2"].component)


# ---- after a doStep's Error or Fatal: only the calls the FMI 2.0 state machine allows ---------------
# The project's FMUs never return Fatal, and their doStep's Error leaves them able to go on, so the
# controller's doStep is made to return the status at its third step; every fmi2 call the master makes is
# recorded on the real FMUs, which answer every other call themselves.

def _recorded(sim: Simulator, scenario, calls: list[tuple[str, str]], fail: dict[str, int]) -> None:
    for name, fmu in sim.fmus(scenario.system).items():
        for function, real in list(fmu.raw.items()):
            def call(*args, _instance=name, _function=function, _real=real):
                calls.append((_instance, _function))
                if _instance == "controller" and _function == "fmi2DoStep" and fail:
                    fail["steps"] -= 1
                    if fail["steps"] == 0:
                        return fail["status"]
                return _real(*args)
            fmu.raw[function] = call


def _after_failure(calls: list[tuple[str, str]], instance: str) -> list[str]:
    """The calls of instance after the controller's failing doStep."""
    failing = max(i for i, call in enumerate(calls) if call == ("controller", "fmi2DoStep"))
    return [function for who, function in calls[failing + 1:] if who == instance]


def _own_controller(tmp_path: Path):
    from cosim.run import load_scenario
    fmu = edited(tmp_path / "my" / "Ctrl.fmu")   # a file of its own: a Fatal makes it unusable in this process
    return fmu, load_scenario(scenario(tmp_path, fmu), [])


def test_after_a_dostep_error_the_instance_is_neither_asked_nor_terminated_but_reset(tmp_path: Path):
    fmu, run = _own_controller(tmp_path)
    calls: list[tuple[str, str]] = []
    fail = {"steps": 3, "status": 3}
    with Simulator(native=False) as sim:
        _recorded(sim, run, calls, fail)
        result = sim.run(run)
        assert result.status == "Error" and result.failed == "controller" and not result.terminated
        assert _after_failure(calls, "controller") == []   # no fmi2GetBooleanStatus, no fmi2Terminate
        assert "fmi2Terminate" in _after_failure(calls, "plant")   # the other FMU ends as usual
        calls.clear()
        assert sim.run(run).status == "OK"
        assert [f for who, f in calls if who == "controller"][0] == "fmi2Reset"


def test_after_a_dostep_discard_the_master_asks_and_terminates_as_before(tmp_path: Path):
    fmu, run = _own_controller(tmp_path)
    calls: list[tuple[str, str]] = []
    with Simulator(native=False) as sim:
        _recorded(sim, run, calls, {"steps": 3, "status": 2})
        assert sim.run(run).status == "Discard"
        assert _after_failure(calls, "controller") == ["fmi2GetBooleanStatus", "fmi2Terminate"]


def test_after_a_dostep_fatal_no_instance_of_that_fmu_is_called_again(tmp_path: Path):
    from cosim.fmu import Unusable
    fmu, run = _own_controller(tmp_path)
    calls: list[tuple[str, str]] = []
    sim = Simulator(native=False)
    _recorded(sim, run, calls, {"steps": 3, "status": 4})
    result = sim.run(run)
    assert result.status == "Fatal" and result.failed == "controller"
    assert _after_failure(calls, "controller") == []
    assert "fmi2Terminate" in _after_failure(calls, "plant")
    with pytest.raises(Unusable, match=rf"^{re.escape(str(fmu))}: an instance of it returned Fatal earlier in this "
                                       rf"process, .* \(fmi2Reset not called\): run it in a new process"):
        sim.run(run)
    sim.close()
    assert _after_failure(calls, "controller") == []   # not even fmi2FreeInstance
    assert ("plant", "fmi2FreeInstance") in calls
    with Simulator(native=False) as other, pytest.raises(Unusable, match=r"\(fmi2Instantiate not called\)"):
        other.fmus(run.system)
