"""Train your own activation scheduler in seconds (tiny settings; docs/schedules.md).

A scheduler chooses which nodes are active, every decision period, from per-node features of
what the robots sense and the channel delivers (``training.scheduler.FEATURES``); the robots run
the paper's potential-field controller.  This script

1. writes a hand-made scheduler (a plain function: features -> active nodes),
2. trains the linear Thompson-sampling bandit on a few saturated-channel episodes,
3. compares both with the alternating timer on the same seeds.

Run: ``PYTHONPATH=. python examples/train_scheduler.py`` (``--steps 600 --train-episodes 32`` for
the real thing: experiments/schedules_learned.py does it with the declared seeds).
"""

from __future__ import annotations

import argparse

import numpy as np

from experiments.configs import build_config
from experiments.policies import run_episodes
from training.scheduler import FEATURES, SchedulerSettings, run_scheduled_episodes, top_nodes, train_bandit


def saturated_config(steps: int):
    """four_nodes_10 on slotted ALOHA with 3 slots per step (v2's saturated cell), inactive robots at 2.5 Hz."""
    return build_config("four_nodes_10", [("radio_mac", "aloha"), ("radio_slots_per_step", 3), ("activation", "alternating"),
                                          ("radio_inactive_tx_hz", 2.5), ("max_cycles", steps)])


def worst_node_first(features: np.ndarray) -> np.ndarray:
    """A hand-made scheduler: activate the node whose robots sense the largest slot error."""
    return top_nodes(features[:, :, FEATURES.index("node_error_m")], n_active=1)


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100, help="episode length, steps of 0.1 s")
    parser.add_argument("--train-episodes", type=int, default=4)
    args = parser.parse_args(argv)
    config = saturated_config(args.steps)
    settings = SchedulerSettings(decision_period_s=1.0)
    training_seeds = range(1100, 1100 + args.train_episodes)  # the tuning range: never test seeds
    scheduler, curve = train_bandit(config, settings, training_seeds, batch=min(4, args.train_episodes), seed=0)
    print("mean decision reward per batch (m of deviation):", np.round(curve, 4).tolist())
    print("learned weights:", {name: round(float(w), 4) for name, w in zip(FEATURES, scheduler.bandit.mean)})
    seeds = [2000, 2001]  # the model-selection range
    final = {}
    for name, choose in (("worst node first", worst_node_first), ("learned", scheduler.choose)):
        run = run_scheduled_episodes(config, seeds, choose, decision_period_s=settings.decision_period_s)
        final[name] = float(np.mean([s.deviation_m for s in run.summaries]))
    final["alternating timer"] = float(np.mean([r.summary.deviation_m for r in run_episodes(config, "potential-field", seeds)]))
    for name, deviation in final.items():
        print(f"{name:>18}: final deviation {deviation * 100:.1f} cm after {args.steps * 0.1:g} s")
    return final


if __name__ == "__main__":
    main()
