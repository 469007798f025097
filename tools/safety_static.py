"""Wall and obstacle contacts with the CBF filter, with and without the static IR rays (issue 31).

For each policy it runs three variants on the same seeds: unfiltered, ``+cbf`` on the neighbour
readings only (the default layout), and ``+cbf`` with ``ir_static_rays`` rays (the filter then
also keeps ``cbf_static_safe_distance_m`` from the sensed wall and obstacle points).  It counts
per episode the robot-wall/obstacle contacts (``SwarmVectorEnv.static_contacts``, the physics
engine's static contacts begun), the robot-robot contacts (``team_collisions``) and the final
deviation.  Episodes run as copies of one vector env (copy k on seed ``seed + k``, as one env
reset with that seed)::

    PYTHONPATH=$PWD python tools/safety_static.py --scenario four_nodes_10 --scenario obstacles \\
        --episodes 100 --seed 10600 --rays 8 --json static.json
    PYTHONPATH=$PWD python tools/safety_static.py --table a.json b.json   # one table of several runs

``obstacles`` is ``four_nodes_10`` with :data:`OBSTACLES` (two circles beside the formation and
two rotated boxes at its lower left and upper right, every slot at least 0.2 m from their surfaces).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import swarm_env
from baselines import make_controller
from swarm_env.safety import safe

OBSTACLES = (
    {"kind": "circle", "center_xy_m": (0.7, 1.0), "radius_m": 0.15},
    {"kind": "circle", "center_xy_m": (2.5, 1.0), "radius_m": 0.15},
    {"kind": "box", "center_xy_m": (0.75, 0.45), "size_xy_m": (0.5, 0.12), "angle_rad": 0.4},
    {"kind": "box", "center_xy_m": (2.3, 1.55), "size_xy_m": (0.5, 0.12), "angle_rad": 0.4},
)
"""The obstacles of the ``obstacles`` scenario (arena 3.2 x 2 m; the formation spans x 1.15-2.05, y 0.74-1.52)."""


def _config(scenario: str, rays: int, overrides: dict) -> swarm_env.SwarmConfig:
    if scenario == "obstacles":
        return swarm_env.make_config("four_nodes_10", obstacles=OBSTACLES, ir_static_rays=rays, **overrides)
    return swarm_env.make_config(scenario, ir_static_rays=rays, **overrides)


def run_variant(config: swarm_env.SwarmConfig, policy: str, filtered: bool, seeds: list[int], copies: int) -> dict:
    """Per-episode static contacts, robot contacts and final deviation of ``policy`` on ``seeds``."""
    static, robot, deviation = [], [], []
    for start in range(0, len(seeds), copies):
        batch = seeds[start:start + copies]
        env = swarm_env.vector_env(config=config, n_envs=len(batch))
        controller = make_controller(policy, env.obs_layout, env.config)
        if filtered:
            controller = safe(controller, env.obs_layout, env.config)
        obs, _ = env.reset(seed=batch)
        controller.reset(len(batch) * env.n_robots, seed=batch[0])
        static_sum = np.zeros(len(batch), dtype=np.int64)
        robot_sum = np.zeros(len(batch), dtype=np.int64)
        while True:
            actions = controller.act(obs.reshape(-1, obs.shape[-1])).reshape(len(batch), env.n_robots, 2)
            obs, _, terminated, truncated, info = env.step(actions)
            static_sum += env.static_contacts.sum(axis=1)
            robot_sum += info["team_collisions"]
            if (terminated | truncated).all():
                break
        static.extend(static_sum.tolist())
        robot.extend(robot_sum.tolist())
        deviation.extend(np.asarray(info["team_deviation_m"], dtype=float).tolist())
        env.close()
    return {"static_contacts": static, "robot_contacts": robot, "deviation_m": deviation}


def _mean_ci(values: list[float]) -> tuple[float, float, float]:
    x = np.asarray(values, dtype=float)
    half = 1.96 * x.std(ddof=1) / math.sqrt(x.size) if x.size > 1 else float("nan")
    return float(x.mean()), float(x.mean() - half), float(x.mean() + half)


def table(results: dict) -> str:
    lines = [
        "| scenario | policy | filter | static contacts / episode | episodes with a static contact | robot contacts / episode | final deviation (m) |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, r in results.items():
        scenario, policy, variant = key.split("|")
        s, rc, d = _mean_ci(r["static_contacts"]), _mean_ci(r["robot_contacts"]), _mean_ci(r["deviation_m"])
        hit = sum(1 for v in r["static_contacts"] if v > 0)
        lines.append(f"| `{scenario}` | `{policy}` | {variant} | {s[0]:.2f} [{s[1]:.2f}, {s[2]:.2f}] | {hit}/{len(r['static_contacts'])} | "
                     f"{rc[0]:.2f} [{rc[1]:.2f}, {rc[2]:.2f}] | {d[0]:.3f} [{d[1]:.3f}, {d[2]:.3f}] |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", action="append", help="four_nodes_10 (default), obstacles, or any preset")
    parser.add_argument("--policy", action="append", help="controller names (default: potential-field, random)")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seed", type=int, default=10600)
    parser.add_argument("--rays", type=int, default=8, help="ir_static_rays of the third variant")
    parser.add_argument("--copies", type=int, default=20, help="episodes run at once as copies of one vector env")
    parser.add_argument("--no-unfiltered", action="store_true", help="skip the unfiltered variant")
    parser.add_argument("--json", type=Path)
    parser.add_argument("--table", type=Path, nargs="+", help="only print the table of these --json outputs (episodes of equal keys joined)")
    args = parser.parse_args(argv)
    if args.table:
        joined: dict[str, dict] = {}
        for path in args.table:
            for key, r in json.loads(path.read_text())["results"].items():
                into = joined.setdefault(key, {name: [] for name in r})
                for name, values in r.items():
                    into[name].extend(values)
        print(table(joined))
        return 0
    seeds = list(range(args.seed, args.seed + args.episodes))
    results: dict[str, dict] = {}
    for scenario in args.scenario or ["four_nodes_10"]:
        for policy in args.policy or ["potential-field", "random"]:
            variants = [] if args.no_unfiltered else [("none", 0, False)]
            variants += [("cbf, neighbours only", 0, True), (f"cbf + {args.rays} static rays", args.rays, True)]
            for label, rays, filtered in variants:
                began = time.perf_counter()
                results[f"{scenario}|{policy}|{label}"] = run_variant(_config(scenario, rays, {}), policy, filtered, seeds, args.copies)
                print(f"{scenario} {policy} {label}: {time.perf_counter() - began:.0f} s", file=sys.stderr, flush=True)
                if args.json:
                    args.json.write_text(json.dumps({"seeds": [seeds[0], seeds[-1]], "results": results}, indent=1))
    print(table(results))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
