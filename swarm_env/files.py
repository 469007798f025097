"""Atomic file writes: a temporary file in the target's folder, then one rename.

A reader (or a later run) sees either the old file or the complete new one, never a half-written
file, and an interrupt (Ctrl-C, a crash) leaves no temporary file behind.  Every record, model,
figure, animation and report the package writes goes through here: ``swarm_env`` (soak,
animations), ``training`` (run folders) and ``experiments`` (JSON, CSV, figures).  Beside them,
the two ways Ctrl-C is held back: dropped while files are renamed (:func:`interrupts_held`), and
delivered late while worker processes start (:func:`interrupts_deferred`).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

__all__ = ["AtomicGroup", "atomic_directory", "atomic_path", "atomic_write_bytes", "atomic_write_text", "interrupts_deferred",
           "interrupts_held", "remove_temporaries_of", "write_failure"]


def remove_temporaries_of(path: str | os.PathLike) -> list[Path]:
    """Remove the temporaries of ``path`` (``.NAME.<random>.tmp...`` beside it, as :func:`atomic_path`
    and :class:`AtomicGroup` make them) that a SIGKILL left behind: no handler runs on SIGKILL, so a
    rerun that writes ``path`` again clears them.  Returns the removed paths."""
    target = Path(path)
    if not target.parent.is_dir():
        return []
    removed = [p for p in target.parent.glob(f".{glob_escape(target.name)}.*.tmp*") if p.is_file()]
    for stale in removed:
        stale.unlink(missing_ok=True)
    return removed


def glob_escape(name: str) -> str:
    """``name`` with the glob wildcards quoted."""
    import glob

    return glob.escape(name)


def write_failure(exc: OSError) -> str | None:
    """One line for an error of writing an output (disk full, read-only file system, no
    permission), naming the folder; None for any other error (a bug: let it show its traceback).
    The atomic writes above leave every earlier output as it was, and no temporary file."""
    import errno

    reasons = {errno.ENOSPC: "no space left on the device", errno.EDQUOT: "the disk quota is exceeded",
               errno.EROFS: "the file system is read-only", errno.EACCES: "permission denied",
               errno.EPERM: "operation not permitted"}
    if exc.errno not in reasons:
        return None
    where = Path(exc.filename).parent if exc.filename else Path.cwd()
    return f"cannot write into {where}: {reasons[exc.errno]}; outputs written before are left as they were"


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """A temporary path beside ``path`` (same suffix, so that writers that go by the suffix,
    such as imageio, still work) that replaces ``path`` when the block ends without an error.

    On any exception, ``KeyboardInterrupt`` included, the temporary file is removed and
    ``path`` is left as it was.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=f".tmp{target.suffix}")
    os.close(handle)
    temporary = Path(name)
    os.chmod(temporary, 0o666 & ~_umask())  # mkstemp makes it private; a written file is not
    try:
        yield temporary
        os.replace(temporary, target)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


@contextlib.contextmanager
def atomic_directory(path: str | os.PathLike) -> Iterator[Path]:
    """A temporary folder beside ``path`` that replaces ``path`` (a folder, or absent) when the
    block ends without an error: for libraries that save a checkpoint as a folder of files
    (RLlib).  On any exception the temporary folder is removed and ``path`` is left as it was.
    Replacing an existing folder takes two renames (the old one is moved aside first)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    temporary = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"))
    os.chmod(temporary, 0o777 & ~_umask())  # mkdtemp makes it private; a saved folder is not
    try:
        yield temporary
        with interrupts_held():
            old = None
            if target.exists():
                old = target.with_name(f"{temporary.name}.old")
                os.replace(target, old)
            os.replace(temporary, target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(temporary, ignore_errors=True)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_path(path) as temporary:
        temporary.write_bytes(data)


def atomic_write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as temporary:
        temporary.write_text(text, encoding=encoding)


class AtomicGroup:
    """Several files written as one set: :meth:`stage` gives a temporary path per target; when
    the ``with`` block ends without an error, every target is replaced (Ctrl-C held back during
    the renames), otherwise every temporary is removed and no target changes.  For a set of
    figures that must not be left half-written."""

    def __init__(self) -> None:
        self._staged: list[tuple[Path, Path]] = []

    def stage(self, path: str | os.PathLike) -> Path:
        """A temporary path that will replace ``path`` when the group commits."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        handle, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=f".tmp{target.suffix}")
        os.close(handle)
        temporary = Path(name)
        os.chmod(temporary, 0o666 & ~_umask())
        self._staged.append((temporary, target))
        return temporary

    def __enter__(self) -> AtomicGroup:
        return self

    def __exit__(self, kind: Any, value: Any, traceback: Any) -> None:
        if kind is not None:
            for temporary, _ in self._staged:
                temporary.unlink(missing_ok=True)
            return
        with interrupts_held():
            for temporary, target in self._staged:
                os.replace(temporary, target)


@contextlib.contextmanager
def interrupts_held() -> Iterator[None]:
    """Hold Ctrl-C back (main thread only) while a few files are written or renamed."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C back (main thread only) while worker processes start, and deliver it after.

    - SIGINT is blocked in this thread: a child started here inherits the blocked mask, so a
      Ctrl-C to the process group while the child is still starting (before it ignores SIGINT)
      stays pending there until it is ignored, instead of killing the child with a traceback.
    - This process's own Ctrl-C is recorded, not raised, until the block ends. The mask alone does
      not stop it: the kernel hands a process's SIGINT to any thread that does not block it (a
      progress bar's monitor, torch's and BLAS's threads), and Python then raises
      KeyboardInterrupt in the main thread anyway. Raised inside ``Process.start`` between the
      spawn and the write of the child's start-up data, it left the child to die on an empty pipe
      (``EOFError: Ran out of input``) after the CLI's last line.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    interrupted = []
    previous_handler = signal.signal(signal.SIGINT, lambda signum, frame: interrupted.append(signum))
    previous_mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous_mask)  # a pending Ctrl-C is recorded here
        signal.signal(signal.SIGINT, previous_handler)
    if interrupted and callable(previous_handler):
        previous_handler(signal.SIGINT, None)  # Python's default handler raises KeyboardInterrupt
    elif interrupted and previous_handler == signal.SIG_DFL:
        raise KeyboardInterrupt
