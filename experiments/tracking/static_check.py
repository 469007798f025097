"""``python -m experiments.tracking.static_check``: the feed-forward's cost on static beacons.

Runs ``swarm-eval`` on ``four_nodes_10`` with the paper's controller as registered
(``potential-field``, slot-velocity feed-forward on) and with ``feedforward_gain = 0`` (the
controller before the feed-forward), on the tuning seeds 1000-1019 by default.  ``swarm-eval``
has no option for controller gains, so the second one is a programmatic loader
(:func:`experiments.policies.register_loader`, prefix ``pf-noff``); such a loader exists in this
process only, hence one worker.  Extra arguments go to ``swarm-eval`` (e.g. ``--json PATH``).

Not here: the moving-formation rows (``swarm-tracking``, :mod:`experiments.tracking`).
"""

from __future__ import annotations

import dataclasses
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from baselines.potential_field import PotentialFieldController, PotentialFieldGains

from ..evaluate import main as evaluate_main
from ..policies import register_loader

PREFIX = "pf-noff"
"""Loader prefix of the controller without feed-forward; its PATH part must name a file."""


def _without_feedforward(_path: str, env: Any) -> PotentialFieldController:
    gains = dataclasses.replace(PotentialFieldGains(), feedforward_gain=0.0)
    return PotentialFieldController(env.obs_layout, env.config, gains)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns swarm-eval's exit status."""
    register_loader(PREFIX, _without_feedforward)
    extra = list(sys.argv[1:] if argv is None else argv)
    spec = f"{PREFIX}:{Path(__file__).resolve()}"  # any existing path: the loader ignores it
    return evaluate_main(
        ["--policy", "potential-field", "--policy", spec, "--scenario", "four_nodes_10",
         "--episodes", "20", "--seed", "1000", "--workers", "1", *extra]
    )


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
