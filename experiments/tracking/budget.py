"""``python -m experiments.tracking.budget``: the moving formation's error budget, by ablation.

Each row is one change to the episode of ``swarm-tracking``'s formation cell (``moving_four_nodes_10``,
u = 0.2, d = 0.3, adaptive low level, the same 60 s episodes and 30 s settling window, RMS error
in % of L = 0.35 m), run for every controller on the same seeds:

========================== =====================================================================
row                        what changes
========================== =====================================================================
``base``                   nothing (the cell as ``swarm-tracking`` runs it)
``static``                 beacons held at their start points: the floor with nothing to track
``oracle``                 the true slot velocity fed forward instead of each robot's estimate
``full_scale_inactive``    ``inactive_command_scale = 1``: inactive robots act in full (the
                           schedule still drives the radio and IR emitters)
``simultaneous``           ``activation = simultaneous``: no node is ever inactive
``noise_off``              ``noise = False``: ideal sensors
``oracle_noise_off``       ``oracle`` and ``noise_off``
``oracle_simultaneous``    ``oracle`` and ``simultaneous``
``oracle_sim_noise_off``   all three: what is left is the controller's own structure
``sim_noise_off``          ``simultaneous`` and ``noise_off``: only the estimator's own error left
``static_noise_off``       ``static`` and ``noise_off``
``static_sim_noise_off``   ``static``, ``simultaneous`` and ``noise_off``
========================== =====================================================================

Every episode's scores (and ``slot_velocity_error_mps``, the estimate's mean error after the
settling window, ``sensed_slot_error_m`` and ``filtered_slot_error_m``, the RMS error of the
observed and of the tracker's slot vector, where the episode recorded them) are checkpointed atomically in ``--out`` after each episode; a rerun with the
same ``--out`` skips the episodes already there.  The summary (mean and 95 % t-interval per
row and controller) is printed and stored under ``rows``.  Seeds: ``--seed`` (default 1000, the
tuning range) + 0 .. ``--episodes`` - 1.

Not here: the grid of ``swarm-tracking`` (:mod:`experiments.tracking.grid`).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env.files import atomic_write_text

from ..seeds import seed_range_use
from ..stats import stat
from .episodes import Settings, run_formation

__all__ = ["ABLATIONS", "main", "summarise"]

PROG = "python -m experiments.tracking.budget"

ABLATIONS: dict[str, dict[str, Any]] = {
    "base": {},
    "static": {"static_beacons": True},
    "oracle": {"oracle_feedforward": True},
    "full_scale_inactive": {"config_overrides": {"inactive_command_scale": 1.0}},
    "simultaneous": {"activation": "simultaneous"},
    "noise_off": {"config_overrides": {"noise": False}},
    "oracle_noise_off": {"oracle_feedforward": True, "config_overrides": {"noise": False}},
    "oracle_simultaneous": {"oracle_feedforward": True, "activation": "simultaneous"},
    "oracle_sim_noise_off": {"oracle_feedforward": True, "activation": "simultaneous", "config_overrides": {"noise": False}},
    "sim_noise_off": {"activation": "simultaneous", "config_overrides": {"noise": False}},
    "static_noise_off": {"static_beacons": True, "config_overrides": {"noise": False}},
    "static_sim_noise_off": {"static_beacons": True, "activation": "simultaneous", "config_overrides": {"noise": False}},
}
"""The ablation rows: keyword arguments of :func:`experiments.tracking.episodes.run_formation`."""


def _key(controller: str, row: str, seed: int) -> str:
    return f"{controller}|{row}|{seed}"


def summarise(episodes: dict[str, dict[str, Any]], controllers: Sequence[str], rows: Sequence[str],
              seeds: Sequence[int]) -> list[dict[str, Any]]:
    """One summary per (controller, row) with all its seeds done: error % and the estimate's error."""
    out = []
    for controller in controllers:
        for row in rows:
            done = [episodes[_key(controller, row, s)] for s in seeds if _key(controller, row, s) in episodes]
            if len(done) < len(seeds):
                continue
            errors = [r["error_pct"] for r in done]
            summary: dict[str, Any] = {
                "controller": controller, "row": row, "error_pct": stat(errors), "error_pct_per_seed": errors,
                "within_5pct": float(np.mean([e < 5.0 for e in errors])), "seeds": list(seeds),
            }
            for name in ("slot_velocity_error_mps", "sensed_slot_error_m", "filtered_slot_error_m"):
                if all(name in r for r in done):
                    summary[name] = stat([r[name] for r in done])
            out.append(summary)
    return out


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description="The moving formation's error budget: ablation rows.")
    p.add_argument("--out", type=Path, required=True, help="JSON checkpoint and result (resumed if it exists)")
    p.add_argument("--controllers", default="potential-field@tuned", help="comma-separated controller specs")
    p.add_argument("--rows", default=",".join(ABLATIONS), help=f"comma-separated subset of {', '.join(ABLATIONS)}")
    p.add_argument("--seed", type=int, default=1000, help="first seed (default 1000: tuning seeds)")
    p.add_argument("--episodes", type=int, default=10, help="seeds per row (default 10)")
    p.add_argument("--duration-s", type=float, default=Settings().formation_duration_s, help="episode length, s")
    p.add_argument("--settle-s", type=float, default=Settings().formation_settle_s, help="settling window, s")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Run (or resume) the budget; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    rows = [r.strip() for r in args.rows.split(",") if r.strip()]
    unknown = [r for r in rows if r not in ABLATIONS]
    if unknown or not rows:
        parser.error(f"--rows: unknown {', '.join(unknown) or '(none given)'}; valid: {', '.join(ABLATIONS)}")
    controllers = [c.strip() for c in args.controllers.split(",") if c.strip()]
    if args.episodes < 1 or args.seed < 0:
        parser.error("--episodes must be >= 1 and --seed >= 0")
    seeds = list(range(args.seed, args.seed + args.episodes))
    document: dict[str, Any] = json.loads(args.out.read_text()) if args.out.exists() else {}
    episodes: dict[str, dict[str, Any]] = document.get("episodes", {})
    meta = document.get("meta", {})
    if meta and (meta.get("duration_s"), meta.get("settle_s")) != (args.duration_s, args.settle_s):
        parser.error(f"--out {args.out} holds {meta.get('duration_s')} s episodes scored after {meta.get('settle_s')} s: "
                     "use another file for other windows")
    # Every controller in the file is summarised, not only this run's (several runs may fill one file).
    summarised = list(dict.fromkeys([key.split("|")[0] for key in episodes] + controllers))
    settings = Settings(formation_duration_s=args.duration_s, formation_settle_s=args.settle_s)
    todo = [(c, r, s) for c in controllers for r in rows for s in seeds if _key(c, r, s) not in episodes]
    command = f"{PROG} {shlex.join(sys.argv[1:] if argv is None else list(argv))}"
    commands = list(meta.get("commands", [])) + ([command] if todo else [])  # the runs that added episodes
    start = time.time()
    for k, (controller, row, seed) in enumerate(todo, 1):
        t0 = time.process_time()
        result = run_formation(0.2, 0.3, "adaptive", seed, settings=settings, controller=controller, **ABLATIONS[row])
        result["cpu_s"] = time.process_time() - t0
        episodes[_key(controller, row, seed)] = result
        document.update(
            meta={"commands": commands,
                  "seeds": f"{seeds[0]}-{seeds[-1]} ({seed_range_use(seeds[0], seeds[-1])})",
                  "cell": "moving_four_nodes_10, u = 0.2, d = 0.3, adaptive low level",
                  "duration_s": args.duration_s, "settle_s": args.settle_s},
            episodes=episodes,
            rows=summarise(episodes, summarised, list(ABLATIONS), seeds),
        )
        atomic_write_text(args.out, json.dumps(document, indent=1, sort_keys=True))
        print(f"[{k}/{len(todo)}] {controller} {row} seed {seed}: {result['error_pct']:.2f} % "
              f"({time.time() - start:.0f} s)", flush=True)
    document["rows"] = summarise(episodes, summarised, list(ABLATIONS), seeds)
    if episodes:
        atomic_write_text(args.out, json.dumps(document, indent=1, sort_keys=True))
    for summary in document["rows"]:
        e = summary["error_pct"]
        v = summary.get("slot_velocity_error_mps")
        extra = "" if v is None else f"   slot-velocity error {100 * v['mean']:.2f} cm/s"
        for name, label in (("sensed_slot_error_m", "sensed slot"), ("filtered_slot_error_m", "filtered slot")):
            if name in summary:
                extra += f"   {label} {100 * summary[name]['mean']:.2f} cm"
        print(f"{summary['controller']:<28} {summary['row']:<22} {e['mean']:6.2f} [{e['ci95'][0]:.2f}, {e['ci95'][1]:.2f}] %{extra}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
