"""Whole-loop training throughput of the backends, one after another in one session.

Usage::

    python tools/train_throughput.py --timesteps 256000 --repeats 2 [--backends sb3 sb3-residual rllib mappo ippo]
                                     [--json out/train_throughput.json]

Each entry runs ``swarm-train`` on ``four_nodes_10`` with its backend's defaults (SB3: 4 copies;
RLlib: 2 env runners x 4 copies, a local Ray instance that ``swarm-train`` starts and stops;
BenchMARL: 32 copies) into a temporary run folder, then reads the run's ``timing.yml``. The
entries alternate within each repeat (sb3, rllib, ..., then again), so a change of machine load
during the session reaches every backend alike; compare rows of one session, not across sessions.
Needs the ``train``, ``rllib`` and ``benchmarl`` extras (the README's ``.[all,marl]`` venv).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from swarm_env.files import atomic_write_text

ENTRIES = {
    "sb3": ["--backend", "sb3", "--algo", "ppo"],
    "sb3-residual": ["--backend", "sb3", "--algo", "ppo", "--residual"],
    "rllib": ["--backend", "rllib"],
    "mappo": ["--backend", "benchmarl", "--algo", "mappo"],
    "ippo": ["--backend", "benchmarl", "--algo", "ippo"],
}
"""Name -> swarm-train arguments beyond scenario, budget, seed and output."""

COLUMNS = ("wall_time_s", "env_steps", "env_steps_per_s", "env_fraction", "env_steps_per_s_inside_env", "eval_time_s")


def run_entry(name: str, timesteps: int, seed: int, scratch: Path) -> dict:
    """Train one entry into a folder under ``scratch``; its ``timing.yml`` fields and the load."""
    out = scratch / f"{name}_{seed}"
    command = [str(Path(sys.executable).parent / "swarm-train"), "--scenario", "four_nodes_10",
               "--timesteps", str(timesteps), "--seed", str(seed), "--out", str(out), "--no-progress",
               *ENTRIES[name]]
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    timing = yaml.safe_load((out / "timing.yml").read_text())
    shutil.rmtree(out)
    return {"entry": name, "seed": seed, "outer_wall_s": round(time.perf_counter() - started, 1),
            "load_1min_before": round(load_before, 2), "load_1min_after": round(os.getloadavg()[0], 2),
            **{key: timing.get(key) for key in COLUMNS}}


def markdown(rows: list[dict]) -> str:
    lines = ["| entry | seed | load before/after | wall (s) | env-steps | env-steps/s, whole loop | env share | inside the env, env-steps/s | evaluations (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['entry']} | {r['seed']} | {r['load_1min_before']:.1f}/{r['load_1min_after']:.1f} | "
                     f"{r['wall_time_s']:.0f} | {r['env_steps']:,} | {r['env_steps_per_s']:.0f} | "
                     f"{100 * r['env_fraction']:.0f} % | {r['env_steps_per_s_inside_env']:.0f} | {r['eval_time_s']:.0f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=256_000, help="robot-steps per run (default 256000)")
    parser.add_argument("--repeats", type=int, default=2, help="rounds over the entries (default 2)")
    parser.add_argument("--backends", nargs="+", default=list(ENTRIES), choices=list(ENTRIES), metavar="ENTRY",
                        help=f"entries to time, of {', '.join(ENTRIES)} (default all)")
    parser.add_argument("--json", type=Path, help="also write the rows here")
    args = parser.parse_args(argv)
    if args.timesteps <= 0 or args.repeats <= 0:
        parser.error("--timesteps and --repeats must be positive")
    rows = []
    with tempfile.TemporaryDirectory(prefix="train_throughput_") as scratch:
        for repeat in range(args.repeats):
            for name in args.backends:
                rows.append(run_entry(name, args.timesteps, repeat, Path(scratch)))
                print(markdown(rows[-1:]).splitlines()[-1], flush=True)
    print(markdown(rows))
    if args.json is not None:
        atomic_write_text(args.json, json.dumps({"timesteps": args.timesteps, "rows": rows}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
