"""Throughput and memory of one large swarm: env-steps/s and resident memory of one parallel env.

Each (robots, channel) row runs in a fresh Python process, so that its peak memory is its own::

    python tools/large_swarms.py --robots 1000 10000 --seconds 10

The env is ``swarm_env.parallel_env("four_nodes_10", n_robots=N)`` (scaled as ``scenario_config``
scales it), stepped with random actions drawn beforehand (a pool of 4 action dicts) after 3
warm-up steps; ``aloha`` is ``radio_mac="aloha", radio_slots_per_step=10``.  Reported per row:
the seconds to build and reset, env-steps/s, and the process's VmRSS after stepping and its peak
(``ru_maxrss``), MB.  Run with ``PYTHONPATH`` pointing at another checkout to time that one.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time

CHANNELS = {"ideal": {}, "aloha": {"radio_mac": "aloha", "radio_slots_per_step": 10}}


def _vm_rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def measure(n_robots: int, channel: str, seconds: float) -> dict:
    """One row, in this process."""
    import numpy as np

    import swarm_env

    start = time.perf_counter()
    env = swarm_env.parallel_env("four_nodes_10", n_robots=n_robots, **CHANNELS[channel])
    env.reset(seed=0)
    build_s = time.perf_counter() - start
    rng = np.random.default_rng(0)
    space = env.action_space(env.agents[0])
    pool = [{a: rng.uniform(space.low, space.high).astype(space.dtype) for a in env.agents} for _ in range(4)]
    for k in range(3):
        env.step(pool[k % 4])
    steps, start = 0, time.perf_counter()
    while steps < 5 or time.perf_counter() - start < seconds:
        if not env.agents:
            env.reset()
        env.step(pool[steps % 4])
        steps += 1
    rate = steps / (time.perf_counter() - start)
    return {
        "robots": n_robots, "channel": channel, "build_reset_s": round(build_s, 2), "env_steps_per_s": round(rate, 2),
        "vm_rss_mb": round(_vm_rss_mb()), "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--channels", nargs="+", choices=sorted(CHANNELS), default=["ideal", "aloha"])
    parser.add_argument("--seconds", type=float, default=10.0, help="stepping time per row")
    parser.add_argument("--row", nargs=2, metavar=("ROBOTS", "CHANNEL"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.row:
        print(json.dumps(measure(int(args.row[0]), args.row[1], args.seconds)))
        return
    print("| robots | channel | build + reset, s | env-steps/s | VmRSS, MB | peak RSS, MB |")
    print("|---|---|---|---|---|---|")
    for n in args.robots:
        for channel in args.channels:
            out = subprocess.run(
                [sys.executable, __file__, "--row", str(n), channel, "--seconds", str(args.seconds)],
                check=True, capture_output=True, text=True,
            ).stdout
            row = json.loads(out.strip().splitlines()[-1])
            print(f"| {n:,} | {channel} | {row['build_reset_s']} | {row['env_steps_per_s']} | {row['vm_rss_mb']} | "
                  f"{row['peak_rss_mb']} |", flush=True)


if __name__ == "__main__":
    main()
