"""Env-steps/s of the vector env in one process against the same copies in worker processes.

For each ``--copies M`` the in-process ``SwarmVectorEnv`` and the ``ProcessVectorEnv`` of
``--workers W`` processes (``swarm_env.vector_env(n_envs=M, n_workers=W)``) take turns of
``--seconds`` wall time each, ``--rounds`` times, stepping random actions with the
``same_step`` autoreset.  Wall time, not CPU time: the point is the workers' parallel CPU.
Reported per M: each side's best env-steps/s (M copy-steps per step) and the median, min and max
over the rounds of the ratio worker processes / one process within the round; alternating turns
cancel most of a shared machine's drift, so the paired ratio is the figure to read.  On a loaded
machine the workers wait for a core, so the tool also gives the CPU time per step (medians): of
the one process, and of the calling process and the busiest worker on the other side; with a free
core per worker a step takes about their sum, which bounds the speed-up a quiet machine would
show (``bound`` = one process's CPU / (caller's + busiest worker's CPU)).  Usage::

    python tools/process_speed.py --copies 16 64 256 --workers 2
    python tools/process_speed.py --copies 256 1024 --workers 2 --physics shared_force
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import swarm_env  # noqa: E402


def _cpu_s(pid: int) -> float:
    """CPU time (user + system) process ``pid`` has used, s (Linux ``/proc``; NaN elsewhere)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()
    except OSError:
        return float("nan")
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _turn(env, seconds: float, rng: np.random.Generator) -> tuple[float, float, float]:
    """Over a turn of about ``seconds``: env-steps/s (copy-steps per wall second), and per step
    the CPU time of this process and the largest of any worker's, ms."""
    shape = (env.n_envs, env.n_robots, 2)
    workers = getattr(env, "worker_pids", ())
    workers_before = [_cpu_s(pid) for pid in workers]
    steps, start, cpu_start = 0, time.perf_counter(), time.process_time()
    while (elapsed := time.perf_counter() - start) < seconds or steps < 3:
        env.step(rng.uniform(-1, 1, shape).astype(np.float32))
        steps += 1
    own_ms = (time.process_time() - cpu_start) / steps * 1e3
    worker_ms = max((_cpu_s(pid) - before for pid, before in zip(workers, workers_before)), default=0.0) / steps * 1e3
    return steps * env.n_envs / elapsed, own_ms, worker_ms


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--copies", type=int, nargs="+", default=[16, 64, 256], help="M copies per env")
    parser.add_argument("--workers", type=int, default=2, help="W worker processes")
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--robots", type=int, default=10, help="N robots per copy")
    parser.add_argument("--rounds", type=int, default=5, help="alternating turns of each side")
    parser.add_argument("--seconds", type=float, default=1.0, help="wall time of one turn, s")
    parser.add_argument("--physics", default="exact", help="the vector env's physics path, on both sides")
    args = parser.parse_args(argv)
    print(f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at the start; scenario {args.scenario}, "
          f"N = {args.robots}, physics {args.physics}, W = {args.workers}, {args.rounds} rounds of {args.seconds:g} s turns")
    print("| copies M | one process, env-steps/s (best) | W processes, env-steps/s (best) | ratio W / one: median (min-max) "
          "| CPU per step, ms: one process / caller + busiest worker | bound |")
    print("|---|---|---|---|---|---|")
    for m in args.copies:
        common = dict(scenario=args.scenario, n_robots=args.robots, n_envs=m, autoreset_mode="same_step",
                      **({} if args.physics == "exact" else {"physics": args.physics}))
        sides = {"one": swarm_env.vector_env(**common), "workers": swarm_env.vector_env(**common, n_workers=args.workers)}
        for env in sides.values():
            env.reset(seed=0)
            _turn(env, 0.2, np.random.default_rng(0))  # warm-up: caches, the workers' first steps
        turns: dict[str, list[tuple[float, float, float]]] = {name: [] for name in sides}
        for round_index in range(args.rounds):
            for name, env in sides.items():
                turns[name].append(_turn(env, args.seconds, np.random.default_rng(round_index)))
        for env in sides.values():
            env.close()
        one, workers = np.array(turns["one"]), np.array(turns["workers"])
        ratios = workers[:, 0] / one[:, 0]
        one_ms, caller_ms, worker_ms = np.median(one[:, 1]), np.median(workers[:, 1]), np.median(workers[:, 2])
        print(f"| {m} | {one[:, 0].max():,.0f} | {workers[:, 0].max():,.0f} | "
              f"{np.median(ratios):.2f}x ({ratios.min():.2f}-{ratios.max():.2f}) | "
              f"{one_ms:.2f} / {caller_ms:.2f} + {worker_ms:.2f} | {one_ms / (caller_ms + worker_ms):.2f}x |", flush=True)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
