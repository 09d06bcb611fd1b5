"""python -m cosim: a thin command line over the cosim library."""
from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path
from typing import NoReturn

from . import interrupt, phases
from .errors import PartlyWritten, ScenarioError, WriteError
from .exits import EXIT_FAILED, EXIT_INTERRUPTED, EXIT_OK, blame_override, describe, show_traceback
from .outdir import check_writable


def _run(args: argparse.Namespace) -> int:
    with phases.span("import"):
        from .run import load_scenario, run_scenario
    path = Path(args.scenario)
    out = Path(args.out) if args.out else Path("results") / path.stem
    overrides = args.set + list(_option_overrides(args))
    with phases.span("setup"):
        scenario = load_scenario(path, overrides)
    with phases.span("output folder"):
        check_writable(out)
    unprinted: list[OSError] = []   # stdout's failure (a full disk, a closed pipe): the files are written still
    try:
        with interrupt.deferred():   # Ctrl-C stops the run at its next chunk; what was computed is written
            output = run_scenario(scenario, out, progress=not args.quiet, plots=not args.no_plots,
                                  measured=lambda m: _print_table(m, unprinted))   # before any file
    except PartlyWritten as error:
        written = ", ".join(f.name for f in error.output.files) or "nothing"
        raise WriteError(f"{error.filename or out / next(iter(error.failed))}: {error.strerror or error}: the run "
                         f"was computed but its results could not all be written to {out}/: wrote {written}; "
                         f"not written: {', '.join(error.failed)}") from None
    except OSError as error:
        # A write to a file already open has no file name (numpy's savetxt, a full disk).
        if error.filename and not Path(error.filename).resolve().is_relative_to(out.resolve()):
            raise
        raise WriteError(f"{error.filename or out}: {error.strerror or error}: the run was computed but its "
                         f"results could not all be written to {out}/") from None
    why = "" if args.no_plots else output.metrics.not_computed.get("*", "")   # metrics.not_measurable
    wrote = f"wrote {', '.join(f.name for f in output.files)} to {out}/"
    _print(wrote + (f" (no figures: {why})" if why else ""), unprinted)
    if unprinted:
        raise WriteError(f"stdout: {unprinted[0].strerror or unprinted[0]}: the table could not be printed; "
                         f"the run's results are complete: {wrote}")
    if output.result.status == interrupt.INTERRUPTED:
        return EXIT_INTERRUPTED
    return EXIT_OK if output.result.status == "OK" else EXIT_FAILED


def _print_table(m: object, unprinted: list[OSError]) -> None:
    from .metrics import table   # imported while the FMUs stepped (cosim.run)
    _print(table(m), unprinted)


def _print(text: str, unprinted: list[OSError]) -> None:
    """print and flush; a stdout that cannot take it is kept in unprinted (once) and given up: its
    unwritten text would fail again at every later print and at exit."""
    if unprinted:
        return
    try:
        print(text, flush=True)
    except OSError as error:
        unprinted.append(error)
        sys.stdout = open(os.devnull, "w", encoding="utf-8")   # noqa: SIM115 - stdout until the process exits


# run's options whose text is a value as --set reads it (a number, "10 ms", 3): the same reader as their keys'
AS_SET = ("output.interval", "simulation.fmi_version")


def _option_overrides(args: argparse.Namespace) -> dict[str, str]:
    """run's --output-* and --fmi-version options as the overrides they stand for (the scenario parser
    checks them like the file's), each -> the option as typed, which an error about it names."""
    import json
    if args.command != "run":
        return {}
    chosen = {"output.variables": ("--output-variables", args.output_variables),
              "output.every": ("--output-every", args.output_every),
              "output.interval": ("--output-interval", args.output_interval),
              "output.format": ("--format", args.format),
              "simulation.fmi_version": ("--fmi-version", args.fmi_version)}
    out = {}
    for key, (option, value) in chosen.items():
        if value is not None:
            text = value if key in AS_SET else json.dumps(value)
            typed = " ".join(value) if isinstance(value, list) else str(value)
            out[f"{key}={text}"] = f"{option} {typed}"
    return out


def _verify(args: argparse.Namespace) -> int:
    from .run import load_scenario
    from .scenario import check_metrics_window
    from .theory.verify import table, verify_scenario, write_json
    path = Path(args.scenario)
    scenario = load_scenario(path, args.set)
    from .theory.beta_sweep import parse_beta_values
    given = args.beta_values is not None
    values = parse_beta_values(args.beta_values) if args.beta_sweep or given else None
    if args.beta_sweep or given:
        check_metrics_window(scenario)   # the sweep's RMS after `after`, as run, compare and campaign
    out = Path(args.out) if args.out else Path("results") / path.stem
    check_writable(out)   # before the simulation and CasADi's minutes, not after
    verification = verify_scenario(scenario, reading=args.norm)
    write_json(verification, out / "verify.json")
    print(table(verification))
    print(f"wrote verify.json to {out}/")
    if (values is not None or args.beta_sweep) and verification.report is not None:   # a loop it covers
        from .theory.beta_sweep import beta_sweep, sweep_table, write_sweep
        sweep = beta_sweep(scenario, verification.report, values)
        write_sweep(sweep, out / "beta_sweep.json")
        print(sweep_table(sweep))
        print(f"wrote beta_sweep.json to {out}/")
    return EXIT_OK if verification.holds else EXIT_FAILED


CAMPAIGN_WORKERS = 2   # a local cluster's worker processes unless --workers says
SCHEDULER_RE = re.compile(r"(tcp|tls)://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(\d{1,5})")


def _check_scheduler(address: str | None) -> None:
    """--scheduler as Dask addresses it, tcp://HOST:PORT (or tls://), refused before anything runs."""
    match = SCHEDULER_RE.fullmatch(address) if address is not None else None
    if address is not None and not (match and 0 < int(match.group(3)) < 65536):
        raise ScenarioError(f"--scheduler {address}: not a scheduler address; give tcp://HOST:PORT, "
                            f"e.g. tcp://127.0.0.1:8786 (what `dask scheduler` prints)")


def _campaign(args: argparse.Namespace) -> int:
    from .campaigns.runner import CampaignError, load_campaign, run_campaign, summary
    if args.workers < 1:
        raise CampaignError(f"--workers {args.workers}: a local cluster needs at least 1 worker")
    _check_scheduler(args.scheduler)
    if args.resume and args.overwrite:
        raise CampaignError("--resume and --overwrite contradict each other: pass one of them")
    campaign = load_campaign(args.campaign, args.set)
    import logging   # here: only a campaign needs it
    logging.getLogger("asyncio").setLevel(logging.CRITICAL)   # Dask's futures of a killed worker: reported as lost runs
    out = Path(args.out) if args.out else Path("results") / "campaigns" / campaign.name
    check_writable(out)
    # Ctrl-C: no new runs, the finished ones are kept; a second one stops at once. Only this process
    # hears it: the local cluster's workers ignore it (a terminal sends it to the whole process group).
    with interrupt.deferred(), interrupt.ignored_by_workers():
        result = run_campaign(campaign, out, workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                              overwrite=args.overwrite, progress=not args.quiet, plots=not args.no_plots)
    print(summary(campaign, result.table))
    print(f"{result.note()}; wrote runs.csv, runs.parquet, summary.txt"
          f"{'' if args.no_plots else ' and plots'} to {result.out_dir}/")
    if result.interrupted:
        return EXIT_INTERRUPTED
    return EXIT_OK if result.ok else EXIT_FAILED


def _compare(args: argparse.Namespace) -> int:
    from .compare import compare, parse_controllers, table, write
    names = parse_controllers(args.controllers)
    if (args.scenario is None) == (args.campaign is None):
        raise ScenarioError("compare: give a SCENARIO or --campaign FILE (one of them)")
    if args.campaign:
        return _compare_campaign(args, names)
    given = [f"{option} {value}" for option, value in (("--workers", args.workers), ("--scheduler", args.scheduler))
             if value is not None]
    if given:   # a scenario's three runs are one process's: a cluster option would be silently ignored
        raise ScenarioError(f"compare {args.scenario}: {', '.join(given)}: only with --campaign (a scenario's "
                            f"runs are made in this process)")
    path = Path(args.scenario)
    out = Path(args.out) if args.out else Path("results") / "compare" / path.stem
    check_writable(out)   # before the runs, not after
    comparison = compare(path, names, args.set)
    written = write(comparison, out, plots=not args.no_plots)
    print(table(comparison))
    print(f"wrote {', '.join(written)} to {out}/")
    return EXIT_OK if comparison.ok else EXIT_FAILED


def _compare_campaign(args: argparse.Namespace, names: list[str]) -> int:
    from .campaigns.runner import CampaignError, summary
    from .compare import compare_campaign
    args.workers = CAMPAIGN_WORKERS if args.workers is None else args.workers
    if args.workers < 1:
        raise CampaignError(f"--workers {args.workers}: a local cluster needs at least 1 worker")
    _check_scheduler(args.scheduler)   # --out: compare_campaign checks it before the runs
    results = compare_campaign(args.campaign, names, args.set, Path(args.out) if args.out else None,
                               plots=not args.no_plots, workers=args.workers, scheduler=args.scheduler,
                               overwrite=True, progress=False)
    for name, result in results.items():
        print(f"== {name}")
        print(summary(result.campaign, result.table))
    out = next(iter(results.values())).out_dir.parent
    print(f"wrote {', '.join(names)}/ (runs.csv, runs.parquet, summary.txt"
          f"{'' if args.no_plots else ', plots'}){'' if args.no_plots else ' and outcome_maps.png'} to {out}/")
    return EXIT_OK if all(r.ok for r in results.values()) else EXIT_FAILED


class OneLineParser(argparse.ArgumentParser):
    """argparse whose errors are one line, `error: ` and a sentence, as every other failure (exit 2)."""

    def error(self, message: str) -> NoReturn:
        from .exits import EXIT_BAD_INPUT, one_line
        self.exit(EXIT_BAD_INPUT, f"error: {one_line(message)} ({self.prog} --help lists the options)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="cosim",
        description="Co-simulation of a system of FMI 2.0 or 3.0 Co-Simulation FMUs, by default the "
                    "QuadrotorPlant and RiseController FMUs of Ton and MacKunis (CDC 2012) in closed loop: "
                    "runs, comparisons, Theorem 1's check, campaigns. Set up first: make setup (see the README).",
        epilog="Exit status: 0 success, 1 the run failed, a check did not hold or results could not be written, "
               "2 bad input (nothing runs), 3 a bug in cosim, 130 interrupted (Ctrl-C; what was computed is written).")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = sub.add_parser("run", help="run one scenario: trajectory (Parquet, CSV or .mat), metrics.json, errors.png, inputs.png",
                         description="Run one scenario file (TOML) and write its trajectory, metrics and the "
                                     "paper's two figures; print the metrics table.")
    run.add_argument("scenario", help="scenario file (TOML), or an SSP package (.ssp) or SystemStructure (.ssd), "
                                      "e.g. scenarios/paper.toml, build/paper.ssp")
    run.add_argument("--out", metavar="DIR", help="output folder (default results/<scenario file name without .toml>)")
    run.add_argument("--set", metavar="NAME=VALUE", action="append", default=[],
                     help="override one value for this run, COMPONENT.NAME, simulation.NAME, metrics.NAME or "
                          "output.NAME, e.g. plant.b[2]=0.3, controller.k1=[2,6,3,3], simulation.step=5e-4, "
                          "'output.interval=\"10 ms\"' (repeatable)")
    run.add_argument("--output-variables", metavar="PATTERN", nargs="+",
                     help="variables to write, names or glob patterns, e.g. 'plant.x*' 'controller.u[1]'; "
                          "'all' for every recorded variable (default: the FMUs' outputs and locals)")
    run.add_argument("--output-every", type=int, metavar="N", help="write every N-th communication point")
    run.add_argument("--output-interval", metavar="SECONDS",
                     help="write a point every SECONDS (a multiple of the step), a number in s or with a unit, "
                          "e.g. 0.01 or '10 ms'; the same as --set output.interval=...")
    run.add_argument("--format", choices=("auto", "parquet", "csv", "mat"),
                     help="trajectory format (default auto: Parquet above 10,000 rows, else CSV)")
    run.add_argument("--fmi-version", metavar="VERSION",
                     help="2.0 or 3.0 (or 2, 3): run each component's FMI 2.0 or FMI 3.0 Co-Simulation build (build/fmus/<Model>.fmu or "
                          "build/fmus/fmi3/<Model>.fmu, the same model; for a component given as a path, "
                          "fmi3/<its file name> beside it); the same as --set simulation.fmi_version=VERSION "
                          "(default: the scenario's [simulation] fmi_version, else 2.0)")
    run.add_argument("--no-plots", action="store_true", help="skip errors.png and inputs.png")
    run.add_argument("--quiet", action="store_true", help="no progress bar and no line while writing")
    run.set_defaults(handler=_run)
    verify = sub.add_parser("verify", help="check Theorem 1's conditions (11), (19), Assumptions 1-4 for a scenario",
                            description="Derive epsilon, zeta_Nd, zeta_Nddot and the bound (19) on beta with CasADi "
                                        "for one scenario, simulate it for Assumptions 1 and 3, print a table and "
                                        "write verify.json. Exit 0 when every checked condition holds, 1 when "
                                        "one fails (k1 large enough and w(0) in S are not checked, and say so), "
                                        "2 on bad input.")
    verify.add_argument("scenario", help="scenario file, e.g. scenarios/smooth-disturbance.toml")
    verify.add_argument("--out", metavar="DIR", help="output folder (default results/<scenario file name without .toml>)")
    verify.add_argument("--set", metavar="NAME=VALUE", action="append", default=[], help="as for run")
    verify.add_argument("--norm", choices=("per-channel", "euclidean"), default="per-channel",
                        help="the reading of (19)'s norms that decides: per channel with each b_i (default) or "
                             "the Euclidean norm of the 4-vector, as the paper writes it; the other is reported")
    verify.add_argument("--beta-sweep", action="store_true",
                        help="also simulate with beta = c (1, 1, 1, 1) over a grid of c and report the smallest "
                             "c with which the run still converges, next to (19)'s bound: beta_sweep.json")
    verify.add_argument("--beta-values", metavar="C1,C2,...",
                        help="the grid of --beta-sweep, implies it (default 0.05, 0.10, ... up to max(1, 1.25 x (19)'s bound))")
    verify.set_defaults(handler=_verify)
    campaign = sub.add_parser("campaign", help="many runs of one scenario on Dask: runs.csv/.parquet, maps, summary",
                              description="Expand a campaign file (grids and seeded samples over scenario values) "
                                          "and run it on a local Dask cluster or an existing one; write one row per "
                                          "run to runs.csv (as they finish) and runs.parquet, heatmaps, an outcome "
                                          "map or histograms, and print a summary. Exit 0 when every run is in the "
                                          "table (a Discard is a result), 1 when runs are missing or ended in "
                                          "Error, 2 on bad input.")
    campaign.add_argument("campaign", help="campaign file, e.g. scenarios/campaigns/robustness-b.toml")
    campaign.add_argument("--out", metavar="DIR", help="output folder (default results/campaigns/<name>)")
    campaign.add_argument("--set", metavar="NAME=VALUE", action="append", default=[],
                          help="override one value in every run, e.g. simulation.stop_time=10 (repeatable)")
    campaign.add_argument("--workers", type=int, default=CAMPAIGN_WORKERS, metavar="N",
                          help=f"worker processes of the local cluster, on 127.0.0.1 (default {CAMPAIGN_WORKERS})")
    campaign.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                          help="use this running Dask scheduler instead of a local cluster")
    campaign.add_argument("--resume", action="store_true", help="skip the runs already in the output's runs.csv")
    campaign.add_argument("--overwrite", action="store_true", help="start again, discarding the output's runs")
    campaign.add_argument("--no-plots", action="store_true", help="skip the plots")
    campaign.add_argument("--quiet", action="store_true", help="no progress bar")
    campaign.set_defaults(handler=_campaign)
    compare = sub.add_parser("compare", help="one scenario with RISE, PID and sliding mode: one table, compare.json, "
                                             "overlaid plots",
                             description="Run a scenario with each controller FMU in RiseController's place "
                                         "(rise, pid, smc); [controller] keys apply to every controller that has "
                                         "them, the baselines' gains follow from RISE's (see cosim/compare.py), "
                                         "[pid]/[smc]/[rise] sections and --set pid.NAME=VALUE set one controller's "
                                         "own. Print one table, write compare.json, errors.png, inputs.png and "
                                         "inputs-detail.png. Exit 0 when every run ends OK, 1 when one ends in "
                                         "Discard or Error (everything is still written), 2 on bad input.")
    compare.add_argument("scenario", nargs="?", help="scenario file, e.g. scenarios/paper.toml")
    compare.add_argument("--campaign", metavar="FILE",
                         help="instead of a scenario: run this campaign once per controller (into <out>/<name>/) "
                              "and draw their outcome maps side by side (outcome_maps.png)")
    compare.add_argument("--workers", type=int, metavar="N",
                         help=f"with --campaign: as for campaign (default {CAMPAIGN_WORKERS})")
    compare.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="with --campaign: as for campaign")
    compare.add_argument("--controllers", default="rise,pid,smc", metavar="LIST",
                         help="comma-separated, from rise, pid, smc (default rise,pid,smc)")
    compare.add_argument("--out", metavar="DIR", help="output folder (default results/compare/<scenario file name>, "
                                                      "or results/compare/campaigns/<campaign name>)")
    compare.add_argument("--set", metavar="NAME=VALUE", action="append", default=[],
                         help="as for run, plus rise.NAME, pid.NAME, smc.NAME for one controller (repeatable)")
    compare.add_argument("--no-plots", action="store_true", help="skip the figures")
    compare.set_defaults(handler=_compare)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except Exception as error:   # noqa: BLE001 - every failure is one line and an exit status (cosim.exits)
        if show_traceback():
            raise
        options = _option_overrides(args)
        code, line = describe(blame_override(error, getattr(args, "scenario", ""), args.set + list(options),
                                             options))
    except KeyboardInterrupt as error:
        code, line = describe(error)
        if args.command == "campaign":   # a StoppedBeforeRuns says that nothing was written
            line += f": {error}" if str(error) else ": the runs that finished are in runs.csv; --resume completes the campaign"
    print(f"{'error: ' if code != EXIT_INTERRUPTED else ''}{line}", file=sys.stderr)
    return code
