"""CPU time per vector-env step with messages (message_dim = 4) over the same channel without them.

Alternates blocks of steps of D = 0 and D = 4 in one process (same seeds, same motion actions, one
long episode each), so machine load hits both alike; prints the ratio of the medians and the
median of the paired block ratios per (channel, copies).

    PYTHONPATH=. python tools/message_cost.py --rounds 40 --steps 25
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import swarm_env


def _block(venv, actions: np.ndarray) -> float:
    """CPU seconds per step over len(actions) steps of a running episode."""
    start = time.process_time()
    for step_actions in actions:
        venv.step(step_actions)
    return (time.process_time() - start) / len(actions)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=40, help="alternating blocks per message_dim")
    parser.add_argument("--steps", type=int, default=25, help="steps per block")
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--copies", default="1,16")
    args = parser.parse_args()
    for mac in ("ideal", "aloha"):
        for m in (int(c) for c in args.copies.split(",")):
            steps = args.rounds * args.steps
            envs = {d: swarm_env.vector_env(n_envs=m, scenario=args.scenario, radio_mac=mac, message_dim=d,
                                            max_cycles=steps + 1) for d in (0, 4)}
            n = envs[0].n_robots
            actions = np.random.default_rng(0).uniform(-1, 1, (args.rounds, args.steps, m, n, 6))
            for venv in envs.values():
                venv.reset(seed=0)
            times: dict[int, list[float]] = {0: [], 4: []}
            for block in actions:
                times[0].append(_block(envs[0], block[..., :2]))
                times[4].append(_block(envs[4], block))
            med = {d: statistics.median(t) for d, t in times.items()}
            pair = statistics.median(b / a for a, b in zip(times[0], times[4]))
            print(f"{mac:5s} M={m:3d}: D=0 {med[0] * 1e3:.3f} ms/step, D=4 {med[4] * 1e3:.3f} ms/step, "
                  f"ratio of medians {med[4] / med[0]:.3f}, median of block ratios {pair:.3f}")


if __name__ == "__main__":
    main()
