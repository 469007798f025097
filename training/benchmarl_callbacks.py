"""The BenchMARL callback of ``swarm-train --backend benchmarl``: checkpoint selection on the
selection seeds, by the rule and records of the SB3 backend (:mod:`training.selection`).

:class:`SelectionCallback` evaluates the current policy after the optimiser steps of a batch
(``on_train_end``) once the robot-step count has reached the next multiple of
``eval.freq_timesteps`` (so evaluations fall on whole batches: the first batch end at or past
each multiple), and after the last batch.  The policy acts as :func:`training.benchmarl_policy.
load_policy` makes it act (:class:`~training.benchmarl_policy.BenchmarlController`:
``ExplorationType.DETERMINISTIC``, eval mode, no gradients) on ``eval.episodes`` episodes of the
training config from seeds ``eval.seed + k``, stepped together; the budget (the reference
controller on the same seeds) is computed before the first evaluation.  The best checkpoint so
far is ``best_policy.pt`` (the policy module, written atomically, its sha256 in ``status.yml``);
every evaluation is a row of ``evaluations.yml`` and goes to TensorBoard as
``selection/<metric>`` at BenchMARL's iteration (:func:`training.selection.logged_scalars`: with
several robot types also ``selection/energy_j``, ``selection/collisions_type_A_B`` and
``selection/energy_j_type_A``, ``selection/success_rate_type_A``).

:class:`TrainingEpisodes` logs the training episodes' team figures after each collected batch,
SB3's ``team/`` scalars (:class:`training.callbacks.TeamMetrics`) by the same definition
(:func:`swarm_env.metrics.episode_team`): ``team/deviation_m``, ``team/near_miss_events``,
``team/collisions``, ``team/distance_travelled_m``, ``team/min_separation_m``, ``team/length`` and
with several robot types ``team/collisions_type_A_B``, ``team/energy_j_type_A`` and
``team/success_rate_type_A``, the means over the batch's finished episodes (BenchMARL's
TensorBoard logger writes the tag ``team_<name>``).  Imports BenchMARL.
"""

from __future__ import annotations

from typing import Any

from benchmarl.experiment.callback import Callback

from swarm_env import SwarmConfig
from swarm_env.files import atomic_path

from .benchmarl_policy import BEST_POLICY_MODULE, BenchmarlController, discrete_outputs
from .run_folder import RunFolder
from .selection import Selection, logged_scalars, team_means

__all__ = ["SelectionCallback", "TrainingEpisodes"]


def collector_env(experiment: Any) -> Any:
    """The :class:`swarm_env.torchrl.SwarmTorchRLEnv` under the transforms of the env the training
    episodes run in: the collector's, or BenchMARL's ``rollout_env`` when it collects with
    gradients (None if there is no such env)."""
    from swarm_env.torchrl import SwarmTorchRLEnv

    collector = getattr(experiment, "collector", None)
    env = getattr(collector, "env", None) if collector is not None else getattr(experiment, "rollout_env", None)
    # not hasattr: a TransformedEnv reads its base env's attributes, but setting one sets its own
    while env is not None and not isinstance(env, SwarmTorchRLEnv):
        env = getattr(env, "base_env", None)
    return env


class TrainingEpisodes(Callback):
    """Logs the training episodes' team figures as ``team/<name>`` after each batch (see the
    module docstring)."""

    def __getstate__(self) -> dict[str, Any]:
        # BenchMARL pickles its callbacks into benchmarl/.../config.pkl at set-up: not the experiment
        return {**self.__dict__, "experiment": None}

    def on_setup(self) -> None:
        env = collector_env(self.experiment)
        if env is not None:
            env.episode_teams = []  # the env keeps each finished episode's team figures from now on

    def on_batch_collected(self, batch: Any) -> None:
        env = collector_env(self.experiment)
        teams = [] if env is None or env.episode_teams is None else env.episode_teams
        if env is not None:
            env.episode_teams = []
        means = team_means(teams)
        if means:
            self.experiment.logger.log({f"team/{name}": value for name, value in means.items()},
                                       step=self.experiment.n_iters_performed)


class SelectionCallback(Callback):
    """Periodic evaluation of a BenchMARL experiment's policy; keeps ``best_policy.pt``."""

    def __init__(self, config: SwarmConfig, folder: RunFolder, eval_hp: dict[str, Any], obs_size: int,
                 shared: bool, group_by: str = "all") -> None:
        from swarm_env.torchrl import agent_groups

        super().__init__()
        self.config = config
        self.groups = None if group_by == "all" else agent_groups(config, group_by)
        """The agent groups of per-type policies (None: one group of every robot)."""
        self.folder = folder
        self.freq = int(eval_hp["freq_timesteps"])
        self.obs_size = int(obs_size)
        self.shared = bool(shared)
        self.selection = Selection([config], folder, eval_hp, None)
        self.last_eval = 0

    def __getstate__(self) -> dict[str, Any]:
        # BenchMARL pickles its callbacks into benchmarl/.../config.pkl at set-up: not the experiment
        return {**self.__dict__, "experiment": None}

    def restore(self) -> None:
        """Take the evaluations so far from the run folder's ``evaluations.yml`` (a resumed run)."""
        self.selection.restore()
        self.last_eval = int(self.selection.history[-1]["timesteps"]) if self.selection.history else 0

    @property
    def eval_time_s(self) -> float:
        return self.selection.eval_time_s

    def on_train_end(self, training_td: Any, group: str) -> None:
        experiment = self.experiment
        if group != list(experiment.train_group_map)[-1]:  # after the last group's optimiser steps
            return
        timesteps = int(experiment.total_frames) * self.config.n_robots
        last_batch = experiment.n_iters_performed + 1 >= experiment.config.get_max_n_iters(experiment.on_policy)
        if timesteps // self.freq > self.last_eval // self.freq or (last_batch and timesteps != self.last_eval):
            self.evaluate(timesteps)
            if not last_batch:  # the stopping rule (training/stopping.py) ends the experiment's loop here
                self.selection.check_stop()

    def evaluate(self, timesteps: int) -> dict[str, Any]:
        """Score the experiment's current policy at ``timesteps`` robot-steps (a row of ``evaluations.yml``)."""
        experiment = self.experiment
        if not self.selection.has_budget:
            self.selection.compute_budget()
        self.last_eval = timesteps
        policy = experiment.policy
        training = policy.training
        policy.eval()
        try:
            row = self.selection.evaluate(
                timesteps,
                lambda config: BenchmarlController(policy, self.config.n_robots, self.obs_size, self.shared,
                                                   name="benchmarl", block_rows=config.n_robots, groups=self.groups,
                                                   **discrete_outputs(self.config, config)),
                "benchmarl", self._save_best)
        finally:
            policy.train(training)
        experiment.logger.log({f"selection/{name}": value for name, value in logged_scalars(row).items()},
                              step=experiment.n_iters_performed)
        return row

    def _save_best(self) -> None:
        import torch

        with atomic_path(self.folder.path / BEST_POLICY_MODULE) as temporary:
            torch.save(self.experiment.policy, temporary)
        self.folder.record_saved(BEST_POLICY_MODULE)

