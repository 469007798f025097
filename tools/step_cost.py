"""CPU time per step of one env under config variants, timed alternately in one process.

What a default change costs: each variant (``--variant NAME=FIELD=VALUE[,FIELD=VALUE]``, or the
defaults as ``default``) steps one env with random actions; the variants take turns, ``--rounds``
times.  The variants share the reset seed and the sequence of random actions, so where a variant
leaves the motion alone (a radio channel, say) every env walks the same trajectory and the ratio
is the variant's own cost, not a difference between swarms that happened to crowd differently.
Reported per variant: the best CPU time per step, and the median (with the quartiles) over the
rounds of its ratio to the first variant's turn in the same round; short alternating turns in
one process cancel most of a shared machine's drift, so the median of paired ratios is the
figure to read.  ``--envs M`` times the vector env of M copies instead of the single env (a step
is then one step of all M).  Usage::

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
    for env in envs.values():
        env.reset(seed=0)
    rngs = {name: np.random.default_rng(0) for name in envs}  # the same actions for every variant
    costs = np.array([[timer(env, args.steps, rngs[name]) for name, env in envs.items()] for _ in range(args.rounds)])
    ratios = costs / costs[:, :1]
    for column, name in enumerate(envs):
        low, median, high = np.percentile(ratios[:, column], [25, 50, 75])
        print(f"{name:>12}: best {1e6 * costs[:, column].min():8.1f} us/step  "
              f"ratio median {median:.3f}x [quartiles {low:.3f}, {high:.3f}]")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
