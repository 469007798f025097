"""SB3 callbacks of ``swarm-train``: a progress bar, team metrics of the training episodes, and
the periodic team evaluation that keeps the best checkpoint.

The evaluation, the budget and the best-checkpoint rule (:data:`BEST_RULE`,
:func:`checkpoint_key`) are :mod:`training.selection`'s, shared with the BenchMARL backend:
first stay within the budget controller's safety events (near-misses + collisions per
episode), then within its distance budget, then lowest end deviation, ties broken by fewer
near-misses.
"""

from __future__ import annotations

import time
from typing import Any

from stable_baselines3.common.callbacks import BaseCallback

import swarm_env
from swarm_env import SwarmConfig

from .policies import PPOController, frozen_normalizer, memory_controller
from .residual import ParkedGate
from .run_folder import RunFolder
from .sb3_adapter import iter_team_infos
from .selection import BEST_RULE, DISTANCE_BUDGET_FACTOR, Selection, budget_controller, checkpoint_key, logged_scalars, team_means

__all__ = ["BEST_RULE", "DISTANCE_BUDGET_FACTOR", "PeriodicCheckpoint", "TeamEval", "TeamMetrics", "TqdmProgress", "UpdateThreads",
           "checkpoint_key", "team_means"]


class UpdateThreads(BaseCallback):
    """``torch.set_num_threads(update)`` for PPO's gradient steps, ``collect`` for everything else
    (collection, evaluations, the end of training): SB3 calls ``on_rollout_end`` just before
    ``train()`` and ``on_rollout_start`` at the next collection.  Put it first in the callback list,
    so the other callbacks' end-of-training work runs at ``collect`` threads."""

    def __init__(self, update: int, collect: int) -> None:
        super().__init__()
        self.update, self.collect = int(update), int(collect)

    def _set(self, threads: int) -> None:
        import torch

        torch.set_num_threads(threads)

    def _on_rollout_end(self) -> None:
        self._set(self.update)

    def _on_rollout_start(self) -> None:
        self._set(self.collect)

    def _on_training_end(self) -> None:
        self._set(self.collect)

    def _on_step(self) -> bool:
        return True


class PeriodicCheckpoint(BaseCallback):
    """A crash-safe checkpoint (:meth:`training.run_folder.RunFolder.save_checkpoint`) at rollout
    boundaries: at the start of a rollout (after PPO's update, with the rollout buffer empty) once
    ``every_s`` seconds of wall time or ``every_rollouts`` rollouts have passed since the last one
    (0 turns a rule off), and once when training starts (so a run killed at any time after that has
    a checkpoint to resume from).  ``extra()`` gives more files of the checkpoint (the state that
    makes a resumed run bit-identical, :func:`training.sb3_backend.capture_resume_state`).  Saving reads the model and the statistics only: it draws no
    random numbers and changes no order of operations, so the weights do not depend on it.
    ``time_s`` is the wall time spent saving, ``saved`` the number of checkpoints."""

    def __init__(self, folder: RunFolder, vecnorm: Any, every_s: float, every_rollouts: int,
                 extra: Any = None) -> None:
        super().__init__()
        self.folder, self.vecnorm, self.extra = folder, vecnorm, extra
        self.every_s, self.every_rollouts = float(every_s), int(every_rollouts)
        self.time_s, self.saved, self.rollouts_since = 0.0, 0, 0
        self.last_saved = time.monotonic()

    def save(self) -> None:
        start = time.perf_counter()
        self.folder.save_checkpoint(self.model, self.vecnorm, self.model.num_timesteps,
                                    None if self.extra is None else self.extra())
        self.time_s += time.perf_counter() - start
        self.saved += 1
        self.rollouts_since = 0
        self.last_saved = time.monotonic()

    def _on_training_start(self) -> None:
        self.save()

    def _on_rollout_start(self) -> None:
        if self.model.num_timesteps == (self.folder.status.get("checkpoint") or {}).get("timesteps"):
            return  # the first rollout: just saved at the start
        self.rollouts_since += 1
        due_by_time = self.every_s > 0 and time.monotonic() - self.last_saved >= self.every_s
        due_by_count = self.every_rollouts > 0 and self.rollouts_since >= self.every_rollouts
        if due_by_time or due_by_count:
            self.save()

    def _on_step(self) -> bool:
        return True


class TqdmProgress(BaseCallback):
    """A tqdm progress bar (SB3's own ``progress_bar=True`` needs ``rich``)."""

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        total = self.locals["total_timesteps"] - self.model.num_timesteps
        self.bar = tqdm(total=total, unit="step", unit_scale=True, desc="swarm-train", dynamic_ncols=True, mininterval=1.0)

    def _on_step(self) -> bool:
        # SB3 overshoots total_timesteps to the end of the rollout: keep the bar at 100 %
        self.bar.update(min(self.training_env.num_envs, self.bar.total - self.bar.n))
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


class TeamMetrics(BaseCallback):
    """Logs the team metrics of training episodes (``infos[...]["team"]``,
    :func:`swarm_env.metrics.episode_team`, the definition RLlib and BenchMARL log too) under
    ``team/``: the registry's (:data:`swarm_env.metrics.TEAM_METRICS`), ``length`` and, with robot types, the metrics by
    type (``team/collisions_type_A_B``, ``team/energy_j_type_A``, ``team/success_rate_type_A``), each the mean over the
    rollout's finished episodes (:func:`training.selection.team_means`)."""

    def _on_rollout_start(self) -> None:
        self.teams: list[dict[str, Any]] = []

    def _on_step(self) -> bool:
        self.teams.extend(iter_team_infos(self.locals["infos"]))
        return True

    def _on_rollout_end(self) -> None:
        for key, value in team_means(self.teams).items():
            self.logger.record(f"team/{key}", value)

class TeamEval(BaseCallback):
    """Periodic team evaluation; keeps the best checkpoint (rule: :mod:`training.selection`,
    shared with the BenchMARL backend)."""

    def __init__(self, configs: list[SwarmConfig], folder: RunFolder, hp: dict[str, Any], reference: str | None,
                 residual_scale: float | None, gate: ParkedGate | None, vecnorm: Any, memory: Any = None) -> None:
        super().__init__()
        self.memory = memory  # training.memory.PolicyMemory (None: the MLP policy)
        self.selection = Selection(configs, folder, hp["eval"], reference)
        self.configs = configs
        self.folder = folder
        self.freq = int(hp["eval"]["freq_timesteps"])
        self.reference = reference
        self.residual_scale = residual_scale
        self.gate = gate
        self.vecnorm = vecnorm
        self.last_eval = 0

    @property
    def history(self) -> list[dict[str, Any]]:
        return self.selection.history

    @property
    def budgets(self) -> list[dict[str, Any]]:
        return self.selection.budgets

    @property
    def budget(self) -> dict[str, Any]:
        """The budget as written to ``evaluations.yml``: one, or one per config of a mix."""
        return self.selection.budget

    @property
    def eval_time_s(self) -> float:
        return self.selection.eval_time_s

    def restore(self) -> None:
        """Take the history, the best checkpoint's key and the budget from the run folder's
        ``evaluations.yml`` (a resumed run goes on judging against the same budget)."""
        self.selection.restore()
        self.last_eval = int(self.history[-1]["timesteps"]) if self.history else 0

    def _on_training_start(self) -> None:
        if not self.selection.has_budget:  # a resumed run's budget came with its evaluations
            self.selection.compute_budget()

    def _on_step(self) -> bool:
        if self.num_timesteps - self.last_eval >= self.freq:
            self.evaluate()
            self.selection.check_stop()  # the stopping rule (training/stopping.py) ends learn() here
        return True

    def _on_training_end(self) -> None:
        if self.last_eval != self.num_timesteps or self.selection.best_key is None:
            self.evaluate()
        # SB3 dumps the logger only between rollouts: without this the final evaluation (the only
        # one of a run shorter than eval.freq_timesteps) never reaches TensorBoard.
        self.logger.dump(step=self.num_timesteps)

    def _controller(self, config: SwarmConfig, stats: Any) -> PPOController:
        """The current policy as a deterministic controller on ``config``."""
        reference = None
        if self.residual_scale is not None:
            reference, _ = budget_controller(self.reference, config)
        if self.memory is not None and self.memory.kind != "none":
            return memory_controller(self.model, self.memory, swarm_env.obs_layout(config).size, normalizer=stats,
                                     block_rows=config.n_robots)
        return PPOController(self.model, normalizer=stats, reference=reference, residual_scale=self.residual_scale,
                             gate=self.gate, block_rows=config.n_robots)

    def evaluate(self) -> None:
        self.last_eval = self.num_timesteps
        stats = frozen_normalizer(self.vecnorm)
        row = self.selection.evaluate(self.num_timesteps, lambda config: self._controller(config, stats), "ppo",
                                      lambda: self.folder.save_model(self.model, self.vecnorm, prefix="best_"))
        for name, value in logged_scalars(row).items():  # with robot types, the row's values by type too
            self.logger.record(f"eval/{name}", value)
