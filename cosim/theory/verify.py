"""python -m cosim verify: Theorem 1's conditions for one scenario, as a table and verify.json.

The scenario is simulated once (Assumptions 1 and 3 are properties of the run);
epsilon, zeta_Nd, zeta_Nd_dot and (19) come from cosim.theory.theorem, which derives
them with CasADi from the same parameters the FMUs receive. The verdict claims
only what was checked: each condition is listed as holds, fails, holds on the
run only, or not checked, and the exit status counts the checked ones.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from . import loop, theorem
from ..master import RunResult, Simulator
from ..results import _json_safe
from ..scenario import Scenario
from ..text import number, table as aligned


@dataclass
class Verification:
    scenario: Scenario
    report: theorem.Report | None     # None when the loop is not the theorem's (outside says why): nothing checked
    run_status: str
    run_message: str
    outside: list[str]          # what puts the scenario outside the theorem's model, one sentence each

    @property
    def failures(self) -> list[str]:
        run = [] if self.run_status in ("OK", NOT_RUN) else [f"the simulation ended in {self.run_status}: {self.run_message}"]
        return (self.report.failures if self.report else []) + self.outside + run

    @property
    def holds(self) -> bool:
        return not self.failures


NOT_RUN = "not run"


def not_the_theorems_loop(scenario: Scenario) -> str | None:
    """One sentence when the loop is not the theorem's, else None: a plant or controller that lacks the
    parameters the theorem reads (theorem.NEEDS: no default of QuadrotorPlant's or RiseController's may stand
    in for one), a plant that is not QuadrotorPlant, or a wiring other than the paper's (cosim.theory.loop).
    Theorem 1 says nothing about such a loop."""
    if (why := loop.missing_role(scenario.system)) is not None:
        return why
    for role in theorem.NEEDS:
        iface = scenario.system.interface(role)
        missing = theorem.undeclared(role, iface.parameter_starts())
        if missing:
            return (f"the {role} is {iface.model_name} ({scenario.system.components[role].name}), not "
                    f"{theorem.NEEDS_WHY[role]}: it has no parameter {', '.join(missing)}, so Theorem 1 and its "
                    f"conditions do not apply to this loop and none was checked.")
    return loop.foreign_plant(scenario.system) or loop.rewired(scenario.system)


def verify_scenario(scenario: Scenario, simulator: Simulator | None = None,
                    reading: str = theorem.READING_CHANNEL) -> Verification:
    """Simulate the scenario once and check Theorem 1's conditions; reading chooses (19)'s norms.
    A loop that is not the theorem's is neither simulated nor checked: its Verification fails, saying why."""
    if (why := not_the_theorems_loop(scenario)) is not None:
        return Verification(scenario, None, NOT_RUN, "", [why])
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
    plant, controller = result.parameters["plant"], result.parameters["controller"]   # the FMUs' own values
    external = controller["reference"] == 1
    report = theorem.verify(plant, controller, scenario.stop_time - scenario.start_time, t, x,
                            x_d if external else None, x_d_dot if external else None, reading, scenario.start_time)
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
    """The additions beyond the paper to the input, the measurements and the law, which the theorem does not
    cover. The terms of d(t) (noise, gusts) are not here: Assumption 2 and the bounds of (15) read them from
    cosim.theory.disturbance, the one list of them."""
    p, c = parameters["plant"], parameters["controller"]
    out = []
    if p.get("actuator", 0) == 1:
        out.append("rotor actuators (saturation, lag, effectiveness) are not the input model of (1) and (10).")
    if any(v > 0 for k, v in p.items() if k.startswith(("sigma_x[", "sigma_xdot["))):
        out.append("sensor noise: the law (16) and the proof assume exact measurements of x and xdot.")
    if c.get("limit_u", False):
        out.append("input limits: the law (16) has none; a clamped u is not the law the proof analyses.")
    return out


def _true_x(result: RunResult) -> np.ndarray:
    """The plant's true state (x_true when sensor noise can differ from x)."""
    names = [f"plant.x_true[{i}]" if f"plant.x_true[{i}]" in result.columns else f"plant.x[{i}]" for i in range(1, 5)]
    return np.column_stack([result.column(n) for n in names])


def _sup(s: theorem.Sup | None) -> str:
    """6 digits: the gap between the sample and the bound is about 1e-6 relative after refinement."""
    return "-" if s is None else f"[{s.lower:.6g}, {s.upper:.6g}]"


def _beta_rows(checks: list[theorem.BetaCheck], bounds: list[theorem.ChannelBound],
               divisor: str) -> tuple[list[str], list[str]]:
    """The aligned rows of one reading of (19), and the footnotes of its failures."""
    reasons: list[str] = []
    rows = [["channel", "zeta_Nd [sampled, bound]", "zeta_Nddot [sampled, bound]", divisor, "alpha2", "rhs (19)",
             "sampled rhs", "beta", "margin", "verdict"]]
    for bound, check in zip(bounds, checks):
        if check.reason and check.reason not in reasons:
            reasons.append(check.reason)
        open_ = (check.reason or "").startswith(theorem.NOT_ESTABLISHED)
        verdict = "holds" if check.holds else ("not established" if open_ else "FAILS") + (
            f" [{reasons.index(check.reason) + 1}]" if check.reason else "")
        rows.append([check.channel, _sup(bound.zeta_Nd), _sup(bound.zeta_Nd_dot), number(check.lower_gain),
                     f"{check.alpha2:g}", number(check.rhs), number(check.rhs_sampled), f"{check.beta:g}",
                     number(check.margin), verdict])
    return ["    " + line for line in aligned(rows)], [f"    [{k + 1}] {r}" for k, r in enumerate(reasons)]


def _readings(r: theorem.Report) -> list[str]:
    used = {True: "  <- decides (--norm)", False: "  (reported)"}
    channel_rows, channel_notes = _beta_rows(r.beta, r.bounds, "b_i")
    euclid_rows, euclid_notes = _beta_rows([r.euclidean], [r.euclidean_bound], "1 - eps")
    common = ", ".join(number(c.rhs_eps) for c in r.beta)
    written = ", ".join(number(c.rhs_norm) for c in r.beta)
    return ([f"  (19) per channel: beta_i > (zeta_Nd,i + zeta_Nddot,i / alpha2_i) / b_i"
             f"{used[r.reading == theorem.READING_CHANNEL]}"] + channel_rows + channel_notes +
            [f"    the same with one eps for all channels: rhs {common} (proof's eps); {written} ((11)'s eps)", "",
             f"  (19) Euclidean, as written: min beta_i > (sup |Nd|_2 + sup |Nd_dot|_2 / min alpha2_i) / (1 - eps)"
             f"{used[r.reading == theorem.READING_EUCLIDEAN]}"] + euclid_rows + euclid_notes)


def _condition_lines(v: Verification) -> list[str]:
    shown = {theorem.FAILS: "FAILS"}
    rows = [[c.name, shown.get(c.status, c.status) + ("" if c.decides or c.status == theorem.NOT_CHECKED else
                                                      " (reported, not deciding)"), c.detail]
            for c in v.report.conditions]
    width = max(len(r[0]) for r in rows)
    lines = [f"    {name.ljust(width)}  {status}: {detail}" for name, status, detail in rows]
    lines.append(f"    {'simulation'.ljust(width)}  {v.run_status}" + (f": {v.run_message}" if v.run_message else ""))
    return lines + [f"    outside the theorem's model: {sentence}" for sentence in v.outside]


def verdict(v: Verification) -> str:
    """One line: what holds or fails among the checked conditions, what the other reading gives,
    what was not checked, and what the exit status stands for."""
    r = v.report
    if r is None:
        return f"verdict: outside the theorem's model: {' '.join(v.outside)} Exit status 1."
    other = r.euclidean if r.reading == theorem.READING_CHANNEL else None
    other_text = (f"Euclidean as written: {'holds' if other.holds else 'fails'}"
                  + (f", rhs {number(other.rhs)} vs beta {other.beta:g}" if other.rhs is not None else "")
                  if other else f"per channel: {'holds' if all(c.holds for c in r.beta) else 'fails'}")
    doubts = [f"{c.name}: {c.doubt}" for c in r.conditions if c.doubt]
    if v.holds and doubts:
        head = (f"no checked condition fails, with (19) read {r.reading} ({other_text}), but the verdict is not robust: "
                + "; ".join(doubts))
    elif v.holds:
        head = f"every checked condition holds, with (19) read {r.reading} ({other_text})"
    else:
        deciding = r.beta if r.reading == theorem.READING_CHANNEL else [r.euclidean]
        open_ = [c.channel for c in deciding if not c.holds and (c.reason or "").startswith(theorem.NOT_ESTABLISHED)]
        failed = [c.channel for c in deciding if not c.holds and c.channel not in open_]
        others = [f for f in v.failures if not f.startswith("(19)")]
        head = "FAILS: " + " ".join(([f"(19) ({r.reading}) does not hold in {', '.join(failed)}."] if failed else [])
                                    + ([f"(19) ({r.reading}) is not established in {', '.join(open_)}."] if open_ else [])
                                    + others).rstrip(".") + f" [{other_text}]"
    partial = [c.name for c in r.conditions if c.status == theorem.ON_RUN_ONLY]
    tail = f"; not checked: {', '.join(r.not_checked)}"
    if partial:
        tail += f"; {', '.join(partial)} holds on [0, {r.horizon:g} s] only"
    code = 0 if v.holds else 1
    return f"verdict: {head}{tail}. Exit status {code} reflects the checked conditions only."


def table(v: Verification) -> str:
    r = v.report
    if r is None:
        return "\n".join([f"Theorem 1 for scenario {v.scenario.name} ({v.scenario.source})", verdict(v)])
    e = r.epsilon
    lines = [f"Theorem 1 for scenario {v.scenario.name} ({v.scenario.source})",
             _plant_line(v.scenario),
             f"  b = {', '.join(f'{b:g}' for b in e.b)}",
             *([f"    {theorem.mismatch_text(e)}"] if e.mismatch else []),
             f"  epsilon of (11) as written (induced inf-norm, largest b_i): {number(e.eps_norm)}  "
             f"[{'holds' if e.norm_holds else 'fails'}]",
             f"  epsilon the proof needs (smallest b_i):                    {number(e.eps_proof)}  "
             f"[{'holds' if e.proof_holds else 'fails'}]",
             f"  sups over [0, {r.window:.4g} s]: [sampled max, guaranteed upper bound]; (19) is decided with the bound",
             "", *_readings(r), "", "  conditions:", *_condition_lines(v), verdict(v)]
    return "\n".join(lines)


def _plant_line(scenario: Scenario) -> str:
    """What the bounds are of: the plant's equations as cosim/theory/symbolic.py states them, which this
    FMU's model name and GUID identify (cosim.theory.loop.foreign_plant refuses any other)."""
    plant = scenario.system.interface("plant")
    return (f"  plant: {plant.model_name} {plant.guid} ({scenario.system.components['plant'].name}); the bounds are "
            f"those of its equations ({loop.SYMBOLIC}), wired as the paper's loop")


def write_json(v: Verification, path: Path) -> None:
    data = {"scenario": v.scenario.name, "source": v.scenario.source, "simulation_status": v.run_status,
            "simulation_message": v.run_message, **(v.report.to_dict() if v.report else {}),
            "outside_the_model": v.outside, "holds": v.holds, "failures": v.failures, "verdict": verdict(v)}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(_json_safe(data), indent=2) + "\n", encoding="utf-8")
