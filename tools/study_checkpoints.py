"""Does the study's conclusion hinge on its checkpoint rule?  Each run's checkpoint with the
lowest deviation, against the controller, on the selection seeds.

Usage::

    python tools/study_checkpoints.py --runs RUNS [--study experiments/grids/study.yml]

The study keeps, per run, the checkpoint that ``training/selection.py``'s rule picks (safety
first, then distance, then deviation); for the from-scratch methods that is an early one that
hardly forms the formation.  This reads every run's ``evaluations.yml`` (each checkpoint scored
on the selection seeds, with the reference controller's budget on the same seeds) and takes, per
run, the checkpoint most favourable to deviation instead.  It prints, per track and method, the
range over the training seeds of that checkpoint's ratios to the controller.  Selection seeds
only: nothing here touches the test set.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from experiments.study import DEFAULT_STUDY, METRICS, SCORED, complete_runs, load_study, ratio, read_evaluations
from training.selection import DISTANCE_BUDGET_FACTOR


def controller_means(budget: dict) -> dict[str, float]:
    """The reference controller's means on the run's selection seeds, from the run's budget (which
    holds DISTANCE_BUDGET_FACTOR x its distance)."""
    means = {m.key: float(budget[m.name]) for m in SCORED}  # rows name a metric by its registry name
    means["distance_m"] /= DISTANCE_BUDGET_FACTOR
    return means


def lowest_deviation_ratios(evaluations: dict) -> tuple[int, dict[str, float | None]]:
    """The robot-steps and the ratios to the controller of the checkpoint with the lowest deviation."""
    reference = controller_means(evaluations["budget"])
    row = min(evaluations["evaluations"], key=lambda r: r["deviation_m"])
    return row["timesteps"], {m.key: ratio(float(row[m.name]), reference[m.key]) for m in SCORED}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, required=True, help="the study's run folders (as for swarm-eval study)")
    parser.add_argument("--study", type=Path, default=DEFAULT_STUDY, help="the study file (default: the declared one)")
    args = parser.parse_args(argv)
    study = load_study(args.study)
    try:
        folders = complete_runs(study, args.runs)
    except ValueError as exc:
        parser.error(str(exc))
    print("| track | method | checkpoint (robot-steps) | " + " | ".join(METRICS) + " |")
    print("|---|---|---|" + "---|" * len(METRICS))
    for track, by_method in folders.items():
        for method, by_seed in by_method.items():
            picked = [lowest_deviation_ratios(read_evaluations(folder)) for folder in by_seed.values()]
            steps = [at for at, _ in picked]
            cells = []
            for metric in METRICS:
                values = [row[metric] for _, row in picked]
                cells.append("n/a" if None in values else f"{np.min(values):.2f}-{np.max(values):.2f}")
            print(f"| {track} | {method} | {min(steps):,}-{max(steps):,} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
