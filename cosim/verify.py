"""python -m cosim verify: Theorem 1's conditions for one scenario, as a table and verify.json.

The scenario is simulated once (Assumptions 1 and 3 are properties of the run);
epsilon, zeta_Nd, zeta_Nd_dot and (19) come from cosim.theorem, which derives
them with CasADi from the same parameters the FMUs receive.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from . import theorem
from .master import RunResult, Simulator
from .results import _json_safe
from .scenario import Scenario
from .text import number


@dataclass
class Verification:
    scenario: Scenario
    report: theorem.Report
    run_status: str
    run_message: str
    outside: list[str]          # what puts the scenario outside the theorem's model, one sentence each

    @property
    def failures(self) -> list[str]:
        run = [] if self.run_status == "OK" else [f"the simulation ended in {self.run_status}: {self.run_message}"]
        return self.report.failures + self.outside + run

    @property
    def holds(self) -> bool:
        return not self.failures


def verify_scenario(scenario: Scenario, simulator: Simulator | None = None) -> Verification:
    own = simulator is None
    sim = simulator or Simulator()
    try:
        result = sim.run(scenario)
    finally:
        if own:
            sim.close()
    t, x = result.time, _true_x(result)
    x_d = np.column_stack([result.column(f"controller.x_d[{i}]") for i in range(1, 5)])
    x_d_dot = np.column_stack([result.column(f"controller.x_d_dot[{i}]") for i in range(1, 5)])
    external = result.parameters["controller"]["reference"] == 1
    report = theorem.verify(scenario.plant, scenario.controller, scenario.stop_time - scenario.start_time, t, x,
                            x_d if external else None, x_d_dot if external else None)
    if plant_left_the_model(result):
        # The plant keeps its last valid state, so the rows never show the violation: its Discard does.
        report = replace(report, assumptions=[
            replace(a, holds=False, note="violated during the run (the plant's Discard, below)") if a.name == "Assumption 1" else a
            for a in report.assumptions])
    return Verification(scenario, report, result.status, result.message, outside_the_model(result.parameters))


def plant_left_the_model(result: RunResult) -> bool:
    """SPEC Assumption 1 broken during the run, as the plant reports it through FMI: its doStep returned
    Discard and it says fmi2Terminated (it stops at its last valid state), not by the text of its message."""
    return result.status == "Discard" and result.failed == "plant" and result.terminated


def outside_the_model(parameters: dict[str, dict]) -> list[str]:
    """The additions beyond the paper that the theorem does not cover (its bounds would not hold)."""
    p, c = parameters["plant"], parameters["controller"]
    out = []
    if p.get("actuator", 0) == 1:
        out.append("rotor actuators (saturation, lag, effectiveness) are not the input model of (1) and (10).")
    if any(v > 0 for k, v in p.items() if k.startswith(("sigma_x[", "sigma_xdot["))):
        out.append("sensor noise: the law (16) and the proof assume exact measurements of x and xdot.")
    if any(v != 0 for k, v in p.items() if k.startswith("gust_step_amp[")):
        out.append("step gusts: d(t) jumps, so its derivative is unbounded and Assumption 2 fails.")
    if any(v != 0 for k, v in p.items() if k.startswith("gust_cos_amp[")):
        out.append("1-cos gusts are not included in zeta_Nd and zeta_Nddot: (19) is not established with them.")
    if c.get("limit_u", False):
        out.append("input limits: the law (16) has none; a clamped u is not the law the proof analyses.")
    return out


def _true_x(result: RunResult) -> np.ndarray:
    """The plant's true state (x_true when sensor noise can differ from x)."""
    names = [f"plant.x_true[{i}]" if f"plant.x_true[{i}]" in result.columns else f"plant.x[{i}]" for i in range(1, 5)]
    return np.column_stack([result.column(n) for n in names])


def table(v: Verification) -> str:
    r = v.report
    e = r.epsilon
    lines = [f"Theorem 1 for scenario {v.scenario.name} ({v.scenario.source})",
             f"  b = {', '.join(f'{b:g}' for b in e.b)}",
             f"  epsilon of (11) as written (induced inf-norm, largest b_i): {number(e.eps_norm)}  "
             f"[{'holds' if e.norm_holds else 'fails'}]",
             f"  epsilon the proof needs (smallest b_i):                    {number(e.eps_proof)}  "
             f"[{'holds' if e.proof_holds else 'fails'}]  <- used for (19)",
             "",
             f"  {'channel':8} {'zeta_Nd':>10} {'zeta_Nddot':>10} {'rhs (19)':>10} {'rhs (11)':>10} "
             f"{'beta':>8} {'margin':>10}  verdict"]
    reasons: list[str] = []
    for bound, check in zip(r.bounds, r.beta):
        if check.reason and check.reason not in reasons:
            reasons.append(check.reason)
        verdict = "holds" if check.holds else "FAILS" + (f" [{reasons.index(check.reason) + 1}]" if check.reason else "")
        lines.append(f"  {bound.channel:8} {number(bound.zeta_Nd):>10} {number(bound.zeta_Nd_dot):>10} "
                     f"{number(check.rhs):>10} {number(check.rhs_norm):>10} {check.beta:>8.4g} "
                     f"{number(check.margin):>10}  {verdict}")
    lines += [f"  [{k + 1}] {reason}" for k, reason in enumerate(reasons)]
    lines.append("")
    for a in r.assumptions:
        lines.append(f"  {a.name}: {'holds' if a.holds else 'FAILS'}: {a.note}")
    lines.append(f"  simulation: {v.run_status}" + (f": {v.run_message}" if v.run_message else ""))
    lines += [f"  outside the theorem's model: {sentence}" for sentence in v.outside]
    lines.append(f"  note: {r.note}")
    failed = [c.channel for c in r.beta if not c.holds]
    others = [f for f in v.failures if not f.startswith("(19)")]
    lines.append("verdict: every condition holds" if v.holds else
                 "verdict: FAILS: " + " ".join(([f"(19) does not hold in {', '.join(failed)}."] if failed else []) + others))
    return "\n".join(lines)


def write_json(v: Verification, path: Path) -> None:
    data = {"scenario": v.scenario.name, "source": v.scenario.source, "simulation_status": v.run_status,
            "simulation_message": v.run_message, **v.report.to_dict(),
            "outside_the_model": v.outside, "holds": v.holds, "failures": v.failures}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(_json_safe(data), indent=2) + "\n", encoding="utf-8")
