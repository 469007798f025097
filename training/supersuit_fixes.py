"""SuperSuit's standard conversion of the ParallelEnv into an SB3 ``VecEnv``, with the traps of
the design notes (section 4) worked around.

``make_supersuit_vec_env(config, n_copies)`` is for users who want the standard route; the
project's own adapter (:class:`training.sb3_adapter.SwarmVecEnv`) is faster and needs none of
these fixes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvIndices, VecEnvStepReturn

from swarm_env import SwarmConfig, SwarmEnv

__all__ = ["SuperSuitFixes", "make_supersuit_vec_env"]


class SuperSuitFixes(VecEnvWrapper):
    """Wraps SuperSuit's ``concat_vec_envs_v1(..., base_class="stable_baselines3")`` output.

    * ``seed(s)`` works (SuperSuit's ``ConcatVecEnv`` has no ``seed``, so ``PPO(seed=...)``
      crashes): the seed is kept and passed to the next ``reset`` as ``reset(seed=s)``, which
      SuperSuit hands to copy ``k`` as ``s + k`` (distinct within a run; use ``num_cpus=0``: with
      ``num_cpus >= 2`` SuperSuit's process copies get overlapping seeds).
    * ``TimeLimit.truncated`` is set: SuperSuit merges terminations and truncations into
      ``dones``; a done at step ``max_cycles`` that is not a success termination is a truncation.
    """

    def __init__(self, venv: VecEnv, config: SwarmConfig) -> None:
        super().__init__(venv)
        self._max_cycles = config.episode.max_cycles
        self._success_ends = config.episode.terminate_on_success
        self._tol = config.metrics.convergence_tol_m
        self._steps = np.zeros(venv.num_envs, dtype=np.int64)
        self._pending_seed: int | None = None

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name == "render_mode":  # SuperSuit's ConcatVecEnv does not answer it
            return [None] * len(list(self._get_indices(indices)))
        return self.venv.get_attr(attr_name, indices)

    def seed(self, seed: int | None = None) -> list[int | None]:
        self._pending_seed = seed
        return [None if seed is None else seed + k for k in range(self.num_envs)]

    def reset(self) -> np.ndarray:
        self._steps[:] = 0
        inner = self.venv
        if self._pending_seed is not None:
            concat = inner.venv  # SB3VecEnvWrapper -> ConcatVecEnv
            obs, inner.reset_infos = concat.reset(seed=self._pending_seed)
            self._pending_seed = None
            return obs
        return inner.reset()

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        self._steps += 1
        for i in np.nonzero(dones)[0]:
            info = infos[i]
            success = self._success_ends and info.get("team_deviation_m", np.inf) < self._tol
            info["TimeLimit.truncated"] = bool(self._steps[i] >= self._max_cycles and not success)
            self._steps[i] = 0
        return obs, rewards, dones, infos


def make_supersuit_vec_env(config: SwarmConfig, n_copies: int = 2) -> VecEnv:
    """SuperSuit's standard conversion of the ParallelEnv, wrapped in :class:`SuperSuitFixes`."""
    import supersuit

    vec = supersuit.pettingzoo_env_to_vec_env_v1(SwarmEnv(config))
    vec = supersuit.concat_vec_envs_v1(vec, n_copies, num_cpus=0, base_class="stable_baselines3")
    return SuperSuitFixes(vec, config)
