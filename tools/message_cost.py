"""CPU time per vector-env step with messages (message_dim = 4) over the same channel without them.

Alternates rounds of D = 0 and D = 4 in one process (same seeds, same motion actions), so machine
load hits both alike; prints the ratio of the medians per (channel, copies).

    PYTHONPATH=. python tools/message_cost.py --rounds 7 --steps 100
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import swarm_env


def _round(venv, actions: np.ndarray) -> float:
    """CPU seconds per step over one episode start and len(actions) steps."""
    venv.reset(seed=0)
    start = time.process_time()
    for step_actions in actions:
        venv.step(step_actions)
    return (time.process_time() - start) / len(actions)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--copies", default="1,16")
    args = parser.parse_args()
    for mac in ("ideal", "aloha"):
        for m in (int(c) for c in args.copies.split(",")):
            envs = {d: swarm_env.vector_env(n_envs=m, scenario=args.scenario, radio_mac=mac, message_dim=d,
                                            max_cycles=args.steps + 1) for d in (0, 4)}
            n = envs[0].n_robots
            rng = np.random.default_rng(0)
            actions = rng.uniform(-1, 1, (args.steps, m, n, 6))
            times = {0: [], 4: []}
            for _ in range(args.rounds):
                times[0].append(_round(envs[0], actions[..., :2]))
                times[4].append(_round(envs[4], actions))
            med = {d: statistics.median(t) for d, t in times.items()}
            print(f"{mac:5s} M={m:3d}: D=0 {med[0] * 1e3:.3f} ms/step, D=4 {med[4] * 1e3:.3f} ms/step, "
                  f"ratio {med[4] / med[0]:.3f}")


if __name__ == "__main__":
    main()
