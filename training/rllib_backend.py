"""``swarm-train --backend rllib``: RLlib PPO with one policy shared by every robot, sampled by
several env runners, locally or on a Ray cluster; and loading the trained module back as a
controller (``swarm-eval --policy rllib:RUN_FOLDER``).

:class:`RLlibBackend` in the run loop of every backend (:mod:`training.run_loop`): env config
(scenario + ``--set``) -> hyperparameters (``training/hyperparams/rllib.yml``, ``default`` merged
with the scenario's key, then ``--hp``) -> the run folder's start records (the loop's) -> Ray
(``--ray-address``: join that cluster; otherwise a local instance on loopback) -> ``PPOConfig`` on
:class:`training.rllib_env.SwarmRobotsVectorEnv` (every robot a sub-environment of one vector
env per runner, ``copies_per_runner`` copies stepped as one batch; the fast way to feed RLlib,
see that module) -> ``train()`` until ``--timesteps`` robot-steps -> checkpoint, the selection's
evaluation of the final policy, TensorBoard scalars, ``timing.yml``.

The code runs unchanged on a cluster: every node needs this package installed (the env
runners import :mod:`training.rllib_env`); the env runners are Ray actors that Ray places
on the cluster's nodes (one CPU each), the learner runs in the driver.  ``timing.yml`` lists
each env runner's node, its sampled env-steps and its sampling rate (``env_runners``) and the
sum per node (``env_steps_by_node``).

Periodic checkpoints (``--checkpoint-every`` seconds, ``--checkpoint-rollouts`` training
iterations, and one before the first): ``checkpoints/<timesteps>/algorithm/``
(``Algorithm.save_to_path``), by the run folder's rules; ``--resume`` restores the algorithm from
it, with env runners seeded afresh (:func:`training.run_loop.resume_seed`; not bit for bit).

Run folder (refused if not empty, unless ``--overwrite``; ``--resume`` from a periodic checkpoint):
``status.yml`` (state; the sha256 of the checkpoint folder, checked by the loader),
``config.yml``, ``args.yml``, ``command.txt``, ``hyperparams.yml``, ``policy.yml`` (observation
layout; ``backend: rllib``), ``checkpoint/`` (``Algorithm.save_to_path``; the module the loader
reads is ``checkpoint/learner_group/learner/rl_module/default_policy``), ``evaluations.yml``
(:mod:`training.selection`'s format: rule, budget, one row, the final policy on ``eval.episodes``
seeds from ``eval.seed``), ``tb/``
(per-iteration returns, losses, throughput; the training episodes' team figures under ``team/``,
SB3's names and definition, with several robot types also by type: :func:`log_training_episodes`; the final
evaluation under ``eval/``, with several robot types its values by type too: :func:`log_evaluation`),
``timing.yml``.

Loaded policies act deterministically (the Gaussian's mean, clipped to [-1, 1]) on each robot's
row alone, so any robot count with the same observation layout runs.
"""

from __future__ import annotations

import argparse
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

import swarm_env
from swarm_env import SwarmEnv
from swarm_env.files import atomic_directory

from . import run_folder
from .extras import require_extra
from .hyperparameters import RLLIB_RULES, apply_overrides, check_hyperparams, read_table
from .ray_cluster import init_ray, prepare_environment
from .run_folder import RunFolder, check_layout
from .run_loop import DISCRETE_HINT, PROG, PeriodicSave, RunSpec, resolved_args, resume_seed
from .selection import Selection, logged_scalars, team_means

__all__ = ["HYPERPARAMS_FILE", "RLlibBackend", "RLlibController", "build_config", "load_policy", "log_evaluation",
           "log_training_episodes"]

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "rllib.yml"
CHECKPOINT_DIR = "algorithm"
"""The folder of a periodic checkpoint (``checkpoints/<timesteps>/algorithm``): ``Algorithm.save_to_path``."""
ENV_NAME = "swarm_env_robots"
"""The name :func:`train` registers :func:`training.rllib_env.env_creator` under."""
MODULE_PATH = ("checkpoint", "learner_group", "learner", "rl_module", "default_policy")


def load_hyperparams(path: str | Path, scenario: str, overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """``rllib.yml``'s ``default`` merged with the scenario's key, ``--hp`` applied, checked
    (:data:`training.hyperparameters.RLLIB_RULES`)."""
    hp = apply_overrides(read_table(path, scenario), overrides)
    check_hyperparams(hp, RLLIB_RULES)
    return hp


def build_config(config: swarm_env.SwarmConfig, hp: dict[str, Any], seed: int) -> Any:
    """The ``PPOConfig`` of a run: one shared policy over every robot's sub-environment."""
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig
    from ray.tune.registry import register_env

    from .rllib_env import env_creator
    from .rllib_runner import SwarmEnvRunner

    register_env(ENV_NAME, env_creator)
    runner = hp["runner"]
    return (
        PPOConfig()
        .environment(ENV_NAME, env_config={"swarm_config": config.to_dict()},
                     normalize_actions=False, clip_actions=False)  # Box(-1, 1): the env clips
        .env_runners(
            num_env_runners=int(hp["env_runners"]),
            num_envs_per_env_runner=int(hp["copies_per_runner"]) * config.n_robots,
            gym_env_vectorize_mode="vector_entry_point",
            env_runner_cls=SwarmEnvRunner,
            rollout_fragment_length=runner.get("rollout_fragment_length", "auto"),
            num_cpus_per_env_runner=runner.get("num_cpus_per_env_runner", 1),
        )
        .learners(num_learners=0)
        .training(**hp["ppo"])
        .rl_module(model_config=DefaultModelConfig(**hp["model"]))
        .debugging(seed=int(seed))
        .reporting(metrics_num_episodes_for_smoothing=10)
    )


class RLlibBackend:
    """The :class:`training.run_loop.Backend` of RLlib PPO."""

    name = "rllib"

    def require(self) -> None:
        prepare_environment()  # read by Ray when it is imported: set before the first import
        require_extra("the RLlib backend", "rllib", "ray", "ray.rllib", "torch")

    def configure(self, args: argparse.Namespace) -> RunSpec:
        config = swarm_env.make_config(args.scenario, n_robots=args.n_robots, **dict(args.overrides))
        if config.control.action_type == "discrete":
            raise ValueError(DISCRETE_HINT.format(backend="rllib"))
        path = args.hyperparams or HYPERPARAMS_FILE
        hp = load_hyperparams(path, args.scenario, args.hp_overrides)
        if args.env_runners is not None:
            hp["env_runners"] = int(args.env_runners)
        if args.n_envs is not None:
            hp["copies_per_runner"] = int(args.n_envs)
        resolved = resolved_args(args, hyperparams=run_folder.recorded_path(path), n_envs=hp["copies_per_runner"],
                                 env_runners=hp["env_runners"], n_robots=config.n_robots)
        return RunSpec(args=args, configs=[config], hp=hp, resolved_args=resolved, algo="ppo")

    def prepare(self, spec: RunSpec, folder: RunFolder) -> RLlibLearner:
        return RLlibLearner(spec, folder)


class RLlibLearner:
    """RLlib's PPO ``Algorithm`` of a run, on Ray (started here, or joined: ``--ray-address``).

    The selection (:class:`training.selection.Selection`) scores the final policy once, after
    training, and writes ``evaluations.yml`` in the format of every backend (its one row is the best).
    """

    saves_on_interrupt = False

    def __init__(self, spec: RunSpec, folder: RunFolder) -> None:
        import ray

        self.args, self.hp, self.config, self.folder = spec.args, spec.hp, spec.configs[0], folder
        self.sampled = self.sampled_at_start = int(folder.status["timesteps"]) if self.args.resume else 0
        self.lifetime_offset: int | None = 0 if not self.args.resume else None  # set by the first result
        self.checkpoints = PeriodicSave(self.args.checkpoint_every, self.args.checkpoint_rollouts)
        self.checkpoint_time_s = 0.0
        # a resumed part samples fresh episodes from seeds of its own (its state comes from the checkpoint)
        self.seed = resume_seed(self.args.seed, len(folder.status["resumes"]) + 1) if self.args.resume else self.args.seed
        self.history: list[dict[str, Any]] = []
        self.runners: list[dict[str, Any]] = []
        self.eval_s = 0.0
        self.algo = self.writer = None
        self.selection = Selection([self.config], folder, self.hp["eval"], None)
        self.started = init_ray(self.args.ray_address,
                                num_cpus=None if self.args.ray_address else max(2, self.hp["env_runners"]))
        self._ray = ray
        try:
            self.algo = build_config(self.config, self.hp, self.seed).build_algo()
            if self.args.resume:
                self._resume(spec)
            if not self.args.no_tb:
                from torch.utils.tensorboard import SummaryWriter

                self.writer = SummaryWriter(str(folder.path / "tb" / "rllib"))
        except BaseException:
            self.close()
            raise

    def _resume(self, spec: RunSpec) -> None:
        """Continue from the checkpoint ``status.yml`` names (the whole ``Algorithm``: module,
        optimiser, runners' connectors)."""
        folder = self.folder
        self.algo.restore_from_path(str((folder.resume_from / CHECKPOINT_DIR).resolve()))
        folder.status["resumes"].append({"at_timesteps": folder.status["timesteps"], "seed": self.seed,
                                         "exact": False, "command": spec.command})
        folder.mark_process()
        folder.set_state("training", folder.status["timesteps"])

    @property
    def timesteps(self) -> int:
        return self.sampled

    def save_checkpoint(self) -> None:
        """``checkpoints/<timesteps>/algorithm/`` (``Algorithm.save_to_path``), atomically, named in ``status.yml``."""
        start = time.perf_counter()
        self.folder.save_checkpoint_files(
            self.sampled, lambda temporary: self.algo.save_to_path(str((temporary / CHECKPOINT_DIR).resolve())))
        self.checkpoints.saved_now()
        self.checkpoint_time_s += time.perf_counter() - start

    def learn(self, timesteps: int) -> None:
        t_learn = time.perf_counter()
        if not self.args.resume:  # a run killed at any time from now on has a checkpoint to resume from
            self.save_checkpoint()
        while self.sampled < timesteps:
            result = self.algo.train()
            lifetime = int(result.get("num_env_steps_sampled_lifetime", result.get("env_runners", {}).get(
                "num_env_steps_sampled_lifetime", 0)))
            if self.lifetime_offset is None:  # a restored Algorithm may count from the checkpoint's steps or from 0
                self.lifetime_offset = self.sampled_at_start if lifetime <= self.sampled_at_start else 0
            self.sampled = lifetime + self.lifetime_offset
            if self.sampled < timesteps and self.checkpoints.due():
                self.save_checkpoint()
            row = _row(result, self.sampled, time.perf_counter() - t_learn)
            self.history.append(row)
            teams = _episode_teams(self.algo)
            if self.writer is not None:
                for key, value in row.items():
                    if key != "timesteps" and value is not None:
                        self.writer.add_scalar(key, value, self.sampled)
                log_training_episodes(self.writer, teams, self.sampled)
            if not self.args.no_progress:
                print(f"{PROG}: {self.sampled}/{timesteps} robot-steps, return {row.get('rollout/ep_rew_mean')}",
                      flush=True)

    def save(self, folder: RunFolder) -> None:
        """The checkpoint, then the selection's evaluation of the final policy."""
        with atomic_directory(folder.path / "checkpoint") as temporary:
            self.algo.save_to_path(str(temporary.resolve()))
        folder.record_saved("checkpoint")
        self.runners = _runner_stats(self.algo)
        module = self.algo.get_module()
        t_eval = time.perf_counter()
        self.selection.compute_budget()
        row = self.selection.evaluate(
            self.sampled, lambda config: RLlibController(module, name="rllib", block_rows=config.n_robots), "rllib",
            lambda: None)  # the one evaluation is of checkpoint/, saved above
        self.eval_s = time.perf_counter() - t_eval
        if self.writer is not None:
            log_evaluation(self.writer, row, self.sampled)

    def timing(self, learn_wall_s: float, wall_s: float) -> dict[str, Any]:
        config, hp, runners = self.config, self.hp, self.runners
        env_steps = (self.sampled - self.sampled_at_start) // config.n_robots  # this process's (a resumed run's part)
        sample_s = max((r["sample_s"] for r in runners), default=0.0)
        timing = run_folder.timing_record(
            wall_s=wall_s, learn_wall_s=learn_wall_s, eval_time_s=0.0, bc_time_s=0.0,
            env_time_s=sum(r["env_s"] for r in runners) / max(1, len(runners)), reference_time_s=0.0,
            env_steps=env_steps, agent_steps=self.sampled, n_copies=hp["copies_per_runner"] * max(1, hp["env_runners"]),
            robots_per_copy=[config.n_robots], workers=hp["env_runners"], torch_threads=max(1, self.args.torch_threads),
        )
        by_node: dict[str, int] = defaultdict(int)
        for runner in runners:
            by_node[runner["node_id"]] += runner["env_steps"]
        timing.update(
            checkpoints=self.checkpoints.saved, checkpoint_time_s=round(self.checkpoint_time_s, 4), backend="rllib", final_eval_time_s=round(self.eval_s, 3), iterations=len(self.history),
            ray_address=self.args.ray_address or "local", env_runners=runners, env_steps_by_node=dict(by_node),
            sampling_env_steps_per_s_per_runner=[r["env_steps_per_s"] for r in runners],
            slowest_runner_sample_s=round(sample_s, 3),
            definitions=run_folder.TIMING_DEFINITIONS + "; rllib: env_time_s = mean over the env runners of the time "
            "inside the env's step/reset (they sample in parallel, beside the learner in the driver); env_runners[k]: "
            "env-steps a runner sampled, its sample() time and rate; final_eval_time_s: the selection's budget and "
            "evaluation of the final policy, after learn_wall_s",
        )
        return timing

    def summary(self, timing: dict[str, Any], folder: RunFolder) -> list[str]:
        best = self.selection.best_row()
        return [f"{PROG}: RLlib PPO {self.sampled} robot-steps ({timing['env_steps']} env-steps) in "
                f"{timing['learn_wall_s']:.1f} s ({timing['env_steps_per_s']:.0f} env-steps/s, "
                f"{timing['agent_steps_per_s']:.0f} robot-steps/s) with {self.hp['env_runners']} env runner(s) on "
                f"{len(timing['env_steps_by_node'])} node(s); sampling per runner "
                f"{', '.join(f'{r:.0f}' for r in timing['sampling_env_steps_per_s_per_runner'])} env-steps/s; final "
                f"deviation {best['deviation_m']:.3f} m; files in {folder.path}"]

    def close(self) -> None:
        if self.algo is not None:
            self.algo.stop()
            self.algo = None
        if self.writer is not None:
            self.writer.close()
            self.writer = None
        if self.started:
            self._ray.shutdown()
            self.started = False


def log_evaluation(writer: Any, row: dict[str, Any], timesteps: int) -> None:
    """The selection's evaluation ``row`` as ``eval/<name>`` scalars at ``timesteps`` robot-steps
    (``writer``: a TensorBoard ``SummaryWriter``), the names SB3's ``eval/`` uses
    (:func:`training.selection.logged_scalars`: with several robot types its values by type too)."""
    for name, value in logged_scalars(row).items():
        writer.add_scalar(f"eval/{name}", value, timesteps)


def log_training_episodes(writer: Any, teams: list[dict[str, float]], timesteps: int) -> None:
    """The team figures of the training episodes of one ``train()`` iteration, ``teams`` (one dict
    per episode, :func:`swarm_env.metrics.episode_team`: the team totals, ``length``, with several
    robot types the metrics by type), as their means ``team/<name>`` at ``timesteps`` robot-steps:
    SB3's ``team/`` scalars (:class:`training.callbacks.TeamMetrics`,
    :func:`training.selection.team_means`).  Nothing for an iteration that ended no episode."""
    for name, value in team_means(teams).items():
        writer.add_scalar(f"team/{name}", value, timesteps)


def _episode_teams(algo: Any) -> list[dict[str, float]]:
    """The team figures of the episodes the env runners ended since the last call (each runner
    empties its env's list: :meth:`training.rllib_runner.SwarmEnvRunner.swarm_episode_teams`)."""
    group = algo.env_runner_group
    kept = group.foreach_env_runner(lambda runner: runner.swarm_episode_teams(),
                                    local_env_runner=group.num_remote_env_runners() == 0)
    return [team for runner in kept for team in runner]


def _row(result: dict[str, Any], sampled: int, elapsed_s: float) -> dict[str, Any]:
    """TensorBoard scalars of one ``train()`` result."""
    runners = result.get("env_runners", {})
    learner = result.get("learners", {}).get("default_policy", {})

    def number(value: Any) -> float | None:
        try:
            value = float(value)
        except (TypeError, ValueError):
            return None
        return value if np.isfinite(value) else None

    return {
        "timesteps": sampled,
        "rollout/ep_rew_mean": number(runners.get("episode_return_mean")),
        "rollout/ep_len_mean": number(runners.get("episode_len_mean")),
        "train/policy_loss": number(learner.get("policy_loss")),
        "train/value_loss": number(learner.get("vf_loss")),
        "train/entropy": number(learner.get("entropy")),
        "train/mean_kl": number(learner.get("mean_kl_loss")),
        "time/robot_steps_per_s": number(sampled / max(elapsed_s, 1e-9)),
    }


def _runner_stats(algo: Any) -> list[dict[str, Any]]:
    """Each remote env runner's node and sampling totals (the local runner when there is none)."""
    group = algo.env_runner_group
    stats = group.foreach_env_runner(lambda runner: runner.swarm_stats(), local_env_runner=group.num_remote_env_runners() == 0)
    return [s for s in stats if s is not None]


# ------------------------------------------------------------------------------------------------
# Loading a trained module as a controller
# ------------------------------------------------------------------------------------------------


class RLlibController:
    """An RLlib RLModule (one policy for every robot) behind the Controller interface: the mean
    of its Gaussian, clipped to [-1, 1] (deterministic).

    ``block_rows`` (the robot count of one episode) runs the module on blocks of that many rows
    (:func:`training.policies.act_in_blocks`), so that a batch of several episodes' robots gives
    each episode's actions bit for bit as alone on any CPU; None runs each call as one block.
    """

    def __init__(self, module: Any, name: str = "rllib", *, block_rows: int | None = None) -> None:
        if block_rows is not None and (isinstance(block_rows, bool) or not isinstance(block_rows, int) or block_rows < 1):
            raise ValueError(f"block_rows = {block_rows!r} is invalid: must be an integer >= 1 (robots of one episode) or None")
        self.module = module
        self.name = name
        self.block_rows = block_rows

    @property
    def rows_independent(self) -> bool:
        """The MLP acts on each robot's row alone, and with ``block_rows`` the shapes of its
        matrix products do not depend on how many episodes are batched (torch's kernels round
        by shape); without it, False."""
        return self.block_rows is not None

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        pass

    def _means(self, rows: np.ndarray) -> np.ndarray:
        import torch

        out = self.module.forward_inference({"obs": torch.from_numpy(rows)})
        dist = self.module.get_inference_action_dist_cls().from_logits(out["action_dist_inputs"])
        return dist.to_deterministic().sample().numpy()

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch

        from .policies import act_in_blocks

        obs = np.ascontiguousarray(obs, dtype=np.float32)
        with torch.no_grad():
            action = self._means(obs) if self.block_rows is None else act_in_blocks(self._means, obs, self.block_rows)
        return np.clip(action.astype(np.float32), -1.0, 1.0)


def load_policy(path: str | Path, env: SwarmEnv) -> RLlibController:
    """The RLlib run folder ``path`` as a controller for ``env`` (declared as the ``rllib`` entry
    point of ``swarm_env.policy_loaders``); checks the observation layout."""
    prepare_environment()  # read by Ray when it is imported: set before the first import
    require_extra("the RLlib policy loader", "rllib", "torch", "ray.rllib.core.rl_module.rl_module")
    import torch
    from ray.rllib.core.rl_module.rl_module import RLModule

    folder = Path(path)
    module_dir = folder.joinpath(*MODULE_PATH)
    if not module_dir.is_dir():
        raise FileNotFoundError(f"no RLlib module at {str(module_dir)!r} (a swarm-train --backend rllib run folder)")
    records = RunFolder.read(folder)
    records.require_backend("rllib", default="sb3")
    records.check_model(folder / MODULE_PATH[0])  # saved by the run its status.yml records, unchanged since
    check_layout(records.expected_layout(), env.obs_layout, module_dir)
    torch.set_num_threads(1)
    module = RLModule.from_checkpoint(str(module_dir.resolve()))
    module.eval()
    return RLlibController(module, name=f"rllib:{folder}", block_rows=env.config.n_robots)
