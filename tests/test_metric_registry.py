"""The metric registry (:data:`swarm_env.metrics.EPISODE_METRICS`) is the one source of the metric
names of every output: the ``swarm-eval`` JSON, tables and CSV, checkpoint selection's rows and
TensorBoard scalars, and the experiments' per-episode numbers (study, frontier, mechanisms)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path
from types import SimpleNamespace

import pytest

from experiments import evaluate, frontier, jobs, mechanisms, study
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import SCORED_METRICS, EpisodeSummary
from training import selection

REPO = Path(__file__).resolve().parents[1]


def fake_result(seed: int, converged: bool, time_s: float, near_misses: int = 0, duration_s: float = 60.0):
    summary = EpisodeSummary(0.01 * (seed + 1), 0.008, 0.004, time_s if converged else math.nan, converged,
                             3.0 + seed, near_misses, seed % 2, 0.2, 0.01, energy_j=5.0 * seed)
    return SimpleNamespace(seed=seed, summary=summary, duration_s=duration_s, n_steps=600)


RESULTS = [fake_result(0, True, 12.5, 2), fake_result(1, False, 0.0, 1), fake_result(2, True, 30.0, 0)]


def test_swarm_eval_json_tables_and_csv_name_every_registry_metric_in_its_order():
    assert list(evaluate.aggregate(RESULTS)) == list(REGISTRY)
    assert [name for name, _, _ in evaluate._DIFFERENCES] == evaluate._TABLE_METRICS
    assert sorted(evaluate._TABLE_METRICS) == sorted(REGISTRY)
    assert {key for key, *_ in evaluate._ROWS} == set(REGISTRY)
    for name, attribute, label in evaluate._DIFFERENCES:
        assert (attribute, label) == (REGISTRY[name].attribute, REGISTRY[name].label)
    table = evaluate.format_table({"a": evaluate.aggregate(RESULTS)})
    for name, metric in REGISTRY.items():
        if name != "convergence_time_s":  # three rows of its own (censored data)
            assert metric.label in table
    assert evaluate._CSV_FIELDS[5:] == [m.attribute for m in REGISTRY.values()]


def test_paired_differences_of_the_convergence_time_are_of_the_restricted_times():
    # restricted: [12.5, 60, 30] vs [12.5, 60, 20] -> per-seed differences 0, 0, 10: mean 10/3 s
    other = [RESULTS[0], RESULTS[1], fake_result(2, True, 20.0, 0)]
    blocks = evaluate.paired_differences({"ref": other, "b": RESULTS})["policies"]["b"]
    assert list(blocks) == evaluate._TABLE_METRICS
    assert blocks["convergence_time_s"]["mean"] == pytest.approx(10.0 / 3.0)
    assert blocks["success_rate"]["mean"] == 0.0


def test_checkpoint_selection_rows_budget_and_tensorboard_scalars_are_the_scored_metrics():
    assert selection._ROW_METRICS == SCORED_METRICS
    assert sorted(selection._BUDGET_METRICS) == sorted(SCORED_METRICS)
    assert selection._BUDGET_METRICS[:2] == ("collisions", "near_miss_events")  # the order evaluations.yml keeps
    assert selection.LOGGED_METRICS == (*SCORED_METRICS, "excess_safety_events", "excess_distance_m")
    score = {name: 1.0 for name in SCORED_METRICS} | {"min_separation_m": 0.2}
    row, _ = selection.evaluation_row(100, [score], [selection.no_budget()], ["x"])
    assert [k for k in row if k in REGISTRY] == [*SCORED_METRICS, "min_separation_m"]
    assert set(selection.LOGGED_METRICS) <= set(row)


def test_experiments_per_episode_numbers_use_the_registry_keys():
    scored = [REGISTRY[name] for name in SCORED_METRICS]
    assert jobs.EPISODE_METRICS == {m.key: m.description for m in scored}
    assert frontier.METRICS is jobs.EPISODE_METRICS and study.METRICS == tuple(jobs.EPISODE_METRICS)
    assert study.SCORED == tuple(scored)  # the study reads evaluations.yml rows by name, writes study.json by key
    numbers = jobs.episode_numbers(RESULTS)
    assert list(numbers) == ["seed", *(m.key for m in scored), "converged"]
    assert numbers["near_misses"] == [2.0, 1.0, 0.0] and numbers["distance_m"] == [3.0, 4.0, 5.0]
    cell = [REGISTRY[name] for name in mechanisms.CELL_METRICS]
    assert mechanisms.METRICS == {m.key: m.short_description for m in cell}
    cell_numbers = mechanisms.episode_numbers([r.summary for r in RESULTS], 45.0)
    assert list(cell_numbers) == list(mechanisms.METRICS)
    assert cell_numbers["time_s"] == [12.5, 45.0, 30.0]  # censored at the horizon
    assert cell_numbers["success"] == [1.0, 0.0, 1.0]


_ADD_A_METRIC = """
import json, swarm_env.metrics as metrics
extra = metrics.EpisodeMetric("energy_again_j", "energy_j", "J", "energy again (J)", "lower", "energy_again",
                              "team energy again, J")
metrics.EPISODE_METRICS[extra.name] = extra
metrics.SCORED_METRICS = (*metrics.SCORED_METRICS, extra.name)
from types import SimpleNamespace
from experiments import evaluate, jobs, study
from training import selection
summary = metrics.EpisodeSummary(0.1, 0.1, 0.1, 1.0, True, 1.0, 0, 0, 0.2, 0.0, energy_j=7.0)
result = SimpleNamespace(seed=0, summary=summary, duration_s=60.0, n_steps=10)
print(json.dumps({
    "aggregate": list(evaluate.aggregate([result])),
    "table": "energy again (J)" in evaluate.format_table({"a": evaluate.aggregate([result])}),
    "differences": [name for name, _, _ in evaluate._DIFFERENCES],
    "csv": evaluate._CSV_FIELDS,
    "jobs": jobs.episode_numbers([result]),
    "study": list(study.METRICS), "rows": {m.key: m.name for m in study.SCORED},
    "selection": list(selection._ROW_METRICS), "budget": list(selection._BUDGET_METRICS),
    "logged": list(selection.LOGGED_METRICS),
}))
"""


def test_a_metric_added_to_the_registry_shows_up_everywhere():
    # a fresh interpreter: the outputs read the registry when their modules are imported
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(_ADD_A_METRIC)], cwd=REPO, env=env,
                         capture_output=True, text=True, check=True).stdout
    seen = json.loads(out)
    assert seen["aggregate"][-1] == "energy_again_j" and seen["table"]
    assert seen["differences"][-1] == "energy_again_j" and seen["csv"][-1] == "energy_j"
    assert seen["jobs"]["energy_again"] == [7.0]
    assert seen["study"][-1] == "energy_again" and seen["rows"]["energy_again"] == "energy_again_j"
    assert seen["selection"][-1] == seen["budget"][-1] == "energy_again_j"
    assert seen["logged"][:5][-1] == "energy_again_j"


def test_training_team_infos_carry_the_registry_metrics_of_an_evaluation_row():
    from training.sb3_adapter import TEAM_METRICS

    assert TEAM_METRICS == (*selection._ROW_METRICS, "min_separation_m")
    assert set(TEAM_METRICS) <= set(REGISTRY)


def test_markdown_decimals_of_frontier_and_mechanisms_come_from_the_registry():
    for module in (frontier, mechanisms):
        assert {key: module._DIGITS[key] for key in module.METRICS} == {
            m.key: m.digits for m in REGISTRY.values() if m.key in module.METRICS}
    assert mechanisms._DIGITS["time_s"] == 1 and frontier._DIGITS["deviation_m"] == 3
