"""What the experiment CLIs share around their outputs: checks before running, JSON, provenance.

An experiment checks every output path and run argument before its first episode
(:func:`check_writable_file`, :func:`check_writable_dir`, :func:`check_run_args`), so that a
typo costs seconds, not the run; clears the outputs it will write (:func:`clear_outputs`), so
that an interrupted run leaves no older result that looks current; writes each output atomically
(:func:`write_output`, :func:`publish`; figures as one set, :class:`swarm_env.files.AtomicGroup`); writes strict
JSON (:func:`to_json_text`: nan and inf become null); records which code produced the numbers
(:func:`provenance`, :func:`sources_changed_since`, :func:`with_provenance`); and ends on Ctrl-C with one line and exit
status 130 (:func:`interruptible`).

Not here: the numbers themselves (:mod:`experiments.stats`) or any CLI's own layout.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import importlib.util
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env.files import atomic_write_text

__all__ = [
    "add_report_arguments",
    "check_report_arguments",
    "check_run_args",
    "clear_outputs",
    "remove_stale_temporaries",
    "interruptible",
    "write_output",
    "check_writable_dir",
    "check_writable_file",
    "provenance",
    "publish",
    "sources_changed_since",
    "to_json_text",
    "with_provenance",
]

SOURCE_PACKAGES = ("swarm_env", "baselines", "training", "experiments")
"""The packages whose source files :func:`provenance` hashes."""


# ----------------------------------------------------------------------------------------------
# Running a CLI: Ctrl-C, outputs
# ----------------------------------------------------------------------------------------------


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill``, a batch scheduler), raised as an exception so that the worker processes
    are stopped on the way out as on Ctrl-C: the default action would leave them orphaned."""


def _raise_terminated(signum: int, frame: Any) -> None:
    raise Terminated()


def interruptible(prog: str) -> Callable[[Callable[..., int]], Callable[..., int]]:
    """Decorate a CLI's ``main``: Ctrl-C prints one line and returns 130, SIGTERM one line and
    143 (no traceback; worker processes are stopped; the outputs were cleared at the start and
    are written atomically, so none is left half-done)."""

    def decorate(main: Callable[..., int]) -> Callable[..., int]:
        @functools.wraps(main)
        def wrapped(*args: Any, **kwargs: Any) -> int:
            in_main_thread = threading.current_thread() is threading.main_thread()
            previous = signal.signal(signal.SIGTERM, _raise_terminated) if in_main_thread else None
            try:
                return main(*args, **kwargs)
            except Terminated:
                print(f"{prog}: terminated; outputs not written", file=sys.stderr, flush=True)
                return 143
            except KeyboardInterrupt:
                print(f"{prog}: interrupted; outputs not written", file=sys.stderr, flush=True)
                return 130
            finally:
                if in_main_thread:
                    signal.signal(signal.SIGTERM, previous)

        return wrapped

    return decorate


def clear_outputs(*paths: str | Path | None) -> None:
    """Remove the files a run is about to write (None entries are skipped), and the temporaries
    of their atomic writes that a SIGKILLed earlier run left beside them: after an interrupted or
    failed run no older output remains that could be taken for this run's."""
    from swarm_env.files import remove_temporaries_of

    for path in paths:
        if path is not None:
            remove_temporaries_of(path)
            if Path(path).is_file():
                Path(path).unlink()


def remove_stale_temporaries(*directories: str | Path | None) -> list[Path]:
    """Remove the temporaries of atomic writes (``.NAME.<random>.tmp<suffix>`` files, see
    :func:`swarm_env.files.atomic_path`) that a SIGKILLed earlier run left in output or cache
    folders it is about to write again (None entries and absent folders are skipped); the
    finished files there are kept.  Returns what was removed.  One run per folder at a time: a
    second run's temporaries in progress would be removed too."""
    removed = []
    for directory in directories:
        if directory is not None and Path(directory).is_dir():
            for stale in Path(directory).glob(".*.tmp*"):
                if stale.is_file():
                    stale.unlink(missing_ok=True)
                    removed.append(stale)
    return removed


def write_output(path: str | Path, text: str) -> None:
    """Write an output file atomically."""
    atomic_write_text(path, text)


# ----------------------------------------------------------------------------------------------
# Checks before anything runs
# ----------------------------------------------------------------------------------------------


def check_run_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """The checks the experiment CLIs share: ``--episodes``, ``--workers``, ``--seed``."""
    if args.episodes < 1:
        parser.error(f"--episodes {args.episodes}: must be >= 1")
    if args.workers < 1:
        parser.error(f"--workers {args.workers}: must be >= 1")
    if args.seed < 0:
        parser.error(f"--seed {args.seed}: must be >= 0")


def add_report_arguments(parser: argparse.ArgumentParser, *, figures: str, cache: str) -> None:
    """The options of the grid CLIs that write a report (``swarm-eval mechanisms``, ``frontier``,
    ``study report``): ``--json``, ``--markdown``, ``--figures DIR`` (``figures``: what goes
    there), ``--workers``, ``--cache DIR`` (``cache``: what one cache file holds) and
    ``--no-progress``; :func:`check_report_arguments` checks them."""
    parser.add_argument("--json", type=Path, help="write the report as JSON")
    parser.add_argument("--markdown", type=Path, help="write the tables as markdown")
    parser.add_argument("--figures", type=Path, metavar="DIR", help=f"write {figures} into this directory")
    parser.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--cache", type=Path, metavar="DIR",
                        help=f"keep {cache} here as it finishes; a rerun resumes from them (keyed by config, policy and "
                        "seeds, not by the code: clear it after changing the engine or the controller)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def check_report_arguments(args: argparse.Namespace) -> None:
    """``ValueError`` naming the option, before anything runs, for the options of
    :func:`add_report_arguments`: ``--workers`` below 1, a JSON or markdown file or a figure or
    cache folder that cannot be written."""
    if args.workers < 1:
        raise ValueError(f"--workers {args.workers}: must be >= 1")
    if args.json:
        check_writable_file(args.json, (".json",))
    if args.markdown:
        check_writable_file(args.markdown, (".md",))
    for directory in (args.figures, args.cache):
        if directory:
            check_writable_dir(directory)


def check_writable_file(path: str | Path, suffixes: Sequence[str] = ()) -> Path:
    """Raise ``ValueError`` unless ``path`` can be written (parents are created)."""
    p = Path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        raise ValueError(f"{str(p)!r}: the file name must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise ValueError(f"{str(p)!r} is a directory, not a file")
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.exists():
            if not os.access(p, os.W_OK):
                raise PermissionError(f"no write permission for {str(p)!r}")
        else:
            with tempfile.NamedTemporaryFile(dir=p.parent, prefix=".swarm-eval-", delete=True):
                pass
    except OSError as exc:
        raise ValueError(f"cannot write {str(p)!r}: {exc}") from exc
    return p


def check_writable_dir(path: str | Path) -> Path:
    """Raise ``ValueError`` unless ``path`` is (or can be made) a writable directory."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=p, prefix=".swarm-eval-", delete=True):
            pass
    except OSError as exc:
        raise ValueError(f"cannot write into directory {str(p)!r}: {exc}") from exc
    return p


# ----------------------------------------------------------------------------------------------
# JSON
# ----------------------------------------------------------------------------------------------


def to_json_text(data: Any) -> str:
    """Strict JSON (nan / inf turned into null)."""
    return json.dumps(_clean(data), indent=2, allow_nan=False) + "\n"


def _clean(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return _clean(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        return _clean(value.item())
    return value


# ----------------------------------------------------------------------------------------------
# Provenance
# ----------------------------------------------------------------------------------------------


def provenance() -> dict[str, Any]:
    """Which code produced a result: git commit (if any), the versions of the libraries the
    numbers depend on, and sha256 prefixes of every source file of :data:`SOURCE_PACKAGES`
    (subpackages included, keyed by their path from the package).

    The file hashes identify the code even when it is not committed yet; compare them to see
    whether a controller changed after a run.
    """
    files: dict[str, str] = {}
    for package in SOURCE_PACKAGES:
        root = Path(importlib.util.find_spec(package).origin).parent  # located, not imported
        for path in sorted(root.rglob("*.py")):
            files[f"{package}/{path.relative_to(root).as_posix()}"] = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    commit = None
    try:
        repo = Path(__file__).resolve().parents[1]
        out = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
        commit = out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        pass
    from training.run_folder import software_versions

    return {"git_commit": commit, "python": sys.version.split()[0], "software": software_versions(),
            "source_sha256_16": files}


def with_provenance(run: Callable[[], dict[str, Any]]) -> dict[str, Any]:
    """``run()``'s report with ``provenance`` taken when it starts (the code that computes the
    numbers, not whatever is checked out at the end) and ``sources_changed_during_run``."""
    started = provenance()
    report = run()
    report["provenance"] = started
    report["sources_changed_during_run"] = sources_changed_since(started)
    return report


def publish(markdown: str, report: dict[str, Any], json_path: str | Path | None, markdown_path: str | Path | None,
            figures: Callable[[], Any] | None = None) -> None:
    """Write a report's JSON and markdown (each atomically, when asked for) and its figures
    (``figures()``, when given); print the markdown when neither file is asked for."""
    if json_path:
        write_output(json_path, to_json_text(report))
    if markdown_path:
        write_output(markdown_path, markdown)
    if figures is not None:
        figures()
    if not (json_path or markdown_path):
        print(markdown)


def sources_changed_since(started: dict[str, Any]) -> list[str]:
    """Source files whose hash differs now from the :func:`provenance` taken at ``started``
    (edited during a long run: the results may mix two versions of the code)."""
    before, now = started["source_sha256_16"], provenance()["source_sha256_16"]
    return sorted(f for f in {*before, *now} if before.get(f) != now.get(f))
