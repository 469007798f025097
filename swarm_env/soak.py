"""Soak test: many steps and resets under random actions, watching memory, speed and validity.

    python -m swarm_env.soak --steps 1000000 [--scenario four_nodes_10] [--n-envs 8]
                             [--max-cycles 50] [--report-every 50000] [--json out/soak.json]
                             [--everything] [--set FIELD=VALUE ...]

Steps ``--n-envs`` copies of a scenario in one :class:`~swarm_env.SwarmVectorEnv` (``--n-envs 0``:
one PettingZoo :class:`~swarm_env.SwarmEnv`) with uniform random actions from a seeded
generator, restarting every copy whose episode ended (short episodes, ``--max-cycles``, so that
resets are exercised as much as steps).  Every step checks that the observations are finite and
inside the observation space, that ``state()`` is inside ``state_space``, and that every robot
lies inside the arena (``positions_m`` within ``[0, width_m] x [0, height_m]``).  ``--set
FIELD=VALUE`` overrides config fields (the value read as YAML); ``--everything`` turns every
optional mechanism on at once (:data:`EVERYTHING`: slotted ALOHA, the adaptive schedule, the
dynamic model, and batteries small enough to run empty within an episode, with depletion), and
the report counts the robot-steps spent with an empty battery.  Every
``--report-every`` env-steps it prints a line: env-steps done, resets, env-steps/s since the last
line, resident memory (RSS) and the counts of non-finite and out-of-space values.  At the end:
the least-squares slope of RSS over env-steps on the second half of the samples (after the
allocator's pools have filled), in MB per million env-steps, and in KB per reset.

Exit status 1 if any value was non-finite or outside its space, or a robot outside the arena.  Memory is read from
``/proc/self/statm`` (Linux); elsewhere RSS is reported as nan.
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from . import parallel_env, vector_env
from .scenarios import DEFAULT_SCENARIO, SCENARIOS

__all__ = ["EVERYTHING", "rss_mb", "soak"]

EVERYTHING: dict[str, Any] = {
    "radio_mac": "aloha",
    "activation": "adaptive",
    "dynamics": "dynamic",
    "battery_depletion": True,
    "battery_capacity_j": 5.0,
}
"""``--everything``: the optional mechanisms together.  5 J lasts about 5 s of driving at the
default power draw (0.2 W idle, 0.5 W driving, 2 J/m), so robots run empty within a 10 s episode."""


def rss_mb() -> float:
    """Resident set size of this process, MB (nan where /proc is missing)."""
    try:
        with open("/proc/self/statm", encoding="ascii") as handle:
            return int(handle.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError, IndexError):
        return math.nan


def _slope_per_million(steps: list[int], rss: list[float]) -> float:
    """Least-squares slope of RSS (MB) over env-steps, MB per million env-steps."""
    if len(steps) < 2 or not all(map(math.isfinite, rss)):
        return math.nan
    slope = np.polyfit(np.asarray(steps, float), np.asarray(rss, float), 1)[0]
    return float(slope * 1e6)


def soak(
    steps: int,
    *,
    scenario: str = DEFAULT_SCENARIO,
    n_envs: int = 8,
    max_cycles: int = 50,
    report_every: int = 50_000,
    seed: int = 0,
    quiet: bool = False,
    overrides: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Run the soak (see the module docstring) and return its report as a dict; ``overrides``:
    config fields set on the scenario (e.g. :data:`EVERYTHING`)."""
    rng = np.random.default_rng(seed)
    copies = max(1, n_envs)
    overrides = dict(overrides or {})
    if n_envs == 0:
        env = parallel_env(scenario, max_cycles=max_cycles, **overrides)
        agents = env.possible_agents
        space, state_space = env.observation_space(agents[0]), env.state_space
        obs_dict, _ = env.reset(seed=seed)
        n = len(agents)
    else:
        venv = vector_env(scenario, n_envs=n_envs, max_cycles=max_cycles, **overrides)
        space = venv.observation_space
        from .env import SwarmEnv

        state_space = SwarmEnv(venv.config).state_space
        obs = venv.reset(seed=seed)
        n = venv.n_robots
    low, high = space.low, space.high
    arena = (env if n_envs == 0 else venv).config.arena
    arena_high = np.array([arena.width_m, arena.height_m])
    bad_values = out_of_space = out_of_arena = empty_battery = resets = done_steps = 0
    samples: list[dict[str, Any]] = []
    start = last_time = time.perf_counter()
    last_steps = 0
    while done_steps < steps:
        actions = rng.uniform(-1.0, 1.0, size=(copies, n, 2))
        if n_envs == 0:
            obs_dict, _, _, _, infos = env.step(dict(zip(env.agents, actions[0])))
            batch = np.stack([obs_dict[a] for a in agents])[None]
            states = env.state()[None]
            positions = env.positions_m[None]  # before a reset moves them
            battery = np.array([infos[a]["battery_frac"] for a in agents])
            if not env.agents:
                obs_dict, _ = env.reset()
                resets += 1
        else:
            batch, _, terminated, truncated, infos = venv.step(actions)
            states = venv.state()
            positions = venv.positions_m
            battery = infos["battery_frac"]
            ended = np.flatnonzero(terminated | truncated)
            if ended.size:
                venv.reset(copies=ended)
                resets += int(ended.size)
        bad_values += int(np.count_nonzero(~np.isfinite(batch))) + int(np.count_nonzero(~np.isfinite(states)))
        out_of_space += int(np.count_nonzero((batch < low) | (batch > high)))
        out_of_space += int(np.count_nonzero((states < state_space.low) | (states > state_space.high)))
        out_of_arena += int(np.count_nonzero(np.any((positions < 0.0) | (positions > arena_high), axis=-1)))
        empty_battery += int(np.count_nonzero(np.asarray(battery) <= 0.0))
        done_steps += copies
        if done_steps - last_steps >= report_every or done_steps >= steps:
            gc.collect()
            now = time.perf_counter()
            sample = {
                "env_steps": done_steps,
                "resets": resets,
                "env_steps_per_s": (done_steps - last_steps) / max(now - last_time, 1e-9),
                "rss_mb": rss_mb(),
                "non_finite": bad_values,
                "out_of_space": out_of_space,
                "out_of_arena": out_of_arena,
            }
            samples.append(sample)
            last_time, last_steps = now, done_steps
            if not quiet:
                print(
                    f"{sample['env_steps']:>10,} env-steps  {resets:>8,} resets  {sample['env_steps_per_s']:>8,.0f}/s  "
                    f"RSS {sample['rss_mb']:8.2f} MB  non-finite {bad_values}  out of space {out_of_space}  "
                    f"out of the arena {out_of_arena}",
                    flush=True,
                )
    half = samples[len(samples) // 2 :]
    slope = _slope_per_million([s["env_steps"] for s in half], [s["rss_mb"] for s in half])
    steps_per_reset = done_steps / max(resets, 1)
    return {
        "scenario": scenario,
        "n_envs": n_envs,
        "max_cycles": max_cycles,
        "overrides": overrides,
        "env_steps": done_steps,
        "resets": resets,
        "wall_s": time.perf_counter() - start,
        "non_finite": bad_values,
        "out_of_space": out_of_space,
        "out_of_arena": out_of_arena,
        "empty_battery_robot_steps": empty_battery,
        "rss_start_mb": samples[0]["rss_mb"],
        "rss_end_mb": samples[-1]["rss_mb"],
        "rss_slope_mb_per_million_steps": slope,
        "rss_slope_kb_per_reset": slope * 1e3 * steps_per_reset / 1e6 if math.isfinite(slope) else math.nan,
        "samples": samples,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m swarm_env.soak", description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=1_000_000, help="env-steps in all (summed over copies)")
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO, choices=sorted(SCENARIOS))
    parser.add_argument("--n-envs", type=int, default=8, help="copies in one vector env (0: one PettingZoo env)")
    parser.add_argument("--max-cycles", type=int, default=50, help="episode length, steps (short: many resets)")
    parser.add_argument("--report-every", type=int, default=50_000, help="env-steps between report lines")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", type=Path, help="write the report (with every sample) as JSON")
    parser.add_argument("--everything", action="store_true",
                        help="ALOHA, the adaptive schedule, the dynamic model and batteries that run empty (depletion)")
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                        help="override a config field (VALUE read as YAML; repeatable; after --everything)")
    args = parser.parse_args(argv)
    overrides = dict(EVERYTHING) if args.everything else {}
    for item in args.set:
        field, sep, text = item.partition("=")
        if not sep or not field:
            parser.error(f"--set {item!r}: expected FIELD=VALUE")
        import yaml

        overrides[field.strip()] = yaml.safe_load(text)
    for name in ("steps", "max_cycles", "report_every"):
        if getattr(args, name) < 1:
            parser.error(f"--{name.replace('_', '-')} {getattr(args, name)}: must be >= 1")
    if args.n_envs < 0:
        parser.error(f"--n-envs {args.n_envs}: must be >= 0")
    try:
        report = soak(args.steps, scenario=args.scenario, n_envs=args.n_envs, max_cycles=args.max_cycles,
                      report_every=args.report_every, seed=args.seed, overrides=overrides)
    except ValueError as exc:
        parser.error(str(exc))
    except KeyboardInterrupt:
        print("soak: interrupted", file=sys.stderr)
        return 130
    print(
        f"{report['env_steps']:,} env-steps and {report['resets']:,} resets in {report['wall_s']:.0f} s; "
        f"non-finite {report['non_finite']}, out of space {report['out_of_space']}, out of the arena "
        f"{report['out_of_arena']}, empty-battery robot-steps {report['empty_battery_robot_steps']:,}; RSS {report['rss_start_mb']:.1f} -> "
        f"{report['rss_end_mb']:.1f} MB, slope {report['rss_slope_mb_per_million_steps']:.3f} MB per million env-steps "
        f"({report['rss_slope_kb_per_reset']:.4f} KB per reset) over the second half"
    )
    if args.json:
        from .files import atomic_write_text

        atomic_write_text(args.json, json.dumps(report, indent=1, allow_nan=True) + "\n")
    return 1 if report["non_finite"] or report["out_of_space"] or report["out_of_arena"] else 0


if __name__ == "__main__":
    sys.exit(main())
