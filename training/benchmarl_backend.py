"""``swarm-train --backend benchmarl``: BenchMARL's algorithms (MAPPO, IPPO, MASAC, ..., and the
value-based QMIX, VDN, IQL) on the swarm's task family (:mod:`training.benchmarl_tasks`), and loading the trained policy back as a
controller (``swarm-eval --policy benchmarl:RUN_FOLDER``).

Read :func:`train` top to bottom: env config (scenario + ``--set``) -> hyperparameters
(``training/hyperparams/benchmarl.yml``: ``default`` merged with the scenario's key, then
``--hp``; sections ``experiment``, ``model``, ``critic_model``, ``algorithms.<algo>``, ``eval``)
-> the run folder's start records (:mod:`training.run_folder`, as every backend) -> BenchMARL's
``Experiment`` on :func:`swarm_env.torchrl_env` with ``n_copies`` copies in one batch and the
checkpoint-selection callback -> ``run`` -> the final policy (``policy.pt``), TensorBoard logs
moved to ``tb/``, ``timing.yml``.

Actions: the config's ``action_type`` decides, and BenchMARL runs the variant of the algorithm
for it (``--set action_type=discrete`` makes MAPPO and IPPO the discrete ones, on
``swarm_env.action_table``); the value-based algorithms (:data:`DISCRETE_ONLY`) have no
continuous form, so for them a continuous config is switched to ``action_type=discrete`` (the
run's ``config.yml`` records it).

``--timesteps`` counts robot-steps, as in every backend: BenchMARL's ``max_n_frames`` (steps of
one copy) is ``timesteps / N``, rounded up to whole batches.

Checkpoint selection is the SB3 backend's (:mod:`training.selection`, one definition for both;
:class:`training.benchmarl_callbacks.SelectionCallback`): every ``eval.freq_timesteps``
robot-steps, rounded up to whole batches (the evaluation falls after the optimiser steps of the
first batch at or past each multiple), and after the last batch, the current policy acts
deterministically (as :func:`load_policy` makes it act) for ``eval.episodes`` episodes of the
training config from seeds ``eval.seed + k`` (2000 on: the selection range); the row, the
reference controller's budget on the same seeds and the key are SB3's, and the best policy so
far is ``best_policy.pt``.  BenchMARL's own evaluation (``experiment.evaluation*``, its own
seeds) runs beside it unchanged, for its TensorBoard curves only.

Run folder (refused if not empty, unless ``--overwrite``; ``--resume`` is SB3-only):
``status.yml`` (state; the sha256 of ``policy.pt`` and ``best_policy.pt``, checked by the
loader), ``config.yml``, ``args.yml``, ``command.txt``, ``hyperparams.yml``, ``policy.yml``
(observation layout; ``backend: benchmarl``), ``policy.pt`` (the final BenchMARL policy module,
pickled whole with ``torch.save``), ``best_policy.pt`` (the module at the best evaluation),
``evaluations.yml`` (SB3's format: rule, budget, one row per evaluation), ``benchmarl/``
(BenchMARL's experiment folder: its checkpoint and ``config.pkl``), ``tb/`` (BenchMARL's
TensorBoard scalars: collection, training, evaluation, timers, and the selection's
``selection_<metric>``), ``timing.yml`` (``eval_time_s`` = BenchMARL's evaluations,
``benchmarl_eval_time_s``, + the selection's, ``selection_eval_time_s``).

Loaded policies (:func:`load_policy`: a run folder means its ``best_policy.pt`` if it has one,
else its ``policy.pt``; either file may be named) act deterministically (TorchRL's
``ExplorationType.DETERMINISTIC``: the distribution's mode, as BenchMARL's own evaluation does)
and check the observation layout.  With shared policy parameters (the default) the robots'
rows are independent, so any robot count with the same layout runs (rows are grouped N at a
time, padded, one group per call of the network, so that its shapes never depend on how many
episodes are batched); without sharing, the env must have the trained robot count.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shlex
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

import swarm_env
from swarm_env import SwarmEnv
from swarm_env.config import ActionType, SwarmConfig
from swarm_env.files import atomic_path

from . import run_folder
from .backends import with_torch_threads
from .hyperparameters import (BENCHMARL_RULES, EVAL_KEYS, apply_overrides, check_hyperparams, check_physics_available,
                              read_table)
from .run_folder import PolicyLayoutError, check_layout, check_model_belongs, expected_layout

__all__ = ["ALGORITHMS", "DISCRETE_ONLY", "HYPERPARAMS_FILE", "BenchmarlController", "load_hyperparams", "load_policy", "train"]

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "benchmarl.yml"
INSTALL_HINT = 'the BenchMARL backend needs the optional extra: pip install -c constraints.txt -e ".[benchmarl]"'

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

POLICY_MODULE = "policy.pt"
"""The final policy module of a run folder."""
BEST_POLICY_MODULE = "best_policy.pt"
"""The best checkpoint's policy module (:mod:`training.benchmarl_callbacks` writes it)."""


def _require() -> None:
    try:
        import benchmarl  # noqa: F401
        import torchrl  # noqa: F401
    except ImportError as exc:
        raise SystemExit(f"swarm-train: {INSTALL_HINT} ({exc})") from None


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
    missing = [key for key in known if key not in section]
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


def _model_config(values: dict[str, Any], section: str) -> Any:
    from benchmarl.models.mlp import MlpConfig

    from .hyperparameters import activations

    values = dict(values)
    activation = values.pop("activation", "tanh")  # checked by BENCHMARL_RULES
    config = MlpConfig.get_from_yaml()
    config.activation_class = activations()[activation]
    return _set_fields(config, values, section)


def build_experiment(config: swarm_env.SwarmConfig, algo: str, hp: dict[str, Any], seed: int, frames: int,
                     save_folder: Path, tensorboard: bool, callbacks: list[Any] = ()) -> Any:
    """BenchMARL's ``Experiment`` of one run (nothing run yet), with ``callbacks``."""
    import benchmarl.algorithms as algorithms
    from benchmarl.experiment import Experiment, ExperimentConfig

    from .benchmarl_tasks import task_for

    task = task_for(config.scenario, {"swarm_config": config.to_dict(), "physics": hp.get("physics", "exact")})
    experiment_config = _set_fields(ExperimentConfig.get_from_yaml(), hp["experiment"], "experiment")
    experiment_config.on_policy_n_envs_per_worker = int(hp["n_copies"])
    experiment_config.off_policy_n_envs_per_worker = int(hp["n_copies"])
    experiment_config.max_n_frames = int(frames)
    experiment_config.loggers = ["tensorboard"] if tensorboard else []
    experiment_config.save_folder = str(save_folder)
    algorithm_config = _set_fields(getattr(algorithms, ALGORITHMS[algo]).get_from_yaml(), hp["algorithm"], "algorithm")
    return Experiment(
        task=task, algorithm_config=algorithm_config, model_config=_model_config(hp["model"], "model"),
        critic_model_config=_model_config(hp["critic_model"], "critic_model"), seed=int(seed), config=experiment_config,
        callbacks=list(callbacks),
    )


def frames_for(timesteps: int, n_robots: int, frames_per_batch: int) -> int:
    """BenchMARL frames for ``timesteps`` robot-steps, rounded up to whole batches."""
    batches = max(1, math.ceil(math.ceil(timesteps / n_robots) / frames_per_batch))
    return batches * frames_per_batch


def train(args: argparse.Namespace, argv: list[str], prog: str = "swarm-train") -> dict[str, Any]:
    """One BenchMARL run, top to bottom (see the module docstring); returns ``timing.yml``."""
    _require()
    import torch

    t_start = time.perf_counter()
    torch.set_num_threads(max(1, args.torch_threads))
    config = swarm_env.make_config(args.scenario, n_robots=args.n_robots, **dict(args.overrides))
    if args.algo in DISCRETE_ONLY and config.control.action_type is not ActionType.DISCRETE:
        config = config.with_overrides(action_type="discrete")  # value-based: an index per robot
        print(f"{prog}: {args.algo} is value-based: action_type = 'discrete' (swarm_env.action_table, "
              f"{len(swarm_env.action_table(config))} commands)", flush=True)
    path = args.hyperparams if args.hyperparams else HYPERPARAMS_FILE
    hp = load_hyperparams(path, args.scenario, args.algo, args.hp_overrides)
    if args.n_envs is not None:
        hp["n_copies"] = int(args.n_envs)
    if getattr(args, "physics", None) is not None:
        hp["physics"] = args.physics
    check_physics_available(hp["physics"])
    on_policy = args.algo in ("mappo", "ippo")
    batch = int(hp["experiment"]["on_policy_collected_frames_per_batch" if on_policy else "off_policy_collected_frames_per_batch"])
    if batch % int(hp["n_copies"]):
        raise ValueError(f"frames per batch ({batch}) must be a multiple of the env copies ({hp['n_copies']}, n_copies "
                         "or --n-envs)")
    frames = frames_for(args.timesteps, config.n_robots, batch)
    folder = run_folder.RunFolder(args.out, overwrite=args.overwrite)  # checked before anything is written
    out = folder.path

    # paths absolute (run_folder.recorded_path): the record names the same files from any directory
    resolved = {**vars(args), "overrides": dict(args.overrides), "hp_overrides": dict(args.hp_overrides),
                "out": run_folder.recorded_path(args.out), "init_from": run_folder.recorded_path(args.init_from),
                "hyperparams": run_folder.recorded_path(path), "n_envs": int(hp["n_copies"]), "physics": hp["physics"],
                "update_threads": max(1, args.update_threads if getattr(args, "update_threads", None) is not None
                                      else args.torch_threads), "n_robots": config.n_robots, "frames": frames}
    run_folder.write_start_records(folder, config, resolved, shlex.join([prog, *argv]), hp)
    layout = swarm_env.obs_layout(config)
    folder.write_yaml(run_folder.POLICY_FILE, {
        **run_folder.policy_record(args.algo, layout, [config], None, None, None),
        "backend": "benchmarl", "share_policy_params": bool(hp["experiment"].get("share_policy_params", True)),
    })

    bm_folder = out / "benchmarl"
    bm_folder.mkdir()
    from .benchmarl_callbacks import SelectionCallback

    selection = SelectionCallback(config, folder, hp["eval"], layout.size,
                                  bool(hp["experiment"].get("share_policy_params", True)))
    experiment = build_experiment(config, args.algo, hp, args.seed, frames, bm_folder, tensorboard=not args.no_tb,
                                  callbacks=[selection])
    env_timer = _EnvTimer(experiment)
    eval_time = [0.0]  # BenchMARL's own evaluations
    evaluate = experiment._evaluation_loop

    def timed_evaluation() -> None:
        start = time.perf_counter()
        evaluate()
        eval_time[0] += time.perf_counter() - start

    experiment._evaluation_loop = timed_evaluation
    # the learner's share of the loop: GAE and value targets (process_batch), gradient steps
    learner_time = [0.0]

    def timed(function: Any) -> Any:
        def call(*args: Any, **kwargs: Any) -> Any:
            start = time.perf_counter()
            try:
                return function(*args, **kwargs)
            finally:
                learner_time[0] += time.perf_counter() - start

        return call

    update_threads = max(1, args.update_threads if getattr(args, "update_threads", None) is not None else args.torch_threads)
    if update_threads != max(1, args.torch_threads):  # the learner's steps only; collection keeps --torch-threads
        experiment._optimizer_loop = with_torch_threads(experiment._optimizer_loop, update_threads)
        experiment.algorithm.process_batch = with_torch_threads(experiment.algorithm.process_batch, update_threads)
    experiment._optimizer_loop = timed(experiment._optimizer_loop)
    experiment.algorithm.process_batch = timed(experiment.algorithm.process_batch)
    t_learn = time.perf_counter()
    try:
        experiment.run()
    except KeyboardInterrupt:
        folder.set_state("interrupted", int(experiment.total_frames) * config.n_robots)
        raise
    learn_wall = time.perf_counter() - t_learn

    with atomic_path(out / POLICY_MODULE) as temporary:
        torch.save(experiment.policy, temporary)
    folder.record_saved(POLICY_MODULE)
    _move_tensorboard(experiment, out)
    env_steps = int(experiment.total_frames)
    eval_time_s = eval_time[0] + selection.eval_time_s
    timing = run_folder.timing_record(
        wall_s=time.perf_counter() - t_start, learn_wall_s=learn_wall, eval_time_s=eval_time_s, bc_time_s=0.0,
        env_time_s=env_timer.collector_env_time_s(), reference_time_s=0.0, env_steps=env_steps,
        agent_steps=env_steps * config.n_robots, n_copies=int(hp["n_copies"]), robots_per_copy=[config.n_robots],
        workers=0, torch_threads=max(1, args.torch_threads),
    )
    timing["update_threads"] = update_threads
    loop_s = max(learn_wall - eval_time_s, 1e-9)
    timing.update(
        backend="benchmarl", algo=args.algo, iterations=int(experiment.n_iters_performed),
        benchmarl_eval_time_s=round(eval_time[0], 3), selection_eval_time_s=round(selection.eval_time_s, 3),
        selection_evaluations=len(selection.selection.history),
        mean_return=float(experiment.mean_return) if experiment.mean_return is not None else None,
        learner_time_s=round(learner_time[0], 3), learner_fraction=round(learner_time[0] / loop_s, 4),
        env_steps_per_s_without_evaluations=round(env_steps / loop_s, 1),
        definitions=run_folder.TIMING_DEFINITIONS + "; benchmarl: learner_time_s = time in the algorithm's "
        "process_batch (GAE, value targets) and the gradient steps; the rest of the loop beside env_time_s and "
        "learner_time_s is the collector's policy calls and TensorDict bookkeeping; eval_time_s = "
        "benchmarl_eval_time_s (BenchMARL's own evaluations) + selection_eval_time_s (the checkpoint selection: "
        "budget, evaluations, saving best_policy.pt)",
    )
    folder.write_yaml("timing.yml", timing)
    folder.set_state("complete", timing["agent_steps"])
    print(f"{prog}: BenchMARL {args.algo} {timing['agent_steps']} robot-steps ({env_steps} env-steps) in "
          f"{learn_wall:.1f} s ({timing['env_steps_per_s']:.0f} env-steps/s, {timing['agent_steps_per_s']:.0f} "
          f"robot-steps/s); env share {100 * timing['env_fraction']:.1f} %, learner {100 * timing['learner_fraction']:.1f} "
          f"%, evaluations {eval_time_s:.1f} s (BenchMARL's {eval_time[0]:.1f} s, selection {selection.eval_time_s:.1f} "
          f"s); files in {out}", flush=True)
    best = selection.selection.best_summary(prog)
    if best:
        print(best, flush=True)
    return timing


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


def _move_tensorboard(experiment: Any, out: Path) -> None:
    """BenchMARL's TensorBoard folder (``<experiment folder>/<name>``) -> ``out/tb/benchmarl``."""
    source = Path(experiment.folder_name) / experiment.name
    if not source.is_dir():
        return
    target = out / "tb" / "benchmarl"
    if target.exists():
        shutil.rmtree(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.move(str(source), str(target))


# ------------------------------------------------------------------------------------------------
# Loading a trained policy as a controller
# ------------------------------------------------------------------------------------------------


class BenchmarlController:
    """A BenchMARL policy module behind the Controller interface (deterministic actions).

    ``n_robots`` is the trained robot count (the group the module acts on); ``block_rows``, the
    robot count of one episode (default ``n_robots``): each episode's rows are grouped on their
    own, so a batch of episodes puts every robot in the same position of a call of the same shape
    as its episode alone.  A policy trained on discrete actions (``table``: the (K, 2) action
    table it chose from, ``limits`` the (2,) speed and turn limits) gives the (N,) indices when
    ``indices_out`` (a discrete env), else the rows as (N, 2) normalised actions.
    """

    def __init__(self, policy: Any, n_robots: int, obs_size: int, shared: bool, name: str,
                 block_rows: int | None = None, table: np.ndarray | None = None,
                 limits: np.ndarray | None = None, indices_out: bool = False) -> None:
        self.policy = policy
        self.table = table
        self.limits = limits
        self.indices_out = bool(indices_out)
        self.n_robots = int(n_robots)
        self.block_rows = self.n_robots if block_rows is None else int(block_rows)
        self.obs_size = int(obs_size)
        self.shared = bool(shared)
        self.name = name

    @property
    def rows_independent(self) -> bool:
        """Shared parameters act row by row, and :meth:`act` runs one group of ``n_robots`` rows
        per call (fixed shapes), so the grouping of rows changes no action on any CPU."""
        return self.shared

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        if not self.shared and n_robots % self.n_robots:
            raise PolicyLayoutError(
                f"{self.name}: the policy has one network per robot of {self.n_robots} robots (share_policy_params: "
                f"false); it cannot act for {n_robots} robots"
            )

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch
        from tensordict import TensorDict
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        from swarm_env.torchrl import GROUP

        from .policies import act_in_blocks

        n = self.n_robots

        def actions(rows: np.ndarray) -> np.ndarray:
            td = TensorDict({GROUP: TensorDict({"observation": torch.from_numpy(rows.reshape(1, n, -1))},
                                               batch_size=(1, n))}, batch_size=(1,))
            return self.policy(td).get((GROUP, "action")).reshape(n, -1).numpy()

        def episode_actions(rows: np.ndarray) -> np.ndarray:
            return act_in_blocks(actions, rows, n)

        # One group of the trained robot count per call, each episode's rows grouped on their own
        # (padded with zero rows): torch's kernels round by shape, so a call on several groups at
        # once would not give each group's actions bit for bit as alone on every CPU.
        obs = np.ascontiguousarray(obs, dtype=np.float32)
        with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
            action = act_in_blocks(episode_actions, obs, self.block_rows)
        if self.table is not None:  # Categorical indices, (rows, 1)
            indices = action.reshape(-1).astype(np.int64)
            return indices if self.indices_out else self.table[indices] / self.limits
        return np.clip(action.astype(np.float32), -1.0, 1.0)


def policy_module_file(path: str | Path) -> Path:
    """The policy module ``path`` names: a run folder means its selected checkpoint,
    ``best_policy.pt`` (the best evaluation), or ``policy.pt`` (the final policy) if the run
    has no best one; a file must be one of the two.  FileNotFoundError if absent."""
    path = Path(path)
    if path.is_dir():
        best = path / BEST_POLICY_MODULE
        return best if best.is_file() else path / POLICY_MODULE
    if path.name not in (POLICY_MODULE, BEST_POLICY_MODULE) and path.is_file():
        raise FileNotFoundError(f"{str(path)!r} is not a BenchMARL policy module: give a run folder, or its "
                                f"{BEST_POLICY_MODULE} or {POLICY_MODULE}")
    return path


def load_policy(path: str | Path, env: SwarmEnv) -> BenchmarlController:
    """The BenchMARL policy of run folder ``path`` as a controller for ``env``: its
    ``best_policy.pt`` (the checkpoint selected on the selection seeds) if it has one, else its
    ``policy.pt`` (the final policy); ``path`` may also name either file.  Declared as the
    ``benchmarl`` entry point of ``swarm_env.policy_loaders``."""
    try:
        import torch
    except ImportError as exc:
        raise ImportError(f"{INSTALL_HINT} ({exc})") from exc
    module_path = policy_module_file(path)
    folder = module_path.parent
    if not module_path.is_file():
        raise FileNotFoundError(f"no BenchMARL policy at {str(module_path)!r} (a swarm-train --backend benchmarl run folder)")
    record = run_folder.read_yaml(folder / run_folder.POLICY_FILE) if (folder / run_folder.POLICY_FILE).exists() else {}
    if record.get("backend", "benchmarl") != "benchmarl":
        raise PolicyLayoutError(f"{str(folder)!r} holds a {record.get('backend')!r} run, not a BenchMARL one")
    check_model_belongs(module_path)  # saved by the run its status.yml records, unchanged since
    check_layout(expected_layout(folder), env.obs_layout, module_path)
    torch.set_num_threads(1)
    try:
        import benchmarl  # noqa: F401 - the pickled module's classes
    except ImportError as exc:
        raise ImportError(f"{INSTALL_HINT} ({exc})") from exc
    policy = torch.load(module_path, weights_only=False, map_location="cpu")
    policy.eval()
    return BenchmarlController(policy, int(record.get("trained_n_robots", env.num_agents_total)), env.obs_layout.size,
                               bool(record.get("share_policy_params", True)), name=f"benchmarl:{module_path}",
                               block_rows=env.config.n_robots, **discrete_outputs(_trained_config(folder), env.config,
                                                                                  module_path))


def _trained_config(folder: Path) -> SwarmConfig | None:
    """The run's env config (``config.yml``), or None for a module without its run folder."""
    path = folder / "config.yml"
    return SwarmConfig.from_yaml(path.read_text(), source=str(path)) if path.is_file() else None


def discrete_outputs(trained: SwarmConfig | None, config: SwarmConfig, where: Any = "policy") -> dict[str, Any]:
    """:class:`BenchmarlController`'s ``table``, ``limits`` and ``indices_out`` for a policy
    trained on ``trained`` acting in an env of ``config``: nothing for continuous training;
    else the trained action table, and indices when ``config`` is discrete too (then its table
    must be the trained one: an index means a row).  PolicyLayoutError otherwise."""
    if trained is None or trained.control.action_type is not ActionType.DISCRETE:
        return {}
    table = swarm_env.action_table(trained)
    indices_out = config.control.action_type is ActionType.DISCRETE
    if indices_out and not np.array_equal(swarm_env.action_table(config), table):
        raise PolicyLayoutError(f"{where}: trained on an action table of {len(table)} rows that differs from this "
                                "env's action_table; evaluate with the trained table (or a continuous env)")
    limits = np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])
    return {"table": table, "limits": limits, "indices_out": indices_out}
