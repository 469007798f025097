"""The learning backends of ``swarm-train --backend {sb3,rllib,benchmarl}``: which algorithms
each offers, the checks that are the same for all, and the dispatch to the non-SB3 backends.

Every backend writes the same run-folder records (:mod:`training.run_folder`): ``config.yml``,
``args.yml``, ``command.txt``, ``hyperparams.yml``, ``policy.yml`` (observation layout and the
``backend``), ``timing.yml`` (whole-loop throughput, env share, evaluation time) and ``tb/``
(TensorBoard), beside the backend's model files; ``swarm-eval`` loads each kind through the
``swarm_env.policy_loaders`` entry points ``ppo:``, ``rllib:`` and ``benchmarl:``.

- ``sb3`` (:mod:`training.train`): Stable-Baselines3 PPO on :class:`training.sb3_adapter.SwarmVecEnv`.
- ``rllib`` (:mod:`training.rllib_backend`): RLlib PPO, one policy shared by every robot, several
  env runners, locally or on a Ray cluster (``--ray-address``).
- ``benchmarl`` (:mod:`training.benchmarl_backend`): BenchMARL's MAPPO, IPPO, MASAC, ... and the
  value-based QMIX, VDN, IQL (discrete actions) on the batched TorchRL env
  (:mod:`training.benchmarl_tasks`).

The run folder follows the SB3 backend's rules (:class:`training.run_folder.RunFolder`): a
non-empty ``--out`` is refused unless ``--overwrite``; every record and model is written
atomically and ``status.yml`` holds the run's state and the sha256 of the saved model.
``--resume`` is SB3-only: the rllib and benchmarl backends always start a run afresh (Ctrl-C
stops them with exit status 130, the state ``interrupted`` and no checkpoint).

The heavy libraries are imported only by the backend that runs; a missing extra gives a
one-line install hint.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from typing import Any

__all__ = ["ALGOS", "BACKENDS", "DISCRETE_HINT", "run_backend", "with_torch_threads"]

BACKENDS = {
    "sb3": ("ppo",),
    "rllib": ("ppo",),
    "benchmarl": ("mappo", "ippo", "masac", "isac", "maddpg", "iddpg", "qmix", "vdn", "iql"),
}
"""Each backend's ``--algo`` choices."""

ALGOS = sorted({algo for algos in BACKENDS.values() for algo in algos})

SB3_ONLY = ("residual", "residual_scale", "bc_steps", "init_from", "mix", "workers")
"""Options only the SB3 backend implements (argparse ``dest`` names)."""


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


def run_backend(parser: argparse.ArgumentParser, args: argparse.Namespace, argv: list[str]) -> int:
    """Check the options shared by the non-SB3 backends, then run ``args.backend``."""
    algo = args.algo if args.algo != "ppo" or args.backend != "benchmarl" else None
    if algo is None or algo not in BACKENDS[args.backend]:
        parser.error(f"--algo {args.algo}: the {args.backend} backend offers {', '.join(BACKENDS[args.backend])}"
                     + (" (choose one with --algo)" if args.backend == "benchmarl" else ""))
    used = [f"--{name.replace('_', '-')}" for name in SB3_ONLY if getattr(args, name) not in (None, False, 0, [])]
    if used:
        parser.error(f"{', '.join(used)}: only the sb3 backend has {'it' if len(used) == 1 else 'them'}")
    if args.resume:
        parser.error(f"--resume is for --backend sb3 only: the {args.backend} backend starts a run afresh "
                     "(--overwrite replaces the run in a non-empty --out)")
    if args.timesteps < 1:
        parser.error("--timesteps must be >= 1")
    if args.n_envs is not None and args.n_envs < 1:
        parser.error("--n-envs must be >= 1")
    if args.env_runners is not None and (args.backend != "rllib" or args.env_runners < 0):
        parser.error("--env-runners: an integer >= 0, for --backend rllib only")
    if args.update_threads is not None and (args.backend == "rllib" or args.update_threads < 1):
        parser.error("--update-threads: an integer >= 1, for --backend sb3 and benchmarl")
    if args.physics is not None and args.backend == "rllib":
        parser.error("--physics is for --backend sb3 and benchmarl (the rllib env runners step the exact physics)")
    if args.ray_address is not None and args.backend != "rllib":
        parser.error("--ray-address is for --backend rllib (sweeps take it in swarm-eval and the experiment CLIs)")
    from .train import PROG, HYPERPARAMS_FILE

    if args.hyperparams == str(HYPERPARAMS_FILE):
        args.hyperparams = None  # the backend's own packaged table
    try:
        if args.backend == "benchmarl":
            from .benchmarl_backend import train
        else:
            from .rllib_backend import train
        _check_config(args)
        train(args, argv, prog=PROG)
    except ValueError as exc:  # RunFolderError and PolicyLayoutError are ValueErrors too
        parser.error(str(exc))
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; the {args.backend} backend saves no checkpoint on Ctrl-C (--resume is "
              f"sb3-only)", file=sys.stderr, flush=True)
        return 130
    return 0


def _check_config(args: Any) -> None:
    import swarm_env

    config = swarm_env.make_config(args.scenario, n_robots=args.n_robots, **dict(args.overrides))
    if args.backend == "rllib" and config.control.action_type == "discrete":
        raise ValueError(DISCRETE_HINT.format(backend="rllib"))


DISCRETE_HINT = ("--set action_type=discrete: the {backend} backend of swarm-train trains continuous actions (its "
                 "policy settings and loader are Gaussian); train discrete actions with --backend benchmarl (qmix, vdn, "
                 "iql, or mappo/ippo with action_type=discrete), or give the adapter's Discrete(K) slots to your own model")
"""Why the sb3 and rllib backends refuse a discrete config (their adapters take one)."""
