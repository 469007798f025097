"""The job runner: episodes split into jobs, run serially or in worker processes.

:class:`Job` names episodes of one policy on one config from consecutive seeds;
:func:`split_jobs` cuts a seed range into one job per worker; :func:`run_jobs` runs any
picklable jobs through a module-level ``worker`` function and returns the results in job order.
The executor is chosen in one place: a ``spawn`` process pool (:func:`_executor`), or Ray tasks
(:func:`use_ray`, the CLIs' ``--ray-address``: ``local`` starts a Ray instance on loopback,
``auto`` or ``HOST:PORT`` joins a cluster, whose nodes need this package installed).  Every
episode is a pure function of its config, policy and seed, so the results never depend on the
number of workers or on where they run: Ray gives the process pool's numbers (tested).

Not here: what an episode is (:mod:`swarm_env.episodes`) or how a policy spec becomes a controller
(:mod:`experiments.policies`).
"""

from __future__ import annotations

import dataclasses
import enum
import hashlib
import json
import signal
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from swarm_env import SwarmConfig
from swarm_env.files import atomic_write_text, interrupts_deferred
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import SCORED_METRICS

from .policies import run_episodes

__all__ = ["EPISODE_METRICS", "RAY_TASK_RETRIES", "CachedJob", "Job", "cache_entry_problem", "cache_name", "cached_numbers",
           "config_key_fields", "KEY_IGNORED_SECTIONS",
           "episode_numbers", "numbers_sha256", "read_cache_entry", "run_job", "run_jobs", "split_jobs", "use_ray",
           "write_cache_entry"]

_ray_address: str | None = None
"""Where :func:`run_jobs` sends its jobs by default (:func:`use_ray`); None: the process pool."""
RAY_TASK_RETRIES = 3
"""How often Ray runs a task again whose worker process or node died (Ray's ``max_retries``): a
lost node costs its jobs in progress a rerun elsewhere, not the sweep.  A job's own exception is
not retried (``retry_exceptions=False``): it is deterministic and would fail again."""


def use_ray(address: str | None) -> None:
    """Run the jobs of later :func:`run_jobs` calls in this process as Ray tasks (one CPU each):
    ``"local"`` starts a Ray instance on loopback at the first call (it ends with the process),
    ``"auto"`` / ``"HOST:PORT"`` join a cluster; ``None`` goes back to the process pool."""
    global _ray_address
    if address is not None and (not isinstance(address, str) or not address.strip()):
        raise ValueError(f"--ray-address {address!r}: use 'local', 'auto' or HOST:PORT")
    _ray_address = address


@dataclass(frozen=True)
class Job:
    """Episodes to run, from seeds ``seed``, ``seed + 1``, ... (picklable: it crosses into worker
    processes).  A policy whose rows are independent runs them together in one vector env."""

    config: SwarmConfig
    policy: str
    seed: int
    max_steps: int | None = None
    episodes: int = 1
    """How many episodes, with consecutive seeds."""

    @property
    def seeds(self) -> range:
        return range(self.seed, self.seed + self.episodes)


KEY_IGNORED_SECTIONS = ("render",)
"""Config sections that cannot change an episode's numbers (frame size, trail length, frame rate),
left out of :func:`config_key_fields`."""


def _field_default(f: dataclasses.Field) -> Any:
    return f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]


def _sparse(value: Any) -> Any:
    """``value`` as plain data with every dataclass field that holds its declared default left out
    (recursively, also inside lists of node specs and robot types): the smallest set of fields
    from which the dataclass rebuilds itself, so the same value whatever fields were added since."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _sparse(getattr(value, f.name)) for f in dataclasses.fields(value)
                if getattr(value, f.name) != _field_default(f)}
    if isinstance(value, enum.Enum):
        return value.value
    if isinstance(value, (tuple, list)):
        return [_sparse(v) for v in value]
    return value


def config_key_fields(config: SwarmConfig) -> dict[str, Any]:
    """The fields of ``config`` that a cache key hashes: those that differ from their declared
    defaults (a config is rebuilt from them alone: ``SwarmConfig`` with the others at their
    defaults), without :data:`KEY_IGNORED_SECTIONS`.  A field added to the config later, at its
    default, leaves every key unchanged; changing a field's value changes the key."""
    fields = _sparse(config)
    for section in KEY_IGNORED_SECTIONS:
        fields.pop(section, None)
    return fields


def cache_name(job: Job, extra: Any = None) -> str:
    """File name of a job's cached numbers: a hash of everything the numbers depend on (the
    config's fields that differ from their defaults, :func:`config_key_fields`; the policy, the
    seeds, and ``extra``, e.g. the hashes of a trained model's files), so a changed grid or a
    retrained model never reads a stale file, and a new config field at its default re-runs
    nothing.  Keyed by inputs, not by code: clear a cache after changing a controller, the env
    or a field's default value."""
    parts: list[Any] = [config_key_fields(job.config), job.policy, job.seed, job.episodes]
    if extra is not None:
        parts.append(extra)
    text = json.dumps(parts, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20] + ".json"


EPISODE_METRICS: dict[str, str] = {REGISTRY[name].key: REGISTRY[name].description for name in SCORED_METRICS}
"""The per-episode figures that :func:`episode_numbers` keeps (smaller is better for each), with
``seed`` and ``converged`` (0 / 1) beside them: :data:`swarm_env.metrics.SCORED_METRICS` under
their registry keys (``deviation_m``, ``near_misses``, ``collisions``, ``distance_m``)."""


def episode_numbers(results: Sequence[Any]) -> dict[str, list[float]]:
    """Per-episode ``seed``, :data:`EPISODE_METRICS` and ``converged`` of episode results, as JSON-ready lists."""
    summaries = [r.summary for r in results]
    numbers: dict[str, list[float]] = {"seed": [r.seed for r in results]}
    for name in SCORED_METRICS:
        numbers[REGISTRY[name].key] = [float(REGISTRY[name].value(s)) for s in summaries]
    numbers["converged"] = [1.0 if s.converged else 0.0 for s in summaries]
    return numbers


@dataclass(frozen=True)
class CachedJob:
    """A :class:`Job` and the file that caches its :func:`episode_numbers` (picklable)."""

    job: Job
    cache: str | None = None

    @property
    def episodes(self) -> int:
        return self.job.episodes


def numbers_sha256(numbers: dict[str, Any]) -> str:
    """sha256 of a cache entry's numbers (canonical JSON, keys sorted)."""
    return hashlib.sha256(json.dumps(numbers, sort_keys=True).encode()).hexdigest()


def write_cache_entry(path: str | Path, numbers: dict[str, Any]) -> None:
    """Store ``numbers`` in cache file ``path`` with their sha256, atomically (a temporary file,
    then a rename): a kill leaves the old entry, none, or the whole new one, never part of one."""
    atomic_write_text(path, json.dumps({"sha256": numbers_sha256(numbers), "numbers": numbers}))


def cache_entry_problem(path: str | Path, seeds: Sequence[int] | None = None) -> tuple[dict[str, Any] | None, str | None]:
    """``(numbers, None)`` for a sound cache entry, ``(None, None)`` when there is none, and
    ``(None, what is wrong)`` for one that must not be trusted: it does not parse, is not an
    object ``{"sha256", "numbers"}`` (a hand-made entry or an older release's unchecked one),
    its numbers do not hash to the stored sha256 (edited after they were stored), they are not
    lists of numbers of one length, or they hold other ``seed`` values than ``seeds``."""
    target = Path(path)
    if not target.is_file():
        return None, None
    try:
        entry = json.loads(target.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        return None, f"does not parse as JSON ({type(exc).__name__}: {exc})"
    if not isinstance(entry, dict) or set(entry) != {"sha256", "numbers"} or not isinstance(entry["numbers"], dict):
        return None, "is not a checked cache entry {\"sha256\": ..., \"numbers\": {...}}"
    numbers = entry["numbers"]
    if entry["sha256"] != numbers_sha256(numbers):
        return None, "its numbers do not match the sha256 stored with them (changed after they were written)"
    lengths = {len(v) if isinstance(v, list) else -1 for v in numbers.values()}
    if not numbers or len(lengths) != 1 or -1 in lengths or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) for v in numbers.values() for x in v):
        return None, "its numbers are not lists of numbers of one length"
    if seeds is not None and numbers.get("seed") != list(seeds):
        return None, f"holds seeds {str(numbers.get('seed'))[:40]}, expected {list(seeds)[:3]}..."
    return numbers, None


def read_cache_entry(path: str | Path | None, seeds: Sequence[int] | None = None) -> dict[str, Any] | None:
    """The numbers of a sound cache entry at ``path`` (:func:`cache_entry_problem`), or None (to
    compute them again): absent, None, or not to be trusted (one line on stderr says why)."""
    if path is None:
        return None
    numbers, problem = cache_entry_problem(path, seeds)
    if problem is not None:
        print(f"cache entry {path} {problem}: not used, computed again", file=sys.stderr, flush=True)
    return numbers


def cached_numbers(cached: CachedJob, numbers_of: Callable[[Any], dict[str, list[float]]] | None = None
                   ) -> dict[str, list[float]]:
    """Worker: the ``numbers_of`` (default :func:`episode_numbers`) of a job's episodes, read from
    its cache file when it holds a sound entry (:func:`read_cache_entry`: hash and seeds checked),
    else run and cached atomically."""
    job = cached.job
    numbers = read_cache_entry(cached.cache, job.seeds)
    if numbers is not None:
        return numbers
    numbers = (numbers_of or episode_numbers)(run_episodes(job.config, job.policy, job.seeds, max_steps=job.max_steps))
    if cached.cache is not None:
        write_cache_entry(cached.cache, numbers)
    return numbers


def split_jobs(config: SwarmConfig, policy: str, seed: int, episodes: int, workers: int, max_steps: int | None = None) -> list[Job]:
    """Episodes ``seed .. seed + episodes - 1`` of one policy as one job per worker process (or
    fewer), consecutive seeds each: few large batches keep the vector env's saving."""
    n_jobs = max(1, min(workers, episodes))
    bounds = [seed + (episodes * k) // n_jobs for k in range(n_jobs + 1)]
    return [Job(config, policy, first, max_steps, stop - first) for first, stop in zip(bounds[:-1], bounds[1:])]


def run_job(job: Job) -> list[Any]:
    """The :class:`~swarm_env.episodes.EpisodeResult` list of a :class:`Job` (the default worker)."""
    return run_episodes(job.config, job.policy, job.seeds, max_steps=job.max_steps)


def _executor(workers: int) -> Executor:
    """The pool that runs jobs in parallel: processes started with ``spawn``, so that no state is
    inherited from the parent and a worker computes what a serial run would.  The workers ignore
    Ctrl-C (it reaches the whole process group): the parent stops them (:func:`_stop_workers`)
    instead of each printing a traceback."""
    return ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn"), initializer=_ignore_interrupts)


def _ignore_interrupts() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop_workers(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the running workers now (Python before 3.14 has no
    public call for the second; ``shutdown`` alone would wait for the running jobs)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())  # shutdown() forgets them
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.terminate()


def run_jobs(
    jobs: Sequence[Any],
    workers: int = 1,
    *,
    progress: bool = True,
    desc: str = "episodes",
    worker: Callable[[Any], Any] = run_job,
    submit_first: Callable[[Any], bool] | None = None,
    ray_address: str | None = None,
) -> list[Any]:
    """Run ``jobs`` and return ``worker(job)`` for each, in job order (the progress bar counts a
    job's ``episodes``, 1 if it has none).

    ``worker`` (default :func:`run_job`) must be a module-level function so it pickles; it runs
    in the worker process, so it can shrink what is sent back.  With worker processes, jobs for
    which ``submit_first`` is true are submitted first (long jobs first pack the processes better;
    the results do not change).  ``workers > 1`` runs the jobs in :func:`_executor`'s pool;
    ``ray_address`` (or :func:`use_ray`) runs every job as a Ray task instead.
    """
    from tqdm import tqdm

    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers = {workers!r} is invalid: must be an integer >= 1")
    results: list[Any] = [None] * len(jobs)
    sizes = [getattr(job, "episodes", 1) for job in jobs]
    bar = tqdm(total=sum(sizes), desc=desc, unit="ep", disable=not progress, file=sys.stderr, dynamic_ncols=True)
    address = ray_address if ray_address is not None else _ray_address
    try:
        if address is not None:
            _run_on_ray(jobs, worker, address, results, sizes, bar, submit_first)
        elif workers == 1 or len(jobs) <= 1:
            for i, job in enumerate(jobs):
                results[i] = worker(job)
                bar.update(sizes[i])
        else:
            pool = _executor(min(workers, len(jobs)))
            try:
                order = range(len(jobs))
                if submit_first is not None:
                    order = sorted(order, key=lambda i: not submit_first(jobs[i]))
                with interrupts_deferred():  # the workers start here; Ctrl-C waits until they have
                    futures = {pool.submit(worker, jobs[i]): i for i in order}
                for future in as_completed(futures):
                    results[futures[future]] = future.result()
                    bar.update(sizes[futures[future]])
            except BaseException:  # Ctrl-C or a failed job: no worker outlives the call
                _stop_workers(pool)
                raise
            pool.shutdown(wait=True)
    finally:
        bar.close()
    return results


def _call(worker: Callable[[Any], Any], job: Any) -> Any:
    """What a Ray task runs: the worker on one job (module-level, so it pickles by reference)."""
    return worker(job)


def _run_on_ray(jobs: Sequence[Any], worker: Callable[[Any], Any], address: str, results: list[Any], sizes: list[int],
                bar: Any, submit_first: Callable[[Any], bool] | None) -> None:
    """Every job as a Ray task; results into ``results`` in job order.  A task whose node or worker
    process dies is run again by Ray (:data:`RAY_TASK_RETRIES`; its result object, if lost with the
    node, is rebuilt from its lineage): each job's result is taken once, from its one reference,
    so a lost node neither drops a job nor counts one twice (every job is a pure function of its
    inputs, so a rerun gives the same numbers; a cache entry is written atomically either way)."""
    from training.ray_cluster import init_ray

    init_ray(address)
    import ray

    task = ray.remote(num_cpus=1, max_retries=RAY_TASK_RETRIES, retry_exceptions=False)(_call)
    order = range(len(jobs))
    if submit_first is not None:
        order = sorted(order, key=lambda i: not submit_first(jobs[i]))
    pending = {task.remote(worker, jobs[i]): i for i in order}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            i = pending.pop(ref)
            results[i] = ray.get(ref)
            bar.update(sizes[i])
