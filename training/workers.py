"""Worker processes of the SB3 adapter: one group of env copies per process, driven over a pipe.

:class:`RemoteGroup` starts a process that builds its copy group from plain data (a config dict
per config, never a pickled env) and answers commands (``reset``, ``step``, ``expert_step``,
``get_attr``, ``set_attr``, ``env_method``, ``reference_time``, ``close``) with ``("ok",
result)`` or ``("error", traceback)``.  SB3's ``SubprocVecEnv`` cannot be used: each process
here steps a whole vector env of copies, not one Gym env.
"""

from __future__ import annotations

import signal
import traceback
from collections.abc import Callable
from typing import Any

from swarm_env.processes import AnsweredPipe

__all__ = ["RemoteGroup"]


def _worker(remote, parent_remote, make_group: Callable[..., Any], group_args: tuple) -> None:  # pragma: no cover - subprocess
    parent_remote.close()
    # Ctrl-C reaches the whole process group: only the parent handles it (it saves a checkpoint,
    # then closes the workers); a worker that died of it would print a traceback and drop its pipe.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        group = make_group(*group_args)
    except Exception:
        remote.send(("error", traceback.format_exc()))
        remote.close()
        return
    remote.send(("ok", None))
    while True:
        try:
            command, data = remote.recv()
        except EOFError:
            break
        try:
            if command == "close":
                group.close()
                remote.send(("ok", None))
                break
            if command == "env_method":
                result = group.env_method(*data)
            elif command == "set_attr":
                result = group.set_attr(*data)
            else:
                method = getattr(group, command)
                result = method() if data is None else method(data)
            remote.send(("ok", result))
        except Exception:
            remote.send(("error", traceback.format_exc()))
    remote.close()


class RemoteGroup:
    """A copy group built by ``make_group(*group_args)`` in a worker process, driven through a pipe
    (``make_group`` must be a module-level callable, so that it pickles).  The pipe is an
    :class:`~swarm_env.processes.AnsweredPipe`: a Ctrl-C at any moment of a command leaves it in
    step (it once left the count of answers owed one too high, and the checkpoint after the
    Ctrl-C waited forever for an answer that never came)."""

    def __init__(self, make_group: Callable[..., Any], group_args: tuple, context: Any) -> None:
        self.remote, work_remote = context.Pipe()
        self.process = context.Process(target=_worker, args=(work_remote, self.remote, make_group, group_args), daemon=True)
        self.process.start()
        work_remote.close()
        self.closed = False
        self.pipe = AnsweredPipe(self.remote, unanswered=1)  # the worker answers once it has built its group

    def wait_ready(self) -> None:
        self.receive()

    def send(self, command: str, data: Any = None) -> None:
        """Send a command; every command is answered once (see :meth:`receive`)."""
        self.pipe.send((command, data))

    def receive(self) -> Any:
        """The answer to the oldest unanswered command."""
        status, result = self.pipe.receive()
        if status == "error":
            raise RuntimeError(f"swarm env worker failed:\n{result}")
        return result

    def call(self, command: str, data: Any = None) -> Any:
        self.send(command, data)
        return self.receive()

    def close(self) -> None:
        if self.closed:
            return
        try:
            self.call("close")
        except (BrokenPipeError, EOFError, RuntimeError):
            pass
        self.process.join(timeout=5)
        if self.process.is_alive():  # pragma: no cover
            self.process.terminate()
        self.closed = True
