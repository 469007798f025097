"""Cross-seed statistics: every figure an experiment reports, over the seeds (episodes) it ran.

Every figure is a mean with a two-sided 95 % Student-t confidence interval over seeds
(:func:`mean_ci95`; :func:`stat` gives it JSON-ready).  Convergence times are censored data, so
they are never summarised by the mean over successful episodes alone
(:func:`censored_convergence`): the success fraction (with a Wilson interval) always goes with
them, and so does the *restricted mean*, which counts every censored episode at the horizon
(episode length), and the median with censored episodes at the horizon
(:func:`restricted_median`).  The restricted mean is a lower bound of the true mean time and
depends on the horizon: compare it only between runs of equal length.  Two policies run on the
same seeds are compared per seed (:func:`paired_difference`).  The intervals are scipy's
(``scipy.stats.t.interval``, ``scipy.stats.binomtest(...).proportion_ci(method="wilson")``).

Not here: what is measured within one episode (:mod:`swarm_env.metrics`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.stats import binomtest
from scipy.stats import t as _student_t

from swarm_env.metrics import EpisodeSummary

__all__ = [
    "censored_convergence",
    "estimate",
    "finite_or_none",
    "mean_ci95",
    "mean_ci95_band",
    "paired_difference",
    "restricted_median",
    "stat",
    "wilson_ci95",
]


def mean_ci95(values, omit_nan: bool = False) -> tuple[float, float, float]:
    """Mean and two-sided 95 % Student-t confidence interval: ``(mean, low, high)``.

    ``low, high = mean -+ t_{0.975, n-1} * s / sqrt(n)`` with the sample standard deviation
    ``s`` (ddof=1), from ``scipy.stats.t.interval``.  One value, or values that are all equal,
    give ``(v, v, v)``; no values give three nans.  A nan among the values makes all three nan
    unless ``omit_nan=True``, which drops nans first.
    """
    data = np.asarray(values, dtype=float).reshape(-1)
    if omit_nan:
        data = data[~np.isnan(data)]
    elif np.isnan(data).any():
        return math.nan, math.nan, math.nan
    n = data.size
    if n == 0:
        return math.nan, math.nan, math.nan
    mean = float(data.mean())
    if n == 1:
        return mean, mean, mean
    sem = float(data.std(ddof=1)) / math.sqrt(n)
    if sem == 0.0:  # scipy refuses scale 0; the interval has no width
        return mean, mean, mean
    low, high = _student_t.interval(0.95, n - 1, loc=mean, scale=sem)
    return mean, float(low), float(high)


def mean_ci95_band(series: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`mean_ci95` at every column of (E, T) data, E episodes: ``(mean, low, high)``, (T,)
    each (for bands over time; E < 2 or a column without spread gives no width)."""
    data = np.asarray(series, dtype=float)
    mean = data.mean(axis=0)
    n = data.shape[0]
    if n < 2:
        return mean, mean, mean
    sem = data.std(axis=0, ddof=1) / math.sqrt(n)
    spread = sem > 0
    low, high = _student_t.interval(0.95, n - 1, loc=mean, scale=np.where(spread, sem, 1.0))
    return mean, np.where(spread, low, mean), np.where(spread, high, mean)


def wilson_ci95(successes: int, n: int) -> tuple[float, float]:
    """Wilson score 95 % interval of a proportion ``successes / n`` (sane at 0 % and 100 %,
    unlike t / Wald: exactly 0 below 0 / n and 1 above n / n), from ``scipy.stats.binomtest``;
    two nans for ``n = 0``."""
    if n == 0:
        return math.nan, math.nan
    interval = binomtest(successes, n).proportion_ci(confidence_level=0.95, method="wilson")
    return float(interval.low), float(interval.high)


def censored_convergence(times, converged, *, episode_length_s: float) -> dict[str, float]:
    """Summarise convergence times over episodes, some of which never converged (censored).

    ``times`` are the convergence times in s (ignored where not converged, e.g. nan),
    ``converged`` the matching flags, ``episode_length_s`` the horizon at which an episode is
    censored (the episode duration).  Returns a flat dict (counts as int, the rest float):

    ``n_episodes``, ``n_converged``
    ``success_fraction``, ``success_ci95_low``, ``success_ci95_high``
        share of converged episodes, Wilson 95 % interval
    ``time_converged_mean_s``, ``time_converged_ci95_low_s``, ``time_converged_ci95_high_s``
        mean time over converged episodes only (nan if none): read it only beside the success
        fraction, it says nothing about the episodes that failed
    ``restricted_mean_time_s``, ``restricted_mean_ci95_low_s``, ``restricted_mean_ci95_high_s``
        mean of ``min(time, horizon)`` with censored episodes counted at the horizon: a lower
        bound of the true mean that penalises failures; comparable only at equal horizons
    ``horizon_s``
        the ``episode_length_s`` used
    """
    flags = np.asarray(converged, dtype=bool).reshape(-1)
    durations = np.asarray(times, dtype=float).reshape(-1)
    if durations.shape != flags.shape:
        raise ValueError(f"times {durations.shape} and converged {flags.shape} differ in length")
    if not episode_length_s > 0:
        raise ValueError(f"episode_length_s = {episode_length_s} must be > 0")
    converged_times = durations[flags]
    if np.any(~np.isfinite(converged_times)) or np.any(converged_times < 0):
        raise ValueError("every converged episode needs a finite time >= 0")
    if np.any(converged_times > episode_length_s):
        raise ValueError(
            f"a converged time exceeds episode_length_s = {episode_length_s}: wrong horizon?"
        )
    n, n_ok = int(flags.size), int(flags.sum())
    success_low, success_high = wilson_ci95(n_ok, n)
    ok_mean, ok_low, ok_high = mean_ci95(converged_times)
    restricted = np.where(flags, durations, float(episode_length_s))
    rm_mean, rm_low, rm_high = mean_ci95(restricted)
    return {
        "n_episodes": n,
        "n_converged": n_ok,
        "success_fraction": n_ok / n if n else math.nan,
        "success_ci95_low": success_low,
        "success_ci95_high": success_high,
        "time_converged_mean_s": ok_mean,
        "time_converged_ci95_low_s": ok_low,
        "time_converged_ci95_high_s": ok_high,
        "restricted_mean_time_s": rm_mean,
        "restricted_mean_ci95_low_s": rm_low,
        "restricted_mean_ci95_high_s": rm_high,
        "horizon_s": float(episode_length_s),
    }


def restricted_median(summaries: Sequence[EpisodeSummary], horizon_s: float) -> float | None:
    """Median convergence time with censored episodes counted at the horizon, s.

    With every episode censored at the same horizon this is the true median time whenever more
    than half of the episodes converged (robust to the few very late settlings that pull the
    means); ``None`` otherwise (the median lies beyond the horizon).
    """
    times = np.array([x.convergence_time_s if x.converged else math.inf for x in summaries])
    if not times.size or np.sum(np.isfinite(times)) * 2 <= times.size:
        return None
    return float(np.median(np.minimum(times, horizon_s)))


# ----------------------------------------------------------------------------------------------
# JSON-ready blocks
# ----------------------------------------------------------------------------------------------


def finite_or_none(x: float | None) -> float | None:
    """JSON has no nan / inf: they (and None) become None."""
    return float(x) if x is not None and math.isfinite(x) else None


def estimate(mean: float, low: float, high: float) -> dict[str, Any]:
    """``{"mean", "ci95": [low, high]}`` with a figure that does not exist (nan) as None."""
    return {"mean": finite_or_none(mean), "ci95": [finite_or_none(low), finite_or_none(high)]}


def stat(values: Sequence[float], scale: float = 1.0) -> dict[str, Any]:
    """``{"mean", "ci95": [low, high], "n"}`` of ``values`` times ``scale`` (:func:`mean_ci95`,
    as an :func:`estimate`)."""
    data = np.asarray(values, dtype=float) * scale
    return {**estimate(*mean_ci95(data)), "n": int(data.size)}


def paired_difference(a: Sequence[float], b: Sequence[float], scale: float = 1.0) -> dict[str, Any]:
    """Per-seed difference ``(a - b) * scale`` as a :func:`stat` block, plus ``significant``:
    whether its 95 % t-interval excludes 0 (``a[k]`` and ``b[k]`` must come from the same seed)."""
    diff = (np.asarray(a, dtype=float) - np.asarray(b, dtype=float)) * scale
    block = stat(diff)
    low, high = block["ci95"]
    block["significant"] = bool(low is not None and high is not None and (low > 0 or high < 0))
    return block
