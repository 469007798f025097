"""Closed-form checks of the censored convergence statistics (experiments.stats): Kaplan-Meier
median and interval, bootstrap intervals that never go below 0, paired bootstrap differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments import stats as st


def test_km_without_censoring_is_the_empirical_median():
    for times in ([3.0, 1.0, 2.0], [1.0, 2.0, 3.0, 4.0], [5.5, 0.5, 7.0, 2.0, 9.0, 1.0]):
        curve = st.kaplan_meier(times)
        assert curve.median_s == pytest.approx(float(np.median(times)))
        # no censoring: S drops by 1/n at each time
        n = len(times)
        assert curve.survival == pytest.approx(1.0 - np.arange(1, n + 1) / n)


def test_km_hand_computed_example_with_censoring():
    # events at 2, 4, 6; censored at 3 and 5.  At risk: 5 at t=2, 3 at t=4, 1 at t=6, so
    # S(2) = 4/5, S(4) = 4/5 * 2/3 = 8/15, S(6) = 8/15 * 0 = 0: the median is 6 (first S <= 0.5).
    curve = st.kaplan_meier([2.0, 4.0, 6.0], [3.0, 5.0])
    assert list(curve.times_s) == [2.0, 3.0, 4.0, 5.0, 6.0]
    assert curve.survival == pytest.approx([0.8, 0.8, 8 / 15, 8 / 15, 0.0])
    assert curve.median_s == 6.0
    # ignoring the censoring (median of the events alone, or censorings read as events) gives 4
    assert float(np.median([2.0, 4.0, 6.0])) == 4.0 != curve.median_s
    assert float(np.median([2.0, 3.0, 4.0, 5.0, 6.0])) == 4.0 != curve.median_s
    # three events: the band never reaches 0.5 from above before the end, the interval is open
    assert curve.median_ci95_low_s <= curve.median_s
    assert curve.median_ci95_high_s == math.inf


def test_km_median_exactly_half_takes_the_midpoint_or_is_beyond():
    # 3 of 4 converge: S(2) = 0.5 exactly until 3: the median is 2.5 (= the restricted median)
    summary = st.censored_convergence([1.0, 2.0, 3.0, math.nan], [True, True, True, False], episode_length_s=10.0)
    assert summary["km_median_time_s"] == pytest.approx(2.5)
    # exactly half converge: S stays 0.5 to the horizon, the median is beyond it
    summary = st.censored_convergence([1.0, 2.0, math.nan, math.nan], [True, True, False, False], episode_length_s=10.0)
    assert summary["km_median_time_s"] == math.inf


def test_censored_convergence_km_respects_censoring_at_the_horizon():
    # 3 of 5 converge by 10 s: S(1) = .8, S(2) = .6, S(3) = .4, so the median is 3 s; the median
    # of the converged times alone would be 2 s
    times = [1.0, 2.0, 3.0, math.nan, math.nan]
    summary = st.censored_convergence(times, [True, True, True, False, False], episode_length_s=10.0)
    assert summary["km_median_time_s"] == 3.0
    assert summary["km_median_ci95_low_s"] <= 3.0 <= summary["km_median_ci95_high_s"]
    # 60 % success, of which the lower Wilson end is below 0.5: the interval is open to the horizon
    assert summary["success_ci95_low"] < 0.5
    assert summary["km_median_ci95_high_s"] == math.inf
    assert summary["horizon_s"] == 10.0


def test_censored_convergence_median_interval_on_a_larger_sample():
    # 30 episodes converge at 1..30 s, 10 never do (horizon 60 s): S(t) = 1 - t / 40 for t <= 30,
    # S(20) = 0.5 exactly until 21: the median is 20.5 s; the interval brackets it, inside 0..60
    times = [*np.arange(1.0, 31.0), *[math.nan] * 10]
    flags = [True] * 30 + [False] * 10
    summary = st.censored_convergence(times, flags, episode_length_s=60.0)
    assert summary["km_median_time_s"] == pytest.approx(20.5)
    low, high = summary["km_median_ci95_low_s"], summary["km_median_ci95_high_s"]
    assert 0.0 < low < 20.5 < high < 60.0
    # the pointwise log-log band at those ends (from scipy) is the one that crosses 0.5
    curve = st.kaplan_meier(np.arange(1.0, 31.0), [60.0] * 10)
    k_low, k_high = list(curve.times_s).index(low), list(curve.times_s).index(high)
    assert curve.band_low[k_low] <= 0.5 < curve.band_low[k_low - 1]
    assert curve.band_high[k_high] <= 0.5 < curve.band_high[k_high - 1]


def test_nothing_converged_gives_beyond_the_horizon():
    summary = st.censored_convergence([math.nan] * 4, [False] * 4, episode_length_s=30.0)
    assert summary["km_median_time_s"] == math.inf
    assert summary["km_median_ci95_low_s"] == math.inf and summary["km_median_ci95_high_s"] == math.inf
    block = st.km_median_block(summary)
    assert block["median"] is None and block["ci95"] == [None, None]
    assert summary["restricted_mean_ci95_low_s"] == summary["restricted_mean_ci95_high_s"] == 30.0


def test_time_intervals_never_go_below_zero():
    # skewed: many fast settlings, a few at the horizon; a t-interval of the converged-only mean
    # reaches below 0 here, the bootstrap never does
    times = [0.1, 0.1, 0.2, 0.1, 55.0, math.nan, math.nan, 0.3]
    flags = [not math.isnan(t) for t in times]
    summary = st.censored_convergence(times, flags, episode_length_s=60.0)
    t_mean, t_low, _ = st.mean_ci95([t for t in times if not math.isnan(t)])
    assert t_low < 0.0  # the old interval
    for key in ("time_converged_ci95_low_s", "restricted_mean_ci95_low_s", "km_median_ci95_low_s"):
        assert summary[key] >= 0.0, key
    assert summary["time_converged_ci95_high_s"] <= 55.0
    assert summary["restricted_mean_ci95_high_s"] <= 60.0
    assert summary["time_converged_mean_s"] == pytest.approx(t_mean)


def test_bootstrap_is_seeded_and_uses_no_global_state():
    values = [3.0, 7.0, 1.0, 12.0, 5.0, 60.0, 60.0]
    first = st.bootstrap_mean_ci95(values)
    np.random.seed(1)  # the global state must not matter
    np.random.random(10)
    assert st.bootstrap_mean_ci95(values) == first
    mean, low, high = first
    assert mean == pytest.approx(np.mean(values))
    assert min(values) <= low < mean < high <= max(values)
    assert st.bootstrap_mean_ci95([4.0]) == (4.0, 4.0, 4.0)
    assert st.bootstrap_mean_ci95([2.0, 2.0]) == (2.0, 2.0, 2.0)
    assert all(math.isnan(v) for v in st.bootstrap_mean_ci95([]))


def test_paired_bootstrap_difference():
    a = np.array([10.0, 12.0, 9.0, 60.0, 11.0, 8.0])
    b = a + 5.0  # a is 5 s faster on every seed: no spread in the differences
    block = st.paired_bootstrap_difference(a, b)
    assert block["mean"] == -5.0 and block["ci95"] == [-5.0, -5.0] and block["significant"] is True
    assert block["method"] == "paired bootstrap" and block["n"] == 6
    # pairing matters: shuffled b would blur the difference; here the per-seed noise is small
    rng = np.random.default_rng(0)
    b = a + 2.0 + rng.normal(0.0, 0.3, a.size)
    paired = st.paired_bootstrap_difference(a, b)
    assert paired["significant"] is True and paired["ci95"][1] < 0.0
    mixed = st.paired_bootstrap_difference([1.0, 2.0, 3.0], [2.0, 1.0, 3.5])
    assert mixed["significant"] is False
    with pytest.raises(ValueError, match="differ in length"):
        st.paired_bootstrap_difference([1.0, 2.0], [1.0])
