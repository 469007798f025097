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


@pytest.mark.parametrize("n", [1, 3, 20])
def test_wilson_bounds_are_exact_at_none_and_all(n):
    low, high = st.wilson_ci95(0, n)
    assert low == 0.0 and 0.0 < high < 1.0  # the hand-written formula gave 5.55e-17 for 0/3
    low, high = st.wilson_ci95(n, n)
    assert high == 1.0 and 0.0 < low < 1.0
    # the two are mirror images, and the closed form z^2 / (n + z^2) at 0 / n
    z = stats.norm.ppf(0.975)
    assert st.wilson_ci95(0, n)[1] == pytest.approx(1.0 - st.wilson_ci95(n, n)[0], rel=1e-12)
    assert st.wilson_ci95(0, n)[1] == pytest.approx(z * z / (n + z * z), rel=1e-12)
    assert all(math.isnan(v) for v in st.wilson_ci95(0, 0))


def test_censored_convergence_gives_a_zero_lower_bound_when_nothing_converged():
    summary = st.censored_convergence([math.nan] * 3, [False] * 3, episode_length_s=30.0)
    assert summary["success_ci95_low"] == 0.0
    assert summary["success_ci95_high"] == pytest.approx(0.5614970317550454, rel=1e-12)


def test_mean_ci95_against_the_closed_form_t_quantiles():
    # t_{0.975} in closed form: df = 1 (Cauchy) tan(pi (q - 1/2)), df = 2 (2q - 1) / sqrt(2 q (1 - q))
    q = 0.975
    mean, low, high = st.mean_ci95([1.0, 3.0])  # mean 2, s = sqrt(2), s / sqrt(n) = 1
    t1 = math.tan(math.pi * (q - 0.5))
    assert mean == 2.0
    assert low == pytest.approx(2.0 - t1, rel=1e-12) and high == pytest.approx(2.0 + t1, rel=1e-12)
    mean, low, high = st.mean_ci95([0.0, 1.0, 2.0])  # mean 1, s = 1, s / sqrt(n) = 1 / sqrt(3)
    t2 = (2 * q - 1) / math.sqrt(2 * q * (1 - q))
    half = t2 / math.sqrt(3.0)
    assert mean == 1.0
    assert low == pytest.approx(1.0 - half, rel=1e-12) and high == pytest.approx(1.0 + half, rel=1e-12)


def test_mean_ci95_of_equal_values_has_no_width():
    assert st.mean_ci95([0.0, 0.0, 0.0]) == (0.0, 0.0, 0.0)
    assert st.mean_ci95([2.5, 2.5]) == (2.5, 2.5, 2.5)


def test_band_is_mean_ci95_per_column():
    rng = np.random.default_rng(3)
    data = rng.normal(size=(6, 4))
    data[:, 2] = 1.5  # no spread: no width
    mean, low, high = st.mean_ci95_band(data)
    for k in range(data.shape[1]):
        ref = st.mean_ci95(data[:, k])
        assert (mean[k], low[k], high[k]) == pytest.approx(ref, rel=1e-12)
    assert low[2] == high[2] == 1.5
    single = st.mean_ci95_band(data[:1])
    assert all(np.array_equal(part, data[0]) for part in single)
