"""The learning backends of ``swarm-train --backend {sb3,rllib,benchmarl}``: which algorithms
each offers, the option checks of the non-SB3 ones, and the :class:`training.run_loop.Backend`
of each name.

- ``sb3`` (:mod:`training.sb3_backend`): Stable-Baselines3 PPO on :class:`training.sb3_adapter.SwarmVecEnv`.
- ``rllib`` (:mod:`training.rllib_backend`): RLlib PPO, one policy shared by every robot, several
  env runners, locally or on a Ray cluster (``--ray-address``).
- ``benchmarl`` (:mod:`training.benchmarl_backend`): BenchMARL's MAPPO, IPPO, MASAC, ... and the
  value-based QMIX, VDN, IQL (discrete actions) on the batched TorchRL env
  (:mod:`training.benchmarl_tasks`).

Every backend runs in the same loop and writes the same records (:mod:`training.run_loop`);
``swarm-eval`` loads each kind of run folder through the ``swarm_env.policy_loaders`` entry
points ``ppo:``, ``rllib:`` and ``benchmarl:``.  Every backend saves periodic checkpoints
(``--checkpoint-every``, ``--checkpoint-rollouts``) that ``--resume`` continues from; only SB3
also saves one on Ctrl-C and resumes bit for bit (``--workers 0``); Ctrl-C stops the rllib and
benchmarl backends with exit status 130 and the state ``interrupted``, their last periodic
checkpoint kept.  The heavy libraries are imported only by the backend that
runs; a missing extra is a :class:`training.extras.MissingExtraError`.
"""

from __future__ import annotations

import argparse
from typing import Any

from .hyperparameters import HYPERPARAMS_FILE

__all__ = ["ALGOS", "BACKENDS", "check_backend_options", "make_backend"]

BACKENDS = {
    "sb3": ("ppo",),
    "rllib": ("ppo",),
    "benchmarl": ("mappo", "ippo", "masac", "isac", "maddpg", "iddpg", "qmix", "vdn", "iql"),
}
"""Each backend's ``--algo`` choices."""

ALGOS = sorted({algo for algos in BACKENDS.values() for algo in algos})

RESUMABLE = ("sb3", "rllib", "benchmarl")
"""The backends with periodic checkpoints and ``--resume``."""

SB3_ONLY = ("residual", "residual_scale", "bc_steps", "init_from", "mix", "workers")
"""Options only the SB3 backend implements (argparse ``dest`` names), but for :data:`SB3_AND_BENCHMARL`."""

SB3_AND_BENCHMARL = ("bc_steps",)
"""Options of :data:`SB3_ONLY` that the benchmarl backend implements too (behaviour cloning of mappo and ippo actors)."""


def make_backend(name: str) -> Any:
    """The :class:`training.run_loop.Backend` called ``name`` (its module imported now)."""
    if name == "sb3":
        from .sb3_backend import SB3Backend

        return SB3Backend()
    if name == "rllib":
        from .rllib_backend import RLlibBackend

        return RLlibBackend()
    if name == "benchmarl":
        from .benchmarl_backend import BenchmarlBackend

        return BenchmarlBackend()
    raise ValueError(f"--backend {name!r}: allowed: {', '.join(BACKENDS)}")


def check_backend_options(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Refuse (``parser.error``) the options the non-SB3 backend ``args.backend`` does not have."""
    algo = args.algo if args.algo != "ppo" or args.backend != "benchmarl" else None
    if algo is None or algo not in BACKENDS[args.backend]:
        parser.error(f"--algo {args.algo}: the {args.backend} backend offers {', '.join(BACKENDS[args.backend])}"
                     + (" (choose one with --algo)" if args.backend == "benchmarl" else ""))
    used = [f"--{name.replace('_', '-')}" for name in SB3_ONLY if getattr(args, name) not in (None, False, 0, [])
            and not (name in SB3_AND_BENCHMARL and args.backend == "benchmarl")]
    if used:
        parser.error(f"{', '.join(used)}: only the sb3 backend has {'it' if len(used) == 1 else 'them'}"
                     + (" (--bc-steps: sb3 and benchmarl)" if "--bc-steps" in used else ""))
    if args.resume and args.backend not in RESUMABLE:
        parser.error(f"--resume is for --backend {' and '.join(RESUMABLE)} only: the {args.backend} backend starts a run "
                     "afresh (--overwrite replaces the run in a non-empty --out)")
    if args.env_runners is not None and (args.backend != "rllib" or args.env_runners < 0):
        parser.error("--env-runners: an integer >= 0, for --backend rllib only")
    if args.update_threads is not None and (args.backend == "rllib" or args.update_threads < 1):
        parser.error("--update-threads: an integer >= 1, for --backend sb3 and benchmarl")
    if getattr(args, "group_by", "all") != "all" and args.backend != "benchmarl":
        parser.error(f"--group-by {args.group_by}: per-type policies are for --backend benchmarl; {args.backend} trains "
                     "one shared policy (each robot's type is in its observation)")
    for option in ("fast_tanh", "fast_loop"):
        if getattr(args, option, False) and args.backend == "rllib":
            parser.error(f"--{option.replace('_', '-')} is for --backend sb3 and benchmarl (RLlib builds its own networks)")
    if args.physics is not None and args.backend == "rllib":
        parser.error("--physics is for --backend sb3 and benchmarl (the rllib env runners step the exact physics)")
    if args.sensing is not None and args.backend == "rllib":
        parser.error("--sensing is for --backend sb3 and benchmarl (the rllib env runners sense exactly)")
    if args.ray_address is not None and args.backend != "rllib":
        parser.error("--ray-address is for --backend rllib (sweeps take it in swarm-eval and the experiment CLIs)")
    if args.hyperparams == str(HYPERPARAMS_FILE):
        args.hyperparams = None  # the backend's own packaged table
