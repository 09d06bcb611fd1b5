"""Each FMU instance's sentences reach its own Simulator, whatever else logs in the process."""
from __future__ import annotations

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from cosim.master import Simulator
from cosim.scenario import ScenarioError

from cosim_support import ensure_fmus, scenario


def test_messages_are_routed_per_instance_even_after_another_importer_registers():
    ensure_fmus()
    with Simulator() as first, Simulator() as second:
        path = str(scenario("paper").system.components["plant"])
        md = read_model_description(path)
        other = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="QuadrotorPlant",
                          instanceName="someone-else")
        other.instantiate()   # fmpy's default callbacks and its process-wide proxy
        try:
            with pytest.raises(ScenarioError, match=r"\[plant\] Parameter m = -1 kg is not physical"):
                first.prepare(scenario("paper", "plant.m=-1"))
            with pytest.raises(ScenarioError, match=r"\[controller\] Parameter k1\[2\] = 0"):
                second.prepare(scenario("paper", "controller.k1[2]=0"))
            assert first.fmus(scenario("paper").system)["controller"].messages == []
            assert second.fmus(scenario("paper").system)["plant"].messages == []
        finally:
            other.freeInstance()


def test_a_simulator_refused_mid_initialisation_runs_the_next_scenario():
    ensure_fmus()
    with Simulator() as sim:
        for bad in ("plant.m=-1", "plant.b[2]=0", "controller.k1[1]=0"):
            with pytest.raises(ScenarioError):
                sim.run(scenario("paper-noise-free", "simulation.stop_time=0.5", bad))
            good = sim.run(scenario("paper-noise-free", "simulation.stop_time=0.5"))
            assert good.status == "OK" and len(good.data) == 501
