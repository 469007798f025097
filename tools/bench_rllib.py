"""Sampling throughput of one RLlib env runner on the swarm: the naive multi-agent wrapper
against the robots-as-sub-environments vector env, side by side in one process.

Usage::

    python tools/bench_rllib.py --scenario four_nodes_10 --copies 1 4 8 16 --seconds 20 [--json out/bench_rllib.json]

(a) ``naive``: RLlib's ``ParallelPettingZooEnv`` over ``SwarmEnv`` in a ``MultiAgentEnvRunner``,
one policy shared by every robot (``policy_mapping_fn`` -> ``"shared"``), with torch's default
thread count (as a remote runner has it) and with one thread;
(b) ``robots xM``: :class:`training.rllib_env.SwarmRobotsVectorEnv` with M copies in a
``SingleAgentEnvRunner`` (what ``swarm-train --backend rllib`` uses), the action connectors'
normalisation off (the Box is [-1, 1] and the env clips), and once with RLlib's defaults.
Each runner is built in this process (no Ray cluster), torch on one thread, and timed on
``sample()`` calls (exploration on, as in training) for ``--seconds`` after a warm-up.
Env-steps are steps of one copy (all N robots).
"""

from __future__ import annotations

import argparse
import json
import os
import time
import warnings

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

from swarm_env.files import atomic_write_text  # noqa: E402


def _time(runner, fragment: int, seconds: float, count) -> float:
    runner.sample(num_timesteps=fragment)  # warm-up
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        steps += count(runner.sample(num_timesteps=fragment))
    return steps / (time.perf_counter() - start)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--copies", type=int, nargs="+", default=[1, 4, 8, 16])
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    import torch

    torch.set_num_threads(1)
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig
    from ray.rllib.core.rl_module.multi_rl_module import MultiRLModuleSpec
    from ray.rllib.core.rl_module.rl_module import RLModuleSpec
    from ray.rllib.env.multi_agent_env_runner import MultiAgentEnvRunner
    from ray.rllib.env.single_agent_env_runner import SingleAgentEnvRunner
    from ray.tune.registry import register_env

    import swarm_env
    from training.rllib_env import env_creator, naive_env_creator

    config = swarm_env.make_config(args.scenario)
    n = config.n_robots
    model = DefaultModelConfig(fcnet_hiddens=[64, 64], fcnet_activation="tanh")
    env_config = {"swarm_config": config.to_dict()}
    register_env("swarm_naive", naive_env_creator)
    register_env("swarm_robots", env_creator)
    rows = []

    naive = (PPOConfig().environment("swarm_naive", env_config=env_config)
             .env_runners(num_env_runners=0, rollout_fragment_length=50)
             .multi_agent(policies={"shared"}, policy_mapping_fn=lambda agent_id, *a, **k: "shared")
             .rl_module(rl_module_spec=MultiRLModuleSpec(rl_module_specs={"shared": RLModuleSpec(model_config=model)}))
             .debugging(seed=0))
    default_threads = os.cpu_count() or 1
    for threads in (default_threads, 1):  # torch's default (all cores), then one thread
        torch.set_num_threads(threads)
        runner = MultiAgentEnvRunner(config=naive)
        rate = _time(runner, 50, args.seconds, lambda eps: sum(e.env_steps() for e in eps))
        rows.append({"runner": f"naive ParallelPettingZooEnv, MultiAgentEnvRunner, torch {threads} thread(s)",
                     "copies": 1, "env_steps_per_s": round(rate, 1)})
        print(f"{rows[-1]['runner']}: {rate:,.1f} env-steps/s", flush=True)
        runner.stop()
    torch.set_num_threads(1)

    for copies in args.copies:
        for normalize in (False, True):
            if normalize and copies != max(args.copies):
                continue
            cfg = (PPOConfig().environment("swarm_robots", env_config=env_config, normalize_actions=normalize,
                                           clip_actions=False)
                   .env_runners(num_env_runners=0, num_envs_per_env_runner=copies * n,
                                gym_env_vectorize_mode="vector_entry_point", rollout_fragment_length=50)
                   .rl_module(model_config=model).debugging(seed=0))
            runner = SingleAgentEnvRunner(config=cfg)
            rate = _time(runner, 50 * copies * n, args.seconds, lambda eps: sum(len(e) for e in eps)) / n
            label = f"robots x{copies}, SingleAgentEnvRunner" + (", RLlib's action normalisation on" if normalize else "")
            rows.append({"runner": label, "copies": copies, "env_steps_per_s": round(rate, 1),
                         "vs_naive_default_threads": round(rate / rows[0]["env_steps_per_s"], 1),
                         "vs_naive_one_thread": round(rate / rows[1]["env_steps_per_s"], 1)})
            print(f"{label}: {rate:,.1f} env-steps/s ({rows[-1]['vs_naive_default_threads']}x naive, "
                  f"{rows[-1]['vs_naive_one_thread']}x naive on one torch thread)", flush=True)
            runner.stop()
    result = {"scenario": args.scenario, "seconds": args.seconds, "rows": rows, "load_average": os.getloadavg()}
    if args.json:
        atomic_write_text(args.json, json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
