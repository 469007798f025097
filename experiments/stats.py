"""Cross-seed statistics: every figure an experiment reports, over the seeds (episodes) it ran.

Means of per-episode figures (deviation, distance, counts, ...) come with a two-sided 95 %
Student-t confidence interval over seeds (:func:`mean_ci95`; :func:`stat` gives it JSON-ready).

Convergence times are censored and skewed data (an episode that never settles is censored at the
horizon, the episode length), so they never get a t-interval (it ignores the censoring and can
reach below 0 s).  :func:`censored_convergence` gives

- the success fraction with a Wilson interval (``scipy.stats.binomtest``), always beside the times;
- the Kaplan-Meier median time and its 95 % interval (:func:`kaplan_meier`, from
  ``scipy.stats.ecdf`` on ``scipy.stats.CensoredData`` right-censored at the horizon): the
  interval's ends are where the 95 % pointwise log-log band of the survival function
  (``res.sf.confidence_interval(method="log-log")``) first reaches 0.5, an end that the band does
  not reach before the horizon is ``inf`` (``None`` in JSON: "beyond the horizon");
- the restricted mean (censored episodes counted at the horizon: a lower bound of the true mean
  that penalises failures, comparable only between runs of equal length) and the mean over
  converged episodes only, each with a 95 % percentile bootstrap interval
  (:func:`bootstrap_mean_ci95`, ``scipy.stats.bootstrap``, 9999 resamples from a generator seeded
  with :data:`BOOTSTRAP_SEED`: reproducible, no global random state, and never outside the range
  of the data, so never below 0 s).

Two policies run on the same seeds are compared per seed: :func:`paired_difference` (t-interval
of the per-seed differences) for ordinary figures, :func:`paired_bootstrap_difference` (percentile
bootstrap of the mean per-seed difference, seeds resampled in pairs, seeded as above) for
convergence times restricted to the horizon, whose differences are bounded and skewed,
:func:`paired_success_difference` for success fractions (0/1 per seed): Newcombe's (1998)
square-and-add interval for paired proportions from Wilson score intervals, which stays within
[-1, 1] where a t-interval of 0/1 data does not (:func:`newcombe_paired_ci95`).  A difference is
``significant`` when its 95 % interval excludes 0.

Many tests at once: :func:`benjamini_hochberg` (``scipy.stats.false_discovery_control``) decides
which survive a false-discovery rate q; :func:`p_value_from_interval` recovers a two-sided p-value
from a reported symmetric interval, for tests whose raw data are no longer at hand.

Across training seeds (one score per training run, a handful of runs) the aggregate is the
interquartile mean with a stratified-bootstrap 95 % interval, the method of Agarwal et al.
(2021), "Deep RL at the edge of the statistical precipice" (rliable's method, :func:`iqm_ci95`).
Two groups of runs trained apart (different policies: nothing pairs them) are compared by
:func:`unpaired_bootstrap_difference`: the difference of their means or IQMs with a percentile
bootstrap that resamples each group on its own, and its two-sided bootstrap p-value.

Not here: what is measured within one episode (:mod:`swarm_env.metrics`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.stats import CensoredData, binomtest, bootstrap, ecdf, false_discovery_control, trim_mean
from scipy.stats import norm as _normal
from scipy.stats import t as _student_t

from swarm_env.metrics import EpisodeSummary, restricted_convergence_times

__all__ = [
    "BOOTSTRAP_RESAMPLES",
    "BOOTSTRAP_SEED",
    "IQM_BOOTSTRAP_SEED",
    "KaplanMeier",
    "benjamini_hochberg",
    "bootstrap_mean_ci95",
    "censored_convergence",
    "estimate",
    "finite_or_none",
    "iqm_ci95",
    "kaplan_meier",
    "km_median_block",
    "mean_ci95",
    "mean_ci95_band",
    "newcombe_paired_ci95",
    "p_value_from_interval",
    "paired_bootstrap_difference",
    "paired_bootstrap_p_value",
    "paired_difference",
    "paired_success_difference",
    "restricted_median",
    "stat",
    "unpaired_bootstrap_difference",
    "wilson_ci95",
]


BOOTSTRAP_SEED = 20240516
"""Seed of the generator of every bootstrap here: the same data give the same interval on every
run and in every order of calls (each call makes its own ``np.random.default_rng``)."""
BOOTSTRAP_RESAMPLES = 9999
"""Bootstrap resamples per interval (scipy's default)."""
_HALF_TOLERANCE = 1e-12
"""A survival value this close to 0.5 is 0.5 (products such as 3/4 * 2/3 are not exact)."""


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


IQM_BOOTSTRAP_SEED = 19
"""Seed of the generator behind :func:`iqm_ci95`'s bootstrap."""


def iqm_ci95(scores: Sequence[float], reps: int = 50_000, seed: int = IQM_BOOTSTRAP_SEED) -> dict[str, Any]:
    """Interquartile mean of per-run ``scores`` (one per training seed) with a 95 % percentile
    bootstrap interval over runs (resampled with replacement, ``reps`` times), as
    ``{"mean", "ci95", "n"}`` (``mean`` is the IQM; the keys match :func:`stat`).

    This is rliable's aggregate (Agarwal et al. 2021): its IQM is ``scipy.stats.trim_mean(x,
    0.25)`` (with 5 runs the mean of the middle 3), and its stratified bootstrap on one task
    resamples runs, which ``scipy.stats.bootstrap`` does here from a seeded generator.  rliable
    1.2.0 itself is not used: its ``StratifiedBootstrap`` draws from numpy's global random state
    (``np.random.choice``), ignoring the ``random_state`` it is given, so its intervals change
    from call to call."""
    values = np.asarray(scores, dtype=float).ravel()
    if values.size == 0 or not np.all(np.isfinite(values)):
        raise ValueError(f"iqm_ci95: need finite scores, got {list(values)}")
    iqm = float(trim_mean(values, 0.25))
    if values.size < 2 or np.ptp(values) == 0:
        return {"mean": iqm, "ci95": [iqm, iqm], "n": int(values.size)}
    result = bootstrap((values,), lambda x, axis=-1: trim_mean(x, 0.25, axis=axis), n_resamples=reps,
                       confidence_level=0.95, method="percentile", rng=np.random.default_rng(seed))
    low, high = result.confidence_interval
    return {"mean": iqm, "ci95": [float(low), float(high)], "n": int(values.size)}


def wilson_ci95(successes: int, n: int) -> tuple[float, float]:
    """Wilson score 95 % interval of a proportion ``successes / n`` (sane at 0 % and 100 %,
    unlike t / Wald: exactly 0 below 0 / n and 1 above n / n), from ``scipy.stats.binomtest``;
    two nans for ``n = 0``."""
    if n == 0:
        return math.nan, math.nan
    interval = binomtest(successes, n).proportion_ci(confidence_level=0.95, method="wilson")
    return float(interval.low), float(interval.high)


def bootstrap_mean_ci95(values) -> tuple[float, float, float]:
    """Mean and 95 % percentile-bootstrap interval of the mean: ``(mean, low, high)``.

    ``scipy.stats.bootstrap`` with :data:`BOOTSTRAP_RESAMPLES` resamples from
    ``np.random.default_rng(BOOTSTRAP_SEED)``.  The percentile interval lies within the range of
    the values (a time interval never goes below 0), and follows their skew.  No values give three
    nans; one value, or values that are all equal, give ``(v, v, v)`` (no spread to resample).
    """
    data = np.asarray(values, dtype=float).reshape(-1)
    if data.size and not np.isfinite(data).all():
        raise ValueError("bootstrap_mean_ci95: every value must be finite")
    if data.size == 0:
        return math.nan, math.nan, math.nan
    mean = float(data.mean())
    if data.size == 1 or np.ptp(data) == 0.0:  # scipy calls this degenerate and returns nan
        return mean, mean, mean
    result = bootstrap(
        (data,), np.mean, n_resamples=BOOTSTRAP_RESAMPLES, confidence_level=0.95, method="percentile",
        vectorized=True, rng=np.random.default_rng(BOOTSTRAP_SEED),
    )
    low, high = float(result.confidence_interval.low), float(result.confidence_interval.high)
    # the percentile interval of a mean never leaves [min, max]; clip the last ulp of rounding
    return mean, max(low, float(data.min())), min(high, float(data.max()))


@dataclass(frozen=True)
class KaplanMeier:
    """A Kaplan-Meier survival curve of times to an event, some right-censored, and its median.

    ``survival[k]`` is S(t) on ``[times_s[k], times_s[k + 1])`` (1 before ``times_s[0]``);
    ``band_low`` / ``band_high`` the pointwise 95 % log-log band of S at the same times.
    """

    times_s: np.ndarray
    """Distinct observed times (events and censorings), ascending, s."""
    survival: np.ndarray
    """Kaplan-Meier estimate of P(T > t) at ``times_s``."""
    band_low: np.ndarray
    """Lower end of the pointwise 95 % interval of the survival (log-log; 0 where S = 0)."""
    band_high: np.ndarray
    """Upper end of the same interval (where S = 0 it keeps its value at the previous time)."""
    median_s: float
    """First time S(t) <= 0.5; where S stays exactly 0.5 over an interval, its midpoint (so
    without censoring this is the sample median); ``inf`` if S stays above 0.5 (or at 0.5 to the
    end), nan without any observation."""
    median_ci95_low_s: float
    """First time the band's lower end reaches 0.5 (``inf`` if it never does)."""
    median_ci95_high_s: float
    """First time the band's upper end reaches 0.5 (``inf`` if it never does: the interval is
    open beyond the last observation, typically the horizon)."""


def _first_at_or_below_half(times: np.ndarray, values: np.ndarray) -> float:
    below = np.nonzero(values <= 0.5 + _HALF_TOLERANCE)[0]
    return float(times[below[0]]) if below.size else math.inf


def kaplan_meier(event_times_s, censored_times_s=()) -> KaplanMeier:
    """Kaplan-Meier curve, median and median 95 % interval of event times (``event_times_s``) with
    right-censored observations (``censored_times_s``: the event had not happened by then).

    ``scipy.stats.ecdf(scipy.stats.CensoredData(uncensored=..., right=...))``; the median interval
    inverts the pointwise log-log band of the survival function (the ends are the first times the
    band reaches 0.5, as in Brookmeyer and Crowley's construction).  At a time with both events
    and censorings, the events come first (the usual convention, and scipy's).
    """
    events = np.asarray(event_times_s, dtype=float).reshape(-1)
    censored = np.asarray(censored_times_s, dtype=float).reshape(-1)
    for name, data in (("event_times_s", events), ("censored_times_s", censored)):
        if not np.isfinite(data).all() or np.any(data < 0):
            raise ValueError(f"kaplan_meier: every {name} must be finite and >= 0")
    if events.size + censored.size == 0:
        empty = np.zeros(0)
        return KaplanMeier(empty, empty, empty, empty, math.nan, math.nan, math.nan)
    if events.size == 0:  # no event: S = 1 throughout, scipy has no band to give
        times = np.unique(censored)
        ones = np.ones(times.size)
        return KaplanMeier(times, ones, ones, ones, math.inf, math.inf, math.inf)
    result = ecdf(CensoredData(uncensored=events, right=censored))
    times = np.asarray(result.sf.quantiles, dtype=float)
    survival = np.asarray(result.sf.probabilities, dtype=float)
    with np.errstate(all="ignore"), warnings.catch_warnings():
        # log-log is undefined where S is 0 or 1 (scipy warns and gives nan)
        warnings.simplefilter("ignore", RuntimeWarning)
        band = result.sf.confidence_interval(confidence_level=0.95, method="log-log")
    low = np.asarray(band.low.probabilities, dtype=float)
    high = np.asarray(band.high.probabilities, dtype=float)
    # undefined where S = 1 (censorings before any event): the band is 1.  Where S = 0 (every
    # remaining episode had the event) the lower end is 0 and the upper end keeps its last value:
    # forcing it to 0 would bound the median by the largest time, overconfident for few episodes
    low = np.where(np.isnan(low), np.where(survival <= 0.0, 0.0, 1.0), low)
    for k in np.nonzero(np.isnan(high))[0]:
        high[k] = 1.0 if survival[k] > 0.0 or k == 0 else high[k - 1]

    median = _first_at_or_below_half(times, survival)
    if math.isfinite(median):
        k = int(np.searchsorted(times, median))
        if abs(survival[k] - 0.5) <= _HALF_TOLERANCE:
            # S is exactly 0.5 from here to the next event: the median is the midpoint (it then
            # equals the sample median without censoring); no later event: not identified
            later = np.nonzero(survival[k:] < 0.5 - _HALF_TOLERANCE)[0]
            median = 0.5 * (median + float(times[k + later[0]])) if later.size else math.inf
    return KaplanMeier(
        times_s=times, survival=survival, band_low=low, band_high=high, median_s=median,
        median_ci95_low_s=_first_at_or_below_half(times, low),
        median_ci95_high_s=_first_at_or_below_half(times, high),
    )


def censored_convergence(times, converged, *, episode_length_s: float) -> dict[str, float]:
    """Summarise convergence times over episodes, some of which never converged (censored).

    ``times`` are the convergence times in s (ignored where not converged, e.g. nan),
    ``converged`` the matching flags, ``episode_length_s`` the horizon at which an episode is
    censored (the episode duration).  Returns a flat dict (counts as int, the rest float; ``inf``
    stands for "beyond the horizon", nan for a figure that does not exist):

    ``n_episodes``, ``n_converged``
    ``success_fraction``, ``success_ci95_low``, ``success_ci95_high``
        share of converged episodes, Wilson 95 % interval
    ``km_median_time_s``, ``km_median_ci95_low_s``, ``km_median_ci95_high_s``
        Kaplan-Meier median time, right-censored at the horizon, and its 95 % interval
        (:func:`kaplan_meier`): ``inf`` where the survival (or its band's end) stays above 0.5
        up to the horizon, i.e. fewer than half converged (with confidence)
    ``time_converged_mean_s``, ``time_converged_ci95_low_s``, ``time_converged_ci95_high_s``
        mean time over converged episodes only (nan if none), percentile bootstrap interval: read
        it only beside the success fraction, it says nothing about the episodes that failed
    ``restricted_mean_time_s``, ``restricted_mean_ci95_low_s``, ``restricted_mean_ci95_high_s``
        mean of ``min(time, horizon)`` with censored episodes counted at the horizon, percentile
        bootstrap interval: a lower bound of the true mean that penalises failures; comparable
        only at equal horizons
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
    curve = kaplan_meier(converged_times, np.full(n - n_ok, float(episode_length_s)))
    ok_mean, ok_low, ok_high = bootstrap_mean_ci95(converged_times)
    restricted = restricted_convergence_times(durations, flags, float(episode_length_s))
    rm_mean, rm_low, rm_high = bootstrap_mean_ci95(restricted)
    return {
        "n_episodes": n,
        "n_converged": n_ok,
        "success_fraction": n_ok / n if n else math.nan,
        "success_ci95_low": success_low,
        "success_ci95_high": success_high,
        "km_median_time_s": curve.median_s,
        "km_median_ci95_low_s": curve.median_ci95_low_s,
        "km_median_ci95_high_s": curve.median_ci95_high_s,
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
    converged = np.array([x.converged for x in summaries], dtype=bool)
    if not converged.size or np.sum(converged) * 2 <= converged.size:
        return None
    times = restricted_convergence_times([x.convergence_time_s for x in summaries], converged, horizon_s)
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


def paired_bootstrap_difference(a: Sequence[float], b: Sequence[float], scale: float = 1.0) -> dict[str, Any]:
    """Per-seed difference ``(a - b) * scale`` with a paired percentile-bootstrap 95 % interval
    of its mean (seeds resampled in pairs; :func:`bootstrap_mean_ci95`), in the shape of
    :func:`paired_difference`, plus ``"method": "paired bootstrap"``.

    For convergence times restricted to the horizon: their differences are bounded by the horizon
    and skewed (many ties at 0 where both failed), which a t-interval ignores.
    """
    first, second = np.asarray(a, dtype=float).reshape(-1), np.asarray(b, dtype=float).reshape(-1)
    if first.shape != second.shape:
        raise ValueError(f"paired_bootstrap_difference: a {first.shape} and b {second.shape} differ in length (one value per seed)")
    diff = (first - second) * scale
    block = {**estimate(*bootstrap_mean_ci95(diff)), "n": int(diff.size)}
    low, high = block["ci95"]
    block["significant"] = bool(low is not None and high is not None and (low > 0 or high < 0))
    block["method"] = "paired bootstrap"
    return block


def paired_bootstrap_p_value(a: Sequence[float], b: Sequence[float]) -> float:
    """Two-sided p-value of "the mean per-seed difference ``a - b`` is 0" from the paired
    bootstrap of :func:`paired_bootstrap_difference` (same resamples, same seed): twice the
    smaller share of resampled means on either side of 0 (at least one side includes 0), capped
    at 1.  All differences equal give 1 for 0, else 0 (nothing to resample)."""
    first, second = np.asarray(a, dtype=float).reshape(-1), np.asarray(b, dtype=float).reshape(-1)
    if first.shape != second.shape or first.size == 0:
        raise ValueError(f"paired_bootstrap_p_value: a {first.shape} and b {second.shape} must be equal, non-empty (one value per seed)")
    diff = first - second
    if not np.isfinite(diff).all():
        raise ValueError("paired_bootstrap_p_value: every value must be finite")
    if np.ptp(diff) == 0.0:
        return 1.0 if diff[0] == 0.0 else 0.0
    result = bootstrap(
        (diff,), np.mean, n_resamples=BOOTSTRAP_RESAMPLES, confidence_level=0.95, method="percentile",
        vectorized=True, rng=np.random.default_rng(BOOTSTRAP_SEED),
    )
    means = np.asarray(result.bootstrap_distribution)
    return float(min(1.0, 2.0 * min(np.mean(means <= 0.0), np.mean(means >= 0.0))))


def km_median_block(summary: dict[str, float]) -> dict[str, Any]:
    """The Kaplan-Meier median of a :func:`censored_convergence` summary as JSON:
    ``{"median", "ci95": [low, high], "horizon_s"}``, ``None`` for "beyond the horizon"."""
    return {
        "median": finite_or_none(summary["km_median_time_s"]),
        "ci95": [finite_or_none(summary["km_median_ci95_low_s"]), finite_or_none(summary["km_median_ci95_high_s"])],
        "horizon_s": summary["horizon_s"],
        "method": "Kaplan-Meier, right-censored at the horizon; log-log band",
    }


# ----------------------------------------------------------------------------------------------
# Paired proportions and many tests at once
# ----------------------------------------------------------------------------------------------

NEWCOMBE_METHOD = "Newcombe (1998) paired square-and-add, Wilson score (method 10)"
"""What :func:`paired_success_difference` writes as its block's ``method``."""


def newcombe_paired_ci95(both: int, first_only: int, second_only: int, neither: int) -> tuple[float, float, float]:
    """Difference of two paired proportions and its 95 % interval: ``(difference, low, high)``.

    The counts of a paired 2 x 2 table over n pairs (seeds): ``both`` succeed, ``first_only``,
    ``second_only``, ``neither``; the difference is ``(first_only - second_only) / n``, first
    minus second.  Newcombe, R. G. (1998), "Improved confidence intervals for the difference
    between binomial proportions based on paired data", Statistics in Medicine 17, 2635-2650,
    method 10: the Wilson score intervals ``(l1, u1)``, ``(l2, u2)`` of the two proportions
    (:func:`wilson_ci95`, scipy) are combined by square-and-add with the correlation of the table,
    ``phi = C / sqrt((a+b)(c+d)(a+c)(b+d))`` where ``C = ad - bc - n/2`` if ``ad - bc > n/2``,
    0 if ``0 <= ad - bc <= n/2``, ``ad - bc`` if negative, and 0 when a margin is empty:

        low  = d - sqrt((p1 - l1)^2 + (u2 - p2)^2 - 2 phi (p1 - l1)(u2 - p2))
        high = d + sqrt((p2 - l2)^2 + (u1 - p1)^2 - 2 phi (p2 - l2)(u1 - p1))

    (as in Fagerland, Lydersen and Laake, "Statistical Analysis of Contingency Tables", 2017,
    ch. 8), clipped to [-1, 1].  No pairs give three nans.
    """
    counts = (both, first_only, second_only, neither)
    if any(int(k) != k or k < 0 for k in counts):
        raise ValueError(f"newcombe_paired_ci95: counts must be integers >= 0, got {counts}")
    a, b, c, d = (int(k) for k in counts)
    n = a + b + c + d
    if n == 0:
        return math.nan, math.nan, math.nan
    p1, p2 = (a + b) / n, (a + c) / n
    l1, u1 = wilson_ci95(a + b, n)
    l2, u2 = wilson_ci95(a + c, n)
    margins = (a + b) * (c + d) * (a + c) * (b + d)
    excess = a * d - b * c
    if margins == 0 or 0 <= excess <= n / 2:
        phi = 0.0
    else:
        phi = (excess - n / 2 if excess > 0 else excess) / math.sqrt(margins)
    difference = p1 - p2
    # the radicands are sums of squares less 2 phi x y with |phi| <= 1: >= 0 up to rounding
    below = math.sqrt(max((p1 - l1) ** 2 + (u2 - p2) ** 2 - 2 * phi * (p1 - l1) * (u2 - p2), 0.0))
    above = math.sqrt(max((p2 - l2) ** 2 + (u1 - p1) ** 2 - 2 * phi * (p2 - l2) * (u1 - p1), 0.0))
    return difference, max(difference - below, -1.0), min(difference + above, 1.0)


def paired_success_difference(a: Sequence[float], b: Sequence[float]) -> dict[str, Any]:
    """Per-seed difference of success flags ``a - b`` (1 settled, 0 not; ``a[k]`` and ``b[k]``
    from the same seed) in the shape of :func:`paired_difference`, with Newcombe's paired interval
    (:func:`newcombe_paired_ci95`, within [-1, 1]) and ``"method"``: :data:`NEWCOMBE_METHOD`."""
    first = np.asarray(a, dtype=float).reshape(-1)
    second = np.asarray(b, dtype=float).reshape(-1)
    if first.shape != second.shape:
        raise ValueError(f"paired_success_difference: a {first.shape} and b {second.shape} differ in length (one flag per seed)")
    if not np.all(np.isin(first, (0.0, 1.0))) or not np.all(np.isin(second, (0.0, 1.0))):
        raise ValueError("paired_success_difference: every flag must be 0 or 1")
    ok_a, ok_b = first == 1.0, second == 1.0
    counts = (int(np.sum(ok_a & ok_b)), int(np.sum(ok_a & ~ok_b)), int(np.sum(~ok_a & ok_b)), int(np.sum(~ok_a & ~ok_b)))
    block = {**estimate(*newcombe_paired_ci95(*counts)), "n": int(first.size)}
    low, high = block["ci95"]
    block["significant"] = bool(low is not None and high is not None and (low > 0 or high < 0))
    block["method"] = NEWCOMBE_METHOD
    block["table"] = {"both": counts[0], "first_only": counts[1], "second_only": counts[2], "neither": counts[3]}
    return block


def benjamini_hochberg(p_values: Sequence[float], q: float = 0.05) -> np.ndarray:
    """Which of the tests with ``p_values`` survive the Benjamini-Hochberg procedure at false
    discovery rate ``q``: a bool array in their order.  A test survives when its BH-adjusted
    p-value (``scipy.stats.false_discovery_control(p, method="bh")``) is <= q, i.e. when
    ``p_(i) <= q i / m`` holds for its rank i or a larger one (Benjamini and Hochberg 1995)."""
    p = np.asarray(p_values, dtype=float).reshape(-1)
    if not 0.0 < q < 1.0:
        raise ValueError(f"benjamini_hochberg: q = {q} must be in (0, 1)")
    if p.size == 0:
        return np.zeros(0, dtype=bool)
    if not np.all((p >= 0.0) & (p <= 1.0)):
        raise ValueError("benjamini_hochberg: every p-value must be in [0, 1]")
    return false_discovery_control(p, method="bh") <= q


def p_value_from_interval(mean: float, low: float, high: float, n: int, distribution: str = "t") -> float:
    """Two-sided p-value of "the mean is 0" recovered from a reported 95 % interval.

    The standard error is the half-width over the 97.5 % quantile: of Student's t with n - 1
    degrees of freedom (``distribution="t"``: exact for a :func:`paired_difference` block) or of
    the normal (``"normal"``: an approximation, for bootstrap intervals).  An interval without
    width gives 1 for a mean of 0, else 0.
    """
    if distribution not in ("t", "normal"):
        raise ValueError(f"p_value_from_interval: distribution {distribution!r} must be 't' or 'normal'")
    if not all(math.isfinite(x) for x in (mean, low, high)) or high < low:
        raise ValueError(f"p_value_from_interval: need finite low <= high, got mean {mean}, [{low}, {high}]")
    if distribution == "t" and n < 2:
        raise ValueError(f"p_value_from_interval: n = {n}: a t-interval needs n >= 2")
    dist = _student_t(n - 1) if distribution == "t" else _normal()
    standard_error = (high - low) / (2.0 * float(dist.ppf(0.975)))
    if standard_error == 0.0:
        return 1.0 if mean == 0.0 else 0.0
    return float(2.0 * dist.sf(abs(mean) / standard_error))


def _iqm_along(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """The interquartile mean along ``axis`` (:func:`iqm_ci95`'s, ``trim_mean(x, 0.25)``)."""
    return trim_mean(x, 0.25, axis=axis)


UNPAIRED_STATISTICS = {"mean": np.mean, "iqm": _iqm_along}
"""The statistics :func:`unpaired_bootstrap_difference` takes the difference of."""


def unpaired_bootstrap_difference(a: Sequence[float], b: Sequence[float], statistic: str = "mean",
                                  reps: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED) -> dict[str, Any]:
    """``statistic(a) - statistic(b)`` of two groups that nothing pairs (one value per training run
    of two tracks), with a 95 % percentile bootstrap interval that resamples each group with
    replacement on its own (``scipy.stats.bootstrap``, ``paired=False``, ``reps`` resamples from
    ``np.random.default_rng(seed)``) and the two-sided bootstrap p-value of "the difference is 0"
    from the same resamples: ``2 min(share <= 0, share >= 0)``, at most 1.  ``statistic`` is
    ``"mean"`` or ``"iqm"`` (:data:`UNPAIRED_STATISTICS`).  Every value of both groups equal
    leaves nothing to resample: the interval is the difference itself and ``p`` is 1 for a
    difference of 0, else 0.

    Returns ``{"mean", "ci95": [low, high], "n": [len(a), len(b)], "p", "significant",
    "statistic", "method"}``; ``mean`` is the difference (the key :func:`stat` uses), and
    ``significant`` whether the interval excludes 0."""
    if statistic not in UNPAIRED_STATISTICS:
        raise ValueError(f"unpaired_bootstrap_difference: statistic {statistic!r}; allowed: {', '.join(UNPAIRED_STATISTICS)}")
    first, second = np.asarray(a, dtype=float).reshape(-1), np.asarray(b, dtype=float).reshape(-1)
    if first.size == 0 or second.size == 0 or not (np.isfinite(first).all() and np.isfinite(second).all()):
        raise ValueError(f"unpaired_bootstrap_difference: need two non-empty groups of finite values, got "
                         f"{first.tolist()} and {second.tolist()}")
    if isinstance(reps, bool) or not isinstance(reps, int) or reps < 1:
        raise ValueError(f"unpaired_bootstrap_difference: reps = {reps!r} must be an integer >= 1 (resamples)")
    function = UNPAIRED_STATISTICS[statistic]
    difference = float(function(first) - function(second))
    sizes = [int(first.size), int(second.size)]
    if np.ptp(first) == 0.0 and np.ptp(second) == 0.0:
        low = high = difference
        p = 1.0 if difference == 0.0 else 0.0
    else:
        # a group of one value resamples to itself; scipy wants two values a group, and two copies resample the same
        first, second = (np.repeat(g, 2) if g.size == 1 else g for g in (first, second))
        result = bootstrap((first, second), lambda x, y, axis=-1: function(x, axis=axis) - function(y, axis=axis),
                           n_resamples=reps, confidence_level=0.95, method="percentile", paired=False, vectorized=True,
                           rng=np.random.default_rng(seed))
        low, high = float(result.confidence_interval.low), float(result.confidence_interval.high)
        resampled = np.asarray(result.bootstrap_distribution)
        p = float(min(1.0, 2.0 * min(np.mean(resampled <= 0.0), np.mean(resampled >= 0.0))))
    return {"mean": difference, "ci95": [low, high], "n": sizes, "p": p,
            "significant": bool(low > 0 or high < 0), "statistic": statistic,
            "method": "unpaired percentile bootstrap, each group resampled on its own"}
