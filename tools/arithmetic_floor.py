"""What a vector-env step of N = 10 cannot shed bit for bit with numpy, against the whole step.

Times, in alternating turns (CPU time, the best turn), one ``shared_force`` step of ``--copies``
copies and, on arrays of that step's shapes, the three parts of it that keep their cost whatever
the code around them does: the per-copy sensor noise draws (two generator calls per copy, so
that copy m draws what one env draws), the transcendental ufuncs (distances, path loss, eq. 2,
the gate's square roots, the bearings and their wraps, the observation's sines and cosines) and
the stable argsorts (proximity, the sensed table).  Usage::

    PYTHONPATH=. python tools/arithmetic_floor.py --copies 256 --turns 15
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import swarm_env

N_ROBOTS, CANDIDATES, TABLE = 10, 9, 6  # four_nodes_10: 6 listed neighbours of 9 candidates


def parts(copies: int) -> dict[str, object]:
    """The step and the three floors as callables, on arrays of the step's shapes."""
    n, k, links, kept = N_ROBOTS, CANDIDATES, CANDIDATES + 1, TABLE + 1
    rows = copies * n
    rng = np.random.default_rng(0)
    rngs = [np.random.Generator(np.random.PCG64(i)) for i in range(copies)]
    normal, uniform = np.empty((copies, 3 * n * links + n)), np.empty((copies, 3 * n * links))
    link = rng.normal(size=(rows, links)) + 1j * rng.normal(size=(rows, links))
    ranges = rng.uniform(0.05, 3.0, (rows, links))
    bearings = rng.uniform(-3.0, 3.0, (rows, kept))
    heading = rng.uniform(-3.0, 3.0, rows)
    points = rng.uniform(0.0, 3.0, (copies, n)) + 1j * rng.uniform(0.0, 2.0, (copies, n))
    distances = np.abs(points[:, :, None] - points[:, None, :]).reshape(rows, n)
    keys = ranges[:, :k].copy()

    def draws() -> None:
        for copy_rng, normal_row, uniform_row in zip(rngs, normal, uniform):
            copy_rng.standard_normal(out=normal_row)
            copy_rng.random(out=uniform_row)

    def transcendental() -> None:
        np.abs(points[:, :, None] - points[:, None, :])  # proximity
        np.abs(link)  # link lengths
        np.log10(ranges), np.exp(ranges), np.sqrt(ranges), np.sqrt(ranges)  # path loss, eq. 2, the gate
        np.arctan2(link.imag, link.real)  # bearings
        np.arctan2(np.sin(bearings), np.cos(bearings))  # their wrap
        np.arctan2(np.sin(heading), np.cos(heading))  # the magnetometer's wrap
        np.sin(bearings[:, :TABLE]), np.cos(bearings[:, :TABLE])  # the observation
        np.sin(heading), np.cos(heading), np.sin(heading), np.cos(heading)

    def sorts() -> None:
        distances.argsort(axis=1, kind="stable")
        keys.argsort(axis=1, kind="stable")

    venv = swarm_env.vector_env("four_nodes_10", n_envs=copies, physics="shared_force")
    venv.reset(seed=0)
    actions = rng.uniform(-1.0, 1.0, (8, copies, n, 2))
    count = [0]

    def step() -> None:
        if venv.ended.any():
            venv.reset(copies=np.flatnonzero(venv.ended))
        venv.step(actions[count[0] % 8])
        count[0] += 1

    return {"whole step": step, "sensor noise draws": draws, "transcendental ufuncs": transcendental,
            "stable argsorts": sorts}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, default=256, help="copies of 10 robots")
    parser.add_argument("--turns", type=int, default=15, help="alternating turns (the best is kept)")
    args = parser.parse_args(argv)
    if args.copies < 1 or args.turns < 1:
        raise SystemExit("--copies and --turns must be >= 1")
    timed = parts(args.copies)
    best: dict[str, float] = {}
    for _ in range(args.turns):
        for name, part in timed.items():
            start = time.process_time()
            part(), part()
            best[name] = min(best.get(name, float("inf")), (time.process_time() - start) / 2)
    for name, seconds in best.items():
        print(f"{name:24s} {seconds * 1e6 / args.copies:6.2f} us per copy-step")


if __name__ == "__main__":
    main()
