"""``swarm-train``: train a policy on a swarm scenario, one run folder per run.

Usage::

    swarm-train --scenario four_nodes_10 --timesteps 500000 --seed 0 --out runs/NAME
                [--backend sb3|rllib|benchmarl] [--algo ALGO] [--n-envs N] [--residual] [--bc-steps N]
                [--init-from PATH] [--mix SCENARIO[:N_ROBOTS] ...] [--set FIELD=VALUE ...]
                [--hp KEY=VALUE ...] [--workers K] [--resume | --overwrite]

This module is the command line only: it parses and checks the options (``--resume`` completes
them from the run's ``args.yml``, :func:`resumed_args`), picks the backend
(:func:`training.backends.make_backend`), lets it configure the run and hands it to the one run
loop (:func:`training.run_loop.run`), which writes the run folder.  Exit status: 0 done (or
nothing left to resume), 2 a refused option or run folder, 130 Ctrl-C.  The variants, the run
folder's files, the checkpoint selection and ``timing.yml`` are described in docs/training.md
("The training command, in detail").
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import SCENARIOS
from swarm_env.config import parse_assignment
from swarm_env.files import write_failure
from swarm_env.scenarios import unknown_scenario_message

from . import run_folder
from .backends import ALGOS, BACKENDS, RESUMABLE, check_backend_options, make_backend
from .extras import MissingExtraError
from .hyperparameters import GROUP_BY_CHOICES, HYPERPARAMS_FILE, PHYSICS_CHOICES, SENSING_CHOICES
from .run_loop import FAST_LOOP_COPIES, PATH_ARGS, PROG, apply_fast_loop, run, stop
from .sb3_backend import training_configs

__all__ = ["PROG", "build_parser", "main", "resumed_args", "training_configs"]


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


def _policy_memory(text: str) -> str:
    """``--policy-memory``, checked (:func:`training.memory.parse_policy_memory`), kept as text."""
    from .memory import parse_policy_memory

    try:
        return str(parse_policy_memory(text))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from exc


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10", choices=sorted(SCENARIOS))
    parser.add_argument(
        "--backend", default="sb3", choices=list(BACKENDS),
        help="learning library: sb3 (Stable-Baselines3 PPO, default), rllib (Ray RLlib PPO), benchmarl (BenchMARL's "
        "algorithms); every backend writes the same run-folder records (training/backends.py)",
    )
    parser.add_argument("--algo", default="ppo", choices=ALGOS,
                        help="learning algorithm: ppo (sb3, rllib); mappo, ippo, masac, isac, maddpg, iddpg, and the "
                        "value-based qmix, vdn, iql (discrete actions) (benchmarl)")
    parser.add_argument("--timesteps", type=int, default=500_000, help="robot-steps to train (SB3 timesteps)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n-envs", type=int, default=None, help="env copies (default: hyperparams n_copies)")
    parser.add_argument("--n-robots", type=int, default=None, help="scale the scenario to this many robots")
    parser.add_argument(
        "--physics", default=None, choices=PHYSICS_CHOICES,
        help="training envs' engine (sb3, benchmarl; default: hyperparams physics, exact): exact = one pymunk space "
        "per env copy, the documented runs bit for bit; shared = the copies share pymunk spaces, faster at many copies, "
        "deterministic but not bit-identical to exact; shared_force = shared spaces with a force drive, faster still, "
        "about 30 %% more robot contacts than exact (evaluations always run exact)",
    )
    parser.add_argument(
        "--sensing", default=None, choices=SENSING_CHOICES,
        help="training envs' sensing path (sb3, benchmarl; default: hyperparams sensing, exact): exact = each env copy "
        "draws its own sensor noise, the documented runs bit for bit; fast = one noise stream per vector env, float32 "
        "normals and angles, cheaper sensing, deterministic but not bit-identical to exact (evaluations and the "
        "checkpoint selection always sense exactly)",
    )
    parser.add_argument(
        "--group-by", default="all", choices=GROUP_BY_CHOICES,
        help="agent groups of the benchmarl backend, each with its own policy: all = one group of every robot (one "
        "policy shared by all, the default), type = one group per robot type of a config with robot.types "
        "(per-type policies); sb3 and rllib train one shared policy with the type in the observation",
    )
    parser.add_argument(
        "--mix", action="append", default=[], metavar="SCENARIO[:N_ROBOTS]", type=parse_mix_entry,
        help="also train on this scenario (repeatable): the env copies are dealt out evenly over --scenario "
        "and the --mix entries, in order; hyperparameters come from --scenario",
    )
    parser.add_argument("--out", required=True, help="run folder (created; it must be empty, see --resume and --overwrite)")
    parser.add_argument(
        "--resume", action="store_true",
        help="continue the interrupted (or finished) run in --out from its checkpoint: its arguments (the backend "
        "too), step count, optimizer state and normalisation statistics; --timesteps may raise the total (sb3: also "
        "from the model saved on Ctrl-C or at the end; rllib, benchmarl: from the last periodic checkpoint)",
    )
    parser.add_argument("--overwrite", action="store_true", help="replace the run in a non-empty --out")
    parser.add_argument(
        "--checkpoint-every", type=float, default=CHECKPOINT_EVERY_S, metavar="SECONDS",
        help=f"save a crash-safe checkpoint (checkpoints/ in --out) at the first rollout (batch) boundary after this many "
        f"seconds (default {CHECKPOINT_EVERY_S:g}; 0 = by --checkpoint-rollouts only), so a SIGKILL loses at most that much; "
        "--resume continues from it",
    )
    parser.add_argument("--checkpoint-rollouts", type=int, default=0, metavar="K",
                        help="also save a checkpoint every K rollouts (batches, rllib: training iterations; default 0 = by time only)")
    parser.add_argument("--residual", action="store_true", help="learn a residual on the reference controller")
    parser.add_argument("--residual-scale", type=float, default=None, help="bound of the residual (default: hyperparams)")
    parser.add_argument("--bc-steps", type=int, default=0, help="behaviour-cloning gradient steps before PPO")
    parser.add_argument(
        "--policy-memory", default="none", type=_policy_memory, metavar="{none,lstm,gru,framestack:K}",
        help="policy with memory (training/memory.py): none (MLP, default); lstm (sb3: sb3-contrib RecurrentPPO; "
        "benchmarl: an LSTM layer before the MLP); gru (benchmarl); framestack:K (sb3: the last K observations)",
    )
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
    parser.add_argument(
        "--tuned-from", default=None, metavar="SEARCH_DIR",
        help="train with the values a swarm-tune search chose (SEARCH_DIR/best.yml, as --hp overrides before the "
        "explicit --hp ones); args.yml records the folder and best.yml's sha256 (tuned_from_sha256)",
    )
    parser.add_argument("--workers", type=int, default=0, help="env worker processes (0 = in this process)")
    parser.add_argument("--torch-threads", type=int, default=1, help="torch intra-op threads")
    parser.add_argument(
        "--update-threads", type=int, default=None, metavar="N",
        help="torch intra-op threads during the gradient steps only (sb3, benchmarl; default: --torch-threads); "
        "collection keeps --torch-threads. Thread counts can change the floating-point sums: a run reproduces "
        "with the same counts",
    )
    parser.add_argument(
        "--fast-tanh", action="store_true",
        help="sb3, benchmarl: the networks' tanh as training.fast_ops.FastTanh (2 sigmoid(2x) - 1, 3-4.5x faster than "
        "torch.tanh on this project's CPUs; within 2.4e-7 of torch.tanh, so not bit-identical: off by default)",
    )
    parser.add_argument(
        "--fast-loop", action="store_true",
        help="sb3, benchmarl: the fastest measured training loop at the declared learner hyperparameters "
        "(docs/benchmarks.md, Training loops): --fast-tanh, --physics shared, --sensing fast and --n-envs "
        + ", ".join(f"{copies} ({name})" for name, copies in FAST_LOOP_COPIES.items())
        + ", each unless given; a run's numbers differ from the default loop's",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--no-tb", action="store_true", help="no TensorBoard logs")
    parser.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (1 prints the logger table)")
    parser.add_argument("--env-runners", type=int, default=None,
                        help="rllib: env runners (Ray actors) sampling in parallel (default: hyperparams env_runners)")
    parser.add_argument("--ray-address", default=None, metavar="ADDRESS",
                        help="rllib: join this Ray cluster (e.g. 127.0.0.1:6379 or 'auto'); default: a local Ray instance")
    return parser


CHECKPOINT_EVERY_S = 60.0
"""Default wall time between periodic checkpoints: a checkpoint of the default network costs tens of
milliseconds (docs/robustness.md), far below 2 % of a minute."""

OLD_RECORD_DIRS = (HYPERPARAMS_FILE.parents[2], HYPERPARAMS_FILE.parent)
"""Where a relative path of an ``args.yml`` written before paths were recorded absolute is looked
for when the current directory does not have it: the directory holding the ``training`` package
(their ``hyperparams: training/hyperparams/ppo.yml``), then the packaged hyperparameter folder."""

RESUME_KEEPS = (
    "backend", "scenario", "algo", "seed", "n_envs", "n_robots", "physics", "sensing", "group_by", "mix", "residual", "residual_scale", "bc_steps", "init_from",
    "policy_memory", "overrides", "hp_overrides", "hyperparams", "fast_tanh", "fast_loop",
)
"""Arguments a resumed run takes from its ``args.yml`` (giving a different one is an error)."""


def resumed_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> argparse.Namespace:
    """``args`` completed from the run folder's ``args.yml``: what the run was keeps, what the
    command gave explicitly must agree with it; ``--timesteps`` (the new total) and the
    process options (workers, threads, progress, logging) come from the command."""
    try:
        saved = run_folder.RunFolder.read(args.out).args  # malformed, or changed after the run wrote it
    except run_folder.RunFolderError as exc:
        stop(f"--resume: {exc}")
    if saved is None:
        stop(f"--resume {args.out}: no args.yml there, so no run to resume")
    defaults = vars(parser.parse_args(["--out", args.out]))
    if args.tuned_from is not None:  # the command that started the run, given again
        args.hp_overrides = [*_tuned_hp_of_resumed(args.tuned_from, saved), *args.hp_overrides]
        args.tuned_from = None  # the run's args.yml keeps its tuned_from and tuned_from_sha256
    for key in RESUME_KEEPS:
        given, before = getattr(args, key), saved.get(key)
        if key in PATH_ARGS:
            before = run_folder.stored_path(before, *OLD_RECORD_DIRS)
        if key == "hyperparams":
            before = _packaged_table(before)
        if key in ("group_by", "fast_tanh", "fast_loop") and before is None:  # a run recorded before the option existed
            before = defaults[key]
        if key == "sensing" and before is None and args.backend != "rllib":  # recorded before --sensing existed:
            before = "exact"  # it sensed exactly, --fast-loop too (rllib has no --sensing: it stays unset)
        if key in ("overrides", "hp_overrides"):
            given, before = dict(given), dict(before or {})
            if given and given != before:
                stop(f"--resume: --{'set' if key == 'overrides' else 'hp'} {given} differs from the run's {before}")
        elif given != defaults[key] and not _same_argument(key, given, before):
            stop(f"--resume: --{key.replace('_', '-')} {given!r} differs from the run's {before!r}")
        setattr(args, key, before if key not in ("overrides", "hp_overrides") else list(before.items()))
    if args.timesteps == defaults["timesteps"]:
        args.timesteps = saved["timesteps"]
    return args


def _packaged_table(recorded: str | None) -> str | None:
    """A run's hyperparameter file as this installation has it: a packaged table that another
    checkout or machine recorded (an absolute ``.../training/hyperparams/NAME.yml`` that is gone)
    is this package's file of that name; ``run`` then checks that the run's hyperparameters come
    out as its ``hyperparams.yml`` recorded them, so a changed table is refused, not used."""
    if recorded is None or Path(recorded).exists():
        return recorded
    path = Path(recorded)
    packaged = HYPERPARAMS_FILE.parent / path.name
    return str(packaged) if path.parent.parts[-2:] == ("training", "hyperparams") and packaged.is_file() else recorded


def _tuned_hp_of_resumed(tuned_from: str, saved: dict[str, Any]) -> list[tuple[str, Any]]:
    """``--tuned-from`` given to ``--resume``: the search's values as ``--hp`` overrides, so that the
    command which started a run resumes it as it is; refused when the run was not tuned, or when
    that ``best.yml`` is not the one the run started with (``tuned_from_sha256``)."""
    from .tuned import best_hp_overrides, read_best

    if saved.get("tuned_from") is None:
        stop(f"--resume: --tuned-from {tuned_from}: the run was not started with --tuned-from; leave it out")
    try:
        best, digest = read_best(tuned_from)
    except (ValueError, OSError) as exc:
        stop(f"--resume: {exc}")
    if digest != saved.get("tuned_from_sha256"):
        stop(f"--resume: --tuned-from {tuned_from}: its best.yml (sha256 {digest[:12]}) is not the one the run started "
             f"with ({saved.get('tuned_from')}, sha256 {str(saved.get('tuned_from_sha256'))[:12]}); a resumed run keeps "
             "its hyperparameters: leave --tuned-from out")
    return best_hp_overrides(best)


def _same_argument(key: str, given: Any, before: Any) -> bool:
    """Whether an argument given to ``--resume`` is the run's: paths compare as the files they name."""
    if key in PATH_ARGS and given is not None and before is not None:
        return Path(given).resolve() == Path(before).resolve()
    return given == before


def apply_tuned(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """``--tuned-from``: best.yml's values put before the explicit ``--hp`` overrides, the folder
    (absolute) and best.yml's sha256 (``tuned_from_sha256``) into ``args.yml``; a search of
    another backend, algorithm or scenario is refused."""
    from .tuned import best_hp_overrides, read_best

    try:
        best, digest = read_best(args.tuned_from)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    for key in ("backend", "algo", "scenario"):
        if best.get(key) != getattr(args, key):
            parser.error(f"--tuned-from {args.tuned_from}: its search tuned {key} {best.get(key)!r}, this run has "
                         f"{getattr(args, key)!r}")
    args.hp_overrides = [*best_hp_overrides(best), *args.hp_overrides]
    args.tuned_from = str(Path(args.tuned_from).resolve())
    args.tuned_from_sha256 = digest


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.resume and args.overwrite:
            parser.error("--resume and --overwrite exclude each other")
        if args.resume:
            if args.backend not in RESUMABLE:  # as given, then as the run's args.yml says
                check_backend_options(parser, args)
            args = resumed_args(parser, args)
        if args.tuned_from is not None:
            apply_tuned(parser, args)
        if args.backend == "sb3":
            if args.algo != "ppo":
                parser.error(f"--algo {args.algo} needs --backend benchmarl; the sb3 backend trains ppo")
            if args.workers < 0:
                parser.error("--workers must be >= 0")
            if args.group_by != "all":
                parser.error(f"--group-by {args.group_by}: per-type policies are for --backend benchmarl; sb3 trains "
                             "one shared policy (each robot's type is in its observation)")
        else:
            check_backend_options(parser, args)
        from .memory import check_memory_backend, parse_policy_memory

        try:
            check_memory_backend(parse_policy_memory(args.policy_memory), args.backend)
        except ValueError as exc:
            parser.error(str(exc))
        if not (args.checkpoint_every >= 0 and np.isfinite(args.checkpoint_every)):
            parser.error("--checkpoint-every must be a finite number of seconds >= 0")
        if args.checkpoint_rollouts < 0:
            parser.error("--checkpoint-rollouts must be >= 0")
        if args.timesteps < 1:
            parser.error("--timesteps must be >= 1")
        if args.n_envs is not None and args.n_envs < 1:
            parser.error("--n-envs must be >= 1")
        if args.update_threads is not None and args.update_threads < 1:
            parser.error("--update-threads must be >= 1")
        apply_fast_loop(args)
        backend = make_backend(args.backend)
        try:
            backend.require()
        except MissingExtraError as exc:
            stop(str(exc))
        try:
            spec = backend.configure(args)
        except (ValueError, OSError) as exc:
            parser.error(str(exc))
        try:
            run(backend, spec, argv)
        except OSError as exc:  # disk full, read-only: one line; the last checkpoint stays valid
            message = write_failure(exc)
            if message is None:
                raise
            stop(message)
    except KeyboardInterrupt:  # before learning started: nothing to save
        stop("interrupted before training started; nothing saved", status=130)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
