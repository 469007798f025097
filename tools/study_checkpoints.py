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
import yaml

from experiments.study import DEFAULT_STUDY, load_study, run_folder
from training.selection import DISTANCE_BUDGET_FACTOR, EVALUATIONS_FILE

RATIOS = {  # ratio name -> (row field, budget field, budget factor)
    "deviation": ("deviation_m", "deviation_m", 1.0),
    "near-misses": ("near_miss_events", "near_miss_events", 1.0),
    "collisions": ("collisions", "collisions", 1.0),
    "distance": ("distance_travelled_m", "distance_travelled_m", DISTANCE_BUDGET_FACTOR),
}
"""Each ratio: the checkpoint's mean over the controller's; the distance budget holds
DISTANCE_BUDGET_FACTOR x the controller's distance, so it is divided back out."""


def lowest_deviation_ratios(evaluations: dict) -> tuple[int, dict[str, float]]:
    """The robot-steps and the ratios to the controller of the checkpoint with the lowest deviation."""
    budget = evaluations["budget"]
    row = min(evaluations["evaluations"], key=lambda r: r["deviation_m"])
    return row["timesteps"], {name: row[field] / (budget[ref] / factor)
                              for name, (field, ref, factor) in RATIOS.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, required=True, help="the study's run folders (as for swarm-eval study)")
    parser.add_argument("--study", type=Path, default=DEFAULT_STUDY, help="the study file (default: the declared one)")
    args = parser.parse_args(argv)
    study = load_study(args.study)
    print("| track | method | checkpoint (robot-steps) | " + " | ".join(RATIOS) + " |")
    print("|---|---|---|" + "---|" * len(RATIOS))
    for track in study.tracks:
        for method in study.methods:
            steps, ratios = [], {name: [] for name in RATIOS}
            for seed in study.train_seeds:
                path = run_folder(args.runs, track, method, seed) / EVALUATIONS_FILE
                if not path.is_file():
                    parser.error(f"{path} is missing: train the study first (swarm-eval study train)")
                at, row = lowest_deviation_ratios(yaml.safe_load(path.read_text()))
                steps.append(at)
                for name, value in row.items():
                    ratios[name].append(value)
            cells = [f"{np.min(v):.2f}-{np.max(v):.2f}" for v in ratios.values()]
            print(f"| {track.name} | {method.name} | {min(steps):,}-{max(steps):,} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
