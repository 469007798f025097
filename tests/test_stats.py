"""Tests of experiments.stats: cross-seed statistics (intervals, censored convergence, JSON blocks)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from experiments import stats as st
from swarm_env.metrics import EpisodeSummary


def test_mean_ci95_against_scipy():
    values = np.array([2.1, 2.5, 1.9, 3.0, 2.2, 2.8])
    mean, low, high = st.mean_ci95(values)
    ref_low, ref_high = stats.t.interval(
        0.95, len(values) - 1, loc=values.mean(), scale=stats.sem(values)
    )
    assert mean == pytest.approx(values.mean())
    assert (low, high) == (pytest.approx(ref_low), pytest.approx(ref_high))


def test_mean_ci95_edges_and_nan():
    assert st.mean_ci95([4.0]) == (4.0, 4.0, 4.0)
    assert all(math.isnan(v) for v in st.mean_ci95([]))
    assert all(math.isnan(v) for v in st.mean_ci95([1.0, math.nan, 3.0]))
    mean, low, high = st.mean_ci95([1.0, math.nan, 3.0], omit_nan=True)
    assert mean == 2.0
    reference = stats.t.interval(0.95, 1, loc=2.0, scale=stats.sem([1.0, 3.0]))
    assert (low, high) == pytest.approx(reference)


def test_censored_convergence_never_averages_only_successes():
    times = [5.0, math.nan, math.nan, math.nan]
    converged = [True, False, False, False]
    summary = st.censored_convergence(times, converged, episode_length_s=60.0)
    assert summary["success_fraction"] == 0.25
    assert summary["n_episodes"] == 4 and summary["n_converged"] == 1
    assert summary["time_converged_mean_s"] == 5.0
    assert summary["restricted_mean_time_s"] == pytest.approx((5.0 + 3 * 60.0) / 4)
    assert summary["restricted_mean_time_s"] > summary["time_converged_mean_s"]
    low, high = summary["success_ci95_low"], summary["success_ci95_high"]
    assert 0.0 < low < 0.25 < high < 1.0
    ref = stats.binomtest(1, 4).proportion_ci(0.95, method="wilson")
    assert (low, high) == (pytest.approx(ref.low), pytest.approx(ref.high))


def test_censored_convergence_no_successes_and_bad_input():
    summary = st.censored_convergence([math.nan] * 3, [False] * 3, episode_length_s=30.0)
    assert summary["success_fraction"] == 0.0
    assert math.isnan(summary["time_converged_mean_s"])
    assert summary["restricted_mean_time_s"] == 30.0
    with pytest.raises(ValueError, match="exceeds"):
        st.censored_convergence([40.0], [True], episode_length_s=30.0)
    with pytest.raises(ValueError, match="finite"):
        st.censored_convergence([math.nan], [True], episode_length_s=30.0)


def test_restricted_median_counts_censored_episodes_at_the_horizon():
    def summary(t):
        return EpisodeSummary(0.0, 0.0, 0.0, t, not math.isnan(t), 0.0, 0, 0, 1.0, 0.0)

    nan = float("nan")
    # 3 of 5 converged: the median is the 3rd smallest time, censored runs count as +inf
    assert st.restricted_median([summary(x) for x in (9.0, nan, 2.0, nan, 4.0)], 60.0) == 9.0
    # half or fewer converged: the median lies beyond the horizon
    assert st.restricted_median([summary(x) for x in (1.0, nan)], 60.0) is None
    assert st.restricted_median([summary(x) for x in (1.0, 2.0, 3.0, 50.0)], 60.0) == 2.5


def test_stat_block_is_json_ready_and_scaled():
    assert st.stat([0.01, 0.03], 100.0) == {
        "mean": pytest.approx(2.0),
        "ci95": [pytest.approx(2.0 - 12.706204736174707), pytest.approx(2.0 + 12.706204736174707)],
        "n": 2,
    }
    assert st.stat([]) == {"mean": None, "ci95": [None, None], "n": 0}
    assert st.stat([5.0]) == {"mean": 5.0, "ci95": [5.0, 5.0], "n": 1}
    assert st.stat([1.0, math.nan]) == {"mean": None, "ci95": [None, None], "n": 2}


def test_paired_difference_is_per_seed():
    a, b = [3.0, 5.0, 4.0], [1.0, 2.0, 2.5]  # differences 2, 3, 1.5: all positive
    block = st.paired_difference(a, b, scale=10.0)
    assert block["n"] == 3 and block["mean"] == pytest.approx(65.0 / 3)
    assert block["significant"] is True and block["ci95"][0] > 0
    noisy = st.paired_difference([1.0, 2.0, 3.0], [2.0, 1.0, 3.5])
    assert noisy["significant"] is False and noisy["ci95"][0] < 0 < noisy["ci95"][1]
    assert st.paired_difference([1.0], [1.0])["significant"] is False  # one seed: no interval
