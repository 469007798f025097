"""The run loop of ``swarm-train``, one for every backend: the run folder and its records, the
learning, the interruption, the final model, ``timing.yml`` and ``status.yml``.

A backend (:class:`Backend`: ``sb3``, ``rllib``, ``benchmarl``) says what a run is
(:meth:`Backend.configure` -> :class:`RunSpec`: env configs, hyperparameters, the resolved
arguments, what ``policy.yml`` adds) and builds its learner on the run folder
(:meth:`Backend.prepare` -> :class:`Learner`); :func:`run` does the rest, in this order:

1. the run folder (:class:`training.run_folder.RunFolder`: refused if not empty unless
   ``--overwrite``; ``--resume`` reopens it);
2. the start records, before anything trains (a crashed run still says what it was):
   ``config.yml``, ``args.yml``, ``command.txt``, ``hyperparams.yml`` and ``policy.yml``
   (observation layout, action semantics, ``backend:``);
3. ``learner.learn(timesteps)``, timed; the learner's checkpoint selection is a
   :class:`training.selection.Selection` writing ``evaluations.yml``;
4. the final model (``learner.save``: saved atomically, its sha256 in ``status.yml``), also on
   Ctrl-C when the backend resumes (``learner.saves_on_interrupt``); ``timing.yml``
   (:func:`training.run_folder.timing_record` and the backend's own figures); the state
   ``complete`` or ``interrupted``; the summary lines.  With ``eval.stop_rule``
   (:mod:`training.stopping`) the selection ends ``learn`` early once the rule is met
   (:class:`~training.stopping.StopRuleMet`): the run is ``complete``, and ``status.yml``'s
   ``stop`` says why it stopped (``stop_rule`` with the window's figures, or ``cap``).

Ctrl-C while learning ends the command with exit status 130 and one line.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, NoReturn, Protocol

import numpy as np

from swarm_env import SwarmConfig
from swarm_env.files import interrupts_held

from . import run_folder
from .run_folder import RunFolder
from .stopping import StopRule, StopRuleMet, parse_stop_rule

__all__ = ["DISCRETE_HINT", "FAST_LOOP_COPIES", "PATH_ARGS", "apply_fast_loop", "PROG", "Backend", "Learner", "PeriodicSave", "RunSpec", "policy_record", "resolved_args", "resume_seed", "run", "stop", "stop_rule_of",
           "with_torch_threads"]

PROG = "swarm-train"

PATH_ARGS = ("out", "hyperparams", "init_from")
"""Arguments that name files or folders: ``args.yml`` records them absolute (:func:`training.run_folder.recorded_path`)."""

DISCRETE_HINT = ("--set action_type=discrete: the {backend} backend of swarm-train trains continuous actions (its "
                 "policy settings and loader are Gaussian); train discrete actions with --backend benchmarl (qmix, vdn, "
                 "iql, or mappo/ippo with action_type=discrete), or give the adapter's Discrete(K) slots to your own model")
"""Why the sb3 and rllib backends refuse a discrete config (their adapters take one)."""


@dataclass
class RunSpec:
    """What a run is, before anything is written (:meth:`Backend.configure`)."""

    args: argparse.Namespace
    """The command's arguments (``--resume``: completed from the run's ``args.yml``)."""
    configs: list[SwarmConfig]
    """The env configs: ``--scenario``'s first (``config.yml``), then the ``--mix`` entries."""
    hp: dict[str, Any]
    """The merged hyperparameters (``hyperparams.yml``)."""
    resolved_args: dict[str, Any]
    """``args.yml``: the arguments with every default resolved, paths absolute."""
    algo: str
    """``policy.yml``'s ``algo``."""
    reference: str | None = None
    """The reference controller a residual policy adds to (None: not residual)."""
    residual_scale: float | None = None
    """Bound of the residual (fraction of full action), None when not residual."""
    gate: Any = None
    """The residual's :class:`training.residual.ParkedGate`, None without one."""
    policy_extra: dict[str, Any] = field(default_factory=dict)
    """Keys ``policy.yml`` adds after ``backend`` (BenchMARL's ``share_policy_params``)."""
    command: str = ""
    """``command.txt``: the command line (:func:`run` sets it)."""


class Learner(Protocol):
    """A backend's prepared run, driven by :func:`run`."""

    saves_on_interrupt: bool
    """Whether Ctrl-C saves the model as a checkpoint that ``--resume`` continues from."""

    @property
    def timesteps(self) -> int:
        """Robot-steps trained so far (the run's total, resumed parts included)."""

    def learn(self, timesteps: int) -> None:
        """Train until ``timesteps`` robot-steps in total (a backend may round up to whole
        batches); KeyboardInterrupt propagates."""

    def save(self, folder: RunFolder) -> None:
        """Save the final model into ``folder`` atomically and record its hash."""

    def timing(self, learn_wall_s: float, wall_s: float) -> dict[str, Any]:
        """``timing.yml``: :func:`training.run_folder.timing_record` and the backend's figures."""

    def summary(self, timing: dict[str, Any], folder: RunFolder) -> list[str]:
        """The lines printed at the end (the best checkpoint's among them)."""

    def close(self) -> None:
        """Release the envs, workers, Ray and writers (also after an error)."""


class Backend(Protocol):
    """A learning library behind ``swarm-train --backend NAME``."""

    name: str
    """``policy.yml``'s ``backend`` and the ``--backend`` choice."""

    def require(self) -> None:
        """Import the backend's optional extra; :class:`training.extras.MissingExtraError` if missing."""

    def configure(self, args: argparse.Namespace) -> RunSpec:
        """The run's configs, hyperparameters and records; ValueError naming a bad option."""

    def prepare(self, spec: RunSpec, folder: RunFolder) -> Learner:
        """Build the env and the learner on ``folder`` (the start records are written)."""


class PeriodicSave:
    """When a periodic checkpoint is due: ``every_s`` seconds of wall time or ``every_batches``
    batches (rollouts) since the last one (0 turns a rule off)."""

    def __init__(self, every_s: float, every_batches: int) -> None:
        self.every_s, self.every_batches = float(every_s), int(every_batches)
        self.saved, self.batches_since = 0, 0
        self.last_saved = time.monotonic()

    def due(self) -> bool:
        """Called once per batch boundary: whether to save now."""
        self.batches_since += 1
        by_time = self.every_s > 0 and time.monotonic() - self.last_saved >= self.every_s
        return by_time or (self.every_batches > 0 and self.batches_since >= self.every_batches)

    def saved_now(self) -> None:
        self.saved += 1
        self.batches_since = 0
        self.last_saved = time.monotonic()


FAST_LOOP_COPIES = {"benchmarl": 128, "sb3": 32}
"""``--fast-loop``'s env copies per backend (docs/benchmarks.md, "Training loops": more copies
spread the per-step inference and glue; BenchMARL's 6,400-frame batch is then 50 steps of each copy)."""

FAST_LOOP_PHYSICS = "shared"
"""``--fast-loop``'s engine: the copies share pymunk spaces (deterministic, not the exact path's numbers)."""

FAST_LOOP_SENSING = "fast"
"""``--fast-loop``'s sensing path: one noise stream per vector env, float32 angles (deterministic,
not the exact path's numbers; ``swarm_env.vector``, "Sensing paths")."""


def apply_fast_loop(args: argparse.Namespace) -> None:
    """``--fast-loop``: ``--fast-tanh``, ``--physics shared``, ``--sensing fast`` and
    :data:`FAST_LOOP_COPIES` copies, each only where the command left it unset (ValueError-free:
    the backends check the values); the learner's hyperparameters (lr, batch and minibatch sizes,
    epochs, networks) stay."""
    if not getattr(args, "fast_loop", False):
        return
    args.fast_tanh = True
    if args.physics is None:
        args.physics = FAST_LOOP_PHYSICS
    if args.sensing is None:
        args.sensing = FAST_LOOP_SENSING
    if args.n_envs is None and args.backend in FAST_LOOP_COPIES:
        args.n_envs = FAST_LOOP_COPIES[args.backend]


def stop(message: str, status: int = 2) -> NoReturn:
    """End the command with one line (no traceback): stderr, or stdout for status 0."""
    print(f"{PROG}: {message}", file=sys.stderr if status else sys.stdout, flush=True)
    raise SystemExit(status)


def with_torch_threads(function: Callable[..., Any], threads: int) -> Callable[..., Any]:
    """``function`` run with ``torch.set_num_threads(threads)``, the caller's count restored after:
    the learner's gradient steps may use more intra-op threads than the collection's small
    per-step batches (``--update-threads``).  The thread count can change the floating-point
    sums, so a run's numbers hold for its thread counts."""
    import torch

    def call(*args: Any, **kwargs: Any) -> Any:
        before = torch.get_num_threads()
        torch.set_num_threads(threads)
        try:
            return function(*args, **kwargs)
        finally:
            torch.set_num_threads(before)

    return call


def resolved_args(args: argparse.Namespace, **resolved: Any) -> dict[str, Any]:
    """``args.yml`` of any backend: the arguments, ``--set``/``--hp`` as mappings, the paths
    absolute (so that the record, and ``--resume``, mean the same files from any directory), then
    ``resolved`` (defaults the backend resolved)."""
    record = {**vars(args), "overrides": dict(args.overrides), "hp_overrides": dict(args.hp_overrides)}
    record.update({key: run_folder.recorded_path(getattr(args, key)) for key in PATH_ARGS})
    record.update(resolved)
    return record


HP_KEYS_ADDED_LATER = {"physics": "exact", "sensing": "exact"}
"""Hyperparameters the packaged tables gained after runs were recorded, with the value those runs
had: a ``hyperparams.yml`` without the key resumes as if it held that value.  Any other key the
run's record lacks is a change (add a key here when a table gains it)."""
PROCESS_HP_KEYS = ("env_runners",)
"""Hyperparameters that a command's process options set (``--env-runners``), which a resumed run
takes from its command, not from its records: the resume check leaves them out."""


def _changed_hyperparams(folder: RunFolder, hp: dict[str, Any]) -> list[str]:
    """The dotted keys at which ``hp`` (as YAML reads it back) differs from the run's
    ``hyperparams.yml``, a key of :data:`HP_KEYS_ADDED_LATER` that the record lacks read as its
    value there, the keys of :data:`PROCESS_HP_KEYS` left out."""
    import yaml

    def flat(table: Any, prefix: str = "") -> dict[str, Any]:
        if not isinstance(table, dict):
            return {prefix.rstrip("."): table}
        return {k: v for key, value in table.items() for k, v in flat(value, f"{prefix}{key}.").items()}

    recorded_path = folder.path / "hyperparams.yml"
    if not recorded_path.is_file():  # a run from before the record: nothing to check against
        return []
    recorded = flat(run_folder.read_yaml(recorded_path))
    # a key a table gained later: a run recorded before it had its default
    recorded = {**{key: value for key, value in HP_KEYS_ADDED_LATER.items() if key in hp}, **recorded}
    now = flat(yaml.safe_load(yaml.safe_dump(hp)))
    return sorted(key for key in recorded.keys() | now.keys()
                  if key not in PROCESS_HP_KEYS and recorded.get(key) != now.get(key))


def resume_seed(seed: int, segment: int) -> int:
    """Seed of a run's ``segment``-th resumed part: its own stream of the run's seed, so a resumed
    run does not replay the episodes it started with."""
    return int(np.random.SeedSequence(int(seed), spawn_key=(0x5E5, segment)).generate_state(1)[0] % (2**31))


def policy_record(backend: str, spec: RunSpec) -> dict[str, Any]:
    """``policy.yml`` of a run: :func:`training.run_folder.policy_record`, ``backend`` and the
    backend's own keys."""
    from swarm_env import obs_layout

    record = run_folder.policy_record(spec.algo, obs_layout(spec.configs[0]), spec.configs, spec.reference,
                                      spec.residual_scale, spec.gate)
    return {**record, "backend": backend, **spec.policy_extra}


def stop_rule_of(hp: dict[str, Any]) -> StopRule | None:
    """The run's stopping rule (``eval.stop_rule``; None: off, the run trains to ``--timesteps``)."""
    return parse_stop_rule((hp.get("eval") or {}).get("stop_rule"))


def run(backend: Backend, spec: RunSpec, argv: list[str]) -> dict[str, Any]:
    """One training run of ``backend`` (see the module docstring); returns ``timing.yml``.

    ``spec`` is ``backend.configure(args)``; ``argv`` the command's arguments (``command.txt``).
    """
    t_start = time.perf_counter()
    import torch

    args = spec.args
    torch.set_num_threads(max(1, args.torch_threads))
    command = spec.command = shlex.join([PROG, *argv])
    try:
        folder = RunFolder(args.out, resume=args.resume, overwrite=args.overwrite)
    except run_folder.RunFolderError as exc:
        stop(str(exc))
    if args.resume:
        try:
            changed = _changed_hyperparams(folder, spec.hp)
        except run_folder.RunFolderError as exc:
            stop(str(exc))
        if changed:
            stop(f"--resume {folder.path}: the hyperparameters come out other than the run's hyperparams.yml "
                 f"({', '.join(changed)}); was its --hyperparams file edited? resume with the file the run started with")
        if args.timesteps <= folder.status["timesteps"]:  # before the folder's state changes
            stop(f"--resume {folder.path}: the run is at {folder.status['timesteps']} robot-steps already; "
                 f"give --timesteps above that to continue it", status=0)
    else:
        run_folder.write_start_records(folder, spec.configs[0], spec.resolved_args, command, spec.hp)
        folder.write_yaml(run_folder.POLICY_FILE, policy_record(backend.name, spec))

    learner = backend.prepare(spec, folder)
    try:
        if args.timesteps <= learner.timesteps:
            stop(f"--resume {folder.path}: the run is at {learner.timesteps} robot-steps already; "
                 f"give --timesteps above that to continue it", status=0)
        t_learn = time.perf_counter()
        interrupted = False
        stop_record = None
        try:
            learner.learn(args.timesteps)
        except KeyboardInterrupt:
            interrupted = True
        except StopRuleMet as met:  # the declared stopping rule (eval.stop_rule): a complete run
            stop_record = met.verdict
        if stop_record is None and stop_rule_of(spec.hp) is not None and not interrupted:
            stop_record = {"reason": "cap", "at_timesteps": learner.timesteps, "rule": stop_rule_of(spec.hp).record()}
        learn_wall = time.perf_counter() - t_learn
        with interrupts_held():  # a second Ctrl-C must not leave half a checkpoint
            if interrupted and not learner.saves_on_interrupt:
                folder.set_state("interrupted", learner.timesteps)
            else:
                learner.save(folder)
                timing = learner.timing(learn_wall, time.perf_counter() - t_start)
                folder.write_yaml("timing.yml", timing)
                folder.status.pop("checkpoint", None)  # the final model is the checkpoint now
                if stop_record is not None:  # why the run stopped (only runs with a stopping rule say)
                    folder.status["stop"] = stop_record
                folder.set_state("interrupted" if interrupted else "complete", learner.timesteps)
                folder.remove_old_checkpoints()
    finally:
        learner.close()
    if interrupted:
        if learner.saves_on_interrupt:
            stop(f"interrupted at {learner.timesteps} robot-steps; checkpoint saved in {folder.path} "
                 f"(continue with: {PROG} --resume --out {folder.path})", status=130)
        checkpoint = folder.status.get("checkpoint")
        if checkpoint:
            stop(f"interrupted at {learner.timesteps} robot-steps; the {backend.name} backend saves no checkpoint on "
                 f"Ctrl-C: continue from its last periodic one, at {checkpoint['timesteps']} robot-steps, with: {PROG} "
                 f"--resume --out {folder.path}", status=130)
        stop(f"interrupted at {learner.timesteps} robot-steps; the {backend.name} backend saves no checkpoint on "
             "Ctrl-C, and it has no periodic one", status=130)
    for line in learner.summary(timing, folder):
        print(line, flush=True)
    return timing
