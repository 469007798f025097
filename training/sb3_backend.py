"""``swarm-train --backend sb3`` (the default): Stable-Baselines3 PPO on
:class:`training.sb3_adapter.SwarmVecEnv` (one slot per robot, ``n_copies`` env copies) wrapped in
``VecMonitor`` and ``VecNormalize``, with the residual, behaviour-cloning and warm-start variants,
periodic crash-safe checkpoints and ``--resume``.  The run loop and its records are
:mod:`training.run_loop`'s; docs/training.md describes the variants, the selection and timing.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

import swarm_env
from swarm_env import SwarmConfig

from . import run_folder
from .hyperparameters import activations, check_physics_available, check_sensing_available, load_hyperparams, residual_gate
from .memory import parse_policy_memory
from .run_folder import RunFolder, config_label
from .run_loop import DISCRETE_HINT, PROG, RunSpec, resolved_args, resume_seed, stop
from .warm_start import WarmStartError, behaviour_clone, check_warm_start, warm_start

__all__ = ["BC_PREFIX", "RESUME_STATE_FILE", "SB3Backend", "capture_resume_state", "training_configs"]

LSTM_POLICY_KEYS = ("lstm_hidden_size", "n_lstm_layers")
"""The ``policy`` hyperparameters of ``--policy-memory lstm`` only (sb3-contrib's ``MlpLstmPolicy``:
unset, its defaults, 256 units in 1 layer)."""

RESUME_STATE_FILE = "resume_state.pkl"
"""File of a periodic checkpoint with the state that the model and statistics files leave out, so
that ``--resume`` continues bit for bit (:func:`capture_resume_state`)."""
BC_PREFIX = "bc_"
"""Prefix of the behaviour-cloned policy a ``--bc-steps`` run saves before PPO (``bc_model.zip``, ``bc_vecnormalize.pkl``)."""


def training_configs(args: argparse.Namespace) -> list[SwarmConfig]:
    """The env configs of a run: ``--scenario`` first, then each ``--mix`` entry, all with the
    ``--set`` overrides (``--n-robots`` scales the entries without their own count)."""
    entries = [(args.scenario, args.n_robots)]
    for text in args.mix:
        name, _, count = text.partition(":")
        entries.append((name, int(count) if count else args.n_robots))
    configs = [swarm_env.make_config(name, n_robots=n, **dict(args.overrides)) for name, n in entries]
    labels = [config_label(c) for c in configs]
    repeated = sorted({label for label in labels if labels.count(label) > 1})
    if repeated:
        raise ValueError(f"--mix: {', '.join(repeated)} listed twice (with --scenario counted); each config once")
    return configs


def _require_registered(name: str, what: str, hint: str) -> None:
    """Stop with a message listing the valid controllers unless ``name`` is in the registry."""
    from baselines import REGISTRY

    if name not in REGISTRY:
        stop(f"{what} is not in baselines.REGISTRY (have: {', '.join(sorted(REGISTRY))}); {hint}")


class SB3Backend:
    """The :class:`training.run_loop.Backend` of Stable-Baselines3 PPO."""

    name = "sb3"

    def require(self) -> None:
        from .extras import require_extra

        require_extra("the SB3 backend", "train", "torch", "stable_baselines3")

    def configure(self, args: argparse.Namespace) -> RunSpec:
        configs = training_configs(args)
        if any(c.control.action_type == "discrete" for c in configs):
            raise ValueError(DISCRETE_HINT.format(backend="sb3"))
        config = configs[0]
        hp = load_hyperparams(args.hyperparams, args.scenario, args.hp_overrides)
        n_copies = int(args.n_envs if args.n_envs is not None else hp["n_copies"])
        physics = str(args.physics if args.physics is not None else hp.get("physics", "exact"))
        try:
            check_physics_available(physics)
        except ValueError as exc:
            raise ValueError(f"--physics / hyperparameter physics: {exc}") from exc
        sensing = str(args.sensing if args.sensing is not None else hp.get("sensing", "exact"))
        try:
            check_sensing_available(sensing)
        except ValueError as exc:
            raise ValueError(f"--sensing / hyperparameter sensing: {exc}") from exc
        if n_copies < len(configs):
            raise ValueError(f"{n_copies} env copies (--n-envs) are fewer than the {len(configs)} configs of --scenario "
                             "and --mix: each needs one copy at least")
        reference = hp.get("reference") or "potential-field"
        residual_scale = None
        gate = residual_gate(hp["residual"]) if args.residual else None
        if args.residual:
            residual_scale = float(args.residual_scale if args.residual_scale is not None else hp["residual"]["scale"])
        if args.residual and args.bc_steps:
            stop("--bc-steps with --residual is pointless: the residual starts at zero already")
        if args.init_from and args.bc_steps:
            stop("--bc-steps with --init-from: the warm start would overwrite the cloned policy")
        memory = parse_policy_memory(args.policy_memory)
        if memory.kind != "none":
            clashing = [flag for flag, on in (("--residual", args.residual), ("--bc-steps", args.bc_steps),
                                              ("--init-from", args.init_from)) if on]
            if clashing:  # each reads or writes the MLP policy's layers
                stop(f"--policy-memory {memory} with {', '.join(clashing)}: the sb3 backend warm-starts, clones "
                     "and adds residuals to the MLP policy only (--policy-memory none)")
            if memory.kind == "lstm":
                from .extras import require_extra

                require_extra("--policy-memory lstm", "train", "sb3_contrib")
        lstm_keys = sorted(set(hp["policy"]) & set(LSTM_POLICY_KEYS))
        if lstm_keys and memory.kind != "lstm":
            raise ValueError(f"policy.{lstm_keys[0]} is for --policy-memory lstm only (this run: {memory})")
        if args.residual or args.bc_steps:
            _require_registered(reference, f"reference controller {reference!r}", "--residual and --bc-steps need it")
        budget_from = hp["eval"].get("budget_from")
        if budget_from is not None:
            _require_registered(budget_from, f"eval.budget_from = {budget_from!r}", "or null for the reference controller")
        update_threads = max(1, args.update_threads if args.update_threads is not None else args.torch_threads)
        resolved = resolved_args(
            args, n_envs=n_copies, reference=reference, residual_scale=residual_scale,
            residual_gate_parked=gate is not None, residual_gate_clearance_m=None if gate is None else gate.clearance_m,
            n_robots=config.n_robots, physics=physics, sensing=sensing, update_threads=update_threads)
        return RunSpec(args=args, configs=configs, hp=hp, resolved_args=resolved, algo=args.algo,
                       reference=reference if args.residual else None, residual_scale=residual_scale, gate=gate,
                       policy_extra={} if memory.kind == "none" else {"policy_memory": str(memory)})

    def prepare(self, spec: RunSpec, folder: RunFolder) -> SB3Learner:
        return SB3Learner(spec, folder)


class SB3Learner:
    """PPO on the swarm's vector env, built on a run folder (fresh, warm-started or resumed)."""

    saves_on_interrupt = True

    def __init__(self, spec: RunSpec, folder: RunFolder) -> None:
        import torch as th
        from stable_baselines3 import PPO
        from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

        from .callbacks import PeriodicCheckpoint, TeamEval, TeamMetrics, TqdmProgress, UpdateThreads
        from .sb3_adapter import SwarmVecEnv

        args, hp, configs = spec.args, spec.hp, spec.configs
        resolved = spec.resolved_args
        n_copies, physics, update_threads = resolved["n_envs"], resolved["physics"], resolved["update_threads"]
        sensing = resolved["sensing"]
        reference, residual_scale, gate = resolved["reference"], spec.residual_scale, spec.gate
        norm = hp.get("normalize")
        self.folder, self.args = folder, args
        self.n_copies, self.update_threads = n_copies, update_threads
        warm = None
        if args.init_from and not args.resume:
            try:
                warm = check_warm_start(args.init_from, swarm_env.obs_layout(configs[0]), args.residual,
                                        residual_scale, reference, bool(norm))
            except WarmStartError as exc:
                stop(str(exc))

        seed = args.seed
        exact = None  # a checkpoint's full state (env copies, RNGs): the resumed run is the uninterrupted one
        if args.resume:
            # a memory policy's collection state (LSTM states, frame stacks) is not in the checkpoint:
            # its resume is not the uninterrupted run, so it starts fresh episodes as a final model's does
            exact = (load_resume_state(folder.resume_from, args.workers)
                     if parse_policy_memory(args.policy_memory).kind == "none" else None)
            # without it, a resumed segment starts fresh episodes from seeds of its own
            seed = None if exact is not None else resume_seed(args.seed, len(folder.status["resumes"]) + 1)
            folder.status["resumes"].append({"at_timesteps": folder.status["timesteps"], "seed": seed,
                                             "exact": exact is not None, "command": spec.command})
            folder.mark_process()
            folder.set_state("training", folder.status["timesteps"])

        # -- the env: one slot per robot, episode statistics, normalisation -------------------------
        if exact is not None:
            venv = exact["venv"]
        else:
            venv = SwarmVecEnv(configs, n_copies, seed=seed, reference=reference if args.residual else None,
                               residual_scale=residual_scale, residual_gate=gate, workers=args.workers, physics=physics,
                               sensing=sensing)
        self.venv = venv
        if not args.resume and len(configs) > 1:
            folder.write_yaml("mix.yml", run_folder.mix_record(configs, venv.copy_config))
        env = monitor = VecMonitor(venv)
        memory = parse_policy_memory(args.policy_memory)
        if memory.kind == "framestack":  # before VecNormalize: the statistics are of the stacked input
            from stable_baselines3.common.vec_env import VecFrameStack

            env = VecFrameStack(env, memory.frames)
        self.env = env
        if exact is not None:
            monitor.episode_returns, monitor.episode_lengths, monitor.episode_count = exact["monitor"]
        vecnorm = None
        source = folder.resume_from if args.resume else None  # the run folder, or its last periodic checkpoint
        if norm:
            vecnorm = (VecNormalize.load(str(source / "vecnormalize.pkl"), env) if args.resume
                       else VecNormalize(env, gamma=float(hp["ppo"]["gamma"]), **norm))
            env = vecnorm
            if exact is not None:
                vecnorm.returns = exact["vecnorm_returns"]
        self.vecnorm = vecnorm

        # -- the learner ------------------------------------------------------------------------------
        tensorboard_log = None if args.no_tb else str(folder.path / "tb")
        algorithm, policy_class = PPO, "MlpPolicy"
        if memory.kind == "lstm":
            from sb3_contrib import RecurrentPPO

            algorithm, policy_class = RecurrentPPO, "MlpLstmPolicy"
        if args.resume:  # policy, critic, log_std, Adam state and the step count, from the checkpoint
            model = algorithm.load(source / "model.zip", env=env, device="cpu", tensorboard_log=tensorboard_log,
                             verbose=args.verbose, print_system_info=False,
                             force_reset=exact is None)  # exact: go on from the checkpoint's last observations
        else:
            policy_hp = dict(hp["policy"])
            policy_hp["activation_fn"] = activations()[policy_hp.get("activation_fn", "tanh")]
            if getattr(args, "fast_tanh", False) and policy_hp["activation_fn"] is activations()["tanh"]:
                from .fast_ops import FastTanh  # --fast-tanh: the same function, a faster kernel (not bit-identical)

                policy_hp["activation_fn"] = FastTanh
            if args.residual:
                policy_hp["log_std_init"] = float(hp["residual"]["log_std_init"])
            model = algorithm(
                policy_class, env, seed=args.seed, device="cpu", verbose=args.verbose, policy_kwargs=policy_hp,
                tensorboard_log=tensorboard_log, **hp["ppo"],
            )
        self.model = model
        if exact is not None:  # after PPO.load, whose set_random_seed re-seeded the RNGs and the env's next reset
            restore_rng_states(exact["rng"])
            venv._pending_seeds = exact["pending_seeds"]
        if warm is not None:
            try:
                warm_start(model, vecnorm, warm)
            except WarmStartError as exc:
                stop(str(exc))
        elif args.residual and hp["residual"].get("zero_init", True) and not args.resume:
            with th.no_grad():
                model.policy.action_net.weight.zero_()
                model.policy.action_net.bias.zero_()

        self.bc_info = None
        if args.bc_steps and not args.resume:
            self.bc_info = bc_info = behaviour_clone(model, vecnorm, configs, n_copies, reference, args.bc_steps, hp,
                                                     args.seed, args.workers)
            folder.write_yaml("bc.yml", bc_info)
            # the cloned policy as PPO starts from it: what a study's warm start is checked against
            folder.save_model(model, vecnorm, prefix=BC_PREFIX)
            print(f"{PROG}: behaviour cloning on {bc_info['samples']} expert samples, {args.bc_steps} steps: "
                  f"action MSE {bc_info['action_mse_first']:.4f} -> {bc_info['action_mse_last']:.4f} "
                  f"({bc_info['bc_time_s']:.1f} s)", flush=True)

        # -- callbacks: the selection, periodic checkpoints -------------------------------------------
        self.evaluator = evaluator = TeamEval(configs, folder, hp, reference, residual_scale, gate, vecnorm, memory)
        if args.resume:
            if source != folder.path:  # the evaluations as they were at the checkpoint, not a later row
                saved_evaluations = source / "evaluations.yml"
                if saved_evaluations.is_file():
                    folder.write_text("evaluations.yml", saved_evaluations.read_text(encoding="utf-8"))
                else:
                    (folder.path / "evaluations.yml").unlink(missing_ok=True)
            evaluator.restore()
        capture = None if args.workers else (lambda: {RESUME_STATE_FILE: capture_resume_state(venv, monitor, vecnorm)})
        self.checkpointer = PeriodicCheckpoint(folder, vecnorm, args.checkpoint_every, args.checkpoint_rollouts, capture)
        self.callbacks = [TeamMetrics(), evaluator, self.checkpointer]
        if not args.no_progress:
            self.callbacks.insert(0, TqdmProgress())
        if update_threads != max(1, args.torch_threads):  # first: the others' end-of-training work at collection threads
            self.callbacks.insert(0, UpdateThreads(update_threads, max(1, args.torch_threads)))

    @property
    def selection(self) -> Any:
        return self.evaluator.selection

    @property
    def timesteps(self) -> int:
        return int(self.model.num_timesteps)

    def learn(self, timesteps: int) -> None:
        self.before = self.after = self.venv.timing()
        try:
            self.model.learn(total_timesteps=timesteps - self.model.num_timesteps, callback=self.callbacks,
                             tb_log_name="ppo", progress_bar=False, reset_num_timesteps=not self.args.resume)
        finally:
            self.after = self.venv.timing()

    def save(self, folder: RunFolder) -> None:
        folder.save_model(self.model, self.vecnorm)

    def timing(self, learn_wall_s: float, wall_s: float) -> dict[str, Any]:
        before, after, checkpointer = self.before, self.after, self.checkpointer
        timing = run_folder.timing_record(
            wall_s=wall_s, learn_wall_s=learn_wall_s, eval_time_s=self.evaluator.eval_time_s,
            bc_time_s=self.bc_info["bc_time_s"] if self.bc_info else 0.0,
            env_time_s=after["env_time_s"] - before["env_time_s"],
            reference_time_s=after["reference_time_s"] - before["reference_time_s"],
            env_steps=after["env_steps"] - before["env_steps"], agent_steps=self.model.num_timesteps,
            n_copies=self.n_copies, robots_per_copy=list(self.venv.copy_n_robots), workers=self.args.workers,
            torch_threads=max(1, self.args.torch_threads),
        )
        timing["update_threads"] = self.update_threads
        timing["checkpoints"] = checkpointer.saved
        timing["checkpoint_time_s"] = round(checkpointer.time_s, 4)
        timing["checkpoint_fraction"] = round(checkpointer.time_s / max(learn_wall_s, 1e-9), 5)
        return timing

    def summary(self, timing: dict[str, Any], folder: RunFolder) -> list[str]:
        lines = [
            f"{PROG}: {timing['agent_steps']} robot-steps in {timing['learn_wall_s']:.1f} s "
            f"({timing['env_steps_per_s']:.0f} env-steps/s, {timing['agent_steps_per_s']:.0f} robot-steps/s); "
            f"env share {100 * timing['env_fraction']:.1f} % of the training loop "
            f"({100 * timing['env_fraction_of_learn_wall']:.1f} % of learn wall), reference controller "
            f"{100 * timing['reference_fraction']:.1f} %, evaluations {timing['eval_time_s']:.1f} s; "
            f"wall {timing['wall_time_s']:.1f} s"
        ]
        best = self.selection.best_summary(PROG)
        return lines + ([best] if best else [])

    def close(self) -> None:
        self.env.close()


def capture_resume_state(venv: Any, monitor: Any, vecnorm: Any) -> bytes:
    """What a bit-identical resume needs beside ``model.zip`` (weights, Adam, step count, the last
    observations) and ``vecnormalize.pkl`` (running statistics), pickled: the env copies as they
    are (pymunk spaces, robots, every RNG; in-process env only, ``--workers 0``), their pending
    first-reset seeds, ``VecNormalize``'s discounted returns (its pickle drops them), the
    monitor's running episode sums, and the global RNG states SB3 draws from (torch: action
    sampling; numpy: minibatch order; random).  Reads only: nothing is drawn or changed."""
    import pickle
    import random

    import torch as th

    return pickle.dumps({
        "venv": venv,
        "pending_seeds": venv._pending_seeds,
        "vecnorm_returns": None if vecnorm is None else vecnorm.returns.copy(),
        "monitor": (monitor.episode_returns.copy(), monitor.episode_lengths.copy(), int(monitor.episode_count)),
        "rng": {"torch": th.get_rng_state(), "numpy": np.random.get_state(), "random": random.getstate()},
    }, protocol=pickle.HIGHEST_PROTOCOL)


def load_resume_state(source: Path, workers: int) -> dict[str, Any] | None:
    """The :func:`capture_resume_state` of the checkpoint in ``source`` (None: a run folder's
    final or Ctrl-C model, a checkpoint without it, or ``--workers`` > 0 now, whose copies live in
    worker processes: then the resumed run is not bit-identical, see docs/robustness.md)."""
    import pickle

    path = source / RESUME_STATE_FILE
    if workers or not path.is_file():
        return None
    with open(path, "rb") as handle:  # the checkpoint's hash was checked against status.yml
        return pickle.load(handle)


def restore_rng_states(states: dict[str, Any]) -> None:
    """Set the global RNGs SB3 draws from to :func:`capture_resume_state`'s."""
    import random

    import torch as th

    th.set_rng_state(states["torch"])
    np.random.set_state(states["numpy"])
    random.setstate(states["random"])
