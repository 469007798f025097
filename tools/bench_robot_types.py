"""CPU time per step of a swarm of several robot types against the same swarm of one type, in
one process, in alternating turns (issue 35: target at most 1.1x).

Usage::

    PYTHONPATH=. python tools/bench_robot_types.py --robots 10 --steps 100 --rounds 40
    PYTHONPATH=. python tools/bench_robot_types.py --robots 1000 --steps 5 --rounds 30

Swarms (``four_nodes_10`` scaled to N, one copy, random actions drawn beforehand): ``homo`` (one
type); ``tiny`` (every node split between the base robot and a type whose every parameter differs
by one part in a million: the per-robot array paths with the same physics); ``real`` (three
types: big and slow, small and fast, the base robot).  Each turn's ``time.process_time`` is a
sample; the report is the median of the per-turn ratios to ``homo`` (the turns see the same load).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import swarm_env
from swarm_env.config import SwarmConfig

KINDS = ("homo", "tiny", "real")


def swarm_config(n_robots: int, kind: str, radio_mac: str = "ideal") -> SwarmConfig:
    """``four_nodes_10`` with ``n_robots`` robots of the ``kind`` of swarm (see the module docstring)."""
    base = swarm_env.make_config("four_nodes_10", n_robots=n_robots).with_overrides(max_cycles=10**6, radio_mac=radio_mac)
    if kind == "homo":
        return base
    if kind == "tiny":
        f = 1 + 1e-6
        r, s, rd, en = base.robot, base.sensors, base.radio, base.energy
        types = [{"name": "b", "diameter_m": r.diameter_m * f, "mass_kg": r.mass_kg * f, "max_speed_mps": r.max_speed_mps / f,
                  "max_turn_rate_radps": r.max_turn_rate_radps / f, "max_drive_force_n": r.max_drive_force_n / f,
                  "max_drive_torque_nm": r.max_drive_torque_nm * f, "ir_min_range_m": s.ir_min_range_m * f,
                  "ir_max_range_m": s.ir_max_range_m / f, "ir_noise_frac": s.ir_noise_frac * f,
                  "comm_range_m": s.comm_range_m / f, "radio_active_tx_hz": rd.radio_active_tx_hz / f,
                  "radio_inactive_tx_hz": rd.radio_inactive_tx_hz / f, "battery_capacity_j": en.battery_capacity_j * f}]
    elif kind == "real":
        types = [{"name": "b", "diameter_m": 0.14, "mass_kg": 0.5, "max_speed_mps": 0.12, "ir_max_range_m": 1.2,
                  "comm_range_m": 2.5, "radio_active_tx_hz": 5.0},
                 {"name": "s", "diameter_m": 0.09, "mass_kg": 0.2, "max_speed_mps": 0.22, "ir_max_range_m": 0.5,
                  "comm_range_m": 1.5, "ir_noise_frac": 0.05}]
    else:
        raise ValueError(f"kind = {kind!r} is invalid: one of {', '.join(KINDS)}")
    names = [t["name"] for t in types] + ["default"]
    nodes = []
    for node in base.to_dict()["formation"]["nodes"]:
        counts = [node["n_robots"] // len(names)] * len(names)
        counts[-1] += node["n_robots"] - sum(counts)
        node["robot_types"] = [[name, count] for name, count in zip(names, counts) if count]
        nodes.append(node)
    return base.with_overrides(types=types, formation={"nodes": nodes})


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--steps", type=int, default=100, help="steps per turn")
    parser.add_argument("--rounds", type=int, default=40, help="turns of each swarm")
    parser.add_argument("--radio-mac", default="ideal")
    args = parser.parse_args(argv)
    n = args.robots
    envs = {}
    for kind in KINDS:
        envs[kind] = swarm_env.SwarmVectorEnv(swarm_config(n, kind, args.radio_mac), n_envs=1)
        envs[kind].reset(seed=0)
    actions = np.random.default_rng(0).uniform(-1, 1, size=(args.steps, 1, n, 2))
    for venv in envs.values():  # warm up
        for step_actions in actions[:3]:
            venv.step(step_actions)
    times: dict[str, list[float]] = {kind: [] for kind in KINDS}
    for turn in range(args.rounds):
        for kind in KINDS if turn % 2 == 0 else KINDS[::-1]:
            start = time.process_time()
            for step_actions in actions:
                envs[kind].step(step_actions)
            times[kind].append((time.process_time() - start) / args.steps)
    homo = times["homo"]
    parts = [f"N={n} ({args.radio_mac}): homo {1e6 * statistics.median(homo):,.1f} us per step"]
    for kind in KINDS[1:]:
        ratios = [t / h for t, h in zip(times[kind], homo)]
        q1, _, q3 = statistics.quantiles(ratios, n=4)
        parts.append(f"{kind}/homo median {statistics.median(ratios):.3f} [quartiles {q1:.3f}, {q3:.3f}]")
    print("; ".join(parts) + f" over {args.rounds} turns of {args.steps} steps")


if __name__ == "__main__":
    main()
