"""CPU time per step of one env under config variants, timed alternately in one process.

What a default change costs: each variant (``--variant NAME=FIELD=VALUE[,FIELD=VALUE]``, or the
defaults as ``default``) steps one env with random actions; the variants take turns, ``--rounds``
times, and the best CPU time per step of each is reported with its ratio to the first variant
(alternating in one process cancels most of a shared machine's drift).  ``--envs M`` times the
vector env of M copies instead of the single env (a step is then one step of all M).  Usage::

    python tools/step_cost.py --robots 10 --variant default --variant "old=n_sensed_extra=0,fusion_gate=rssi"
    python tools/step_cost.py --robots 100 --envs 16 --variant default --variant "tdma=radio_mac=tdma"
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import swarm_env  # noqa: E402


def _variant(spec: str) -> tuple[str, dict]:
    name, _, fields = spec.partition("=")
    overrides = {}
    for item in filter(None, fields.split(",")):
        field, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"--variant {spec!r}: expected NAME=FIELD=VALUE[,FIELD=VALUE]")
        overrides[field] = yaml.safe_load(value)
    return name, overrides


def _time_steps(env, steps: int, rng: np.random.Generator) -> float:
    """CPU seconds per step over ``steps`` random-action steps (resetting when an episode ends)."""
    start = time.process_time()
    for _ in range(steps):
        if not env.agents:
            env.reset(seed=int(rng.integers(1 << 30)))
        env.step({a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents})
    return (time.process_time() - start) / steps


def _time_vector_steps(env, steps: int, rng: np.random.Generator) -> float:
    """CPU seconds per step of all copies of a vector env (ended copies restart within the step)."""
    shape = (env.n_envs, env.n_robots, 2)
    start = time.process_time()
    for _ in range(steps):
        env.step(rng.uniform(-1, 1, shape).astype(np.float32))
    return (time.process_time() - start) / steps


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--variant", action="append", required=True, help="NAME=FIELD=VALUE[,...] or NAME")
    parser.add_argument("--steps", type=int, default=500, help="steps per turn")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--envs", type=int, default=0, help="time the vector env of this many copies (0: the single env)")
    args = parser.parse_args(argv)
    variants = [_variant(spec) for spec in args.variant]
    if args.envs:
        envs = {
            name: swarm_env.vector_env(args.scenario, n_envs=args.envs, n_robots=args.robots,
                                       autoreset_mode="same_step", **o)
            for name, o in variants
        }
        timer = _time_vector_steps
    else:
        envs = {name: swarm_env.parallel_env(args.scenario, n_robots=args.robots, **o) for name, o in variants}
        timer = _time_steps
    for seed, env in enumerate(envs.values()):
        env.reset(seed=seed)
    rng = np.random.default_rng(0)
    best = {name: np.inf for name in envs}
    for _ in range(args.rounds):
        for name, env in envs.items():
            best[name] = min(best[name], timer(env, args.steps, rng))
    first = next(iter(best.values()))
    for name, cost in best.items():
        print(f"{name:>12}: {1e6 * cost:8.1f} us/step  {cost / first:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
