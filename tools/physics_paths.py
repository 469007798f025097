"""Env-steps/s of the vector env on its physics paths, ``physics="exact"`` vs ``"shared"`` (and ``"shared_force"``).

For each batch size M, one env per path (random actions, ``autoreset_mode="same_step"``) takes
alternating turns of ``--steps-per-turn`` / M steps, ``--rounds`` times, timed in CPU seconds
(``process_time``): peers in the same run, so a busy machine moves both alike.  Reported per
path: env-steps/s (M x steps / median CPU time of a turn), the physics stage's share of a step
(``_simulate``, timed apart on the same envs) and pymunk's ``cpSpaceStep`` share of a step
(cProfile over one more turn).  Usage::

    python tools/physics_paths.py --envs 16 64 256 1024
    python tools/physics_paths.py --envs 256 --dynamics dynamic
    python tools/physics_paths.py --envs 64 256 1024 --paths exact shared shared_force

Ratios are printed against the first path (``--paths``, default exact and shared).
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import swarm_env  # noqa: E402
from swarm_env.vector import PHYSICS_PATHS  # noqa: E402

PATHS = ("exact", "shared")
"""The default ``--paths``."""
_SPACE_STEP = "<built-in method pymunk._chipmunk.cpSpaceStep>"


def _turn(venv, steps: int, actions: np.ndarray) -> tuple[float, float]:
    """CPU seconds of ``steps`` steps, and of their physics stages alone."""
    physics_s = 0.0
    simulate = venv._simulate

    def timed(commands):
        nonlocal physics_s
        start = time.process_time()
        simulate(commands)
        physics_s += time.process_time() - start

    venv._simulate = timed
    start = time.process_time()
    for t in range(steps):
        venv.step(actions[t % len(actions)])
    total = time.process_time() - start
    del venv._simulate
    return total, physics_s


def _space_step_share(venv, steps: int, actions: np.ndarray) -> float:
    profile = cProfile.Profile()
    profile.enable()
    for t in range(steps):
        venv.step(actions[t % len(actions)])
    profile.disable()
    stats = pstats.Stats(profile)
    return sum(row[2] for key, row in stats.stats.items() if key[2] == _SPACE_STEP) / stats.total_tt


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--envs", type=int, nargs="+", default=[16, 64, 256, 1024])
    parser.add_argument("--dynamics", default="kinematic")
    parser.add_argument("--steps-per-turn", type=int, default=1500, help="env-steps (over all copies) per turn")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--robots", type=int, default=None, help="n_robots (default: the scenario's)")
    parser.add_argument("--paths", nargs="+", default=list(PATHS), choices=list(PHYSICS_PATHS))
    args = parser.parse_args(argv)
    for m in args.envs:
        sizes = {} if args.robots is None else {"n_robots": args.robots}
        envs = {path: swarm_env.vector_env(args.scenario, n_envs=m, physics=path, dynamics=args.dynamics,
                                           autoreset_mode="same_step", **sizes) for path in args.paths}
        first = args.paths[0]
        actions = np.random.default_rng(0).uniform(-1, 1, (8, m, envs[first].n_robots, 2))
        steps = max(2, args.steps_per_turn // m)
        for venv in envs.values():
            venv.reset(seed=0)
            venv.step(actions[0])
        turns: dict[str, list[tuple[float, float]]] = {path: [] for path in args.paths}
        for _ in range(args.rounds):
            for path, venv in envs.items():
                turns[path].append(_turn(venv, steps, actions))
        line = [f"M={m:5d}"]
        rates = {}
        for path, venv in envs.items():
            total = np.array([t[0] for t in turns[path]])
            physics = np.array([t[1] for t in turns[path]])
            rates[path] = m * steps / float(np.median(total))
            share = _space_step_share(venv, steps, actions)
            line.append(f"{path} {rates[path]:8.0f} env-steps/s (physics {np.median(physics / total):.0%}, "
                        f"cpSpaceStep {share:.0%})")
        line += [f"{path}/{first} {rates[path] / rates[first]:.2f}x" for path in args.paths[1:]]
        print("  ".join(line), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
