"""Log categories: logCalls traces every call with its arguments, only when
fmi2SetDebugLogging asks for it (by name, or all categories with
nCategories = 0); loggingOn = fmi2True alone shows errors, discards and
warnings; errors always reach the logger."""
from __future__ import annotations

import ctypes

from fmu_support import DISCARD, ERROR, OK


def _ask_for(inst, *categories: bytes, on: int = 1) -> int:
    names = (ctypes.c_char_p * max(1, len(categories)))(*categories)
    return inst.raw("fmi2SetDebugLogging", inst.slave.component, on, len(categories), names)


def _trace(inst) -> list[str]:
    return [m for _, category, m in inst.log if category == "logCalls"]


def test_log_calls_traces_each_call_with_its_arguments(plant, new):
    inst = new(plant, init=False, logging_on=True)
    assert _ask_for(inst, b"logCalls") == OK
    inst.slave.setupExperiment(startTime=0.0, stopTime=1.0)
    inst.slave.enterInitializationMode()
    inst.set({"m": 7.0})
    inst.get1("x[2]")
    state = ctypes.c_void_p()
    inst.raw("fmi2GetFMUstate", inst.slave.component, ctypes.byref(state))
    inst.slave.exitInitializationMode()
    inst.slave.doStep(0.0, 0.01)
    calls = [m for _, category, m in inst.log if category == "logCalls"]
    text = "\n".join(calls)
    assert "fmi2SetupExperiment(toleranceDefined=0, tolerance=0, startTime=0, stopTimeDefined=1, stopTime=1)" in text
    assert f"fmi2SetReal(vr={plant.vr('m')}, value=7)" in text
    assert f"fmi2GetReal(vr={plant.vr('x[2]')}) = 0.1" in text
    assert "fmi2GetFMUstate(FMUstate=" in text and "fmi2ExitInitializationMode()" in text
    assert "fmi2DoStep(currentCommunicationPoint=0, communicationStepSize=0.01" in text
    inst.raw("fmi2FreeFMUstate", inst.slave.component, ctypes.byref(state))


def test_no_trace_without_log_calls_but_errors_still_logged(plant, new):
    inst = new(plant, init=False)
    inst.slave.setupExperiment(startTime=0.0)
    assert not [m for _, category, m in inst.log if category == "logCalls"]
    status = inst.raw("fmi2DoStep", inst.slave.component, 0.0, 0.1, 1)
    assert status == ERROR
    assert inst.log[-1][1] == "logStatusError" and "Illegal call sequence" in inst.log[-1][2]


def test_logging_on_alone_shows_errors_discards_and_warnings_but_no_trace(plant, new):
    """Importers such as libcosim and OMSimulator always pass loggingOn = fmi2True."""
    inst = new(plant, {"u[2]": 40.0}, logging_on=True)
    t, status = 0.0, OK
    while status == OK and t < 2.0:
        status = inst.raw("fmi2DoStep", inst.slave.component, t, 0.1, 1)
        t = round(t + 0.1, 10)
    assert status == DISCARD and inst.log[-1][1] == "logStatusDiscard"
    assert inst.raw("fmi2DoStep", inst.slave.component, t, 0.1, 1) == ERROR
    assert inst.log[-1][1] == "logStatusError"
    assert _trace(inst) == []


def test_all_categories_with_no_names_include_the_trace(plant, new):
    inst = new(plant, init=False, logging_on=True)
    assert inst.raw("fmi2SetDebugLogging", inst.slave.component, 1, 0, None) == OK
    inst.slave.setupExperiment(startTime=0.0)
    assert _trace(inst) == ["fmi2SetupExperiment(toleranceDefined=0, tolerance=0, startTime=0, stopTimeDefined=0, "
                            "stopTime=0)"]
    assert inst.raw("fmi2SetDebugLogging", inst.slave.component, 0, 0, None) == OK
    inst.slave.enterInitializationMode()
    assert _trace(inst)[1:] == ["fmi2SetDebugLogging(loggingOn=0, nCategories=0)"]   # traced, then off
    logged = len(inst.log)
    assert inst.raw("fmi2DoStep", inst.slave.component, 0.0, 0.1, 1) == ERROR     # every category is off
    assert len(inst.log) == logged


def test_an_unknown_category_changes_no_category(plant, new):
    inst = new(plant, init=False)
    assert _ask_for(inst, b"logCalls", b"logEverything") == ERROR
    inst.slave.setupExperiment(startTime=0.0)
    assert _trace(inst) == []


def test_set_debug_logging_selects_categories_and_names_an_unknown_one(plant, new):
    inst = new(plant, init=False)
    names = (ctypes.c_char_p * 1)(b"logCalls")
    assert inst.raw("fmi2SetDebugLogging", inst.slave.component, 1, 1, names) == OK
    inst.slave.setupExperiment(startTime=0.0)
    assert any(category == "logCalls" for _, category, _ in inst.log)
    bad = (ctypes.c_char_p * 1)(b"logEverything")
    assert inst.raw("fmi2SetDebugLogging", inst.slave.component, 1, 1, bad) == ERROR
    assert 'Unknown log category "logEverything"' in inst.last()
