"""The CBF safety filter's CPU cost per step as a ratio to the env step it guards (issue 31).

Runs M copies of a scenario with random actions (the filter's worst case: many barriers break),
and times, interleaved in the same loop, ``SwarmVectorEnv.step`` with the filter off and
:func:`swarm_env.safety.cbf_filter` on the same observations and actions.  Prints the median
times and the ratio filter / step (the ratio is what the issue's goal "<= 1.3x the env step"
refers to: the filter adds that fraction to a step)::

    PYTHONPATH=$PWD python tools/safety_cost.py --copies 1 16 --steps 300
    PYTHONPATH=$PWD python tools/safety_cost.py --copies 1 16 --steps 300 --rays 8   # + the static IR rays
    PYTHONPATH=$PWD python tools/safety_cost.py --copies 1 16 --steps 300 --preset settle   # + a named filter setting

With ``--rays K`` the env reads K static IR rays (``ir_static_rays``), the step is timed with
them, and the filter is timed twice on the same observations: on the neighbour fields alone (the
default layout) and with the K static barriers.  With ``--preset NAME`` the filter is also timed
with that named setting (``swarm_env.safety.CBF_PRESETS``) on the same observations and actions.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import swarm_env
from swarm_env.safety import cbf_filter, with_preset


def measure(scenario: str, copies: int, steps: int, seed: int = 1000, rays: int = 0, preset: str = "") -> dict[str, float]:
    config = swarm_env.make_config(scenario, ir_static_rays=rays)
    plain = swarm_env.obs_layout(swarm_env.make_config(scenario))
    venv = swarm_env.SwarmVectorEnv(config, n_envs=copies)
    obs, _ = venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    layout, n = venv.obs_layout, venv.n_robots
    step_s, filter_s, plain_s, preset_s, relaxed, changed = [], [], [], [], 0, 0
    preset_params = with_preset(config.safety, preset) if preset else None
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (copies, n, 2)).astype(np.float32)
        flat_obs = obs.reshape(copies * n, -1)
        start = time.perf_counter()
        result = cbf_filter(layout, flat_obs, actions.reshape(-1, 2), config.safety, config.robot, config.sensors)
        filter_s.append(time.perf_counter() - start)
        if rays:
            start = time.perf_counter()
            cbf_filter(plain, flat_obs[:, :plain.size], actions.reshape(-1, 2), config.safety, config.robot, config.sensors)
            plain_s.append(time.perf_counter() - start)
        if preset_params is not None:
            start = time.perf_counter()
            cbf_filter(layout, flat_obs, actions.reshape(-1, 2), preset_params, config.robot, config.sensors)
            preset_s.append(time.perf_counter() - start)
        start = time.perf_counter()
        step = venv.step(actions)
        step_s.append(time.perf_counter() - start)
        obs = step[0]
        relaxed += int(result.relaxed.sum())
        changed += int((result.correction > 0).sum())
        if step[2].any() or step[3].any():
            obs, _ = venv.reset(seed=seed + 1)
    step_med, filter_med = float(np.median(step_s)), float(np.median(filter_s))
    rows = steps * copies * n
    return {"copies": copies, "step_ms": 1e3 * step_med, "filter_ms": 1e3 * filter_med,
            "ratio": filter_med / step_med, "changed_frac": changed / rows, "relaxed_frac": relaxed / rows,
            "plain_filter_ms": 1e3 * float(np.median(plain_s)) if rays else float("nan"),
            "preset_filter_ms": 1e3 * float(np.median(preset_s)) if preset else float("nan"),
            "preset_ratio": float(np.median(preset_s)) / step_med if preset else float("nan")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--copies", type=int, nargs="+", default=[1, 16])
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--rays", type=int, default=0, help="ir_static_rays (0: none)")
    parser.add_argument("--preset", default="", help="also time the filter with this named setting (e.g. settle)")
    args = parser.parse_args()
    for copies in args.copies:
        r = measure(args.scenario, copies, args.steps, rays=args.rays, preset=args.preset)
        print(f"{args.scenario} x{r['copies']:>3}: step {r['step_ms']:.3f} ms, filter {r['filter_ms']:.3f} ms, "
              f"filter/step {r['ratio']:.2f}; actions changed {r['changed_frac']:.3f}, relaxed {r['relaxed_frac']:.4f}")
        if args.preset:
            print(f"  preset {args.preset}: filter {r['preset_filter_ms']:.3f} ms, filter/step {r['preset_ratio']:.2f}")
        if args.rays:
            print(f"  neighbours-only filter {r['plain_filter_ms']:.3f} ms on the same observations; "
                  f"with {args.rays} rays {r['filter_ms'] / r['plain_filter_ms']:.2f}x that")


if __name__ == "__main__":
    main()
