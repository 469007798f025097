"""Feeding RLlib: the swarm's robots as the sub-environments of one Gymnasium vector env.

RLlib's multi-agent path (``MultiAgentEnv`` -> ``MultiAgentEnvRunner`` -> ``MultiAgentEpisode``)
pays a per-agent, per-step Python overhead: a naive ``ParallelPettingZooEnv`` over the swarm
samples at about 27 env-steps/s at N = 10 on this machine.  With one policy shared by every
robot (parameter sharing, as in the SB3 pipeline) nothing needs the multi-agent machinery: each
robot of each copy is one sub-environment of :class:`SwarmRobotsVectorEnv`, stepped by RLlib's
single-agent ``SingleAgentEnvRunner`` through ``gym_env_vectorize_mode="vector_entry_point"``,
and the M copies step as one :class:`~swarm_env.SwarmVectorEnv` batch.

Contract (the SB3 adapter's, in Gymnasium's vector form)
--------------------------------------------------------
``num_envs = M N``; sub-environment ``m N + i`` is robot i of copy m.  Observations
``(M N, obs_size)`` float32, actions ``(M N, 2)`` (clipped to [-1, 1]; with ``action_type="discrete"``
``(M N,)`` integer indices, each sub-environment a ``Discrete(K)``), rewards ``(M N,)``
float32 (each robot's own reward), ``terminated`` / ``truncated`` ``(M N,)``.  ``reset(seed=s)``
seeds copy m with ``copy_seeds(s, M)[m]``; later episodes continue each copy's seed sequence.

Autoreset is Gymnasium's ``NEXT_STEP`` (what RLlib's runner expects): the step after an
episode's end returns the next episode's first observation with reward 0 and no done flag,
ignoring that step's actions.  The copies step in lockstep, so the copies of one env end
together: when one copy ends (``terminate_on_success``), the others are truncated at the same
step (PPO bootstraps their value); with the default time limit they end together anyway.  Each
episode is then exactly ``SwarmEnv``'s, bit for bit.  ``info`` is empty (RLlib's
``DictInfoToList`` turns every key into M N dicts each step) except on the steps that end
episodes, where ``info["team_deviation_m"]`` etc. hold each slot's copy's team metrics (masked
by ``info["_team_deviation_m"]``).

:func:`env_creator` is what ``ray.tune.registry.register_env`` takes: it builds the env from an
``env_config`` holding ``swarm_config`` (``SwarmConfig.to_dict()``) and RLlib's ``num_envs``
(the slots per env runner, a multiple of N).  :func:`naive_env_creator` is the multi-agent
baseline (``ParallelPettingZooEnv``) kept for the throughput comparison.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv

from swarm_env import SwarmConfig, SwarmVectorEnv

__all__ = ["SwarmRobotsVectorEnv", "env_creator", "naive_env_creator"]

TEAM_KEYS = ("team_deviation_m", "team_min_separation_m", "team_near_miss_events", "team_collisions")


class SwarmRobotsVectorEnv(VectorEnv):
    """Every robot of M swarm copies as one sub-environment (see the module docstring)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, config: SwarmConfig, n_copies: int) -> None:
        self.engine = SwarmVectorEnv(config, n_copies)
        self.config = config
        self.n_copies, self.n_robots = self.engine.n_envs, self.engine.n_robots
        self.num_envs = self.n_copies * self.n_robots
        self.single_observation_space = self.engine.robot_observation_space
        self.single_action_space = self.engine.robot_action_space
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self.obs_layout = self.engine.obs_layout
        self._restart = False
        """The last step ended the copies' episodes: the next step resets them (NEXT_STEP)."""
        self.env_time_s = 0.0
        """Wall time inside ``reset`` and ``step``, s."""
        self.episode_teams: list[dict[str, float | int | bool]] | None = None
        """None (the default): nothing kept, so an env stepped outside ``swarm-train`` does not
        grow a list.  A list (set by the consumer, :class:`training.rllib_runner.SwarmEnvRunner`,
        before it samples): the team figures (:meth:`swarm_env.SwarmVectorEnv.episode_teams`: team
        totals, ``length``, with several robot types the metrics by type) of each episode ended
        since the runner last emptied it (``swarm_episode_teams``): one small dict per copy and episode."""

    def reset(self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        start = time.perf_counter()
        if isinstance(seed, (list, tuple)):  # one seed per sub-environment: take each copy's first robot's
            seed = [seed[m * self.n_robots] for m in range(self.n_copies)]
        obs, _ = self.engine.reset(seed=seed)
        self._restart = False
        self.env_time_s += time.perf_counter() - start
        return obs.reshape(self.num_envs, -1), {}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        start = time.perf_counter()
        try:
            return self._step(actions)
        finally:
            self.env_time_s += time.perf_counter() - start

    def _step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        n_slots = self.num_envs
        if self._restart:
            obs, _ = self.engine.reset()
            self._restart = False
            zeros = np.zeros(n_slots, dtype=bool)
            return obs.reshape(n_slots, -1), np.zeros(n_slots, dtype=np.float32), zeros, zeros.copy(), {}
        if self.engine.discrete:  # indices, checked by the engine
            actions = np.asarray(actions).reshape(self.n_copies, self.n_robots)
        else:
            actions = np.clip(np.asarray(actions, dtype=np.float64).reshape(self.n_copies, self.n_robots, -1), -1.0, 1.0)
        obs, rewards, terminated, truncated, info = self.engine.step(actions)
        ended = terminated | truncated
        infos: dict[str, Any] = {}
        if ended.any():
            # lockstep: every copy ends with the first; the others are truncated (bootstrapped)
            truncated = truncated | ~terminated
            self._restart = True
            for key in TEAM_KEYS:
                infos[key] = np.repeat(info[key], self.n_robots)
                infos[f"_{key}"] = np.ones(n_slots, dtype=bool)
            if self.episode_teams is not None:  # every copy ends (lockstep), read before the next step's reset
                self.episode_teams.extend(self.engine.episode_teams())
        return (obs.reshape(n_slots, -1), rewards.reshape(-1).astype(np.float32),
                np.repeat(terminated, self.n_robots), np.repeat(truncated, self.n_robots), infos)

    def close_extras(self, **kwargs: Any) -> None:
        self.engine.close()


def env_creator(env_config: Mapping[str, Any]) -> SwarmRobotsVectorEnv:
    """RLlib's env creator: ``env_config["swarm_config"]`` (a ``SwarmConfig.to_dict()``) and
    ``env_config["num_envs"]`` slots (a multiple of the robot count; default one copy)."""
    config = SwarmConfig.from_dict(dict(env_config["swarm_config"]))
    n = config.n_robots
    slots = int(env_config.get("num_envs", n))
    if slots < n or slots % n:
        raise ValueError(f"num_envs_per_env_runner = {slots} must be a positive multiple of the robot count {n} "
                         "(one sub-environment per robot of each copy)")
    return SwarmRobotsVectorEnv(config, slots // n)


def naive_env_creator(env_config: Mapping[str, Any]) -> Any:
    """The multi-agent baseline: RLlib's ``ParallelPettingZooEnv`` over ``SwarmEnv``."""
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    from swarm_env import SwarmEnv

    return ParallelPettingZooEnv(SwarmEnv(SwarmConfig.from_dict(dict(env_config["swarm_config"]))))
