"""The vector env's copies stepped in worker processes over shared memory: both cores for one batch.

:class:`ProcessVectorEnv` splits the M copies of :class:`~swarm_env.vector.SwarmVectorEnv` into W
contiguous groups (``numpy.array_split`` of the copy indices) and steps each group in its own
worker process, all W at once, while the calling process waits.  It has the public API and the
contract of :class:`~swarm_env.vector.SwarmVectorEnv` (``reset(seed=..., options={"reset_mask":
...}, copies=...)``, ``step(actions, active_nodes=None)``, both autoreset modes, the spaces,
``info_keys``, ``episode_summaries``, ``state`` and the array views), and copy m gives exactly the
numbers ``SwarmVectorEnv`` gives for copy m, bit for bit: each group is a ``SwarmVectorEnv`` of
its copies, seeded with their seeds from :func:`~swarm_env.vector.copy_seeds` ``(seed, M)``, and
a copy's numbers never depend on the other copies.  Build it with
``swarm_env.vector_env(n_envs=M, n_workers=W)``.

Each worker builds its group from plain data (``SwarmConfig.to_dict()`` and the group's size),
never from a pickled env.  Actions, observations, rewards, ``terminated``/``truncated`` and the
info arrays travel through one ``multiprocessing.shared_memory`` block allocated at start-up
(each worker reads and writes only its own copies' rows); the pipes carry only small commands
and answers.  Arguments are checked in the calling process before any worker is told anything,
so a bad action raises ``SwarmVectorEnv``'s ``ValueError`` (copies named by their global index)
and leaves every copy as it was; an error inside a worker is raised here with the worker's own
exception and message, its traceback attached as the cause.

Workers start with the ``"forkserver"`` (default) or ``"spawn"`` method (torch in the calling
process is not fork-safe) and ignore Ctrl-C: the calling process handles it and closes them.
``close()`` stops the workers and unlinks the shared memory; so do garbage collection and
interpreter exit.  Worth it only when the batch's step is long against a pipe round trip and
a core is free for each worker: see docs/benchmarks.md, "Worker processes".

Not provided (they are objects, not arrays): ``readings``, ``commands``, ``drives``,
``sensed_neighbours``; a ``ProcessVectorEnv`` cannot be pickled.
"""

from __future__ import annotations

import multiprocessing
import pickle
import signal
import traceback
import weakref
from collections.abc import Sequence
from multiprocessing import shared_memory
from typing import Any, NamedTuple

import gymnasium
import numpy as np
from gymnasium.vector import VectorEnv

from .config import SwarmConfig
from .files import interrupts_deferred
from .metrics import EpisodeSummary
from .observation import ObsLayout
from .vector import (
    ResetResult,
    SwarmVectorEnv,
    VectorStep,
    checked_actions,
    checked_active_nodes,
    copy_indices,
    require_running,
    reset_request,
)

__all__ = ["START_METHODS", "AnsweredPipe", "ProcessVectorEnv"]

START_METHODS = ("forkserver", "spawn")
"""The ``multiprocessing`` start methods allowed (``"fork"`` is not: torch is not fork-safe)."""

ARRAY_VIEWS = ("positions_m", "headings_rad", "slots_m", "slot_distance_m", "ghost_m", "node_of_robot", "active_nodes")
"""The read-only array properties of ``SwarmVectorEnv`` that the process env serves as well."""

_ALIGN_BYTES = 64
"""Each array in the shared block starts on a cache line: two workers never write one line."""


class _Field(NamedTuple):
    """Where one (M, ...) array lies in the shared block."""

    offset: int
    """Start of the array, bytes from the block's start."""
    shape: tuple[int, ...]
    """Its shape; the first axis is the copy."""
    dtype: str
    """Its numpy dtype, as a string (plain data for the workers)."""


def _field_layout(specs: dict[str, tuple[tuple[int, ...], np.dtype]]) -> tuple[dict[str, _Field], int]:
    """The place of each named array (shape, dtype) in one block, and the block's size in bytes."""
    layout, offset = {}, 0
    for name, (shape, dtype) in specs.items():
        layout[name] = _Field(offset, tuple(int(s) for s in shape), np.dtype(dtype).str)
        size = int(np.prod(shape, dtype=np.int64)) * np.dtype(dtype).itemsize
        offset += -(-max(size, 1) // _ALIGN_BYTES) * _ALIGN_BYTES
    return layout, max(offset, 1)


def _arrays_in(buffer: memoryview, layout: dict[str, _Field]) -> dict[str, np.ndarray]:
    """Numpy views of the block's arrays."""
    return {
        name: np.ndarray(field.shape, dtype=np.dtype(field.dtype), buffer=buffer, offset=field.offset)
        for name, field in layout.items()
    }


def _array_specs(probe: SwarmVectorEnv, n_envs: int) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Shape and dtype of every shared array for ``n_envs`` copies, read off a one-copy env that
    has been reset and stepped (so the dtypes are those the engine produces)."""
    n, m = probe.n_robots, n_envs
    obs, _ = probe.reset(seed=0)
    out = probe.step(np.zeros((1, n, 2)))
    info = out.info.get("final_info", out.info)
    specs: dict[str, tuple[tuple[int, ...], np.dtype]] = {
        "actions": ((m, n, 2), np.dtype(np.float64)),
        "active_nodes_given": ((m, probe.config.n_nodes), np.dtype(bool)),
        "obs": ((m, *obs.shape[1:]), obs.dtype),
        "rewards": ((m, n), out.rewards.dtype),
        "terminated": ((m,), np.dtype(bool)),
        "truncated": ((m,), np.dtype(bool)),
        "final_obs": ((m, *obs.shape[1:]), obs.dtype),
        "final_mask": ((m,), np.dtype(bool)),
        "ended": ((m,), np.dtype(bool)),
        "step_count": ((m,), np.dtype(np.int64)),
    }
    for key in probe.info_keys:
        specs[f"info:{key}"] = ((m, *info[key].shape[1:]), info[key].dtype)
        specs[f"final_info:{key}"] = specs[f"info:{key}"]
    for name in ARRAY_VIEWS:
        value = getattr(probe, name)
        specs[f"view:{name}"] = ((m, *value.shape[1:]), value.dtype)
    state = probe.state()
    specs["view:state"] = ((m, *state.shape[1:]), state.dtype)
    return specs


# -- the worker process --------------------------------------------------------------------


def _serve(connection: Any, config_data: dict, n_copies: int, first_copy: int, env_kwargs: dict, memory_name: str,
           layout: dict[str, _Field]) -> None:  # pragma: no cover - runs in the worker process
    """A worker: build the group's env, then answer commands until ``close`` or a closed pipe.

    Every command gets one answer, ``("ok", result)`` or ``("error", exception, traceback)``.
    """
    # Ctrl-C reaches the whole process group: only the calling process handles it (and then
    # closes the workers); a worker that died of it would print a traceback and drop its pipe.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    memory = env = rows = None
    try:
        memory = shared_memory.SharedMemory(name=memory_name)
        group = slice(first_copy, first_copy + n_copies)
        rows = {name: array[group] for name, array in _arrays_in(memory.buf, layout).items()}
        env = SwarmVectorEnv(SwarmConfig.from_dict(config_data), n_copies, **env_kwargs)
        connection.send(("ok", None))
        while True:
            try:
                command, data = connection.recv()
            except EOFError:  # the calling process has gone
                break
            if command == "close":
                break
            try:
                connection.send(("ok", _run(env, rows, command, data)))
            except Exception as error:
                connection.send(_error_answer(error))
    except Exception as error:
        try:
            connection.send(_error_answer(error))
        except OSError:
            pass
    finally:
        rows = None  # the views must go before the block can be closed
        if env is not None:
            env.close()
        if memory is not None:
            memory.close()
        connection.close()


def _run(env: SwarmVectorEnv, rows: dict[str, np.ndarray], command: str, data: Any) -> Any:  # pragma: no cover
    """One command on the group's env; results go into the group's rows of the shared arrays."""
    if command == "step":
        given = np.array(rows["active_nodes_given"]) if data else None
        out = env.step(np.array(rows["actions"]), given)
        rows["obs"][...] = out.observations
        rows["rewards"][...] = out.rewards
        rows["terminated"][...] = out.terminated
        rows["truncated"][...] = out.truncated
        autoreset = "final_obs" in out.info
        for key in env.info_keys:
            rows[f"info:{key}"][...] = out.info[key]
        if autoreset:
            rows["final_obs"][...] = out.info["final_obs"]
            rows["final_mask"][...] = out.info["_final_obs"]
            for key in env.info_keys:
                rows[f"final_info:{key}"][...] = out.info["final_info"][key]
        _write_status(env, rows)
        return autoreset
    if command == "reset":
        seeds, copies = data
        obs, info = env.reset(seed=seeds, copies=copies)
        rows["obs"][...] = obs
        for key in env.info_keys:
            rows[f"info:{key}"][...] = info[key]
        _write_status(env, rows)
        return None
    if command == "summaries":
        return env.episode_summaries(data)
    if command == "view":
        rows[f"view:{data}"][...] = env.state() if data == "state" else getattr(env, data)
        return None
    raise ValueError(f"unknown worker command {command!r}")


def _write_status(env: SwarmVectorEnv, rows: dict[str, np.ndarray]) -> None:  # pragma: no cover
    rows["ended"][...] = env.ended
    rows["step_count"][...] = env.step_count


def _error_answer(error: Exception) -> tuple[str, Any, str]:
    """The answer for an error: the exception itself if it pickles, else its text."""
    text = traceback.format_exc()
    try:
        pickle.loads(pickle.dumps(error))
        portable: Any = error
    except Exception:
        portable = RuntimeError(f"{type(error).__name__}: {error}")
    return "error", portable, text


class WorkerTraceback(Exception):
    """The traceback of an error raised in a worker process (the cause of the error raised here)."""

    def __str__(self) -> str:
        return f"in the worker process:\n{self.args[0]}"


class AnsweredPipe:
    """The parent's end of a worker's pipe, on which every command is answered once, safe to stop.

    A message goes whole or not at all: a Ctrl-C raised inside a pipe write or read would leave
    half a message in the pipe (the next read finds a bad length where a header should be), and one
    raised between a read and the count of answers owed leaves the next :meth:`drain` waiting for
    an answer that never comes. So a write or read and its count are one step, with Ctrl-C
    delivered right after it; the answers an interrupted caller left are stale, and are dropped
    before the next command goes. (:class:`ProcessVectorEnv`'s workers and the SB3 adapter's
    ``training.workers.RemoteGroup`` both talk through it.)
    """

    def __init__(self, connection: Any, unanswered: int = 0) -> None:
        self.connection = connection
        """A ``multiprocessing`` connection to the worker."""
        self.unanswered = unanswered
        """Commands sent and not yet answered (more than one only when a Ctrl-C stopped the caller
        between a send and its receive)."""

    def send(self, message: Any) -> None:
        """Drop the stale answers, then send ``message`` (a command the worker answers once)."""
        self.drain()
        with interrupts_deferred():
            self.connection.send(message)
            self.unanswered += 1

    def receive(self) -> Any:
        """The answer to the oldest unanswered command (waits for it)."""
        with interrupts_deferred():
            answer = self.connection.recv()
            self.unanswered -= 1
        return answer

    def drain(self) -> None:
        """Wait for the answers an interrupted caller left (they are stale) and drop them: until
        they are in, the worker may still be running those commands."""
        while self.unanswered > 0:
            self.receive()


class _Worker:
    """One worker process, its pipe and its copies."""

    def __init__(self, context: Any, index: int, copies: range, args: tuple) -> None:
        self.index = index
        self.copies = copies
        """The global indices of its copies (contiguous)."""
        self.connection, worker_end = context.Pipe()
        self.process = context.Process(target=_serve, args=(worker_end, *args), daemon=True,
                                       name=f"swarm-env-worker-{index}")
        self.process.start()
        worker_end.close()
        self.pipe = AnsweredPipe(self.connection, unanswered=1)  # it answers once it has built its env

    def send(self, command: str, data: Any = None) -> None:
        try:
            self.pipe.send((command, data))
        except (EOFError, OSError):
            raise self.died() from None

    def receive(self) -> tuple:
        try:
            return self.pipe.receive()
        except (EOFError, OSError):
            raise self.died() from None

    def drain(self) -> None:
        """Wait for the answers an interrupted caller left and drop them: until they are in, the
        worker may still be writing its rows."""
        try:
            self.pipe.drain()
        except (EOFError, OSError):
            raise self.died() from None

    def died(self) -> RuntimeError:
        self.process.join(timeout=1)
        return RuntimeError(
            f"worker process {self.index} (pid {self.process.pid}) of the ProcessVectorEnv has exited (exit code "
            f"{self.process.exitcode}); close this env and build a new one"
        )


def _shut_down(workers: list[_Worker], memory: shared_memory.SharedMemory) -> None:
    """Stop the workers and free the shared block (the env's finalizer: it holds no env)."""
    for worker in workers:
        try:
            worker.connection.send(("close", None))
        except OSError:
            pass
    for worker in workers:
        worker.process.join(timeout=5)
        if worker.process.is_alive():
            worker.process.terminate()
            worker.process.join(timeout=5)
        worker.connection.close()
    try:
        memory.close()
    except BufferError:  # views of it are still alive (interpreter exit): the mapping goes with them
        pass
    try:
        memory.unlink()
    except FileNotFoundError:
        pass


class ProcessVectorEnv(VectorEnv):
    """``SwarmVectorEnv``'s M copies stepped in W worker processes (see the module docstring).

    ``config``: the swarm's configuration; ``n_envs``: M copies; ``n_workers``: W processes
    (1 <= W <= M), each stepping a contiguous group of about M / W copies; ``start_method``: one
    of :data:`START_METHODS`; ``env_kwargs``: passed to each group's ``SwarmVectorEnv``
    (``autoreset_mode``, ...).
    """

    def __init__(self, config: SwarmConfig | None = None, n_envs: int = 1, n_workers: int = 2, *,
                 start_method: str = "forkserver", **env_kwargs: Any) -> None:
        # A one-copy env checks the arguments here, with SwarmVectorEnv's errors, and gives the
        # spaces, layout and dtypes.
        probe = SwarmVectorEnv(config, 1, **env_kwargs)
        if isinstance(n_envs, bool) or not isinstance(n_envs, (int, np.integer)) or n_envs < 1:
            raise ValueError(f"n_envs = {n_envs!r} is invalid: must be an integer >= 1")
        if isinstance(n_workers, bool) or not isinstance(n_workers, (int, np.integer)) or not 1 <= n_workers <= n_envs:
            raise ValueError(f"n_workers = {n_workers!r} is invalid: must be an integer in [1, n_envs = {n_envs}]")
        if start_method not in START_METHODS:
            raise ValueError(f"start_method = {start_method!r} is invalid; allowed: {', '.join(START_METHODS)}")
        config = probe.config
        if config.control.message_dim:  # the shared action buffer below is (M, N, 2) floats
            raise ValueError(f"ProcessVectorEnv takes (M, N, 2) actions only: message_dim = {config.control.message_dim} "
                             "needs the in-process SwarmVectorEnv (vector_env(n_workers=1))")
        config_data = config.to_dict()
        if SwarmConfig.from_dict(config_data) != config:  # pragma: no cover - a guard on to_dict
            raise ValueError("config does not survive to_dict/from_dict, so the workers would run another config")
        self.config: SwarmConfig = config
        self.n_envs = self.num_envs = int(n_envs)
        """M, the number of copies (``num_envs``: Gymnasium's name)."""
        self.n_workers = int(n_workers)
        """W, the number of worker processes."""
        self.n_robots: int = probe.n_robots
        self.obs_layout: ObsLayout = probe.obs_layout
        self.autoreset_mode: str = probe.autoreset_mode
        """``"disabled"`` or ``"same_step"`` (see :mod:`swarm_env.vector`)."""
        self.metadata = dict(probe.metadata)
        self.info_keys: tuple[str, ...] = probe.info_keys
        """The keys of every step's and reset's ``info``, in order."""
        self.state_size: int = probe.state_size
        self.robot_observation_space = probe.robot_observation_space
        self.robot_action_space = probe.robot_action_space
        self.single_observation_space = probe.single_observation_space
        self.single_action_space = probe.single_action_space
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.n_envs)
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.n_envs)
        layout, size = _field_layout(_array_specs(probe, self.n_envs))
        probe.close()

        self._started = False
        """Every copy has been reset (the first reset must start them all)."""
        self._workers: list[_Worker] = []
        memory = shared_memory.SharedMemory(create=True, size=size)
        self._memory_name = memory.name
        self._arrays = _arrays_in(memory.buf, layout)
        self._finalizer = weakref.finalize(self, _shut_down, self._workers, memory)
        context = multiprocessing.get_context(start_method)
        groups = np.array_split(np.arange(self.n_envs), self.n_workers)
        try:
            with interrupts_deferred():  # a Ctrl-C while a worker starts waits until it has started
                for index, copies in enumerate(groups):
                    first = int(copies[0])
                    args = (config_data, len(copies), first, env_kwargs, memory.name, layout)
                    self._workers.append(_Worker(context, index, range(first, first + len(copies)), args))
            self._collect(self._workers)
        except BaseException:
            self.close_extras()
            raise
        self.closed = False

    # -- API -------------------------------------------------------------------------------

    def reset(
        self,
        seed: int | Sequence[int | None] | None = None,
        options: dict[str, Any] | None = None,
        *,
        copies: Sequence[int] | np.ndarray | None = None,
    ) -> ResetResult:
        """Start new episodes for ``copies`` (default: all), as ``SwarmVectorEnv.reset`` does."""
        self._require_open()
        targets, seeds = reset_request(seed, options, copies, self.n_envs, started=self._started)
        seed_of = dict(zip(targets, seeds))
        calls = []
        for worker in self._workers:
            mine = [copy for copy in targets if copy in worker.copies]
            if mine:
                local = [copy - worker.copies.start for copy in mine]
                calls.append((worker, "reset", ([seed_of[copy] for copy in mine], local)))
        self._call(calls)
        self._started = True
        return ResetResult(self._arrays["obs"].copy(), self._info("info:"))

    def step(self, actions: np.ndarray, active_nodes: np.ndarray | None = None) -> VectorStep:
        """Advance every copy by one control period, as ``SwarmVectorEnv.step`` does."""
        self._require_started()
        self._drain()  # no worker may still be writing (after a Ctrl-C) the arrays read and filled here
        require_running(self._arrays["ended"])
        action_array = checked_actions(actions, self.n_envs, self.n_robots)
        given = None if active_nodes is None else checked_active_nodes(active_nodes, self.n_envs, self.config.n_nodes)
        self._arrays["actions"][...] = action_array.reshape(self._arrays["actions"].shape)
        if given is not None:
            self._arrays["active_nodes_given"][...] = given
        autoresets = self._call([(worker, "step", given is not None) for worker in self._workers])
        arrays = self._arrays
        obs, info = arrays["obs"].copy(), self._info("info:")
        if any(autoresets):  # the same_step autoreset of SwarmVectorEnv, assembled from the groups
            final_obs = np.zeros_like(obs)
            final_info = {key: value.copy() for key, value in info.items()}  # groups that did not reset
            ended = np.zeros(self.n_envs, dtype=bool)
            for worker, autoreset in zip(self._workers, autoresets):
                if autoreset:
                    rows = slice(worker.copies.start, worker.copies.stop)
                    final_obs[rows] = arrays["final_obs"][rows]
                    ended[rows] = arrays["final_mask"][rows]
                    for key in self.info_keys:
                        final_info[key][rows] = arrays[f"final_info:{key}"][rows]
            info.update(final_obs=final_obs, _final_obs=ended, final_info=final_info, _final_info=ended.copy())
        return VectorStep(obs, arrays["rewards"].copy(), arrays["terminated"].copy(), arrays["truncated"].copy(), info)

    def episode_summaries(self, copies: Sequence[int] | None = None) -> list[EpisodeSummary]:
        """The team metrics of each copy's episode so far (default: every copy), as
        ``SwarmVectorEnv.episode_summaries`` gives them."""
        self._require_started()
        targets = range(self.n_envs) if copies is None else copy_indices(copies, self.n_envs)
        calls, asked = [], []
        for worker in self._workers:
            mine = [copy for copy in targets if copy in worker.copies]
            if mine:
                calls.append((worker, "summaries", [copy - worker.copies.start for copy in mine]))
                asked.append(mine)
        summary_of = {}
        for mine, summaries in zip(asked, self._call(calls)):
            summary_of.update(zip(mine, summaries))
        return [summary_of[copy] for copy in targets]

    def state(self) -> np.ndarray:
        """(M, state_size) float32: true positions, heading cos/sin and ghost positions per copy."""
        return self._view("state")

    def close_extras(self, **kwargs: Any) -> None:
        """Stop the workers and unlink the shared memory (Gymnasium's ``close`` calls this)."""
        self._arrays = {}  # the views must go before the block can be closed
        finalizer = getattr(self, "_finalizer", None)
        if finalizer is not None:
            finalizer()

    def __getstate__(self) -> dict:
        raise TypeError("a ProcessVectorEnv cannot be pickled: its copies live in worker processes")

    # -- read-only views -------------------------------------------------------------------

    @property
    def observations(self) -> np.ndarray:
        """(M, N, obs_size) float32 latest observations."""
        self._require_started()
        self._drain()
        return self._arrays["obs"].copy()

    @property
    def ended(self) -> np.ndarray:
        """(M,) bool: copies whose episode has ended (reset them before the next step)."""
        self._require_open()
        self._drain()
        return self._arrays["ended"].copy()

    @property
    def step_count(self) -> np.ndarray:
        """(M,) env steps since each copy's reset."""
        self._require_open()
        self._drain()
        return self._arrays["step_count"].copy()

    @property
    def time_s(self) -> np.ndarray:
        """(M,) simulated time since each copy's reset, s."""
        return self.step_count * self.config.physics.dt_s

    @property
    def positions_m(self) -> np.ndarray:
        """(M, N, 2) true robot positions, m."""
        return self._view("positions_m")

    @property
    def headings_rad(self) -> np.ndarray:
        """(M, N) true headings wrapped to (-pi, pi], rad."""
        return self._view("headings_rad")

    @property
    def slots_m(self) -> np.ndarray:
        """(M, N, 2) each robot's current target slot, m."""
        return self._view("slots_m")

    @property
    def slot_distance_m(self) -> np.ndarray:
        """(M, N) each robot's distance to its slot, m."""
        return self._view("slot_distance_m")

    @property
    def ghost_m(self) -> np.ndarray:
        """(M, n_nodes, 2) current ghost node / beacon positions, m."""
        return self._view("ghost_m")

    @property
    def node_of_robot(self) -> np.ndarray:
        """(M, N) node index of each robot."""
        return self._view("node_of_robot")

    @property
    def active_nodes(self) -> np.ndarray:
        """(M, n_nodes) bool: the nodes active at each copy's current time."""
        return self._view("active_nodes")

    @property
    def worker_pids(self) -> tuple[int, ...]:
        """The process id of each worker."""
        return tuple(worker.process.pid for worker in self._workers)

    # -- internals -------------------------------------------------------------------------

    def _view(self, name: str) -> np.ndarray:
        """A fresh copy of an array property of every group's env."""
        self._require_started()
        self._call([(worker, "view", name) for worker in self._workers])
        return self._arrays[f"view:{name}"].copy()

    def _info(self, prefix: str) -> dict[str, np.ndarray]:
        return {key: self._arrays[prefix + key].copy() for key in self.info_keys}

    def _call(self, calls: list[tuple[_Worker, str, Any]]) -> list[Any]:
        """Send each worker its command (all or none: a Ctrl-C waits until all are sent), then
        collect the answers in order; a worker's error is raised once every answer is in."""
        self._drain()
        with interrupts_deferred():
            for worker, command, data in calls:
                worker.send(command, data)
        return self._collect([worker for worker, _, _ in calls])

    def _collect(self, workers: list[_Worker]) -> list[Any]:
        answers, failure = [], None
        for worker in workers:
            try:
                answer = worker.receive()
            except RuntimeError as died:
                failure = failure or (died, None)
                continue
            if answer[0] == "error":
                failure = failure or (answer[1], WorkerTraceback(answer[2]))
                answers.append(None)
            else:
                answers.append(answer[1])
        if failure is not None:
            error, cause = failure
            raise error from cause
        return answers

    def _drain(self) -> None:
        """Wait until no worker is still running a command an interrupted caller sent (then its
        rows of the shared arrays hold its env's state)."""
        for worker in self._workers:
            worker.drain()

    def _require_open(self) -> None:
        if self.closed:
            raise RuntimeError("this ProcessVectorEnv is closed: build a new one")

    def _require_started(self) -> None:
        self._require_open()
        if not self._started:
            raise RuntimeError("call reset() first")
