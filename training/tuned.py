"""A finished ``swarm-tune`` search's ``best.yml``, as ``swarm-train --tuned-from`` reads it
(apart from :mod:`training.tuning`, which runs ``swarm-train``'s main and needs Optuna)."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

from .run_folder import read_yaml

__all__ = ["BEST_FILE", "best_hp_overrides", "read_best", "sha256_file"]

BEST_FILE = "best.yml"
"""A search folder's record of the chosen values (:func:`training.tuning.best_record`)."""


def sha256_file(path: str | Path) -> str:
    """The sha256 of a file's bytes, hex."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def read_best(folder: str | Path) -> tuple[dict[str, Any], str]:
    """A search folder's ``best.yml`` and its sha256; ValueError naming the folder if missing."""
    path = Path(folder) / BEST_FILE
    if not path.is_file():
        raise ValueError(f"--tuned-from {folder}: no {BEST_FILE} there (a finished swarm-tune --out folder has one)")
    return read_yaml(path), sha256_file(path)


def best_hp_overrides(best: dict[str, Any]) -> list[tuple[str, Any]]:
    """``best.yml``'s chosen values as ``--hp`` overrides."""
    return list((best.get("hyperparams") or {}).items())
