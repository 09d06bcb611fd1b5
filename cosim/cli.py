"""python -m cosim: a thin command line over the cosim library."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .fmu import FMUError
from .scenario import ScenarioError

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


def _run(args: argparse.Namespace) -> int:
    from .metrics import table
    from .run import run_scenario
    path = Path(args.scenario)
    out = Path(args.out) if args.out else Path("results") / path.stem
    output = run_scenario(path, out, args.set, progress=not args.quiet, plots=not args.no_plots)
    print(table(output.metrics))
    written = "trajectory.csv, metrics.json" + ("" if args.no_plots else ", errors.png, inputs.png")
    print(f"wrote {written} to {out}/")
    return EXIT_OK if output.result.status == "OK" else EXIT_FAILED


def _verify(args: argparse.Namespace) -> int:
    from .run import load_scenario
    from .verify import table, verify_scenario, write_json
    path = Path(args.scenario)
    scenario = load_scenario(path, args.set)
    verification = verify_scenario(scenario)
    out = Path(args.out) if args.out else Path("results") / path.stem
    write_json(verification, out / "verify.json")
    print(table(verification))
    print(f"wrote verify.json to {out}/")
    return EXIT_OK if verification.holds else EXIT_FAILED


def _campaign(args: argparse.Namespace) -> int:
    from .campaign import CampaignError, load_campaign, run_campaign, summary
    if args.workers < 1:
        raise CampaignError(f"--workers {args.workers}: a local cluster needs at least 1 worker")
    if args.resume and args.overwrite:
        raise CampaignError("--resume and --overwrite contradict each other: pass one of them")
    campaign = load_campaign(args.campaign, args.set)
    result = run_campaign(campaign, Path(args.out) if args.out else None, workers=args.workers,
                          scheduler=args.scheduler, resume=args.resume, overwrite=args.overwrite,
                          progress=not args.quiet, plots=not args.no_plots)
    print(summary(campaign, result.table))
    print(f"{result.note()}; wrote runs.csv, runs.parquet, summary.txt"
          f"{'' if args.no_plots else ' and plots'} to {result.out_dir}/")
    return EXIT_OK if result.ok else EXIT_FAILED


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m cosim",
        description="Closed-loop co-simulation of the QuadrotorPlant and RiseController FMUs "
                    "(Ton and MacKunis, CDC 2012) on fmpy. Build the FMUs first: python build.py.",
        epilog="Exit status: 0 success, 1 the run failed or a check did not hold, 2 bad input.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = sub.add_parser("run", help="run one scenario: trajectory.csv, metrics.json, errors.png, inputs.png",
                         description="Run one scenario file (TOML) and write its trajectory, metrics and the "
                                     "paper's two figures; print the metrics table.")
    run.add_argument("scenario", help="scenario file (TOML), or an SSP package (.ssp) or SystemStructure (.ssd), "
                                      "e.g. scenarios/paper.toml, build/paper.ssp")
    run.add_argument("--out", metavar="DIR", help="output folder (default results/<scenario file name without .toml>)")
    run.add_argument("--set", metavar="NAME=VALUE", action="append", default=[],
                     help="override one value for this run, COMPONENT.NAME, simulation.NAME or metrics.NAME, "
                          "e.g. plant.b[2]=0.3, controller.k1=[2,6,3,3], simulation.step=5e-4 (repeatable)")
    run.add_argument("--no-plots", action="store_true", help="skip errors.png and inputs.png")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.set_defaults(handler=_run)
    verify = sub.add_parser("verify", help="check Theorem 1's conditions (11), (19), Assumptions 1-4 for a scenario",
                            description="Derive epsilon, zeta_Nd, zeta_Nddot and the bound (19) on beta with CasADi "
                                        "for one scenario, simulate it for Assumptions 1 and 3, print a table and "
                                        "write verify.json. Exit 0 when every condition holds, 1 when one fails, "
                                        "2 on bad input.")
    verify.add_argument("scenario", help="scenario file, e.g. scenarios/smooth-disturbance.toml")
    verify.add_argument("--out", metavar="DIR", help="output folder (default results/<scenario file name without .toml>)")
    verify.add_argument("--set", metavar="NAME=VALUE", action="append", default=[], help="as for run")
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
    campaign.add_argument("--workers", type=int, default=2, metavar="N",
                          help="worker processes of the local cluster, on 127.0.0.1 (default 2)")
    campaign.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                          help="use this running Dask scheduler instead of a local cluster")
    campaign.add_argument("--resume", action="store_true", help="skip the runs already in the output's runs.csv")
    campaign.add_argument("--overwrite", action="store_true", help="start again, discarding the output's runs")
    campaign.add_argument("--no-plots", action="store_true", help="skip the plots")
    campaign.add_argument("--quiet", action="store_true", help="no progress bar")
    campaign.set_defaults(handler=_campaign)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except (ScenarioError, FileNotFoundError) as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except FMUError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_FAILED
