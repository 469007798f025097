"""Per-episode numbers of the study reports that need more than the four scored figures: every
registry metric under its key (deviation under the optimal assignment, settled flag, energy...),
with robot types the registry's metrics by type (contacts by type pair, energy by type) and the
final deviation of each type (the communication study, the heterogeneous study).

:func:`full_numbers` is :func:`experiments.jobs.episode_numbers` plus those; :func:`full_episodes_job`
and the worker :func:`cached_full_numbers` run and cache them like the study's other jobs, under
cache names of their own (:data:`FULL_NUMBERS`), so an entry of the four figures is never read
for them.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import obs_layout
from swarm_env.config import SwarmConfig
from swarm_env.metrics import episode_metrics, restricted_convergence_times

from ..jobs import CachedJob, Job, cache_name, cached_numbers, episode_numbers

__all__ = ["FINAL_WINDOW_S", "FULL_NUMBERS", "cached_full_numbers", "deviation_by_type", "deviation_type_key",
           "by_type_keys", "final_window_samples", "full_episodes_job", "full_numbers", "settled_key", "TYPED_PREFIXES"]

FINAL_WINDOW_S = 1.0
"""The final window of the episode ledger (:class:`swarm_env.metrics.EpisodeLedger`'s default
``final_window_s``, which the engine uses), s: the end-of-episode deviations are means over it."""
FULL_NUMBERS = "full-numbers-1"
"""What a cache name of :func:`full_episodes_job` hashes beside the job: its numbers are
:func:`full_numbers`' (a change of what they hold gets a new tag)."""
TYPED_NUMBERS = "typed-numbers-2"
"""What a cache name of :func:`full_episodes_job` on a swarm of several robot types hashes too:
its numbers by type (2: with each type's settled flag), so a homogeneous job keeps its entry."""


def deviation_type_key(type_name: str) -> str:
    """The per-episode key of the final deviation of the robots of type ``type_name``, m."""
    return f"deviation_m_type_{type_name}"


def settled_key() -> str:
    """The per-episode key of the settled flag (0 / 1): the registry key of ``success_rate``."""
    return episode_metrics()["success_rate"].key


def final_window_samples(n_samples: int, dt_s: float, window_s: float = FINAL_WINDOW_S) -> int:
    """How many of an episode's last ``n_samples`` samples (T + 1, sample 0 after the reset) its
    final window holds, as the ledger counts them: ``W = max(1, round(window_s / dt_s))`` step
    samples, and with fewer than W steps every sample, sample 0 too."""
    window = max(1, int(round(window_s / dt_s)))
    steps = n_samples - 1
    return n_samples if steps < window else window


def deviation_by_type(positions_m: np.ndarray, slots_m: np.ndarray, robot_type: np.ndarray, type_names: Sequence[str],
                      dt_s: float) -> dict[str, float]:
    """The final deviation of each robot type, m: over the final window
    (:func:`final_window_samples`), the mean over the robots of the type of ``||p_i - s_i||`` (each
    robot judged against its own slot, as the team's ``deviation_m``), averaged over the window's
    samples.  The team's ``deviation_m`` is their mean weighted by the robots of each type.

    ``positions_m``, ``slots_m``: (T + 1, N, 2) robot centres and their slots, m; ``robot_type``:
    (N,) each robot's index into ``type_names``; ``dt_s``: the control period, s.  Keys:
    :func:`deviation_type_key`.  A type with no robot gets nan."""
    positions, slots = np.asarray(positions_m, dtype=float), np.asarray(slots_m, dtype=float)
    kinds = np.asarray(robot_type, dtype=np.intp)
    count = final_window_samples(positions.shape[0], dt_s)
    distances = np.linalg.norm(positions[-count:] - slots[-count:], axis=-1)  # (W, N)
    robots = np.bincount(kinds, minlength=len(type_names)).astype(float)
    sums = np.stack([np.bincount(kinds, weights=row, minlength=len(type_names)) for row in distances])  # (W, types)
    with np.errstate(invalid="ignore", divide="ignore"):  # a type without robots: nan, said above
        per_type = (sums / robots).mean(axis=0)
    return {deviation_type_key(name): float(value) for name, value in zip(type_names, per_type)}


def full_numbers(results: Sequence[Any]) -> dict[str, list[float]]:
    """Per-episode numbers of episode results (:class:`swarm_env.episodes.EpisodeResult`, one
    config): :func:`experiments.jobs.episode_numbers`, then every metric of the registry of the
    episodes' types (:func:`swarm_env.metrics.episode_metrics`) under its key, the convergence
    time restricted to each episode's horizon (``time_s``) and the settled flag (``success``) as
    0 / 1, and with several types :func:`deviation_by_type` of each episode."""
    numbers = episode_numbers(results)
    if not results:
        return numbers
    type_names = tuple(results[0].type_names)
    summaries = [r.summary for r in results]
    for name, metric in episode_metrics(type_names).items():
        if metric.key in numbers:
            continue
        if name == "convergence_time_s":
            numbers[metric.key] = restricted_convergence_times([s.convergence_time_s for s in summaries],
                                                               [s.converged for s in summaries],
                                                               [r.duration_s for r in results]).tolist()
        else:
            numbers[metric.key] = [float(metric.value(s)) for s in summaries]
    if len(type_names) > 1:
        rows = [deviation_by_type(r.positions_m, r.slots_m, r.robot_type, type_names, r.dt_s) for r in results]
        for key in rows[0]:
            numbers[key] = [row[key] for row in rows]
    return numbers


def full_episodes_job(config: SwarmConfig, spec: str, seeds: range, cache_dir: Path | None, model: Any = None) -> CachedJob:
    """All of ``seeds`` for one policy in one job, its :func:`full_numbers` cached by config,
    policy, seeds, the model's file hashes ``model`` and :data:`FULL_NUMBERS` (with several robot
    types :data:`TYPED_NUMBERS` too)."""
    job = Job(config, spec, seeds.start, None, len(seeds))
    extra = {"model": model, "numbers": FULL_NUMBERS}
    if len(obs_layout(config).robot_types) > 1:
        extra["typed_numbers"] = TYPED_NUMBERS
    cache = None if cache_dir is None else str(cache_dir / cache_name(job, extra=extra))
    return CachedJob(job, cache)


def cached_full_numbers(cached: CachedJob) -> dict[str, list[float]]:
    """Worker: a job's :func:`full_numbers`, from its cache file when it holds a sound entry, else
    run and cached atomically (:func:`experiments.jobs.cached_numbers`, with these numbers)."""
    return cached_numbers(cached, full_numbers)


TYPED_PREFIXES = (f"{settled_key()}_type_", "deviation_m_type_", "collisions_type_", "energy_j_type_")
"""The per-episode keys by robot type, in the order the reports list them: the settled flag of
each type (``success_type_A``, the registry's ``success_rate_type_A``), deviation of each type,
contacts of each type pair, energy of each type."""


def by_type_keys(numbers: dict[str, list[float]]) -> list[str]:
    """The keys of a type report: the settled flag and the team's deviation, then the keys of
    ``numbers`` by type (:data:`TYPED_PREFIXES` order, each group in the order ``numbers`` holds
    it: the registry's); just the first two for a swarm of one type."""
    typed = [key for prefix in TYPED_PREFIXES for key in numbers if key.startswith(prefix)]
    return [settled_key(), "deviation_m", *typed]
