"""The paper runner's claims (``experiments/paper.py``): each claim's cells, its summary on episodes
with closed-form statistics, its rows, and the paper's figures written in one table only.

No episode is run here: the summaries get hand-made digests (test_evaluate.py runs the CLI)."""

from __future__ import annotations

import ast
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from experiments import paper
from experiments.configs import build_config
from swarm_env.metrics import EpisodeSummary

REPO = Path(__file__).resolve().parents[1]
FULL_PLAN = paper.Plan(proposed="potential-field", behavior="behavior-based", leader="leader-follower",
                       long_cycles=paper.LONG, sizes=paper.SCALING_SIZES, short_cycles=None)
"""The run parameters of the published run (not ``--reduced``)."""


def digest(seed: int, *, deviation_m: float = 0.02, shape_error_m: float = 0.01, time_s: float = 10.0,
           converged: bool = True, distance_m: float = 10.0, near_misses: int = 0, collisions: int = 0,
           n_robots: int = 10, duration_s: float = 60.0, mean_deviation_m: float | None = None,
           first_step_near_misses: int = 0) -> paper.Digest:
    """One episode's digest with the given team figures (the deviation series constant at
    ``mean_deviation_m``, default ``deviation_m``)."""
    summary = EpisodeSummary(
        deviation_m=deviation_m, deviation_opt_m=deviation_m, shape_error_m=shape_error_m,
        convergence_time_s=time_s if converged else math.nan, converged=converged,
        distance_travelled_m=distance_m, near_miss_events=near_misses, collisions=collisions,
        min_separation_m=0.1, inter_node_stability_m=0.0,
    )
    over_time = deviation_m if mean_deviation_m is None else mean_deviation_m
    return paper.Digest(seed=seed, summary=summary, duration_s=duration_s, n_robots=n_robots,
                        deviation_t=np.full(int(duration_s * 10) + 1, over_time),
                        near_miss_first_step=first_step_near_misses)


def claim(key: str) -> paper.Claim:
    return next(c for c in paper.CLAIMS if c.key == key)


def figures(key: str) -> dict:
    return paper.PAPER[key].figures


# ----------------------------------------------------------------------------------------------
# The one table of the paper's figures
# ----------------------------------------------------------------------------------------------


def test_every_claim_has_its_published_figures_and_the_claims_are_in_output_order():
    assert paper.CLAIM_KEYS == ("static_deviation", "square_convergence", "distance_5min", "dense_near_miss",
                                "scaling", "method_comparison")
    assert set(paper.PAPER) == set(paper.CLAIM_KEYS)


def _numbers(value) -> list:
    if isinstance(value, dict):
        return [x for key, v in value.items() for x in (_numbers(key) if key.isdigit() else []) + _numbers(v)]
    return [int(value)] if isinstance(value, str) and value.isdigit() else [value]


@pytest.mark.parametrize("key", sorted(paper.PAPER))
def test_every_published_figure_is_in_the_papers_sentence(key):
    # a figure mistyped in the table no longer matches the paper's own sentence beside it
    published = paper.PAPER[key]
    for figure in _numbers(published.figures):
        word = figure if isinstance(figure, str) else f"{figure:g}"
        assert re.search(rf"(?<![\d.]){re.escape(word)}(?![\d.])", published.text), (key, word)


def _figures_table_lines() -> range:
    tree = ast.parse((REPO / "experiments" / "paper.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.AnnAssign) and getattr(node.target, "id", None) == "PAPER":
            return range(node.lineno, node.end_lineno + 1)
    raise AssertionError("experiments/paper.py has no PAPER table")


def test_the_papers_decimal_figures_are_written_only_in_the_figures_table():
    # 2.3, 5.7, 12.3, 18.7 and 5.2 (and the derived -6.4 and 0.78) anywhere else in experiments/
    # would be a second copy of the paper's numbers
    decimals = sorted({f"{x:g}" for p in paper.PAPER.values() for x in _numbers(p.figures)
                       if isinstance(x, float) and x != int(x)})
    assert decimals == ["12.3", "18.7", "2.3", "5.2", "5.7"]
    pattern = re.compile(r"(?<![\w.])(" + "|".join(re.escape(d) for d in [*decimals, "6.4", "0.78"]) + r")(?![\w.])")
    table = _figures_table_lines()
    stray = [
        f"{path.relative_to(REPO)}:{number}: {line.strip()}"
        for path in sorted((REPO / "experiments").rglob("*.py"))
        for number, line in enumerate(path.read_text().splitlines(), 1)
        if pattern.search(line) and not (path.name == "paper.py" and path.parent.name == "experiments" and number in table)
    ]
    assert not stray, stray


def test_the_committed_results_carry_the_figures_table_and_regenerate_their_markdown_table():
    # docs/results/paper_table.md is the --markdown output of the run in docs/results/paper.json
    claims = json.loads((REPO / "docs" / "results" / "paper.json").read_text())["claims"]
    for key, published in paper.PAPER.items():
        assert (claims[key]["claim"], claims[key]["paper"]) == (published.text, published.figures), key
    table = paper.format_markdown(paper.summary_rows(claims))
    assert table == (REPO / "docs" / "results" / "paper_table.md").read_text()


# ----------------------------------------------------------------------------------------------
# Cells: which runs each claim needs
# ----------------------------------------------------------------------------------------------

TWO_WAY = {  # claim: (scenario, horizon in s) of the published run
    "static_deviation": ("four_nodes_10", 60.0),
    "square_convergence": ("square_10", 60.0),
    "distance_5min": ("four_nodes_10", 300.0),
    "dense_near_miss": ("dense_20", 60.0),
}


def _horizon_s(cell: paper.Cell) -> float:
    config = build_config(cell.scenario, cell.overrides)
    return config.episode.max_cycles * config.physics.dt_s


def _activation(cell: paper.Cell) -> str:
    return build_config(cell.scenario, cell.overrides).activation.activation.value


@pytest.mark.parametrize("key", sorted(TWO_WAY))
def test_a_two_way_claim_runs_the_proposed_method_on_its_scenario_under_each_activation(key):
    scenario, horizon_s = TWO_WAY[key]
    cells = claim(key).cells(FULL_PLAN)
    assert list(cells) == ["alternating", "simultaneous"]
    for mode, cell in cells.items():
        assert (cell.scenario, cell.policy, _activation(cell)) == (scenario, "potential-field", mode)
        assert _horizon_s(cell) == pytest.approx(horizon_s)


def test_scaling_runs_every_size_for_300_s_under_each_activation_and_the_one_node_case():
    cells = claim("scaling").cells(FULL_PLAN)
    expected = [f"n{n}_{mode}" for n in (4, 10, 20, 50, 100) for mode in ("alternating", "simultaneous")]
    assert list(cells) == expected + ["one_node_4_alternating", "one_node_4_simultaneous"]
    for name, cell in cells.items():
        config = build_config(cell.scenario, cell.overrides)
        n = 4 if name.startswith("one_node") else int(name[1:].split("_")[0])
        assert config.n_robots == n, name
        assert cell.scenario == ("one_node_4" if name.startswith("one_node") else "four_nodes_10"), name
        assert (_activation(cell), _horizon_s(cell)) == (name.rsplit("_", 1)[1], pytest.approx(300.0)), name


def test_the_method_comparison_runs_each_controller_under_each_activation_for_60_s():
    plan = paper.Plan(proposed="P", behavior="B", leader="L", long_cycles=3000, sizes=(4,), short_cycles=None)
    cells = claim("method_comparison").cells(plan)
    policies = {"proposed": "P", "behavior_based": "B", "leader_follower": "L"}
    assert list(cells) == [f"{role}_{mode}" for role in policies for mode in ("alternating", "simultaneous")]
    for name, cell in cells.items():
        role, mode = name.rsplit("_", 1)
        assert (cell.scenario, cell.policy, _activation(cell), _horizon_s(cell)) == (
            "four_nodes_10", policies[role], mode, pytest.approx(60.0))


def test_the_reduced_plan_shortens_every_cell():
    plan = paper.Plan(proposed="p", behavior="b", leader="l", long_cycles=30, sizes=(4, 10), short_cycles=20)
    for c in paper.CLAIMS:
        for name, cell in c.cells(plan).items():
            assert _horizon_s(cell) == pytest.approx(3.0 if c.key in ("distance_5min", "scaling") else 2.0), name


# ----------------------------------------------------------------------------------------------
# Summaries: the claim's statistic from its episodes (closed-form cases)
# ----------------------------------------------------------------------------------------------


def test_static_deviation_is_alternating_minus_simultaneous_in_cm_beside_the_papers_ratio():
    data = {
        "alternating": [digest(k, deviation_m=d) for k, d in enumerate((0.01, 0.02, 0.03))],
        "simultaneous": [digest(k, deviation_m=d) for k, d in enumerate((0.05, 0.07, 0.06))],
    }
    published = figures("static_deviation")
    ours = claim("static_deviation").summary(data, published)
    assert ours["alternating"]["deviation_cm"]["mean"] == pytest.approx(2.0)
    assert ours["simultaneous"]["deviation_cm"]["mean"] == pytest.approx(6.0)
    assert ours["paired_difference"]["mean"] == pytest.approx(-4.0)  # (-4 - 5 - 3) / 3 cm
    assert ours["paired_difference"]["significant"]
    assert ours["comparison"] == {"paper_direction": "alternating < simultaneous", "same_direction": True,
                                  "paper_ratio": published["alternating_cm"] / published["simultaneous_cm"],
                                  "our_ratio": pytest.approx(2.0 / 6.0)}
    # the direction comes from the figures it is given, not from a copy of them
    flipped = claim("static_deviation").summary(data, {"alternating_cm": 6.0, "simultaneous_cm": 3.0})
    assert flipped["comparison"]["paper_direction"] == "alternating > simultaneous"
    assert flipped["comparison"]["same_direction"] is False
    assert flipped["comparison"]["paper_ratio"] == 2.0


def test_square_convergence_compares_restricted_times_and_success():
    data = {
        "alternating": [digest(k, time_s=t) for k, t in enumerate((10.0, 20.0, 30.0))],
        "simultaneous": [digest(0, time_s=20.0), digest(1, time_s=30.0), digest(2, converged=False)],
    }
    published = figures("square_convergence")
    ours = claim("square_convergence").summary(data, published)
    # the censored episode counts at the 60 s horizon: (-10 - 10 - 30) / 3
    assert ours["paired_difference_restricted_s"]["mean"] == pytest.approx(-50.0 / 3.0)
    assert ours["paired_difference_success"]["mean"] == pytest.approx(1.0 / 3.0)
    assert ours["alternating"]["restricted_mean_s"]["mean"] == pytest.approx(20.0)
    assert ours["simultaneous"]["restricted_mean_s"]["mean"] == pytest.approx(110.0 / 3.0)
    assert ours["simultaneous"]["success_rate"]["n_converged"] == 2
    assert ours["comparison"]["same_direction_restricted_mean"] is True
    assert ours["comparison"]["paper_ratio"] == published["alternating_s"] / published["simultaneous_s"]
    assert ours["comparison"]["our_ratio_restricted_mean"] == pytest.approx(20.0 / (110.0 / 3.0))


def test_distance_5min_reduction_is_relative_to_the_simultaneous_distance():
    data = {
        "alternating": [digest(k, distance_m=d, duration_s=300.0) for k, d in enumerate((8.0, 9.0, 10.0))],
        "simultaneous": [digest(k, distance_m=10.0, duration_s=300.0) for k in range(3)],
    }
    ours = claim("distance_5min").summary(data, figures("distance_5min"))
    assert ours["reduction_pct_of_means"] == pytest.approx(10.0)  # 1 - 9 / 10
    assert ours["reduction_pct_per_seed"]["mean"] == pytest.approx(10.0)  # (20 + 10 + 0) / 3
    assert ours["paired_difference"]["mean"] == pytest.approx(-1.0)
    assert ours["comparison"]["paper_ratio"] == pytest.approx(1 - figures("distance_5min")["reduction_pct"] / 100)
    assert ours["comparison"]["our_ratio"] == pytest.approx(0.9)


def test_dense_near_miss_counts_events_collisions_and_the_first_step():
    data = {
        "alternating": [digest(k, near_misses=3 + k, collisions=1, first_step_near_misses=2) for k in range(3)],
        "simultaneous": [digest(k, near_misses=10 + 2 * k, collisions=3 + k) for k in range(3)],
    }
    ours = claim("dense_near_miss").summary(data, figures("dense_near_miss"))
    assert ours["paired_difference"]["mean"] == pytest.approx(-8.0)  # 4 - 12
    assert ours["paired_difference_collisions"]["mean"] == pytest.approx(-3.0)  # 1 - 4
    assert ours["alternating"]["near_miss_events_in_step_1"]["mean"] == 2.0
    assert ours["simultaneous"]["near_miss_events_in_step_1"]["mean"] == 0.0
    assert ours["comparison"]["paper_ratio"] == figures("dense_near_miss")["alternating"] / figures(
        "dense_near_miss")["simultaneous"]
    assert ours["comparison"]["same_direction"] is True


def test_scaling_fits_the_log_log_slope_of_the_convergence_times():
    # converged alternating times grow as sqrt(n) (slope 0.5), simultaneous ones are half of them;
    # one alternating episode of n = 16 never settles (counted at the 300 s horizon)
    data = {}
    for n in (4, 16):
        for mode, factor in (("alternating", 2.0), ("simultaneous", 1.0)):
            data[f"n{n}_{mode}"] = [digest(k, n_robots=n, time_s=factor * math.sqrt(n), duration_s=300.0,
                                           converged=not (n == 16 and mode == "alternating" and k == 3))
                                    for k in range(4)]
    for mode, t in (("alternating", 6.0), ("simultaneous", 5.0)):
        data[f"one_node_4_{mode}"] = [digest(k, n_robots=4, time_s=t, duration_s=300.0) for k in range(4)]
    ours = claim("scaling").summary(data, figures("scaling"))
    assert ours["sizes"] == [4, 16]
    assert ours["alternating_loglog_slope_converged"] == pytest.approx(0.5)  # 4 s -> 8 s
    assert ours["alternating_loglog_slope_median"] == pytest.approx(0.5)  # median of 8, 8, 8, 300
    assert ours["alternating_loglog_slope_restricted"] == pytest.approx(math.log(81.0 / 4.0) / math.log(4.0))
    assert ours["simultaneous_loglog_slope_restricted"] == pytest.approx(0.5)
    differences = ours["alternating_minus_simultaneous_restricted_s"]
    assert differences["4"]["mean"] == pytest.approx(2.0)
    assert differences["16"]["mean"] == pytest.approx((3 * 4.0 + 296.0) / 4)
    assert differences["one_node_4"]["mean"] == pytest.approx(1.0)
    published = figures("scaling")["convergence_time_s"]
    assert ours["paper_loglog_slope_4_to_10"] == pytest.approx(
        math.log(published["10"] / published["4"]) / math.log(10 / 4))
    assert ours["alternating"]["16"]["time_converged_s"]["mean"] == pytest.approx(8.0)
    assert ours["alternating"]["16"]["success_rate"]["n_converged"] == 3


def _methods(deviations: dict[str, float]) -> dict[str, list[paper.Digest]]:
    return {f"{role}_{mode}": [digest(k, deviation_m=d + 0.01 * k, shape_error_m=3 * d, mean_deviation_m=2 * d)
                               for k in range(3)]
            for role, d in deviations.items() for mode in ("alternating", "simultaneous")}


def test_method_comparison_ranks_the_controllers_and_differences_the_proposed_one_against_each():
    data = _methods({"proposed": 0.01, "behavior_based": 0.03, "leader_follower": 0.02})
    ours = claim("method_comparison").summary(data, figures("method_comparison"))
    for key, ranking in ours["ranking_lowest_first"].items():
        assert ranking == ["proposed", "leader_follower", "behavior_based"], key
    assert ours["proposed_best_everywhere"] is True
    vs = ours["paired_differences_vs_proposed"]
    assert vs["alternating:deviation_cm"]["proposed_minus_behavior_based"]["mean"] == pytest.approx(-2.0)
    assert vs["simultaneous:mean_deviation_over_time_cm"]["proposed_minus_leader_follower"]["mean"] == pytest.approx(-2.0)
    assert vs["alternating:shape_error_cm"]["proposed_minus_leader_follower"]["mean"] == pytest.approx(-3.0)
    assert ours["proposed_alternating_minus_behavior_based_simultaneous_cm"]["mean"] == pytest.approx(-2.0)
    worse = claim("method_comparison").summary(_methods({"proposed": 0.04, "behavior_based": 0.03,
                                                         "leader_follower": 0.02}), figures("method_comparison"))
    assert worse["proposed_best_everywhere"] is False
    assert worse["paired_differences_vs_proposed"]["simultaneous:deviation_cm"]["proposed_minus_leader_follower"][
        "mean"] == pytest.approx(2.0)


# ----------------------------------------------------------------------------------------------
# Rows: the tables' text
# ----------------------------------------------------------------------------------------------


def test_the_rows_print_the_papers_figures_from_the_table(monkeypatch):
    # other figures in the table show up in the paper column: the rows hold no copy of them
    claims = json.loads((REPO / "docs" / "results" / "paper.json").read_text())["claims"]
    table = dict(paper.PAPER)
    table["static_deviation"] = paper.Published("t", {"alternating_cm": 1.5, "simultaneous_cm": 4.0})
    table["square_convergence"] = paper.Published("t", {"alternating_s": 10.0, "simultaneous_s": 15.5})
    table["distance_5min"] = paper.Published("t", {"reduction_pct": 30.0})
    table["dense_near_miss"] = paper.Published("t", {"alternating": 1, "simultaneous": 7})
    table["scaling"] = paper.Published("t", {"convergence_time_s": {"4": 4.5, "20": 11.0}})
    table["method_comparison"] = paper.Published("t", {"best": "leader_follower"})
    monkeypatch.setattr(paper, "PAPER", table)
    paper_column = {row[0]: row[1] for row in paper.summary_rows(claims)}
    assert paper_column["static_deviation: final deviation, four_nodes_10, alternating vs simultaneous"] == (
        "1.5 cm vs 4 cm")
    assert paper_column["square_convergence: square_10 convergence time, alternating"] == "10 s"
    assert paper_column["square_convergence: square_10 convergence time, simultaneous"] == "15.5 s"
    assert paper_column["square_convergence: alternating - simultaneous, per seed"] == "-5.5 s"
    assert paper_column["distance_5min: team distance in 300 s, four_nodes_10, alternating vs simultaneous"] == (
        "30 % less")
    assert paper_column["dense_near_miss: near-miss events, dense_20, alternating vs simultaneous"] == "1 vs 7"
    assert paper_column["scaling: one_node_4 (paper's 4-robot case), alternating"] == "4.5 s"
    assert paper_column["scaling: four_nodes_10 scaled to n=4, alternating"] == "4.5 s"
    assert paper_column["scaling: four_nodes_10 scaled to n=10, alternating"] == "-"
    assert paper_column["scaling: four_nodes_10 scaled to n=20, alternating"] == "11 s"
    assert paper_column["scaling: four_nodes_10 scaled to n=20, simultaneous"] == "-"
    slope_row = "scaling: log-log slope of the median time vs n, alternating (sizes with a value)"
    assert paper_column[slope_row].endswith("(4 -> 20), 'sub-linear'")
    assert paper_column["method_comparison: leader_follower, alternating"] == "best"
    assert paper_column["method_comparison: proposed, alternating"] == "-"


def test_cm_keys_come_from_the_registrys_metres():
    assert [paper.cm_key(name) for name in paper.IN_CM] == ["deviation_cm", "deviation_opt_cm", "shape_error_cm"]
    with pytest.raises(ValueError, match="near_miss_events"):
        paper.cm_key("near_miss_events")
