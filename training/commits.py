"""Committing a long run's records as they finish (``--commit`` of ``swarm-tune`` and of
``swarm-eval study run``): a session may end at any moment and the next one may start on another
machine, where only what is committed survives.

The side effects are ``git`` calls in the repository that holds the given paths; nothing else
that is staged goes into these commits.
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Sequence
from pathlib import Path

__all__ = ["CommitError", "check_committable", "commit_paths", "git"]


class CommitError(RuntimeError):
    """A git call that failed; the message holds the command and git's own message."""


LOCK_RETRIES = 20
"""Tries of a git call that finds the index locked by another git (a developer's, in the same
clone), LOCK_WAIT_S apart: git does not wait for the lock itself, and a search or study must not
stop over a moment's contention."""
LOCK_WAIT_S = 0.5


def git(repo: Path, *args: str) -> str:
    """``git -C repo ARGS``'s output; :class:`CommitError` with git's message when it fails
    (after :data:`LOCK_RETRIES` tries if another git holds the index lock)."""
    for _ in range(LOCK_RETRIES):
        done = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True)
        if done.returncode == 0 or "index.lock" not in done.stderr:
            break
        time.sleep(LOCK_WAIT_S)
    if done.returncode != 0:
        raise CommitError(f"git {' '.join(args)} in {repo} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stdout


def commit_paths(paths: Sequence[Path], message: str) -> bool:
    """``git add`` and ``git commit`` exactly ``paths`` (nothing else staged goes in) in the
    repository holding them; False when they hold nothing new to commit."""
    first = Path(paths[0]).resolve()
    repo = Path(git(first if first.is_dir() else first.parent, "rev-parse", "--show-toplevel").strip())
    names = [os.path.relpath(Path(p).resolve(), repo) for p in paths]
    # a path gone from the disk goes in only if git tracks it (its removal is then committed)
    names = [n for n in names if (repo / n).exists() or git(repo, "ls-files", "--", n).strip()]
    if not names:
        return False
    git(repo, "add", "-A", "--", *names)  # -A: a path removed (a carried run, finished now) is committed removed
    if not git(repo, "status", "--porcelain", "--", *names).strip():
        return False
    git(repo, "commit", "-q", "-m", message, "--", *names)
    return True


def check_committable(folder: Path, probe: str, option: str) -> None:
    """ValueError unless ``folder`` lies in a git repository that does not ignore its file
    ``probe`` (the command's ``--commit`` would fail after its first run otherwise); ``option``
    names the command's folder option in the message."""
    try:
        repo = git(folder, "rev-parse", "--show-toplevel").strip()
    except CommitError as exc:
        raise ValueError(f"--commit: {folder} is not inside a git repository ({exc})") from None
    relative = os.path.relpath((folder / probe).resolve(), repo)
    ignored = subprocess.run(["git", "-C", repo, "check-ignore", "-q", "--", relative], capture_output=True)
    if ignored.returncode == 0:
        raise ValueError(f"--commit: git ignores {folder} (git check-ignore {relative}); add a rule such as "
                         f"'!/{os.path.relpath(folder.resolve(), repo)}/' to {repo}/.gitignore, or choose "
                         f"another {option}")
