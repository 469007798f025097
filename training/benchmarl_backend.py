"""``swarm-train --backend benchmarl``: BenchMARL's algorithms (MAPPO, IPPO, MASAC, ..., and the
value-based QMIX, VDN, IQL) on the swarm's task family (:mod:`training.benchmarl_tasks`).  Loading a trained policy back as a
controller is :mod:`training.benchmarl_policy` (re-exported here).

:class:`BenchmarlBackend` in the run loop of every backend (:mod:`training.run_loop`): env config
(scenario + ``--set``) -> hyperparameters (``training/hyperparams/benchmarl.yml``: ``default``
merged with the scenario's key, then ``--hp``; sections ``experiment``, ``model``,
``critic_model``, ``algorithms.<algo>``, ``eval``) -> the run folder's start records (the loop's)
-> BenchMARL's ``Experiment`` on :func:`swarm_env.torchrl_env` with ``n_copies`` copies in one
batch and the checkpoint-selection callback -> ``run`` -> the final policy (``policy.pt``),
TensorBoard logs moved to ``tb/``, ``timing.yml``.

Actions: the config's ``action_type`` decides, and BenchMARL runs the variant of the algorithm
for it (``--set action_type=discrete`` makes MAPPO and IPPO the discrete ones, on
``swarm_env.action_table``); the value-based algorithms (:data:`DISCRETE_ONLY`) have no
continuous form, so for them a continuous config is switched to ``action_type=discrete`` (the
run's ``config.yml`` records it).

``--timesteps`` counts robot-steps, as in every backend: BenchMARL's ``max_n_frames`` (steps of
one copy) is ``timesteps / N``, rounded up to whole batches.

Checkpoint selection is every backend's (:mod:`training.selection`;
:class:`training.benchmarl_callbacks.SelectionCallback`): every ``eval.freq_timesteps``
robot-steps, rounded up to whole batches (the evaluation falls after the optimiser steps of the
first batch at or past each multiple), and after the last batch, the current policy acts
deterministically (as :func:`training.benchmarl_policy.load_policy` makes it act) for
``eval.episodes`` episodes of the training config from seeds ``eval.seed + k`` (2000 on: the
selection range); the best policy so far is ``best_policy.pt``.  BenchMARL's own evaluation
(``experiment.evaluation*``, its own seeds) runs beside it unchanged, for its TensorBoard curves.

Periodic checkpoints (``--checkpoint-every`` seconds, ``--checkpoint-rollouts`` batches, and one
before the first batch): ``checkpoints/<timesteps>/experiment.pt``, BenchMARL's
``Experiment.state_dict()`` (networks, losses, collector, counters; the on-policy batch left out),
by the run folder's rules (:meth:`training.run_folder.RunFolder.save_checkpoint_files`).
``--resume`` loads it into a new experiment whose env copies start fresh episodes from a seed of
their own (:func:`training.run_loop.resume_seed`): the resumed run goes on, not bit for bit.

Run folder (refused if not empty, unless ``--overwrite``; ``--resume`` from a periodic checkpoint): the loop's
records (``policy.yml`` with ``backend: benchmarl`` and ``share_policy_params``), ``policy.pt``
(the final BenchMARL policy module, pickled whole with ``torch.save``), ``best_policy.pt`` (the
module at the best evaluation), ``benchmarl/`` (BenchMARL's experiment folder: its checkpoint and
``config.pkl``), ``tb/`` (BenchMARL's TensorBoard scalars and the selection's
``selection_<metric>``), ``timing.yml`` (``eval_time_s`` = BenchMARL's evaluations,
``benchmarl_eval_time_s``, + the selection's, ``selection_eval_time_s``).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import shutil
import time
from pathlib import Path
from typing import Any

import swarm_env
from swarm_env.config import ActionType
from swarm_env.files import atomic_path

from . import run_folder
from .benchmarl_policy import BEST_POLICY_MODULE, POLICY_MODULE, BenchmarlController, load_policy
from .extras import require_extra
from .hyperparameters import (BENCHMARL_RULES, EVAL_KEYS, apply_overrides, check_hyperparams, check_physics_available,
                              check_sensing_available, read_table)
from .memory import parse_policy_memory
from .run_folder import RunFolder
from .run_loop import PROG, PeriodicSave, RunSpec, resolved_args, resume_seed, with_torch_threads

__all__ = ["ALGORITHMS", "BEST_POLICY_MODULE", "DISCRETE_ONLY", "HYPERPARAMS_FILE", "POLICY_MODULE", "BenchmarlBackend",
           "BenchmarlController", "build_experiment", "frames_for", "load_hyperparams", "load_policy"]

BC_POLICY_MODULE = "bc_policy.pt"
"""The actor behaviour cloning made (``--bc-steps``), saved before the first batch."""
BC_REFERENCE = "potential-field"
"""The controller ``--bc-steps`` clones (the sb3 backend's default ``reference``)."""

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "benchmarl.yml"
CHECKPOINT_FILE = "experiment.pt"
"""The file of a periodic checkpoint: BenchMARL's ``Experiment.state_dict()`` (``torch.save``)."""

ALGORITHMS = {
    "mappo": "MappoConfig",
    "ippo": "IppoConfig",
    "masac": "MasacConfig",
    "isac": "IsacConfig",
    "maddpg": "MaddpgConfig",
    "iddpg": "IddpgConfig",
    "qmix": "QmixConfig",
    "vdn": "VdnConfig",
    "iql": "IqlConfig",
}
"""``--algo`` names of the backend -> BenchMARL's algorithm config classes."""

DISCRETE_ONLY = ("qmix", "vdn", "iql")
"""The value-based algorithms: discrete actions only (the env is switched to ``action_type=discrete``)."""

def load_hyperparams(path: str | Path, scenario: str, algo: str, overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """The merged hyperparameters of one run: ``n_copies``, ``experiment``, ``model``,
    ``critic_model`` and ``algorithm`` (the ``algorithms.<algo>`` section)."""
    table = read_table(path, scenario)
    algorithms = table.pop("algorithms", {}) or {}
    if algo not in ALGORITHMS:
        raise ValueError(f"--algo {algo!r} is not a BenchMARL algorithm of this backend; allowed: {', '.join(ALGORITHMS)}")
    hp = {**table, "algorithm": dict(algorithms.get(algo) or {})}
    # --hp algorithm.KEY may set a field the table leaves at BenchMARL's default
    known = _dataclass_fields(algo)
    for dotted, _ in overrides:
        section, _, key = dotted.partition(".")
        if section == "algorithm" and key in known and key not in hp["algorithm"]:
            hp["algorithm"][key] = None
    hp = apply_overrides(hp, overrides)
    check_hyperparams(hp, BENCHMARL_RULES)
    _check_eval_section(hp["eval"])
    return hp


def _check_eval_section(section: dict[str, Any]) -> None:
    """ValueError naming an unknown or missing key of the ``eval`` section (its values are
    checked by ``BENCHMARL_RULES``), or a budget controller that is not registered."""
    from baselines import REGISTRY

    known = [key.partition(".")[2] for key in EVAL_KEYS]
    unknown = sorted(set(section) - set(known))
    missing = [key for key in known if key not in section and key != "stop_rule"]  # stop_rule: optional, off
    if unknown or missing:
        raise ValueError(f"hyperparameter eval.{(unknown or missing)[0]}: {'unknown' if unknown else 'missing'} key of "
                         f"the eval section; keys: {', '.join(known)}")
    budget_from = section["budget_from"]
    if budget_from is not None and budget_from not in REGISTRY:
        raise ValueError(f"eval.budget_from = {budget_from!r} is not in baselines.REGISTRY (have: "
                         f"{', '.join(sorted(REGISTRY))}); or null for potential-field")


def _dataclass_fields(algo: str) -> set[str]:
    try:
        import benchmarl.algorithms as algorithms
    except ImportError:
        return set()
    return {f.name for f in dataclasses.fields(getattr(algorithms, ALGORITHMS[algo]))}


def _set_fields(config: Any, values: dict[str, Any], section: str) -> Any:
    """Set dataclass fields from a plain mapping; ValueError naming an unknown field."""
    names = {f.name for f in dataclasses.fields(config)}
    for key, value in values.items():
        if key not in names:
            raise ValueError(f"hyperparameter {section}.{key}: unknown field of {type(config).__name__}; "
                             f"fields: {', '.join(sorted(names))}")
        setattr(config, key, value)
    return config


def _model_config(values: dict[str, Any], section: str, fast_tanh: bool = False) -> Any:
    """BenchMARL's ``MlpConfig`` of a ``model``/``critic_model`` section; ``fast_tanh`` (``--fast-tanh``)
    makes a tanh activation :class:`training.fast_ops.FastTanh` (not bit-identical to ``nn.Tanh``)."""
    from benchmarl.models.mlp import MlpConfig

    from .hyperparameters import activations

    values = dict(values)
    activation = values.pop("activation", "tanh")  # checked by BENCHMARL_RULES
    config = MlpConfig.get_from_yaml()
    config.activation_class = activations()[activation]
    if fast_tanh and config.activation_class is activations()["tanh"]:
        from .fast_ops import FastTanh

        config.activation_class = FastTanh
    return _set_fields(config, values, section)


def _recurrent_model_config(values: dict[str, Any], memory: str) -> Any:
    """The actor of ``--policy-memory gru|lstm``: BenchMARL's ``GruConfig`` / ``LstmConfig`` (its
    packaged defaults: 128 units, 1 layer), whose own MLP after the recurrent layer takes the
    ``model`` section's ``num_cells`` and ``activation`` (the MLP actor's)."""
    from benchmarl.models.gru import GruConfig
    from benchmarl.models.lstm import LstmConfig

    from .hyperparameters import activations

    values = dict(values)
    config = (GruConfig if memory == "gru" else LstmConfig).get_from_yaml()
    config.mlp_activation_class = activations()[values.pop("activation", "tanh")]
    if "num_cells" in values:
        config.mlp_num_cells = list(values.pop("num_cells"))
    if values:
        raise ValueError(f"hyperparameter model.{sorted(values)[0]}: --policy-memory {memory} takes model.num_cells and "
                         "model.activation only (the MLP after the recurrent layer)")
    return config


def build_experiment(config: swarm_env.SwarmConfig, algo: str, hp: dict[str, Any], seed: int, frames: int,
                     save_folder: Path, tensorboard: bool, callbacks: list[Any] = (), memory: str = "none",
                     group_by: str = "all", fast_tanh: bool = False) -> Any:
    """BenchMARL's ``Experiment`` of one run (nothing run yet), with ``callbacks``; ``memory``
    (``--policy-memory``: none, gru, lstm) picks the actor (the critic stays an MLP); ``group_by``
    (``--group-by``: all, type) the agent groups, each with its own policy; ``fast_tanh``
    (``--fast-tanh``) the MLPs' tanh kernel (:mod:`training.fast_ops`).

    A feed-forward on-policy run (mappo, ippo) keeps only the keys its loss reads in the batch it
    samples minibatches from (:func:`slim_on_policy_batch`): the same numbers, fewer copies."""
    import benchmarl.algorithms as algorithms
    from benchmarl.experiment import Experiment, ExperimentConfig

    from .benchmarl_tasks import task_for

    task_config = {"swarm_config": config.to_dict(), "physics": hp.get("physics", "exact")}
    if hp.get("sensing", "exact") != "exact":  # the default runs' task config as it always was
        task_config["sensing"] = hp["sensing"]
    if group_by != "all":  # the default runs' task config as it always was
        task_config["group_by"] = group_by
    task = task_for(config.scenario, task_config)
    experiment_config = _set_fields(ExperimentConfig.get_from_yaml(), hp["experiment"], "experiment")
    experiment_config.on_policy_n_envs_per_worker = int(hp["n_copies"])
    experiment_config.off_policy_n_envs_per_worker = int(hp["n_copies"])
    experiment_config.max_n_frames = int(frames)
    experiment_config.loggers = ["tensorboard"] if tensorboard else []
    experiment_config.save_folder = str(save_folder)
    algorithm_config = _set_fields(getattr(algorithms, ALGORITHMS[algo]).get_from_yaml(), hp["algorithm"], "algorithm")
    # BenchMARL wraps a recurrent actor's env in a second TransformedEnv (its RNN transforms):
    # say that torchrl's default, unwrapping the nested one, is meant (else a FutureWarning)
    from torchrl._utils import set_auto_unwrap_transformed_env

    model_config = (_model_config(hp["model"], "model", fast_tanh) if memory == "none"
                    else _recurrent_model_config(hp["model"], memory))
    with set_auto_unwrap_transformed_env(True) if memory != "none" else contextlib.nullcontext():
        experiment = Experiment(
            task=task, algorithm_config=algorithm_config, model_config=model_config,
            critic_model_config=_model_config(hp["critic_model"], "critic_model", fast_tanh), seed=int(seed),
            config=experiment_config, callbacks=list(callbacks),
        )
    if algo in ON_POLICY and memory == "none":
        experiment.algorithm.process_batch = slim_on_policy_batch(experiment.algorithm.process_batch, experiment.losses)
    return experiment


ON_POLICY = ("mappo", "ippo")
"""The on-policy algorithms: one collected batch, ``on_policy_n_minibatch_iters`` epochs of minibatches over it."""


def loss_keys(loss: Any) -> list[Any]:
    """The keys a PPO loss reads from a batch whose advantage and value target are computed
    (``process_batch``): the actor's and the critic's inputs, action, old log-probability,
    advantage, value target and old value (PPO's clipped value loss)."""
    keys = [*loss.actor_network.in_keys, *loss.critic_network.in_keys]
    tensor_keys = loss.tensor_keys
    keys += [tensor_keys.action, tensor_keys.sample_log_prob, tensor_keys.advantage, tensor_keys.value_target,
             tensor_keys.value]
    return list(dict.fromkeys(keys))


def slim_on_policy_batch(process_batch: Any, losses: dict[str, Any]) -> Any:
    """``process_batch`` (GAE, value targets) followed by a ``select`` of :func:`loss_keys`.

    Why: BenchMARL extends the replay buffer with the whole batch (the ``next`` step, every info
    field, the logits) and each of the 40 minibatches gathers every key: 14 % of MAPPO's gradient
    steps at the study's sizes.  The loss reads the same values and the sampler draws the same
    indices (it sees only the batch size), so the run's numbers do not change."""

    def call(group: str, batch: Any) -> Any:
        processed = process_batch(group, batch)
        present = set(processed.keys(True, True))
        keys = [key for key in loss_keys(losses[group]) if key in present]
        return processed.select(*keys)

    return call


def frames_for(timesteps: int, n_robots: int, frames_per_batch: int) -> int:
    """BenchMARL frames for ``timesteps`` robot-steps, rounded up to whole batches."""
    batches = max(1, math.ceil(math.ceil(timesteps / n_robots) / frames_per_batch))
    return batches * frames_per_batch


class BenchmarlBackend:
    """The :class:`training.run_loop.Backend` of BenchMARL's algorithms."""

    name = "benchmarl"

    def require(self) -> None:
        require_extra("the BenchMARL backend", "benchmarl", "benchmarl", "torchrl")

    def configure(self, args: argparse.Namespace) -> RunSpec:
        config = swarm_env.make_config(args.scenario, n_robots=args.n_robots, **dict(args.overrides))
        if args.algo in DISCRETE_ONLY and config.control.action_type is not ActionType.DISCRETE:
            config = config.with_overrides(action_type="discrete")  # value-based: an index per robot
            print(f"{PROG}: {args.algo} is value-based: action_type = 'discrete' (swarm_env.action_table, "
                  f"{len(swarm_env.action_table(config))} commands)", flush=True)
        memory = str(parse_policy_memory(getattr(args, "policy_memory", None)))
        if getattr(args, "bc_steps", 0) and (args.algo not in ("mappo", "ippo") or memory != "none"
                                             or config.control.action_type is ActionType.DISCRETE):
            raise ValueError(f"--bc-steps: the benchmarl backend clones the controller into a feed-forward mappo or ippo "
                             f"actor with continuous actions (not {args.algo}, --policy-memory {memory}, "
                             f"action_type {config.control.action_type.value})")
        if memory != "none" and args.algo not in ("mappo", "ippo"):
            raise ValueError(f"--policy-memory {memory}: the benchmarl backend trains recurrent policies with mappo and "
                             f"ippo (not {args.algo})")
        group_by = str(getattr(args, "group_by", "all"))
        if group_by != "all" and memory != "none":
            raise ValueError(f"--group-by {group_by} with --policy-memory {memory}: per-type policies are feed-forward "
                             "(the recurrent actor takes one group)")
        from swarm_env.torchrl import agent_groups

        agent_groups(config, group_by)  # a type that cannot name a group is refused before training
        path = args.hyperparams if args.hyperparams else HYPERPARAMS_FILE
        hp = load_hyperparams(path, args.scenario, args.algo, args.hp_overrides)
        if args.n_envs is not None:
            hp["n_copies"] = int(args.n_envs)
        if getattr(args, "physics", None) is not None:
            hp["physics"] = args.physics
        check_physics_available(hp["physics"])
        if getattr(args, "sensing", None) is not None:
            hp["sensing"] = args.sensing
        sensing = str(hp.get("sensing", "exact"))  # a --hyperparams table written before the key existed: exact
        check_sensing_available(sensing)
        on_policy = args.algo in ("mappo", "ippo")
        batch = int(hp["experiment"]["on_policy_collected_frames_per_batch" if on_policy
                                      else "off_policy_collected_frames_per_batch"])
        if batch % int(hp["n_copies"]):
            raise ValueError(f"frames per batch ({batch}) must be a multiple of the env copies ({hp['n_copies']}, "
                             "n_copies or --n-envs)")
        frames = frames_for(args.timesteps, config.n_robots, batch)
        update_threads = max(1, args.update_threads if getattr(args, "update_threads", None) is not None
                             else args.torch_threads)
        resolved = resolved_args(args, hyperparams=run_folder.recorded_path(path), n_envs=int(hp["n_copies"]),
                                 physics=hp["physics"], sensing=sensing, update_threads=update_threads, n_robots=config.n_robots,
                                 frames=frames)
        return RunSpec(args=args, configs=[config], hp=hp, resolved_args=resolved, algo=args.algo,
                       policy_extra={"share_policy_params": bool(hp["experiment"].get("share_policy_params", True)),
                                     **({} if memory == "none" else {"policy_memory": memory}),
                                     **({} if group_by == "all" else {"group_by": group_by})})

    def prepare(self, spec: RunSpec, folder: RunFolder) -> BenchmarlLearner:
        return BenchmarlLearner(spec, folder)


class BenchmarlLearner:
    """BenchMARL's ``Experiment`` of a run, with the selection callback and the timers of
    ``timing.yml`` (BenchMARL's own evaluations, the learner's steps, the collector's env)."""

    saves_on_interrupt = False

    def __init__(self, spec: RunSpec, folder: RunFolder) -> None:
        from .benchmarl_callbacks import SelectionCallback, TrainingEpisodes

        args, hp, config = spec.args, spec.hp, spec.configs[0]
        self.args, self.hp, self.config, self.folder = args, hp, config, folder
        bm_folder = folder.path / "benchmarl"
        bm_folder.mkdir(exist_ok=args.resume)
        layout = swarm_env.obs_layout(config)
        group_by = str(getattr(args, "group_by", "all"))
        self.callback = SelectionCallback(config, folder, hp["eval"], layout.size,
                                          bool(hp["experiment"].get("share_policy_params", True)), group_by=group_by)
        # the training episodes' team figures under team/, as SB3's (with several robot types by type too)
        callbacks = [self.callback, TrainingEpisodes()]
        # a resumed part collects fresh episodes from seeds of its own (its networks come from the checkpoint)
        self.seed = resume_seed(args.seed, len(folder.status["resumes"]) + 1) if args.resume else args.seed
        self.experiment = experiment = build_experiment(
            config, args.algo, hp, self.seed, spec.resolved_args["frames"], bm_folder, tensorboard=not args.no_tb,
            callbacks=callbacks, memory=str(parse_policy_memory(getattr(args, "policy_memory", None))),
            group_by=group_by, fast_tanh=bool(getattr(args, "fast_tanh", False)))
        self.env_timer = _EnvTimer(experiment)
        self.benchmarl_eval_s = 0.0  # BenchMARL's own evaluations
        evaluate = experiment._evaluation_loop

        def timed_evaluation() -> None:
            start = time.perf_counter()
            evaluate()
            self.benchmarl_eval_s += time.perf_counter() - start

        experiment._evaluation_loop = timed_evaluation
        # the learner's share of the loop: GAE and value targets (process_batch), gradient steps
        self.learner_s = 0.0

        def timed(function: Any) -> Any:
            def call(*args: Any, **kwargs: Any) -> Any:
                start = time.perf_counter()
                try:
                    return function(*args, **kwargs)
                finally:
                    self.learner_s += time.perf_counter() - start

            return call

        self.update_threads = update_threads = spec.resolved_args["update_threads"]
        if update_threads != max(1, args.torch_threads):  # the learner's steps only; collection keeps --torch-threads
            experiment._optimizer_loop = with_torch_threads(experiment._optimizer_loop, update_threads)
            experiment.algorithm.process_batch = with_torch_threads(experiment.algorithm.process_batch, update_threads)
        experiment._optimizer_loop = timed(experiment._optimizer_loop)
        experiment.algorithm.process_batch = timed(experiment.algorithm.process_batch)

        # periodic checkpoints: BenchMARL offers one after every batch (its counters updated),
        # saved into the run folder by its rules when due by time or by batches
        self.checkpoints = PeriodicSave(args.checkpoint_every, args.checkpoint_rollouts)
        self.checkpoint_time_s = 0.0
        experiment.config.checkpoint_interval = experiment.config.collected_frames_per_batch(experiment.on_policy)
        experiment._save_experiment = self._offer_checkpoint
        if args.resume:
            self._resume(spec)
        elif getattr(args, "bc_steps", 0):
            self._behaviour_clone(args.bc_steps)
        self.frames_at_start = int(experiment.total_frames)

    def _behaviour_clone(self, steps: int) -> None:
        """Clone the reference controller into the actor before the first batch
        (:func:`training.warm_start.behaviour_clone_benchmarl`): ``bc.yml`` and the clone as
        ``bc_policy.pt`` (the policy MAPPO/IPPO fine-tunes from)."""
        import torch

        from .warm_start import behaviour_clone_benchmarl

        info = behaviour_clone_benchmarl(self.experiment.policy, self.config, int(self.hp["n_copies"]), BC_REFERENCE,
                                         steps, self.args.seed)
        self.folder.write_yaml("bc.yml", info)
        with atomic_path(self.folder.path / BC_POLICY_MODULE) as temporary:
            torch.save(self.experiment.policy, temporary)
        self.folder.record_saved(BC_POLICY_MODULE)
        print(f"{PROG}: behaviour cloning on {info['samples']} expert samples, {steps} steps: action MSE "
              f"{info['action_mse_first']:.4f} -> {info['action_mse_last']:.4f} ({info['bc_time_s']:.1f} s)", flush=True)

    def _resume(self, spec: RunSpec) -> None:
        """Continue from the checkpoint ``status.yml`` names: the experiment's state (networks,
        losses, collector, counters) and the selection's evaluations as they were then."""
        import torch

        folder, source = self.folder, self.folder.resume_from
        self.experiment.load_state_dict(torch.load(source / CHECKPOINT_FILE, weights_only=False, map_location="cpu"))
        saved_evaluations = source / "evaluations.yml"
        if saved_evaluations.is_file():
            folder.write_text("evaluations.yml", saved_evaluations.read_text(encoding="utf-8"))
        else:
            (folder.path / "evaluations.yml").unlink(missing_ok=True)
        self.callback.restore()
        folder.status["resumes"].append({"at_timesteps": folder.status["timesteps"], "seed": self.seed,
                                         "exact": False, "command": spec.command})
        folder.mark_process()
        folder.set_state("training", folder.status["timesteps"])

    def _offer_checkpoint(self) -> None:
        """BenchMARL's ``_save_experiment`` after a batch: a checkpoint when one is due."""
        experiment = self.experiment
        last = experiment.n_iters_performed >= experiment.config.get_max_n_iters(experiment.on_policy)
        if not last and self.checkpoints.due():  # the final policy.pt follows the last batch
            self.save_checkpoint()

    def save_checkpoint(self) -> None:
        """``checkpoints/<timesteps>/experiment.pt`` (BenchMARL's state dict), atomically, named in ``status.yml``."""
        import torch

        start = time.perf_counter()
        state = self.experiment.state_dict()
        self.folder.save_checkpoint_files(self.timesteps, lambda temporary: torch.save(state, temporary / CHECKPOINT_FILE))
        self.checkpoints.saved_now()
        self.checkpoint_time_s += time.perf_counter() - start

    @property
    def selection(self) -> Any:
        return self.callback.selection

    @property
    def timesteps(self) -> int:
        return int(self.experiment.total_frames) * self.config.n_robots

    def learn(self, timesteps: int) -> None:
        if not self.args.resume:  # a run killed at any time from now on has a checkpoint to resume from
            self.save_checkpoint()
        self.experiment.run()  # to the frames of the run (``timesteps`` rounded up to whole batches)

    def save(self, folder: RunFolder) -> None:
        import torch

        with atomic_path(folder.path / POLICY_MODULE) as temporary:
            torch.save(self.experiment.policy, temporary)
        folder.record_saved(POLICY_MODULE)
        _move_tensorboard(self.experiment, folder.path)

    def timing(self, learn_wall_s: float, wall_s: float) -> dict[str, Any]:
        experiment, config, selection_s = self.experiment, self.config, self.callback.eval_time_s
        env_steps = int(experiment.total_frames) - self.frames_at_start  # this process's (a resumed run's part)
        eval_time_s = self.benchmarl_eval_s + selection_s
        timing = run_folder.timing_record(
            wall_s=wall_s, learn_wall_s=learn_wall_s, eval_time_s=eval_time_s, bc_time_s=0.0,
            env_time_s=self.env_timer.collector_env_time_s(), reference_time_s=0.0, env_steps=env_steps,
            agent_steps=int(experiment.total_frames) * config.n_robots, n_copies=int(self.hp["n_copies"]),
            robots_per_copy=[config.n_robots], workers=0, torch_threads=max(1, self.args.torch_threads),
        )
        timing["update_threads"] = self.update_threads
        timing["checkpoints"] = self.checkpoints.saved
        timing["checkpoint_time_s"] = round(self.checkpoint_time_s, 4)
        loop_s = max(learn_wall_s - eval_time_s, 1e-9)
        timing.update(
            backend="benchmarl", algo=self.args.algo, iterations=int(experiment.n_iters_performed),
            benchmarl_eval_time_s=round(self.benchmarl_eval_s, 3), selection_eval_time_s=round(selection_s, 3),
            selection_evaluations=len(self.selection.history),
            mean_return=float(experiment.mean_return) if experiment.mean_return is not None else None,
            learner_time_s=round(self.learner_s, 3), learner_fraction=round(self.learner_s / loop_s, 4),
            env_steps_per_s_without_evaluations=round(env_steps / loop_s, 1),
            definitions=run_folder.TIMING_DEFINITIONS + "; benchmarl: learner_time_s = time in the algorithm's "
            "process_batch (GAE, value targets) and the gradient steps; the rest of the loop beside env_time_s and "
            "learner_time_s is the collector's policy calls and TensorDict bookkeeping; eval_time_s = "
            "benchmarl_eval_time_s (BenchMARL's own evaluations) + selection_eval_time_s (the checkpoint selection: "
            "budget, evaluations, saving best_policy.pt)",
        )
        return timing

    def summary(self, timing: dict[str, Any], folder: RunFolder) -> list[str]:
        selection_s = self.callback.eval_time_s
        lines = [f"{PROG}: BenchMARL {self.args.algo} {timing['agent_steps']} robot-steps ({timing['env_steps']} "
                 f"env-steps) in {timing['learn_wall_s']:.1f} s ({timing['env_steps_per_s']:.0f} env-steps/s, "
                 f"{timing['agent_steps_per_s']:.0f} robot-steps/s); env share {100 * timing['env_fraction']:.1f} %, "
                 f"learner {100 * timing['learner_fraction']:.1f} %, evaluations {timing['eval_time_s']:.1f} s "
                 f"(BenchMARL's {self.benchmarl_eval_s:.1f} s, selection {selection_s:.1f} s); files in {folder.path}"]
        best = self.selection.best_summary(PROG)
        return lines + ([best] if best else [])

    def close(self) -> None:
        pass


class _EnvTimer:
    """Wall time inside the training collector's env (``SwarmTorchRLEnv._step`` / ``_reset``)."""

    def __init__(self, experiment: Any) -> None:
        self.envs: list[Any] = []
        collector = experiment.collector
        env = getattr(collector, "env", None)
        base = getattr(env, "base_env", env)
        if base is not None and hasattr(base, "env_time_s"):
            self.envs.append(base)

    def collector_env_time_s(self) -> float:
        return float(sum(env.env_time_s for env in self.envs))


def _close_tensorboard(experiment: Any) -> None:
    """Flush and close the TensorBoard writers of BenchMARL's loggers (its ``Logger.finish`` closes
    only wandb's): a writer's thread still flushing into a moved folder would fail there."""
    from torchrl.record.loggers.tensorboard import TensorboardLogger

    for logger in getattr(experiment.logger, "loggers", []):
        if isinstance(logger, TensorboardLogger):
            logger.experiment.close()


def _move_tensorboard(experiment: Any, out: Path) -> None:
    """BenchMARL's TensorBoard folder (``<experiment folder>/<name>``) -> ``out/tb/benchmarl``,
    once its writers are closed."""
    source = Path(experiment.folder_name) / experiment.name
    if not source.is_dir():
        return
    _close_tensorboard(experiment)
    target = out / "tb" / "benchmarl"
    if target.exists():
        shutil.rmtree(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.move(str(source), str(target))
