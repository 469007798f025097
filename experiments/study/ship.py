"""``swarm-eval study ship``: the report's shipped run folder, copied whole (without BenchMARL's
own experiment folder) and only while its model files are those the report was made with."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from swarm_env.files import atomic_directory

from .report import run_hashes
from .train import run_state

__all__ = ["SHIP_LEFT_OUT", "ship_run"]

SHIP_LEFT_OUT = ("benchmarl",)
"""What ``ship`` leaves out of a run folder: BenchMARL's experiment folder (its own checkpoint;
the policy loads from ``best_policy.pt``/``policy.pt``)."""


def ship_run(rep: dict[str, Any], to: Path, overwrite: bool) -> Path:
    """Copy the report's shipped run (``shipped_run``) to ``to``, atomically (see the module
    docstring); a ValueError says why not: the run is not complete, its model files' hashes
    differ from the report's ``shipped_model_files``, or ``to`` is not empty without ``overwrite``."""
    source = Path(rep["shipped_run"])
    hashes = rep.get("shipped_model_files")
    if run_state(source) != "complete":
        raise ValueError(f"{source}: not a complete run folder")
    if hashes is not None and run_hashes(source) != hashes:
        raise ValueError(f"{source}: its model files changed since the report (status.yml hashes differ)")
    if to.exists() and any(to.iterdir()) and not overwrite:
        raise ValueError(f"{to} is not empty; give --overwrite to replace it")
    with atomic_directory(to) as temporary:
        shutil.copytree(source, temporary, ignore=shutil.ignore_patterns(*SHIP_LEFT_OUT), dirs_exist_ok=True)
    return to

