"""Throughput benchmark: env-steps/s and agent-steps/s with random actions and full sensing.

    python -m swarm_env.bench [--json FILE] [--robots 4 10 20 100 500] [--seconds 2] [--with-dynamic]
                              [--with-radio] [--vector-envs 16]

Each row times the parallel env on ``four_nodes_10`` scaled to N robots (default noise, every
sensor on), with actions drawn beforehand from a seeded generator so that sampling is not
timed.  When ``mpe2`` is installed, MPE2's ``simple_formation_v2`` with the same N runs in the
same process right after, the same way, so the two can be compared as a ratio: absolute figures
drift with the machine's load.  ``--with-dynamic`` adds the dynamic motion model with the adaptive
low level under 20 % parameter uncertainty and 30 % disturbance (:data:`DYNAMIC_OVERRIDES`),
timed right after the kinematic model, and its cost per step as a multiple of the kinematic one.
``--vector-envs M`` (default 16, 0 = off) also times :func:`swarm_env.vector_env` with M copies
in one process, as env-steps/s summed over the copies, and its speed-up over the single env.
``--with-radio`` adds the shared radio channel (:data:`RADIO_OVERRIDES`: slotted ALOHA and TDMA),
each timed right after the ideal channel in the single env and, with ``--vector-envs``, in the
vector env, with its cost per step as a multiple of the ideal channel's.
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from . import parallel_env, vector_env

DEFAULT_ROBOTS = (4, 10, 20, 100, 500)
DYNAMIC_OVERRIDES: dict[str, Any] = {
    "dynamics": "dynamic",
    "low_level": "adaptive",
    "param_uncertainty": 0.2,
    "disturbance_frac": 0.3,
}
"""The dynamic-model row: wheel forces, eq. (14) low level, the paper's worst uncertainty case."""
RADIO_OVERRIDES: dict[str, dict[str, Any]] = {
    "aloha": {"radio_mac": "aloha", "radio_slots_per_step": 10},
    "tdma": {"radio_mac": "tdma", "radio_slots_per_step": 10},
}
"""The radio rows: the two channel models at ten slots per step."""
DEFAULT_VECTOR_ENVS = 16
"""Copies in the vector-env column (a typical number of parallel envs for PPO)."""
_ACTION_POOL = 64


def _steps_per_s(step: Callable[[int], None], seconds: float) -> float:
    """Calls per second of ``step(k)`` over about ``seconds``, after 3 warm-up calls (imports,
    caches, first allocations); the clock is read every 8 calls."""
    for k in range(3):
        step(k)
    steps, start = 0, time.perf_counter()
    deadline = start + seconds
    while True:
        step(steps)
        steps += 1
        if steps % 8 == 0 and time.perf_counter() >= deadline:
            break
    return steps / (time.perf_counter() - start)


def _time_env(make: Callable[[], Any], seconds: float, seed: int = 0) -> float:
    """Env-steps per second of ``make()`` under random actions, over about ``seconds``."""
    env = make()
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    agents = list(env.agents)
    spaces = [env.action_space(a) for a in agents]
    pool = [
        {a: rng.uniform(s.low, s.high).astype(s.dtype) for a, s in zip(agents, spaces)}
        for _ in range(_ACTION_POOL)
    ]

    def step(k: int) -> None:
        if not env.agents:
            env.reset()
        env.step(pool[k % _ACTION_POOL])

    rate = _steps_per_s(step, seconds)
    env.close()
    return rate


def _time_vector_env(n_envs: int, n_robots: int, seconds: float, seed: int = 0, **overrides: Any) -> float:
    """Env-steps per second, summed over the copies, of ``vector_env(n_envs)`` under random actions."""
    venv = vector_env("four_nodes_10", n_envs=n_envs, n_robots=n_robots, **overrides)
    venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    pool = rng.uniform(-1.0, 1.0, size=(_ACTION_POOL, n_envs, n_robots, 2)).astype(np.float32)

    def step(k: int) -> None:
        ended = venv.ended
        if ended.any():
            venv.reset(copies=np.flatnonzero(ended))
        venv.step(pool[k % _ACTION_POOL])

    return n_envs * _steps_per_s(step, seconds)


def _mpe2_factory(n_robots: int) -> Callable[[], Any] | None:
    try:
        from mpe2 import simple_formation_v2
    except ImportError:
        return None
    return lambda: simple_formation_v2.parallel_env(N=n_robots, continuous_actions=True, max_cycles=100)


def run(
    robots: tuple[int, ...] = DEFAULT_ROBOTS,
    seconds: float = 2.0,
    *,
    with_dynamic: bool = False,
    with_radio: bool = False,
    vector_envs: int = DEFAULT_VECTOR_ENVS,
) -> list[dict[str, Any]]:
    """One row per robot count: our throughput, the dynamic model's and the vector env's if asked,
    and MPE2's if installed."""
    rows = []
    for n in robots:
        ours = _time_env(lambda: parallel_env("four_nodes_10", n_robots=n), seconds)
        row: dict[str, Any] = {
            "n_robots": n,
            "env_steps_per_s": round(ours, 1),
            "agent_steps_per_s": round(ours * n, 1),
        }
        if with_dynamic:
            dynamic = _time_env(lambda: parallel_env("four_nodes_10", n_robots=n, **DYNAMIC_OVERRIDES), seconds)
            row["dynamic_env_steps_per_s"] = round(dynamic, 1)
            row["dynamic_cost_ratio"] = round(ours / dynamic, 2)
        if with_radio:
            for mac, overrides in RADIO_OVERRIDES.items():
                rate = _time_env(lambda: parallel_env("four_nodes_10", n_robots=n, **overrides), seconds)
                row[f"{mac}_env_steps_per_s"] = round(rate, 1)
                row[f"{mac}_cost_ratio"] = round(ours / rate, 2)
        if vector_envs > 0:
            vector = _time_vector_env(vector_envs, n, seconds)
            row["vector_n_envs"] = vector_envs
            row["vector_env_steps_per_s"] = round(vector, 1)
            row["vector_speedup"] = round(vector / ours, 2)
            if with_radio:
                for mac, overrides in RADIO_OVERRIDES.items():
                    rate = _time_vector_env(vector_envs, n, seconds, **overrides)
                    row[f"vector_{mac}_env_steps_per_s"] = round(rate, 1)
                    row[f"vector_{mac}_cost_ratio"] = round(vector / rate, 2)
        mpe2 = _mpe2_factory(n)
        if mpe2 is not None:
            theirs = _time_env(mpe2, seconds)
            row["mpe2_env_steps_per_s"] = round(theirs, 1)
            row["ratio_vs_mpe2"] = round(ours / theirs, 2)
        rows.append(row)
        print(_format_row(row), flush=True)
    return rows


def _format_row(row: dict[str, Any]) -> str:
    text = f"N={row['n_robots']:>4}  {row['env_steps_per_s']:>10.1f} env-steps/s  {row['agent_steps_per_s']:>11.1f} agent-steps/s"
    if "dynamic_env_steps_per_s" in row:
        text += f"  | dynamic {row['dynamic_env_steps_per_s']:>8.1f} env-steps/s, cost {row['dynamic_cost_ratio']:.2f}x"
    for mac in RADIO_OVERRIDES:
        if f"{mac}_cost_ratio" in row:
            text += f"  | {mac} cost {row[f'{mac}_cost_ratio']:.2f}x"
    if "vector_env_steps_per_s" in row:
        text += f"  | vector x{row['vector_n_envs']} {row['vector_env_steps_per_s']:>9.1f} env-steps/s, {row['vector_speedup']:.1f}x"
    for mac in RADIO_OVERRIDES:
        if f"vector_{mac}_cost_ratio" in row:
            text += f"  | vector {mac} cost {row[f'vector_{mac}_cost_ratio']:.2f}x"
    if "mpe2_env_steps_per_s" in row:
        text += f"  | MPE2 simple_formation_v2 {row['mpe2_env_steps_per_s']:>8.1f} env-steps/s  ratio {row['ratio_vs_mpe2']:.1f}x"
    return text


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, help="write the rows to this JSON file")
    parser.add_argument("--robots", type=int, nargs="+", default=list(DEFAULT_ROBOTS), help="robot counts")
    parser.add_argument("--seconds", type=float, default=2.0, help="timing budget per row, s")
    parser.add_argument("--with-dynamic", action="store_true", help="add the dynamic model + adaptive low level")
    parser.add_argument("--with-radio", action="store_true", help="add the ALOHA and TDMA radio channels")
    parser.add_argument(
        "--vector-envs", type=int, default=DEFAULT_VECTOR_ENVS, help="copies for the vector-env column (0 = off)"
    )
    args = parser.parse_args(argv)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.touch()  # fail on an unwritable path before spending minutes measuring
    if args.vector_envs < 0:
        parser.error(f"--vector-envs {args.vector_envs}: must be >= 0")
    rows = run(tuple(args.robots), args.seconds, with_dynamic=args.with_dynamic, with_radio=args.with_radio,
               vector_envs=args.vector_envs)
    if args.json is not None:
        payload = {
            "dynamic_overrides": DYNAMIC_OVERRIDES if args.with_dynamic else None,
            "radio_overrides": RADIO_OVERRIDES if args.with_radio else None,
            "rows": rows,
        }
        args.json.write_text(json.dumps(payload, indent=2) + "\n")


if __name__ == "__main__":
    main()
