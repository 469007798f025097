"""RLlib's single-agent env runner with the bookkeeping ``swarm-train --backend rllib`` reports:
the node each runner ran on, the env-steps it sampled and the time it took (one torch thread)."""

from __future__ import annotations

import os
import time
from typing import Any

import torch
from ray.rllib.env.single_agent_env_runner import SingleAgentEnvRunner

__all__ = ["SwarmEnvRunner"]


class SwarmEnvRunner(SingleAgentEnvRunner):
    """``SingleAgentEnvRunner`` that counts what it samples (:meth:`swarm_stats`).

    It sets torch to one intra-op thread: the policy is a small MLP on a few hundred rows, for
    which more threads only add synchronisation (several times slower on a loaded 2-core machine).
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        torch.set_num_threads(1)
        super().__init__(*args, **kwargs)
        self._swarm_steps = 0
        self._swarm_sample_s = 0.0
        self._swarm_env_s = 0.0

    def sample(self, *args: Any, **kwargs: Any) -> Any:
        start = time.perf_counter()
        env = getattr(self.env, "unwrapped", None)
        if getattr(env, "episode_teams", []) is None:  # the swarm env keeps its episodes' team figures from now on
            env.episode_teams = []
        env_before = getattr(env, "env_time_s", 0.0)
        episodes = super().sample(*args, **kwargs)
        self._swarm_sample_s += time.perf_counter() - start
        self._swarm_env_s += getattr(env, "env_time_s", 0.0) - env_before
        self._swarm_steps += sum(len(episode) for episode in episodes)
        return episodes

    def swarm_episode_teams(self) -> list[dict[str, float]]:
        """The team figures of the episodes this runner's env ended since the last call
        (:attr:`training.rllib_env.SwarmRobotsVectorEnv.episode_teams`), taken once."""
        env = getattr(self.env, "unwrapped", None)
        kept = getattr(env, "episode_teams", None)
        if not kept:
            return []
        env.episode_teams = []
        return kept

    def swarm_stats(self) -> dict[str, Any]:
        """This runner's node, process, and the robot-steps / env-steps it sampled so far."""
        import ray

        env = getattr(self.env, "unwrapped", None)
        n_robots = int(getattr(env, "n_robots", 1))
        context = ray.get_runtime_context() if ray.is_initialized() else None
        env_steps = self._swarm_steps // n_robots
        return {
            "worker_index": int(self.worker_index),
            "node_id": context.get_node_id() if context is not None else "local",
            "pid": os.getpid(),
            "robot_steps": int(self._swarm_steps),
            "env_steps": int(env_steps),
            "sample_s": round(self._swarm_sample_s, 3),
            "env_s": round(self._swarm_env_s, 3),
            "env_steps_per_s": round(env_steps / max(self._swarm_sample_s, 1e-9), 1),
        }
