"""``swarm-eval study``'s command line: ``train``, ``run``, ``report`` and ``ship`` (usage and the study's
pipeline: docs/training.md, "The study's pipeline")."""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from ..outputs import (
    add_report_arguments,
    check_report_arguments,
    clear_outputs,
    interruptible,
    publish,
    with_provenance,
)
from .communication_report import (
    communication_figures,
    declares_comparisons,
    format_communication_markdown,
    load_plan,
    make_communication_report,
    tier_status,
)
from .render import figures, format_markdown
from .report import complete_runs, make_report
from .ship import ship_run
from .runner import SNAPSHOT_EVERY_S, run_study
from .spec import DEFAULT_STUDY, ablation_study, load_study
from .train import PROG, train_runs

__all__ = ["main", "register"]

HELP = "learned policies against the paper's controller, as a declared study: train, report, ship"
"""The one line ``swarm-eval -h`` shows for this command."""


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description="Learned control against the paper's controller, as a "
                                     "declared study (experiments/grids/study.yml): train its runs, report once on the "
                                     "test seeds, ship the chosen run.")
    parser.add_argument("--study", type=Path, default=DEFAULT_STUDY, help="the study YAML (default: the declared one)")
    sub = parser.add_subparsers(dest="command", required=True)
    tr = sub.add_parser("train", help="train every missing run of the study")
    tr.add_argument("--runs", type=Path, required=True, help="folder of the run folders (TRACK/METHOD/seed_S)")
    tr.add_argument("--only", action="append", default=[], metavar="METHOD", help="only this method (repeatable)")
    tr.add_argument("--track", action="append", default=[], metavar="TRACK", help="only this track (repeatable)")
    tr.add_argument("--python", default=sys.executable, help="interpreter that runs swarm-train (default: this one)")
    tr.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    rn = sub.add_parser("run", help="train the study's unfinished runs one by one, each finished run's records "
                        "written into the study folder atomically (and committed with --commit); resumable across sessions")
    rn.add_argument("--spec", type=Path, default=None, help="the study YAML (default: --study)")
    rn.add_argument("--runs", type=Path, required=True, help="the study folder (TRACK/METHOD/seed_S; runs train in RUNS/.work)")
    rn.add_argument("--only", action="append", default=[], metavar="METHOD", help="only this method (repeatable)")
    rn.add_argument("--track", action="append", default=[], metavar="TRACK", help="only this track (repeatable)")
    rn.add_argument("--ablation", action="store_true", help="run the study's declared ablation (its factorial cells) "
                    "instead of its methods")
    rn.add_argument("--commit", action="store_true", help="git add + git commit each finished run's folder, one "
                    "commit per run naming it")
    rn.add_argument("--max-hours", type=float, default=None, metavar="H", help="stop between runs once H hours have "
                    "passed, or when the next run would not fit in what is left (its method's longest run so far)")
    rn.add_argument("--carry-over", action="store_true", help="with --max-hours: start a run whenever time is left; "
                    "when the hours are up, interrupt it and keep (with --commit: commit) its checkpoint in "
                    "RUNS/_unfinished, so the next session, on any machine, resumes it")
    rn.add_argument("--snapshot-every", type=float, default=SNAPSHOT_EVERY_S, metavar="SECONDS", help="with "
                    "--carry-over: also keep (with --commit: commit) the training run's resumable state in RUNS/_unfinished "
                    f"every SECONDS while it trains, so a machine lost mid-session loses little (default {SNAPSHOT_EVERY_S:g}; 0: never)")
    rn.add_argument("--python", default=sys.executable, help="interpreter that runs swarm-train (default: this one)")
    rn.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    rn.add_argument("--no-progress", action="store_true", help="no progress bars")
    rp = sub.add_parser("report", help="choose on the selection seeds, then test every run once (a study file with a "
                        "comparisons section, the communication study: its declared tests over the tiers run)")
    rp.add_argument("--runs", type=Path, required=True, help="folder of the run folders (TRACK/METHOD/seed_S)")
    rp.add_argument("--frontier", type=Path, help="the JSON of swarm-eval frontier (places the methods against it)")
    add_report_arguments(rp, figures="the learning curves and frontier figures", cache="each job's episode numbers")
    sh = sub.add_parser("ship", help="copy the report's shipped run folder (without BenchMARL's checkpoint folder)")
    sh.add_argument("--report", type=Path, required=True, help="the JSON of swarm-eval study report")
    sh.add_argument("--to", type=Path, required=True, help="where the run folder goes (e.g. runs/shipped)")
    sh.add_argument("--overwrite", action="store_true", help="replace a non-empty --to")
    return parser


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval study``; returns the exit status."""
    argv = list(sys.argv[2:] if argv is None else argv)
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "ship":
            rep = json.loads(args.report.read_text())
            print(f"{PROG}: shipped {rep['shipped_run']} to {ship_run(rep, args.to, args.overwrite)}")
            return 0
        study = load_study(args.spec if getattr(args, "spec", None) is not None else args.study)
        if args.command == "run":
            if args.max_hours is not None and args.max_hours <= 0:
                raise ValueError(f"--max-hours {args.max_hours:g}: must be > 0 (hours)")
            if args.carry_over and args.max_hours is None:
                raise ValueError("--carry-over needs --max-hours H (the hours after which the running run is carried over)")
            if args.ablation:
                study = ablation_study(study)
            for name in args.only:
                study.method(name)
            for name in args.track:
                study.track(name)
            return run_study(study, args.runs, only=args.only, tracks=args.track, python=args.python,
                             commit=args.commit, max_hours=args.max_hours, carry_over=args.carry_over,
                             snapshot_every_s=args.snapshot_every, dry_run=args.dry_run,
                             progress=not args.no_progress)
        if args.command == "train":
            for name in args.only:
                study.method(name)
            for name in args.track:
                study.track(name)
            return train_runs(study, args.runs, args.only, args.track, args.python, args.dry_run)
        check_report_arguments(args)
        frontier = json.loads(args.frontier.read_text()) if args.frontier is not None else None
        communication = declares_comparisons(study)  # the communication study: its declared tests, tier by tier
        if communication:
            if frontier is not None:
                raise ValueError("--frontier: the communication study's report places no method against a frontier")
            tiers = tier_status(study, load_plan(study), args.runs)
            if not any(status["run"] for status in tiers.values()):
                first = next(iter(tiers))
                raise ValueError(f"runs not complete (run `{PROG} run` first): no tier has run; tier {first} misses "
                                 f"{', '.join(tiers[first]['missing'])}")
        else:
            complete_runs(study, args.runs)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    clear_outputs(args.json, args.markdown)
    if communication:
        rep = with_provenance(lambda: make_communication_report(study, args.runs, args.cache, args.workers, not args.no_progress))
        rep["command"] = shlex.join(["swarm-eval", "study", *argv])
        publish(format_communication_markdown(rep), rep, args.json, args.markdown,
                (lambda: communication_figures(rep, args.figures)) if args.figures else None)
        return 0
    rep = with_provenance(lambda: make_report(study, args.runs, args.cache, args.workers, not args.no_progress, frontier))
    rep["command"] = shlex.join(["swarm-eval", "study", *argv])
    publish(format_markdown(rep), rep, args.json, args.markdown,
            (lambda: figures(rep, args.figures, frontier)) if args.figures else None)
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``study`` to ``swarm-eval``'s commands (:func:`experiments.commands.add_command`)."""
    from ..commands import add_command

    add_command(subparsers, "study", main, HELP)
