"""What per-type policies cost: BenchMARL MAPPO with one shared policy against one policy per
robot type (``swarm-train --group-by type``), on the swarm of tools/robot_types_figure.py
(``four_nodes_10`` with ``hetero_10``'s three types in its slots) with reward v2, the packaged
hyperparameters (32 copies, batches of 6,400 frames), alternating shared / per type for
``--rounds`` rounds of ``--timesteps`` robot-steps each.

    PYTHONPATH=$PWD nice -n 10 python tools/hetero_train_cost.py --out /tmp/hetero_cost --rounds 2

Prints, per run, the learning wall without evaluations (``timing.yml``: ``learn_wall_s -
eval_time_s``), robot-steps per second, and per round the per-type / shared time ratio (the
runs of a round are made one after the other: on a shared machine read the ratios).  The
machine-hour estimate of experiments/grids/hetero_v1.yml comes from this.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from robot_types_figure import NODE_TYPES, TYPES  # noqa: E402

import swarm_env  # noqa: E402


def _set_arguments() -> list[str]:
    nodes = swarm_env.make_config("four_nodes_10").to_dict()["formation"]["nodes"]
    for node, robot_types in zip(nodes, NODE_TYPES):
        node["robot_types"] = robot_types
    return ["--set", f"types={json.dumps(TYPES)}", "--set", f"formation={json.dumps({'nodes': nodes})}",
            "--set", "reward_preset=v2"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="folder of the run folders (replaced runs)")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--timesteps", type=int, default=128_000, help="robot-steps per run (2 batches of 64,000)")
    args = parser.parse_args(argv)
    walls: dict[tuple[int, str], float] = {}
    for round_ in range(args.rounds):
        for group_by in ("all", "type"):
            run = args.out / f"round{round_}_{group_by}"
            subprocess.run([sys.executable, "-m", "training.train", "--backend", "benchmarl", "--algo", "mappo",
                            "--scenario", "four_nodes_10", *_set_arguments(), "--group-by", group_by,
                            "--timesteps", str(args.timesteps), "--seed", "0", "--out", str(run), "--overwrite",
                            "--hp", "eval.freq_timesteps=100000000", "--hp", "eval.episodes=1", "--no-progress",
                            "--no-tb"], check=True, stdout=subprocess.DEVNULL)
            timing = yaml.safe_load((run / "timing.yml").read_text())
            wall = timing["learn_wall_s"] - timing["eval_time_s"]
            walls[round_, group_by] = wall
            print(f"round {round_} group_by {group_by}: {wall:.1f} s, {timing['agent_steps'] / wall:.0f} robot-steps/s",
                  flush=True)
        print(f"round {round_}: per-type / shared time {walls[round_, 'type'] / walls[round_, 'all']:.2f}x", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
