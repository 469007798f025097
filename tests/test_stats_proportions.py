"""Tests of experiments.stats' paired-proportion interval (Newcombe 1998), Benjamini-Hochberg and
p-values recovered from reported intervals: published values, closed forms and properties."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy import stats

from experiments import stats as st


def test_newcombe_matches_the_published_cavo_example():
    # Fagerland, Lydersen and Laake (2017), ch. 8: complete response before / after consolidation
    # therapy (Cavo et al. 2012), table [[59, 6], [16, 80]]: -0.0621 (95 % CI -0.1186 to -0.0046)
    difference, low, high = st.newcombe_paired_ci95(59, 6, 16, 80)
    assert difference == pytest.approx(-10 / 161)
    assert round(low, 4) == -0.1186 and round(high, 4) == -0.0046


def test_newcombe_without_correlation_is_square_and_add_of_wilson():
    # ad - bc = 5 * 5 - 5 * 5 = 0: phi = 0, the interval is the plain square-and-add
    a, b, c, d = 5, 5, 5, 5
    n = a + b + c + d
    l1, u1 = stats.binomtest(a + b, n).proportion_ci(method="wilson")
    l2, u2 = stats.binomtest(a + c, n).proportion_ci(method="wilson")
    p1, p2 = (a + b) / n, (a + c) / n
    difference, low, high = st.newcombe_paired_ci95(a, b, c, d)
    assert difference == 0.0
    assert low == pytest.approx(-math.hypot(p1 - l1, u2 - p2))
    assert high == pytest.approx(math.hypot(p2 - l2, u1 - p1))


def test_newcombe_is_mirrored_when_the_two_are_swapped_and_stays_in_bounds():
    for a, b, c, d in itertools.product(range(0, 5), repeat=4):
        if a + b + c + d == 0:
            continue
        difference, low, high = st.newcombe_paired_ci95(a, b, c, d)
        back, back_low, back_high = st.newcombe_paired_ci95(a, c, b, d)
        assert -1.0 <= low <= difference <= high <= 1.0
        assert (back, back_low, back_high) == pytest.approx((-difference, -high, -low))


def test_positive_correlation_narrows_the_interval():
    # same margins (12/20 against 8/20), concordant pairs against discordant ones
    _, low_corr, high_corr = st.newcombe_paired_ci95(8, 4, 0, 8)
    _, low_ind, high_ind = st.newcombe_paired_ci95(5, 7, 3, 5)
    assert high_corr - low_corr < high_ind - low_ind


def test_the_v1_t_interval_case_that_left_one_stays_within_one():
    # 17 seeds settle only under the first schedule, 3 under both: +0.85, t-interval [0.62, 1.08]
    first = [1.0] * 20
    second = [0.0] * 17 + [1.0] * 3
    t_block = st.paired_difference(first, second)
    assert t_block["ci95"][1] > 1.0
    block = st.paired_success_difference(first, second)
    assert block["mean"] == pytest.approx(0.85) and block["ci95"][1] <= 1.0 and block["significant"]
    assert block["table"] == {"both": 3, "first_only": 17, "second_only": 0, "neither": 0}
    assert block["method"] == st.NEWCOMBE_METHOD and block["n"] == 20


def test_paired_success_difference_pairs_seed_by_seed():
    # same margins, different pairing: the table (and so the interval) must follow the seeds
    together = st.paired_success_difference([1, 1, 0, 0, 1, 0], [1, 1, 0, 0, 0, 0])
    crossed = st.paired_success_difference([1, 1, 0, 0, 1, 0], [0, 0, 1, 0, 0, 0])
    assert together["table"] == {"both": 2, "first_only": 1, "second_only": 0, "neither": 3}
    assert crossed["table"] == {"both": 0, "first_only": 3, "second_only": 1, "neither": 2}
    assert together["mean"] == pytest.approx(1 / 6) and crossed["mean"] == pytest.approx(2 / 6)


@pytest.mark.parametrize("bad, words", [((1, -1, 0, 0), "integers >= 0"), ((1.5, 0, 0, 0), "integers >= 0")])
def test_newcombe_refuses_bad_counts(bad, words):
    with pytest.raises(ValueError, match=words):
        st.newcombe_paired_ci95(*bad)


def test_paired_success_difference_refuses_non_flags_and_unequal_lengths():
    with pytest.raises(ValueError, match="0 or 1"):
        st.paired_success_difference([0.5, 1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="differ in length"):
        st.paired_success_difference([1.0], [1.0, 0.0])
    assert all(math.isnan(v) for v in st.newcombe_paired_ci95(0, 0, 0, 0))


def test_benjamini_hochberg_step_up_by_hand():
    # m = 5, q = 0.05: thresholds q i / m = 0.01, 0.02, 0.03, 0.04, 0.05.  The largest rank with
    # p_(i) <= q i / m is 3 (0.028 <= 0.03), so ranks 1-3 survive, rank 2 (0.025 > 0.02) included:
    # the step-up, which a test of each p against its own threshold would miss
    p = [0.2, 0.025, 0.001, 0.5, 0.028]
    assert st.benjamini_hochberg(p).tolist() == [False, True, True, False, True]
    # Bonferroni (0.01) would keep only 0.001: BH is between it and no correction
    assert st.benjamini_hochberg([0.04, 0.5], q=0.05).tolist() == [False, False]
    assert st.benjamini_hochberg([]).size == 0


def test_benjamini_hochberg_refuses_bad_input():
    with pytest.raises(ValueError, match="in \\[0, 1\\]"):
        st.benjamini_hochberg([0.1, 1.2])
    with pytest.raises(ValueError, match="q = 0"):
        st.benjamini_hochberg([0.1], q=0.0)


def test_p_value_from_a_t_interval_is_the_t_test():
    rng = np.random.default_rng(3)
    diff = rng.normal(0.4, 1.0, size=12)
    block = st.paired_difference(diff, np.zeros(12))
    recovered = st.p_value_from_interval(block["mean"], *block["ci95"], block["n"])
    assert recovered == pytest.approx(stats.ttest_1samp(diff, 0.0).pvalue, rel=1e-9)
    # a normal interval mean +- 1.96 se has p = 0.05 at its edge
    z = stats.norm.ppf(0.975)
    assert st.p_value_from_interval(z, 0.0, 2 * z, 20, distribution="normal") == pytest.approx(0.05)
    assert st.p_value_from_interval(0.0, 0.0, 0.0, 20) == 1.0 and st.p_value_from_interval(2.0, 2.0, 2.0, 20) == 0.0
    with pytest.raises(ValueError, match="distribution"):
        st.p_value_from_interval(0.0, -1.0, 1.0, 20, distribution="z")


def test_paired_bootstrap_p_value_agrees_with_its_interval():
    rng = np.random.default_rng(5)
    base = rng.uniform(20.0, 60.0, size=20)
    shifted = base + rng.normal(8.0, 4.0, size=20)  # clearly later: p tiny, interval above 0
    assert st.paired_bootstrap_p_value(shifted, base) < 0.01
    assert st.paired_bootstrap_difference(shifted, base)["ci95"][0] > 0
    noise = base + rng.normal(0.0, 4.0, size=20)
    p = st.paired_bootstrap_p_value(noise, base)
    low, high = st.paired_bootstrap_difference(noise, base)["ci95"]
    assert (p < 0.05) == (low > 0 or high < 0) or abs(p - 0.05) < 0.01  # same resamples: they agree
    # mirror: swapping a and b gives the same p
    assert st.paired_bootstrap_p_value(base, noise) == pytest.approx(p, abs=2e-4)
    assert st.paired_bootstrap_p_value([1.0, 1.0], [1.0, 1.0]) == 1.0
    assert st.paired_bootstrap_p_value([2.0, 2.0], [1.0, 1.0]) == 0.0
