"""Checkpoint selection (training/selection.py), shared by the SB3 and BenchMARL backends: the key,
the budget, the evaluation row and evaluations.yml, without SB3 or torch."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

import swarm_env
from baselines import make_controller
from swarm_env.episodes import record_episodes
from training import selection
from training.run_folder import RunFolder

BUDGET = {"collisions": 3.0, "near_miss_events": 6.0, "distance_travelled_m": 12.0}


def _config():
    return swarm_env.make_config("one_node_4", max_cycles=20)


def test_the_key_of_a_hand_built_row_is_the_one_of_before():
    row = {"collisions": 4.5, "near_miss_events": 7.25, "distance_travelled_m": 13.0, "deviation_m": 0.1}
    assert selection.checkpoint_key(row, BUDGET) == (2.75, 1.0, 0.1, 7.25)
    within = {"collisions": 1.0, "near_miss_events": 2.0, "distance_travelled_m": 12.0, "deviation_m": 0.04}
    assert selection.checkpoint_key(within, BUDGET) == (0.0, 0.0, 0.04, 2.0)
    # float noise in the means decides nothing: 0.1 + 0.2 collisions are within a budget of 0.3
    noisy = {**within, "collisions": 0.1 + 0.2}
    assert selection.checkpoint_key(noisy, {**BUDGET, "collisions": 0.3})[0] == 0.0
    # the SB3 callbacks module serves the same definition
    pytest.importorskip("stable_baselines3")
    from training import callbacks

    assert callbacks.checkpoint_key is selection.checkpoint_key and callbacks.BEST_RULE == selection.BEST_RULE


def test_a_mix_row_sums_the_excesses_over_its_budgets_in_the_record_order():
    scores = [{"deviation_m": 0.2, "near_miss_events": 8.0, "collisions": 3.0, "distance_travelled_m": 10.0,
               "min_separation_m": 0.1},
              {"deviation_m": 0.4, "near_miss_events": 1.0, "collisions": 0.0, "distance_travelled_m": 14.0,
               "min_separation_m": 0.05}]
    budgets = [{**BUDGET, "source": "potential-field"}, {**BUDGET, "collisions": 0.0, "source": "potential-field"}]
    row, key = selection.evaluation_row(1234, scores, budgets, ["a:4", "b:6"])
    assert list(row) == ["timesteps", "deviation_m", "near_miss_events", "collisions", "distance_travelled_m",
                         "min_separation_m", "excess_safety_events", "excess_distance_m", "per_config"]
    assert key == (2.0, 2.0, pytest.approx(0.3), 4.5) and selection.row_key(row) == key
    assert row["min_separation_m"] == 0.05 and row["per_config"]["b:6"]["excess_distance_m"] == 2.0
    single, single_key = selection.evaluation_row(1, scores[:1], budgets[:1], ["a:4"])
    assert "per_config" not in single and single_key == selection.checkpoint_key(scores[0], budgets[0])


def test_the_budget_is_the_reference_on_the_selection_seeds():
    config, seeds = _config(), [2000, 2001]
    budget = selection.reference_budget(config, None, seeds)  # null: potential-field
    controller = make_controller("potential-field", swarm_env.SwarmEnv(config).obs_layout, config)
    summaries = [r.summary for r in record_episodes(config, controller, seeds, label="pf")]
    assert list(budget) == ["collisions", "near_miss_events", "deviation_m", "distance_travelled_m", "source"]
    for name in ("collisions", "near_miss_events", "deviation_m"):
        assert budget[name] == float(np.mean([getattr(s, name) for s in summaries]))
    assert budget["distance_travelled_m"] == float(np.mean([s.distance_travelled_m for s in summaries])) * 1.2
    assert budget["source"] == "potential-field"
    none = selection.reference_budget(config, "nowhere", seeds)
    assert none["distance_travelled_m"] == math.inf and none["source"] == "none (no reference controller)"


def test_selection_keeps_the_best_row_and_restores_it(tmp_path):
    config = _config()
    folder = RunFolder(tmp_path / "run")
    hp = {"freq_timesteps": 100, "episodes": 2, "seed": 2000, "budget_from": None}
    chosen = selection.Selection([config], folder, hp, reference=None)
    assert chosen.seeds == [2000, 2001]
    chosen.compute_budget()
    saved = []
    layout = swarm_env.SwarmEnv(config).obs_layout
    for step, name in ((10, "zero"), (20, "potential-field"), (30, "zero")):
        chosen.evaluate(step, lambda c, name=name: make_controller(name, layout, c), name, lambda: saved.append(step))
    log = yaml.safe_load((folder.path / "evaluations.yml").read_text())
    assert log["rule"] == selection.BEST_RULE and log["budget"] == chosen.budget
    assert [row["best"] for row in log["evaluations"]] == [True, True, False] and saved == [10, 20]
    assert chosen.best_row()["timesteps"] == 20 and chosen.eval_time_s > 0
    again = selection.Selection([config], folder, hp, reference=None)
    again.restore()
    assert again.has_budget and again.best_key == chosen.best_key and again.history == log["evaluations"]
