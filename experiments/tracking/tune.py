"""``python -m experiments.tracking.tune``: a coordinate search for a moving-formation setting.

Declared before it ran (issue 31, item 5: "the moving formation tracks within 5 % of the path
length"; tune only on seeds 1000-1999).  Everything here is on tuning seeds:

* **Cell**: ``swarm-tracking``'s formation cell (``moving_four_nodes_10``, alternating activation,
  ``inactive_mode = scale``, default noise, u = 0.2, d = 0.3, adaptive low level, 60 s episodes,
  RMS error over 30-60 s in % of L = 0.35 m).
* **Start**: ``potential-field@tuned``.  **Loss**: the mean error over seeds 1000-1007.
* **Search**: one pass over ``DIMENSIONS`` in their order; for each, every listed value is tried
  with the others at the incumbent's, and the value of the lowest loss is kept (ties: the
  incumbent).  15 new points at most, 8 episodes each.
* **Check**: the final setting against the start on seeds 1010-1029 (20 fresh tuning seeds, the
  same for both), reported with the paired difference.  Only then is it measured, once, on the
  test seeds 10610-10629 with ``swarm-tracking``.

**Stage 2** (``--stage 2``, declared after stage 1's points had run, before it ran): the
turn-rate compensation of inactive robots (``feedforward_compensate_turn``, added after the
error budget showed inactive robots at half the error) on top of stage 1's final setting, on the
same search seeds; kept if its loss is lower, then checked on seeds 1010-1029 against stage 1's
final setting (paired).

Each episode is checkpointed atomically in ``--out``; a rerun resumes.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env.files import atomic_write_text

from ..stats import paired_difference, stat
from .episodes import run_formation

__all__ = ["DIMENSIONS", "START", "main", "spec"]

START = "potential-field@tuned"
"""The incumbent the search starts from."""
SEARCH_SEEDS = range(1000, 1008)
CHECK_SEEDS = range(1010, 1030)

DIMENSIONS: tuple[tuple[str, tuple[dict[str, Any], ...]], ...] = (
    ("known speed", ({}, {"feedforward_known_speed": True})),
    ("tracker weight", ({}, {"tracker_weight": 0.1}, {"tracker_weight": 0.15}, {"tracker_weight": 0.2}, {"tracker_weight": 0.45})),
    ("filter beta", ({}, {"feedforward_beta": 0.0025}, {"feedforward_beta": 0.01})),
    ("filter alpha", ({}, {"feedforward_alpha": 0.05}, {"feedforward_alpha": 0.2})),
    ("parking band", ({}, {"park_in_m": 0.008, "park_out_m": 0.02}, {"park_in_m": 0.025, "park_out_m": 0.045})),
    ("park pull", ({}, {"feedforward_park_gain_per_s": 0.5}, {"feedforward_park_gain_per_s": 2.5})),
    ("ghost gain", ({}, {"ghost_gain_per_m": 4.0})),
    ("cruise speed", ({}, {"cruise_speed_mps": 0.15})),
)
"""The searched gains, in search order; ``{}`` is the incumbent's value."""


def spec(changes: dict[str, Any]) -> str:
    """The policy spec of ``START`` with ``changes`` (sorted fields, ``true``/``false`` for flags)."""
    if not changes:
        return START
    text = ",".join(f"{k}={str(v).lower() if isinstance(v, bool) else repr(v)}" for k, v in sorted(changes.items()))
    return f"{START}[{text}]"


def _errors(document: dict[str, Any], path: Path, controller: str, seeds: Sequence[int]) -> list[float]:
    episodes = document.setdefault("episodes", {})
    out = []
    for seed in seeds:
        key = f"{controller}|{seed}"
        if key not in episodes:
            t0 = time.time()
            result = run_formation(0.2, 0.3, "adaptive", seed, controller=controller)
            episodes[key] = {"error_pct": result["error_pct"], "slot_velocity_error_mps": result.get("slot_velocity_error_mps")}
            atomic_write_text(path, json.dumps(document, indent=1, sort_keys=True))
            print(f"  {controller} seed {seed}: {result['error_pct']:.2f} % ({time.time() - t0:.0f} s)", flush=True)
        out.append(episodes[key]["error_pct"])
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Run (or resume) the search and the check; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m experiments.tracking.tune", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="JSON checkpoint and record (resumed if it exists)")
    parser.add_argument("--stage", type=int, choices=(1, 2), default=1, help="1: the search and check; 2: stage 2 (needs stage 1's record)")
    args = parser.parse_args(argv)
    document: dict[str, Any] = json.loads(args.out.read_text()) if args.out.exists() else {}
    if args.stage == 2:
        return _stage_2(document, args.out)
    incumbent: dict[str, Any] = {}
    best = float(np.mean(_errors(document, args.out, spec(incumbent), SEARCH_SEEDS)))
    trail = [{"dimension": "start", "spec": spec(incumbent), "loss": best}]
    for dimension, values in DIMENSIONS:
        choice = incumbent
        for value in values[1:]:
            candidate = {**incumbent, **value}
            loss = float(np.mean(_errors(document, args.out, spec(candidate), SEARCH_SEEDS)))
            trail.append({"dimension": dimension, "spec": spec(candidate), "loss": loss})
            print(f"{dimension}: {spec(candidate)} loss {loss:.2f} (best {best:.2f})", flush=True)
            if loss < best:
                best, choice = loss, candidate
        incumbent = choice
    final = spec(incumbent)
    start_errors = _errors(document, args.out, START, CHECK_SEEDS)
    final_errors = _errors(document, args.out, final, CHECK_SEEDS)
    document["record"] = {
        "search_seeds": f"{SEARCH_SEEDS[0]}-{SEARCH_SEEDS[-1]}", "check_seeds": f"{CHECK_SEEDS[0]}-{CHECK_SEEDS[-1]}",
        "trail": trail, "final": final, "final_changes": incumbent,
        "check": {"start": stat(start_errors), "final": stat(final_errors),
                  "final_minus_start": paired_difference(final_errors, start_errors)},
    }
    atomic_write_text(args.out, json.dumps(document, indent=1, sort_keys=True))
    check = document["record"]["check"]
    print(f"final {final}\ncheck seeds {CHECK_SEEDS[0]}-{CHECK_SEEDS[-1]}: start {check['start']['mean']:.2f} % "
          f"final {check['final']['mean']:.2f} % {check['final']['ci95']}, paired {check['final_minus_start']}")
    return 0


STAGE_2 = {"feedforward_compensate_turn": True}
"""Stage 2's change on top of stage 1's final setting."""


def _stage_2(document: dict[str, Any], path: Path) -> int:
    if "record" not in document:
        raise SystemExit("stage 2 needs stage 1's record in --out: run stage 1 first")
    stage_1 = document["record"]["final_changes"]
    before, after = spec(stage_1), spec({**stage_1, **STAGE_2})
    loss_before = float(np.mean(_errors(document, path, before, SEARCH_SEEDS)))
    loss_after = float(np.mean(_errors(document, path, after, SEARCH_SEEDS)))
    final = after if loss_after < loss_before else before
    before_errors = _errors(document, path, before, CHECK_SEEDS)
    final_errors = _errors(document, path, final, CHECK_SEEDS)
    document["stage_2"] = {
        "search": {before: loss_before, after: loss_after}, "final": final,
        "check": {"stage_1": stat(before_errors), "final": stat(final_errors),
                  "final_minus_stage_1": paired_difference(final_errors, before_errors)},
    }
    atomic_write_text(path, json.dumps(document, indent=1, sort_keys=True))
    print(f"stage 2: {before} {loss_before:.2f} -> {after} {loss_after:.2f}; final {final}; check {document['stage_2']['check']}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
