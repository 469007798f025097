"""The parts ``sensing="fast"`` replaces, at M copies of 10 robots: us per step, exact -> fast.

Each part timed alone (CPU time, the best of 7 repeats of 20 calls), on random inputs of the
shapes one 256-copy step of ``four_nodes_10`` has (10 links per robot, the table's 6 bearings):

- the sensor noise: 256 generators drawing per copy (``draw_sensor_noise``) against one stream
  drawing per sensing block of 1,280 robots (``draw_shared_sensor_noise``);
- the wraps of the table's bearings and of the heading (``wrap_angle`` against ``wrap_angle_fast``);
- the observation's sines and cosines of 7 angles per robot, float64 against float32.

Usage: ``PYTHONPATH=. python tools/fast_sensing_parts.py [--copies 256]`` (docs/benchmarks.md,
"An opt-in sensing path").
"""

from __future__ import annotations

import argparse
import time
from typing import Callable

import numpy as np

from swarm_env.sensors import SENSE_BLOCK_ROWS, draw_sensor_noise, draw_shared_sensor_noise, wrap_angle, wrap_angle_fast

N_ROBOTS, N_LINKS, TABLE_LINKS = 10, 10, 6


def best_us(call: Callable[[], object], calls: int = 20, repeats: int = 7) -> float:
    """The best mean CPU time of ``calls`` calls over ``repeats`` repeats, us."""
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        for _ in range(calls):
            call()
        best = min(best, (time.process_time() - start) / calls)
    return best * 1e6


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=256, help="copies of 10 robots")
    args = parser.parse_args(argv)
    m = args.copies
    rows = m * N_ROBOTS
    rngs = [np.random.default_rng(seed) for seed in range(m)]
    stream = np.random.default_rng(0)
    blocks = [min(SENSE_BLOCK_ROWS, rows - start) for start in range(0, rows, SENSE_BLOCK_ROWS)]
    parts = {
        "noise draws": (lambda: draw_sensor_noise(rngs, N_ROBOTS, N_LINKS),
                        lambda: [draw_shared_sensor_noise(stream, size, N_LINKS) for size in blocks]),
    }
    angles = np.random.default_rng(1).uniform(-7.0, 7.0, (rows, TABLE_LINKS + 1))
    bearings, heading = angles[:, :TABLE_LINKS].copy(), angles[:, TABLE_LINKS].copy()
    parts["wraps"] = (lambda: (wrap_angle(bearings), wrap_angle(heading)),
                      lambda: (wrap_angle_fast(bearings), wrap_angle_fast(heading)))
    wrapped = wrap_angle(angles)
    parts["observation sin + cos"] = (lambda: (np.sin(wrapped), np.cos(wrapped)),
                                      lambda: (np.sin(wrapped.astype(np.float32)), np.cos(wrapped.astype(np.float32))))
    for name, (exact, fast) in parts.items():
        exact_us, fast_us = best_us(exact), best_us(fast)
        print(f"{name:24s} exact {exact_us:8.0f} us per step, fast {fast_us:6.0f} ({exact_us / fast_us:.1f}x)")


if __name__ == "__main__":
    main()
