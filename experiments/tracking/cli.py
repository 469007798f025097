"""``swarm-tracking``: the command line of the tracking experiment (:mod:`experiments.tracking`).

Usage::

    swarm-tracking --json tracking.json [--episodes 20] [--formation-episodes 10] [--workers 2]

Every option is checked before the first episode; the grid runs through
:func:`experiments.tracking.grid.run_experiment`, the table is printed and the JSON written.

Not here: the experiment itself (:mod:`experiments.tracking.grid`, :mod:`.episodes`).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from baselines import REGISTRY
from baselines.tracking import OuterGains
from swarm_env.config import RlsRate

from ..jobs import use_ray
from ..seeds import first_seed, seed_ranges_help
from ..outputs import check_run_args, check_writable_file, clear_outputs, interruptible, to_json_text, write_output
from ..policies import policy_spec_error
from .episodes import DEFAULT_GAINS, SOFT_GAINS, Settings, scripted_name
from .grid import DISTURBANCES, LOW_LEVELS, PROG, TRAJECTORIES, UNCERTAINTIES, TrackingGrid, format_table, run_experiment

__all__ = ["main"]


def _floats(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: expected comma-separated numbers") from exc
    if not values or any(not 0.0 <= v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError(f"{text!r}: expected numbers in [0, 1]")
    return values


def _names(valid: Sequence[str]) -> Callable[[str], list[str]]:
    def parse(text: str) -> list[str]:
        names = [v.strip() for v in text.split(",") if v.strip()]
        bad = [n for n in names if n not in valid]
        if not names or bad:
            raise argparse.ArgumentTypeError(f"{text!r}: valid names are {', '.join(valid)}")
        return names

    return parse


def _gains(text: str) -> OuterGains:
    try:
        kx, ky, kt = (float(v) for v in text.split(","))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KX,KY,KTHETA") from exc
    if min(kx, ky, kt) <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: gains must be > 0")
    return OuterGains(kx, ky, kt)


def _parser() -> argparse.ArgumentParser:
    d = Settings()
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Trajectory tracking under parametric uncertainty and disturbances (paper, "
        "section 2.4): RMS tracking error in %% of the trajectory's characteristic length for "
        "circle, figure_eight and the moving formation, over uncertainty x disturbance x low level.",
    )
    p.add_argument("--json", type=Path, help="write the results as JSON")
    p.add_argument("--episodes", type=int, default=20, help="seeds per single-robot cell (default 20)")
    p.add_argument("--formation-episodes", type=int, default=10, help="seeds per formation cell (default 10)")
    p.add_argument("--seed", type=int, default=first_seed("reported test set"),
                   help=f"episode k uses seed SEED + k in every cell (default %(default)s; reserved ranges: {seed_ranges_help()})")
    p.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    p.add_argument("--ray-address", default=None, metavar="ADDRESS",
                   help="run the cells' episodes as Ray tasks: 'local', 'auto' or HOST:PORT")
    p.add_argument("--trajectories", type=_names(TRAJECTORIES), default=list(TRAJECTORIES), help="comma-separated subset")
    p.add_argument("--uncertainties", type=_floats, default=list(UNCERTAINTIES), help="default 0,0.1,0.2")
    p.add_argument("--disturbances", type=_floats, default=list(DISTURBANCES), help="default 0,0.15,0.3")
    p.add_argument("--low-levels", type=_names(LOW_LEVELS), default=list(LOW_LEVELS), help="comma-separated subset")
    p.add_argument("--outer-gains", type=_gains, default=DEFAULT_GAINS, metavar="KX,KY,KTHETA",
                   help=f"Kanayama gains (default {DEFAULT_GAINS.label})")
    p.add_argument("--duration-s", type=float, default=d.duration_s, help=f"single-robot episode (default {d.duration_s:g} s)")
    p.add_argument("--settle-s", type=float, default=d.settle_s, help=f"single-robot settling window (default {d.settle_s:g} s)")
    p.add_argument("--formation-duration-s", type=float, default=d.formation_duration_s,
                   help=f"formation episode (default {d.formation_duration_s:g} s)")
    p.add_argument("--formation-settle-s", type=float, default=d.formation_settle_s,
                   help=f"formation settling window (default {d.formation_settle_s:g} s)")
    p.add_argument("--formation-controller", default=d.formation_controller,
                   help="potential-field (the paper's, falls back to pursuit if not registered), a scripted "
                        "controller's spec (e.g. potential-field@tuned, potential-field[cruise_speed_mps=0.2]) or pursuit")
    p.add_argument("--rls-rate", choices=[r.value for r in RlsRate], default=d.rls_rate.value,
                   help=f"when the RLS estimates update (default {d.rls_rate.value}: once per env step)")
    p.add_argument("--no-extras", action="store_true", help="skip the kinematic and soft-gain rows")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-tracking``; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    check_run_args(parser, args)
    if args.formation_controller != "pursuit":
        problem = policy_spec_error(args.formation_controller)
        if problem is None and scripted_name(args.formation_controller) not in REGISTRY:
            problem = f"{args.formation_controller!r} is not a scripted controller"
        if problem:
            parser.error(f"--formation-controller: {problem}")
    if args.formation_episodes < 1:
        parser.error(f"--formation-episodes {args.formation_episodes}: must be >= 1")
    if not (0 <= args.settle_s < args.duration_s and 0 <= args.formation_settle_s < args.formation_duration_s):
        parser.error("each settling window must be >= 0 and shorter than its episode")
    if args.json is not None:
        try:
            check_writable_file(args.json)
        except ValueError as exc:
            parser.error(str(exc))
        clear_outputs(args.json)
    settings = Settings(
        duration_s=args.duration_s,
        settle_s=args.settle_s,
        formation_duration_s=args.formation_duration_s,
        formation_settle_s=args.formation_settle_s,
        formation_controller=args.formation_controller,
        rls_rate=RlsRate(args.rls_rate),
    )
    grid = TrackingGrid(
        episodes=args.episodes,
        formation_episodes=args.formation_episodes,
        seed=args.seed,
        trajectories=tuple(args.trajectories),
        uncertainties=tuple(args.uncertainties),
        disturbances=tuple(args.disturbances),
        low_levels=tuple(args.low_levels),
        gains=args.outer_gains,
        settings=settings,
        extras=not args.no_extras,
    )
    use_ray(args.ray_address)
    document = run_experiment(grid, workers=args.workers, progress=not args.no_progress)
    argv_list = sys.argv[1:] if argv is None else list(argv)
    document["meta"]["command"] = shlex.join([PROG, *argv_list])
    print(format_table(document["rows"]))
    for name, title in (("kinematic_rows", "kinematic motion model (outer law alone)"),
                        ("sensitivity_rows", f"soft outer law {SOFT_GAINS.label}"),
                        ("formation_variant_rows", "formation variants"),
                        ("feedforward_rows", "formation without feed-forward (ff 0) and with static beacons")):
        if document.get(name):
            print(f"\n{title}:")
            print(format_table(document[name], columns=("kinematic", *LOW_LEVELS)))
    meta = document["meta"]
    print(f"\n{meta['n_jobs']} episodes, wall {meta['wall_s']:.0f} s, CPU {meta['cpu_s']:.0f} s, workers {meta['workers']}")
    if args.json is not None:
        write_output(args.json, to_json_text(document))
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
