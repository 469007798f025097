"""Why the CBF-filtered swarm does not settle (issue 31): slot spacing and deadlocks.

Two measurements:

1. ``--slots``: for every scenario preset, the smallest centre-to-centre distance between any two
   formation slots (at the beacons' start positions), beside the filter's safe distance: a slot
   pair closer than the safe distance makes the formation itself infeasible for the filter.
2. A rollout (copies of one vector env, copy k on seed ``seed + k``, as swarm-eval's episodes)
   of a policy with and without the filter, logging per robot and step whether it *stalls*: the
   policy commands a forward speed of at least ``--moving`` (fraction of the limit) but the
   filtered forward speed is below ``--still``, while the robot is still farther than 0.05 m
   from its slot.  Prints the stall fraction, how many robots end unsettled and how many of
   those are stalled at the end, and their true distance to the nearest robot::

    PYTHONPATH=$PWD python tools/safety_diagnose.py --slots
    PYTHONPATH=$PWD python tools/safety_diagnose.py --policy potential-field@tuned --episodes 20 --seed 1000 --set noise=false
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

import swarm_env
from experiments.configs import parse_assignments
from experiments.policies import make_policy
from swarm_env.safety import cbf_filter


def slot_spacing(scenario: str) -> float:
    """The smallest centre distance between two slots of ``scenario`` at its start, m."""
    env = swarm_env.vector_env(config=swarm_env.make_config(scenario), n_envs=1)
    env.reset(seed=0)
    slots = env.slots_m[0]
    env.close()
    gaps = np.linalg.norm(slots[:, None] - slots[None], axis=-1)
    return float(gaps[~np.eye(len(slots), dtype=bool)].min())


def rollout(config: swarm_env.SwarmConfig, policy: str, filtered: bool, seeds: list[int], moving: float, still: float,
            settle_m: float = 0.05) -> dict:
    """Stall statistics of ``policy`` (filtered or not) over ``seeds``, one batch of copies."""
    env = swarm_env.vector_env(config=config, n_envs=len(seeds))
    nominal = make_policy(policy, env)
    obs, _ = env.reset(seed=seeds)
    nominal.reset(len(seeds) * env.n_robots, seed=seeds[0])
    params = env.config.safety
    stall_steps = away_steps = relaxed_steps = 0
    stalled = np.zeros(len(seeds) * env.n_robots, bool)
    contacts = np.zeros(len(seeds), np.int64)
    while True:
        flat = obs.reshape(-1, obs.shape[-1])
        commanded = np.clip(np.asarray(nominal.act(flat), dtype=np.float64).reshape(-1, 2), -1.0, 1.0)
        actions = commanded
        away = env.slot_distance_m.reshape(-1) > settle_m
        if filtered:
            result = cbf_filter(env.obs_layout, flat, commanded, params, env.config.robot, env.config.sensors)
            actions = result.actions
            relaxed_steps += int(result.relaxed.sum())
            # the policy wants to drive (|forward| >= moving), the filter leaves it standing (< still)
            stalled = (np.abs(commanded[:, 0]) >= moving) & (np.abs(actions[:, 0]) < still) & away
        stall_steps += int(stalled.sum())
        away_steps += int(away.sum())
        obs, _, terminated, truncated, info = env.step(np.asarray(actions, np.float32).reshape(len(seeds), env.n_robots, 2))
        contacts += info["team_collisions"]
        if (terminated | truncated).all():
            break
    final_away = env.slot_distance_m > settle_m
    positions = env.positions_m
    gaps = np.linalg.norm(positions[:, :, None] - positions[:, None], axis=-1)
    gaps[:, np.arange(env.n_robots), np.arange(env.n_robots)] = np.inf
    nearest = gaps.min(axis=2)
    deviation = np.asarray(info["team_deviation_m"], dtype=float)
    slot_distance = env.slot_distance_m
    env.close()
    stalled_end = stalled.reshape(final_away.shape)
    # who blocks a robot stalled at the end: its nearest robot parked in its slot, or itself stalled (a mutual deadlock)
    nearest_index = gaps.argmin(axis=2)
    blocker_parked = np.take_along_axis(~final_away, nearest_index, axis=1)
    blocker_stalled = np.take_along_axis(stalled_end, nearest_index, axis=1)
    stuck = final_away & stalled_end
    return {
        "episodes": len(seeds),
        "contacts_per_episode": float(contacts.mean()),
        "deviation_m": float(deviation.mean()),
        "episodes_final_deviation_below_settle": int((deviation < settle_m).sum()),
        "stalled_fraction_of_away_robot_steps": stall_steps / max(away_steps, 1),
        "away_robot_steps": away_steps,
        "relaxed_robot_steps": relaxed_steps,
        "robots_unsettled_at_end": int(final_away.sum()),
        "of_those_stalled_at_end": int((final_away & stalled_end).sum()),
        "stalled_at_end_nearest_is_parked": int((stuck & blocker_parked).sum()),
        "stalled_at_end_nearest_is_stalled": int((stuck & blocker_stalled).sum()),
        "unsettled_nearest_robot_m_median": float(np.median(nearest[final_away])) if final_away.any() else None,
        "unsettled_slot_distance_m_median": float(np.median(slot_distance[final_away])) if final_away.any() else None,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--slots", action="store_true", help="print the slot spacing of every scenario and stop")
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--policy", default="potential-field@tuned")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--set", action="append", default=[], help="config override FIELD=VALUE (as swarm-eval's --set)")
    parser.add_argument("--moving", type=float, default=0.3, help="a commanded |forward| at least this (fraction of the limit) counts as wanting to drive")
    parser.add_argument("--still", type=float, default=0.05, help="a filtered |forward| below this (fraction of the limit) counts as standing")
    parser.add_argument("--no-unfiltered", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    if args.slots:
        safe_distance = swarm_env.make_config().safety.cbf_safe_distance_m
        for name in swarm_env.SCENARIOS:
            print(f"{name}: smallest slot spacing {slot_spacing(name):.3f} m (safe distance {safe_distance} m)")
        return 0
    config = swarm_env.make_config(args.scenario, **dict(parse_assignments(",".join(args.set))))
    seeds = list(range(args.seed, args.seed + args.episodes))
    out = {}
    for filtered in ([True] if args.no_unfiltered else [False, True]):
        out["filtered" if filtered else "unfiltered"] = rollout(config, args.policy, filtered, seeds, args.moving, args.still)
        print(json.dumps(out, indent=1), file=sys.stderr, flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
