"""python -m cosim verify: Theorem 1's conditions for one scenario, as a table and verify.json.

The scenario is simulated once (Assumptions 1 and 3 are properties of the run);
epsilon, zeta_Nd, zeta_Nd_dot and (19) come from cosim.theorem, which derives
them with CasADi from the same parameters the FMUs receive.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import theorem
from .master import RunResult, Simulator
from .results import _json_safe
from .scenario import Scenario


@dataclass
class Verification:
    scenario: Scenario
    report: theorem.Report
    run_status: str
    run_message: str


def verify_scenario(scenario: Scenario, simulator: Simulator | None = None) -> Verification:
    own = simulator is None
    sim = simulator or Simulator()
    try:
        result = sim.run(scenario)
    finally:
        if own:
            sim.close()
    t, x = result.time, _plant_x(result)
    x_d = np.column_stack([result.column(f"controller.x_d[{i}]") for i in range(1, 5)])
    x_d_dot = np.column_stack([result.column(f"controller.x_d_dot[{i}]") for i in range(1, 5)])
    external = scenario.controller.get("reference", 0) == 1
    report = theorem.verify(scenario.plant, scenario.controller, scenario.stop_time - scenario.start_time, t, x,
                            x_d if external else None, x_d_dot if external else None)
    return Verification(scenario, report, result.status, result.message)


def _plant_x(result: RunResult) -> np.ndarray:
    return np.column_stack([result.column(f"plant.x[{i}]") for i in range(1, 5)])


def _num(x: float | None) -> str:
    return "-" if x is None else "inf" if isinstance(x, float) and math.isinf(x) else f"{x:.4g}"


def table(v: Verification) -> str:
    r = v.report
    e = r.epsilon
    lines = [f"Theorem 1 for scenario {v.scenario.name} ({v.scenario.source})",
             f"  b = {', '.join(f'{b:g}' for b in e.b)}",
             f"  epsilon of (11) as written (induced inf-norm, largest b_i): {_num(e.eps_norm)}  "
             f"[{'holds' if e.norm_holds else 'fails'}]",
             f"  epsilon the proof needs (smallest b_i):                    {_num(e.eps_proof)}  "
             f"[{'holds' if e.proof_holds else 'fails'}]  <- used for (19)",
             "",
             f"  {'channel':8} {'zeta_Nd':>10} {'zeta_Nddot':>10} {'rhs (19)':>10} {'rhs (11)':>10} "
             f"{'beta':>8} {'margin':>10}  verdict"]
    reasons: list[str] = []
    for bound, check in zip(r.bounds, r.beta):
        if check.reason and check.reason not in reasons:
            reasons.append(check.reason)
        verdict = "holds" if check.holds else "FAILS" + (f" [{reasons.index(check.reason) + 1}]" if check.reason else "")
        lines.append(f"  {bound.channel:8} {_num(bound.zeta_Nd):>10} {_num(bound.zeta_Nd_dot):>10} "
                     f"{_num(check.rhs):>10} {_num(check.rhs_norm):>10} {check.beta:>8.4g} "
                     f"{_num(check.margin):>10}  {verdict}")
    lines += [f"  [{k + 1}] {reason}" for k, reason in enumerate(reasons)]
    lines.append("")
    for a in r.assumptions:
        lines.append(f"  {a.name}: {'holds' if a.holds else 'FAILS'}: {a.note}")
    lines.append(f"  simulation: {v.run_status}" + (f": {v.run_message}" if v.run_message else ""))
    lines.append(f"  note: {r.note}")
    failed = [c.channel for c in r.beta if not c.holds]
    others = [f for f in r.failures if not f.startswith("(19)")]
    lines.append("verdict: every condition holds" if r.holds else
                 "verdict: FAILS: " + " ".join(([f"(19) does not hold in {', '.join(failed)}."] if failed else []) + others))
    return "\n".join(lines)


def write_json(v: Verification, path: Path) -> None:
    data = {"scenario": v.scenario.name, "source": v.scenario.source, "simulation_status": v.run_status,
            "simulation_message": v.run_message, **v.report.to_dict()}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(_json_safe(data), indent=2) + "\n", encoding="utf-8")
