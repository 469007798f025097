"""``swarm-train``: train a shared per-robot PPO policy on a swarm scenario; one folder per run.

Usage::

    swarm-train --scenario four_nodes_10 --algo ppo --timesteps 500000 --seed 0 --n-envs 4 \\
                --out runs/NAME [--residual] [--bc-steps N] [--set FIELD=VALUE ...] \\
                [--hp KEY=VALUE ...] [--workers K] [--mix SCENARIO[:N_ROBOTS] ...]

Read :func:`train` top to bottom: parse arguments -> environment config (scenario + ``--set``
overrides) -> hyperparameters (:mod:`training.hyperparameters`: ``training/hyperparams/ppo.yml``,
``default`` merged with the scenario's key, then ``--hp``) -> the run folder's records
(:mod:`training.run_folder`) -> vector env (:class:`~training.sb3_adapter.SwarmVecEnv`, one slot
per robot, ``n_copies`` env copies) wrapped in SB3's ``VecMonitor`` and ``VecNormalize`` -> PPO
-> optional warm start (:mod:`training.warm_start`) -> ``learn`` with the callbacks
(:mod:`training.callbacks`) -> models, statistics and timing.

Variants
--------
plain
    PPO from scratch.
``--residual``
    the env receives ``clip(reference(obs) + scale * policy(obs), -1, 1)``; the reference is the
    potential-field controller, ``scale`` = ``residual.scale`` (``--residual-scale``).  The
    policy's output layer starts at zero, so training starts from the reference's behaviour.
    ``residual.gate_parked: true`` (``--hp``) gives the robots that the reference has parked at
    their slots no correction, so a parked robot stays put; ``residual.gate_clearance_m: d``
    exempts parked robots with a sensed neighbour nearer than ``d`` m
    (:class:`training.residual.ParkedGate`).
``--bc-steps N``
    behaviour-cloning warm start: roll out the reference controller on ``bc.episodes_per_copy``
    episodes per copy (separate env copies, seed ``--seed + 1``), then N Adam steps on the MSE
    between the policy mean and the expert actions (plus ``bc.value_weight`` times the MSE of the
    critic against the expert's discounted returns-to-go, so PPO does not start with a random
    critic), then ``log_std`` = ``bc.log_std_init``.  Observation statistics of ``VecNormalize``
    are initialised from the expert data.

``--mix SCENARIO[:N_ROBOTS]`` (repeatable)
    train on ``--scenario`` and these configs at once (scenario randomisation): the env copies
    are dealt out over them in order (:class:`SwarmVecEnv` with several configs), every config
    gets the ``--set`` overrides, and ``--n-robots`` scales the entries without their own count.
    The hyperparameters are ``--scenario``'s.

``--init-from PATH``
    warm start (fine-tuning): PPO starts from the saved model at ``PATH`` (a ``model.zip`` /
    ``best_model.zip`` or a run folder, meaning its ``model.zip``): policy, critic, ``log_std``
    and Adam state, and the ``VecNormalize`` statistics saved with it.  The source must have the
    env's observation layout and the same residual set-up (``--residual``, reference, bound) and
    network; the rest (reward weights, gate, scenarios, seed) may differ.

Run folder (``--out``)
----------------------
``config.yml`` (the env's ``SwarmConfig.to_yaml``; ``--scenario``'s with ``--mix``, whose
configs and copy counts go to ``mix.yml``), ``args.yml`` (arguments, resolved),
``command.txt``, ``hyperparams.yml`` (the merged hyperparameters), ``policy.yml`` (observation
layout the model needs; checked when loading), ``model.zip`` + ``vecnormalize.pkl`` (final),
``best_model.zip`` + ``best_vecnormalize.pkl`` (best evaluation), ``evaluations.yml``,
``timing.yml``, ``tb/`` (TensorBoard; ``--no-tb`` skips it), ``bc.yml`` (with ``--bc-steps``),
``checkpoints/<timesteps>/`` (the last periodic checkpoint while training: ``--checkpoint-every``
seconds, ``--checkpoint-rollouts``; a SIGKILLed run resumes from it with ``--resume``, bit for bit
with ``--workers 0``; see docs/robustness.md) and ``status.yml`` (state, step count, hashes).

Evaluation and the best checkpoint
----------------------------------
Every ``eval.freq_timesteps`` and once at the end, the policy (deterministic actions, current
normalisation statistics) runs ``eval.episodes`` full episodes on a separate env from seeds
``eval.seed + k`` (``eval.seed: 2000`` by default: the model-selection range 2000-2999 of
:data:`experiments.seeds.SEED_RANGES`, apart from the reported test set 10000+ that ``swarm-eval``
starts at) and the team metrics of
``swarm_env.metrics`` (end deviation, near-miss events, collisions, distance) go to TensorBoard
under ``eval/``.  The budget controller (``eval.budget_from``; by default the reference
controller) is evaluated once on the same seeds at the start; its mean near-miss and collision
counts are the safety budget, and 1.2 x its mean distance travelled
the distance budget (the goals of the comparison).  A checkpoint becomes the best when its key
``(excess, distance_excess, deviation, near_misses)`` is lexicographically smaller than the best
one's, where ``excess = max(0, collisions - ref_collisions) + max(0, near_misses -
ref_near_misses)`` and ``distance_excess = max(0, distance - 1.2 x ref_distance)`` in metres
(means per episode): first stay within the controller's safety events, then within the distance
budget, then lowest mean end deviation, ties broken by fewer near-misses.  With ``--mix`` every
config is evaluated on the same seeds against its own budget; the excesses are summed over the
configs and the deviation and near-misses averaged (``evaluations.yml`` also holds each config's
row under ``per_config`` and its budget under ``budget``).

Timing (``timing.yml``, printed at the end)
-------------------------------------------
``learn_wall_s`` is the wall time of ``PPO.learn`` (rollouts, updates, callbacks, evaluations).
The time inside the adapter's ``reset``/``step_async``/``step_wait`` during it splits into
``reference_time_s``, the reference controller's calls (residual mode: part of the policy), and
``env_time_s``, the rest (the env copies and the adapter's bookkeeping).  ``env_fraction`` =
``env_time_s / (learn_wall_s - eval_time_s)`` is the share of the training loop spent in the
environment, ``reference_fraction`` the controller's, ``env_and_reference_fraction`` their sum
(the evaluations step their own env and are reported apart).
``env_steps_per_s`` counts steps of one env copy (all N robots), ``agent_steps_per_s`` robot-steps
(= SB3 timesteps).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

import swarm_env
from swarm_env import SCENARIOS, SwarmConfig
from swarm_env.scenarios import unknown_scenario_message
from swarm_env.config import parse_assignment
from swarm_env.files import interrupts_held, write_failure

from . import run_folder
from .backends import ALGOS, BACKENDS, run_backend
from .hyperparameters import (HYPERPARAMS_FILE, PHYSICS_CHOICES, activations, check_physics_available, load_hyperparams,
                              residual_gate)
from .run_folder import config_label
from .warm_start import WarmStartError, behaviour_clone, check_warm_start, warm_start

PROG = "swarm-train"


# ------------------------------------------------------------------------------------------------
# Arguments and hyperparameters
# ------------------------------------------------------------------------------------------------


def assignment_type(flag: str) -> Callable[[str], tuple[str, Any]]:
    """The argparse ``type=`` of a ``KEY=VALUE`` option: :func:`swarm_env.config.parse_assignment`
    (the rules of every CLI), its ``ValueError`` turned into the ``ArgumentTypeError`` argparse
    reports for ``flag``."""

    def parse(text: str) -> tuple[str, Any]:
        try:
            return parse_assignment(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"{flag}: {exc}") from exc

    return parse


def parse_mix_entry(text: str) -> str:
    """``SCENARIO`` or ``SCENARIO:N_ROBOTS`` for ``--mix``, checked (returned as given)."""
    name, sep, count = text.partition(":")
    if name not in SCENARIOS:
        raise argparse.ArgumentTypeError(f"--mix {text!r}: {unknown_scenario_message(name)}")
    if sep and not (count.isdigit() and int(count) >= 1):
        raise argparse.ArgumentTypeError(f"--mix {text!r}: N_ROBOTS must be an integer >= 1, got {count!r}")
    return text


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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10", choices=sorted(SCENARIOS))
    parser.add_argument(
        "--backend", default="sb3", choices=list(BACKENDS),
        help="learning library: sb3 (Stable-Baselines3 PPO, default), rllib (Ray RLlib PPO), benchmarl (BenchMARL's "
        "algorithms); every backend writes the same run-folder records (training/backends.py)",
    )
    parser.add_argument("--algo", default="ppo", choices=ALGOS,
                        help="learning algorithm: ppo (sb3, rllib); mappo, ippo, masac, isac, maddpg, iddpg (benchmarl)")
    parser.add_argument("--timesteps", type=int, default=500_000, help="robot-steps to train (SB3 timesteps)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n-envs", type=int, default=None, help="env copies (default: hyperparams n_copies)")
    parser.add_argument("--n-robots", type=int, default=None, help="scale the scenario to this many robots")
    parser.add_argument(
        "--physics", default=None, choices=PHYSICS_CHOICES,
        help="training envs' engine (sb3, benchmarl; default: hyperparams physics, exact): exact = one pymunk space "
        "per env copy, the documented runs bit for bit; shared = the copies share pymunk spaces, faster at many copies, "
        "deterministic but not bit-identical to exact (evaluations always run exact)",
    )
    parser.add_argument(
        "--mix", action="append", default=[], metavar="SCENARIO[:N_ROBOTS]", type=parse_mix_entry,
        help="also train on this scenario (repeatable): the env copies are dealt out evenly over --scenario "
        "and the --mix entries, in order; hyperparameters come from --scenario",
    )
    parser.add_argument("--out", required=True, help="run folder (created; it must be empty, see --resume and --overwrite)")
    parser.add_argument(
        "--resume", action="store_true",
        help="continue the interrupted (or finished) run in --out from its checkpoint: its arguments, step count, "
        "optimizer state and normalisation statistics; --timesteps may raise the total (sb3 backend only)",
    )
    parser.add_argument("--overwrite", action="store_true", help="replace the run in a non-empty --out")
    parser.add_argument(
        "--checkpoint-every", type=float, default=CHECKPOINT_EVERY_S, metavar="SECONDS",
        help=f"sb3: save a crash-safe checkpoint (checkpoints/ in --out) at the first rollout boundary after this many "
        f"seconds (default {CHECKPOINT_EVERY_S:g}; 0 = by --checkpoint-rollouts only), so a SIGKILL loses at most that much; "
        "--resume continues from it",
    )
    parser.add_argument("--checkpoint-rollouts", type=int, default=0, metavar="K",
                        help="sb3: also save a checkpoint every K rollouts (default 0 = by time only)")
    parser.add_argument("--residual", action="store_true", help="learn a residual on the reference controller")
    parser.add_argument("--residual-scale", type=float, default=None, help="bound of the residual (default: hyperparams)")
    parser.add_argument("--bc-steps", type=int, default=0, help="behaviour-cloning gradient steps before PPO")
    parser.add_argument(
        "--init-from", default=None, metavar="PATH",
        help="warm start from a saved model (model.zip, best_model.zip or a run folder) and its normalisation statistics",
    )
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
        type=assignment_type("--set"), help="env config override by flat field name (repeatable)",
    )
    parser.add_argument(
        "--hp", dest="hp_overrides", action="append", default=[], metavar="KEY=VALUE",
        type=assignment_type("--hp"), help="hyperparameter override, dotted key: ppo.n_steps=64",
    )
    parser.add_argument("--hyperparams", default=str(HYPERPARAMS_FILE), help="hyperparameter YAML file")
    parser.add_argument("--workers", type=int, default=0, help="env worker processes (0 = in this process)")
    parser.add_argument("--torch-threads", type=int, default=1, help="torch intra-op threads")
    parser.add_argument(
        "--update-threads", type=int, default=None, metavar="N",
        help="torch intra-op threads during the gradient steps only (sb3, benchmarl; default: --torch-threads); "
        "collection keeps --torch-threads. Thread counts can change the floating-point sums: a run reproduces "
        "with the same counts",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--no-tb", action="store_true", help="no TensorBoard logs")
    parser.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (1 prints the logger table)")
    parser.add_argument("--env-runners", type=int, default=None,
                        help="rllib: env runners (Ray actors) sampling in parallel (default: hyperparams env_runners)")
    parser.add_argument("--ray-address", default=None, metavar="ADDRESS",
                        help="rllib: join this Ray cluster (e.g. 127.0.0.1:6379 or 'auto'); default: a local Ray instance")
    return parser


# ------------------------------------------------------------------------------------------------
# The run
# ------------------------------------------------------------------------------------------------


def _require_registered(name: str, what: str, hint: str) -> None:
    """Stop with a message listing the valid controllers unless ``name`` is in the registry."""
    from baselines import REGISTRY

    if name not in REGISTRY:
        _stop(f"{what} is not in baselines.REGISTRY (have: {', '.join(sorted(REGISTRY))}); {hint}")


def train(args: argparse.Namespace, argv: list[str]) -> dict[str, Any]:
    """One training run, top to bottom (see the module docstring); returns ``timing.yml``.

    Ctrl-C during learning saves a checkpoint (``model.zip``, its statistics, ``status.yml``
    ``interrupted``) and exits 130 with one line; ``--resume`` continues from it.
    """
    t_start = time.perf_counter()
    import torch as th
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from .callbacks import PeriodicCheckpoint, TeamEval, TeamMetrics, TqdmProgress, UpdateThreads
    from .sb3_adapter import SwarmVecEnv

    th.set_num_threads(max(1, args.torch_threads))
    try:
        folder = run_folder.RunFolder(args.out, resume=args.resume, overwrite=args.overwrite)
    except run_folder.RunFolderError as exc:
        _stop(str(exc))

    # -- what the run is: env configs, hyperparameters, residual set-up -------------------------
    configs = training_configs(args)
    config = configs[0]
    hp = load_hyperparams(args.hyperparams, args.scenario, args.hp_overrides)
    n_copies = int(args.n_envs if args.n_envs is not None else hp["n_copies"])
    physics = str(args.physics if args.physics is not None else hp.get("physics", "exact"))
    reference = hp.get("reference") or "potential-field"
    residual_scale = None
    gate = residual_gate(hp["residual"]) if args.residual else None
    if args.residual:
        residual_scale = float(args.residual_scale if args.residual_scale is not None else hp["residual"]["scale"])
    if args.residual and args.bc_steps:
        _stop("--bc-steps with --residual is pointless: the residual starts at zero already")
    if args.init_from and args.bc_steps:
        _stop("--bc-steps with --init-from: the warm start would overwrite the cloned policy")
    if args.residual or args.bc_steps:
        _require_registered(reference, f"reference controller {reference!r}", "--residual and --bc-steps need it")
    budget_from = hp["eval"].get("budget_from")
    if budget_from is not None:
        _require_registered(budget_from, f"eval.budget_from = {budget_from!r}", "or null for the reference controller")
    norm = hp.get("normalize")
    update_threads = max(1, args.update_threads if args.update_threads is not None else args.torch_threads)
    warm = None
    if args.init_from and not args.resume:
        try:
            warm = check_warm_start(args.init_from, swarm_env.obs_layout(config), args.residual,
                                    residual_scale, reference, bool(norm))
        except WarmStartError as exc:
            _stop(str(exc))

    # -- records written before training, so a crashed run still says what it was --------------
    resolved = resolved_args(args, n_copies, reference, residual_scale, gate, config)
    resolved["physics"] = physics
    resolved["update_threads"] = update_threads
    if not args.resume:
        run_folder.write_start_records(folder, config, resolved, shlex.join([PROG, *argv]), hp)
    seed = args.seed
    if args.resume and args.timesteps <= folder.status["timesteps"]:  # before the folder's state changes
        _stop(f"--resume {folder.path}: the run is at {folder.status['timesteps']} robot-steps already; "
              f"give --timesteps above that to continue it", status=0)
    exact = None  # a checkpoint's full state (env copies, RNGs): the resumed run is the uninterrupted one
    if args.resume:
        exact = load_resume_state(folder.resume_from, args.workers)
    if args.resume:  # without it, a resumed segment starts fresh episodes from seeds of its own
        seed = None if exact is not None else resume_seed(args.seed, len(folder.status["resumes"]) + 1)
        folder.status["resumes"].append({"at_timesteps": folder.status["timesteps"], "seed": seed,
                                         "exact": exact is not None, "command": shlex.join([PROG, *argv])})
        folder.mark_process()
        folder.set_state("training", folder.status["timesteps"])

    # -- the env: one slot per robot, episode statistics, normalisation -------------------------
    if exact is not None:
        venv = exact["venv"]
    else:
        venv = SwarmVecEnv(configs, n_copies, seed=seed, reference=reference if args.residual else None,
                           residual_scale=residual_scale, residual_gate=gate, workers=args.workers, physics=physics)
    if not args.resume:
        folder.write_yaml(run_folder.POLICY_FILE, run_folder.policy_record(
            args.algo, venv.obs_layout, configs, reference if args.residual else None, residual_scale, gate))
        if len(configs) > 1:
            folder.write_yaml("mix.yml", run_folder.mix_record(configs, venv.copy_config))
    env = monitor = VecMonitor(venv)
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

    # -- the learner ------------------------------------------------------------------------------
    tensorboard_log = None if args.no_tb else str(folder.path / "tb")
    if args.resume:  # policy, critic, log_std, Adam state and the step count, from the checkpoint
        model = PPO.load(source / "model.zip", env=env, device="cpu", tensorboard_log=tensorboard_log,
                         verbose=args.verbose, print_system_info=False,
                         force_reset=exact is None)  # exact: go on from the checkpoint's last observations
    else:
        policy_hp = dict(hp["policy"])
        policy_hp["activation_fn"] = activations()[policy_hp.get("activation_fn", "tanh")]
        if args.residual:
            policy_hp["log_std_init"] = float(hp["residual"]["log_std_init"])
        model = PPO(
            "MlpPolicy", env, seed=args.seed, device="cpu", verbose=args.verbose, policy_kwargs=policy_hp,
            tensorboard_log=tensorboard_log, **hp["ppo"],
        )
    if exact is not None:  # after PPO.load, whose set_random_seed re-seeded the RNGs and the env's next reset
        restore_rng_states(exact["rng"])
        venv._pending_seeds = exact["pending_seeds"]
    if warm is not None:
        try:
            warm_start(model, vecnorm, warm)
        except WarmStartError as exc:
            _stop(str(exc))
    elif args.residual and hp["residual"].get("zero_init", True) and not args.resume:
        with th.no_grad():
            model.policy.action_net.weight.zero_()
            model.policy.action_net.bias.zero_()

    bc_info = None
    if args.bc_steps and not args.resume:
        bc_info = behaviour_clone(model, vecnorm, configs, n_copies, reference, args.bc_steps, hp, args.seed, args.workers)
        folder.write_yaml("bc.yml", bc_info)
        print(f"{PROG}: behaviour cloning on {bc_info['samples']} expert samples, {args.bc_steps} steps: "
              f"action MSE {bc_info['action_mse_first']:.4f} -> {bc_info['action_mse_last']:.4f} "
              f"({bc_info['bc_time_s']:.1f} s)", flush=True)

    # -- learn, then save -----------------------------------------------------------------------
    evaluator = TeamEval(configs, folder, hp, reference, residual_scale, gate, vecnorm)
    if args.resume:
        if source != folder.path:  # the evaluations as they were at the checkpoint, not a later row
            saved_evaluations = source / "evaluations.yml"
            if saved_evaluations.is_file():
                folder.write_text("evaluations.yml", saved_evaluations.read_text(encoding="utf-8"))
            else:
                (folder.path / "evaluations.yml").unlink(missing_ok=True)
        evaluator.restore()
    capture = None if args.workers else (lambda: {RESUME_STATE_FILE: capture_resume_state(venv, monitor, vecnorm)})
    checkpointer = PeriodicCheckpoint(folder, vecnorm, args.checkpoint_every, args.checkpoint_rollouts, capture)
    callbacks = [TeamMetrics(), evaluator, checkpointer]
    if not args.no_progress:
        callbacks.insert(0, TqdmProgress())
    if update_threads != max(1, args.torch_threads):  # first: the others' end-of-training work at collection threads
        callbacks.insert(0, UpdateThreads(update_threads, max(1, args.torch_threads)))
    remaining = args.timesteps - model.num_timesteps
    if remaining <= 0:
        env.close()
        _stop(f"--resume {folder.path}: the run is at {model.num_timesteps} robot-steps already; "
              f"give --timesteps above that to continue it", status=0)
    before = venv.timing()
    t_learn = time.perf_counter()
    interrupted = False
    try:
        model.learn(total_timesteps=remaining, callback=callbacks, tb_log_name="ppo", progress_bar=False,
                    reset_num_timesteps=not args.resume)
    except KeyboardInterrupt:
        interrupted = True
    learn_wall = time.perf_counter() - t_learn
    with interrupts_held():  # a second Ctrl-C must not leave half a checkpoint
        after = venv.timing()
        folder.save_model(model, vecnorm)
        env.close()
        timing = run_folder.timing_record(
            wall_s=time.perf_counter() - t_start, learn_wall_s=learn_wall, eval_time_s=evaluator.eval_time_s,
            bc_time_s=bc_info["bc_time_s"] if bc_info else 0.0,
            env_time_s=after["env_time_s"] - before["env_time_s"],
            reference_time_s=after["reference_time_s"] - before["reference_time_s"],
            env_steps=after["env_steps"] - before["env_steps"], agent_steps=model.num_timesteps,
            n_copies=n_copies, robots_per_copy=list(venv.copy_n_robots), workers=args.workers,
            torch_threads=max(1, args.torch_threads),
        )
        timing["update_threads"] = update_threads
        timing["checkpoints"] = checkpointer.saved
        timing["checkpoint_time_s"] = round(checkpointer.time_s, 4)
        timing["checkpoint_fraction"] = round(checkpointer.time_s / max(learn_wall, 1e-9), 5)
        folder.write_yaml("timing.yml", timing)
        folder.status.pop("checkpoint", None)  # model.zip is the checkpoint now
        folder.set_state("interrupted" if interrupted else "complete", model.num_timesteps)
        folder.remove_old_checkpoints()
    if interrupted:
        _stop(f"interrupted at {model.num_timesteps} robot-steps; checkpoint saved in {folder.path} "
              f"(continue with: {PROG} --resume --out {folder.path})", status=130)
    _print_summary(timing, evaluator)
    return timing


def resolved_args(args: argparse.Namespace, n_copies: int, reference: str, residual_scale: float | None,
                  gate: Any, config: SwarmConfig) -> dict[str, Any]:
    """``args.yml``: the arguments with every default resolved."""
    resolved = {**vars(args), "overrides": dict(args.overrides), "hp_overrides": dict(args.hp_overrides)}
    # paths absolute, so that the record (and --resume) means the same files from any directory
    resolved.update({key: run_folder.recorded_path(getattr(args, key)) for key in PATH_ARGS})
    resolved.update(n_envs=n_copies, reference=reference, residual_scale=residual_scale,
                    residual_gate_parked=gate is not None,
                    residual_gate_clearance_m=None if gate is None else gate.clearance_m, n_robots=config.n_robots)
    return resolved


RESUME_STATE_FILE = "resume_state.pkl"
"""File of a periodic checkpoint with the state that the model and statistics files leave out, so
that ``--resume`` continues bit for bit (:func:`capture_resume_state`)."""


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


def resume_seed(seed: int, segment: int) -> int:
    """Seed of a run's ``segment``-th resumed part: its own stream of the run's seed, so a resumed
    run does not replay the episodes it started with."""
    return int(np.random.SeedSequence(int(seed), spawn_key=(0x5E5, segment)).generate_state(1)[0] % (2**31))


def _stop(message: str, status: int = 2) -> NoReturn:
    """End the command with one line (no traceback)."""
    print(f"{PROG}: {message}", file=sys.stderr if status else sys.stdout, flush=True)
    raise SystemExit(status)




def _print_summary(timing: dict[str, Any], evaluator: Any) -> None:
    print(
        f"{PROG}: {timing['agent_steps']} robot-steps in {timing['learn_wall_s']:.1f} s "
        f"({timing['env_steps_per_s']:.0f} env-steps/s, {timing['agent_steps_per_s']:.0f} robot-steps/s); "
        f"env share {100 * timing['env_fraction']:.1f} % of the training loop "
        f"({100 * timing['env_fraction_of_learn_wall']:.1f} % of learn wall), reference controller "
        f"{100 * timing['reference_fraction']:.1f} %, evaluations {timing['eval_time_s']:.1f} s; "
        f"wall {timing['wall_time_s']:.1f} s",
        flush=True,
    )
    best = evaluator.selection.best_summary(PROG)
    if best:
        print(best, flush=True)


CHECKPOINT_EVERY_S = 60.0
"""Default wall time between periodic checkpoints: a checkpoint of the default network costs tens of
milliseconds (docs/robustness.md), far below 2 % of a minute."""

PATH_ARGS = ("out", "hyperparams", "init_from")
"""Arguments that name files or folders: ``args.yml`` records them absolute (:func:`training.run_folder.recorded_path`)."""
OLD_RECORD_DIRS = (HYPERPARAMS_FILE.parents[2], HYPERPARAMS_FILE.parent)
"""Where a relative path of an ``args.yml`` written before paths were recorded absolute is looked
for when the current directory does not have it: the directory holding the ``training`` package
(their ``hyperparams: training/hyperparams/ppo.yml``), then the packaged hyperparameter folder."""

RESUME_KEEPS = (
    "scenario", "algo", "seed", "n_envs", "n_robots", "physics", "mix", "residual", "residual_scale", "bc_steps", "init_from",
    "overrides", "hp_overrides", "hyperparams",
)
"""Arguments a resumed run takes from its ``args.yml`` (giving a different one is an error)."""


def resumed_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> argparse.Namespace:
    """``args`` completed from the run folder's ``args.yml``: what the run was keeps, what the
    command gave explicitly must agree with it; ``--timesteps`` (the new total) and the
    process options (workers, threads, progress, logging) come from the command."""
    saved_path = Path(args.out) / "args.yml"
    if not saved_path.is_file():
        _stop(f"--resume {args.out}: no args.yml there, so no run to resume")
    try:
        saved = run_folder.read_yaml(saved_path)  # malformed, or changed after the run wrote it
    except run_folder.RunFolderError as exc:
        _stop(f"--resume: {exc}")
    defaults = vars(parser.parse_args(["--out", args.out]))
    for key in RESUME_KEEPS:
        given, before = getattr(args, key), saved.get(key)
        if key in PATH_ARGS:
            before = run_folder.stored_path(before, *OLD_RECORD_DIRS)
        if key in ("overrides", "hp_overrides"):
            given, before = dict(given), dict(before or {})
            if given and given != before:
                _stop(f"--resume: --{'set' if key == 'overrides' else 'hp'} {given} differs from the run's {before}")
        elif given != defaults[key] and not _same_argument(key, given, before):
            _stop(f"--resume: --{key.replace('_', '-')} {given!r} differs from the run's {before!r}")
        setattr(args, key, before if key not in ("overrides", "hp_overrides") else list(before.items()))
    if args.timesteps == defaults["timesteps"]:
        args.timesteps = saved["timesteps"]
    return args


def _same_argument(key: str, given: Any, before: Any) -> bool:
    """Whether an argument given to ``--resume`` is the run's: paths compare as the files they name."""
    if key in PATH_ARGS and given is not None and before is not None:
        return Path(given).resolve() == Path(before).resolve()
    return given == before


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.backend != "sb3":
        return run_backend(parser, args, argv)
    if args.algo != "ppo":
        parser.error(f"--algo {args.algo} needs --backend benchmarl; the sb3 backend trains ppo")
    try:
        if args.resume and args.overwrite:
            parser.error("--resume and --overwrite exclude each other")
        if args.resume:
            args = resumed_args(parser, args)
        if args.timesteps < 1:
            parser.error("--timesteps must be >= 1")
        if args.n_envs is not None and args.n_envs < 1:
            parser.error("--n-envs must be >= 1")
        if args.workers < 0:
            parser.error("--workers must be >= 0")
        if args.update_threads is not None and args.update_threads < 1:
            parser.error("--update-threads must be >= 1")
        if not (args.checkpoint_every >= 0 and np.isfinite(args.checkpoint_every)):
            parser.error("--checkpoint-every must be a finite number of seconds >= 0")
        if args.checkpoint_rollouts < 0:
            parser.error("--checkpoint-rollouts must be >= 0")
        try:
            configs = training_configs(args)
            hp = load_hyperparams(args.hyperparams, args.scenario, args.hp_overrides)
        except (ValueError, OSError) as exc:
            parser.error(str(exc))
        n_copies = args.n_envs if args.n_envs is not None else hp["n_copies"]
        try:
            check_physics_available(args.physics if args.physics is not None else hp.get("physics", "exact"))
        except ValueError as exc:
            parser.error(f"--physics / hyperparameter physics: {exc}")
        if n_copies < len(configs):
            parser.error(f"{n_copies} env copies (--n-envs) are fewer than the {len(configs)} configs of --scenario and "
                         "--mix: each needs one copy at least")
        try:
            train(args, argv)
        except OSError as exc:  # disk full, read-only: one line; the last checkpoint stays valid
            message = write_failure(exc)
            if message is None:
                raise
            _stop(message)
    except KeyboardInterrupt:  # before learning started: nothing to save
        _stop("interrupted before training started; nothing saved", status=130)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
