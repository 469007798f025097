"""Metrics show types (issue 35's constraint): the ``swarm-eval`` CSV has the registry's columns
by type when the swarm has several types (and only then: a homogeneous CSV keeps its columns),
each row's contacts by type pair sum to its collisions and its energy by type to its energy;
SB3 training episodes report them in ``infos[...]["team"]`` and the TensorBoard callback logs
their means under ``team/``."""

from __future__ import annotations

import csv
from types import SimpleNamespace

import numpy as np
import pytest

from experiments.configs import build_config
from experiments.evaluate import _CSV_FIELDS, csv_metrics, write_csv
from experiments.policies import run_episodes
from swarm_env.metrics import typed_episode_metrics


def _rows(path) -> tuple[list[str], list[dict[str, str]]]:
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        return list(reader.fieldnames or ()), list(reader)


def test_the_csv_of_a_typed_swarm_has_the_metrics_by_type_and_they_add_up(tmp_path):
    config = build_config("hetero_10", [("max_cycles", 40)])
    results = {"potential-field": run_episodes(config, "potential-field", [10100, 10101]),
               "zero": run_episodes(config, "zero", [10100, 10101])}
    kinds = results["zero"][0].type_names
    assert kinds == ("large", "small", "leader")
    write_csv(tmp_path / "typed.csv", results)
    header, rows = _rows(tmp_path / "typed.csv")
    typed = list(typed_episode_metrics(kinds))
    assert header == [*_CSV_FIELDS, *typed]  # the team's columns as ever, then contacts by type pair, energy, settled by type
    assert len(typed) == 6 + 3 + 3 and len(rows) == 4  # 6 type pairs, then energy and settled flag of 3 types
    for row in rows:
        contacts = sum(int(float(row[name])) for name in typed if name.startswith("collisions_type_"))
        assert contacts == int(row["collisions"])
        energy = sum(float(row[f"energy_j_type_{kind}"]) for kind in kinds)
        assert energy == pytest.approx(float(row["energy_j"]), rel=1e-12)


def test_a_homogeneous_csv_keeps_its_columns(tmp_path):
    config = build_config("four_nodes_10", [("max_cycles", 5)])
    results = {"zero": run_episodes(config, "zero", [10100])}
    assert [m.attribute for m in csv_metrics(results)] == _CSV_FIELDS[5:]
    write_csv(tmp_path / "plain.csv", results)
    header, _ = _rows(tmp_path / "plain.csv")
    assert header == _CSV_FIELDS and not any("_type_" in name for name in header)


def test_team_means_average_each_metric_over_the_episodes_that_have_it():
    from training.callbacks import team_means

    teams = [{"collisions": 2, "length": 10, "energy_j_type_a": 1.0}, {"collisions": 4, "length": 10, "energy_j_type_a": 3.0},
             {"collisions": 9, "length": 20}]  # a config of one type in a mix: no metric by type
    assert team_means(teams) == {"collisions": 5.0, "length": pytest.approx(40 / 3), "energy_j_type_a": 2.0}
    assert list(team_means(teams)) == ["collisions", "length", "energy_j_type_a"]
    assert team_means([]) == {}


class _Logger:
    def __init__(self) -> None:
        self.records: dict[str, float] = {}

    def record(self, key: str, value: float) -> None:
        self.records[key] = value


def _log_training_episodes(scenario: str, cycles: int) -> tuple[dict[str, float], list[dict]]:
    """Step an SB3 vec env of ``scenario`` through one episode and log it through TeamMetrics."""
    pytest.importorskip("stable_baselines3")
    from training.callbacks import TeamMetrics
    from training.sb3_adapter import SwarmVecEnv

    venv = SwarmVecEnv(build_config(scenario, [("max_cycles", cycles)]), n_copies=2, seed=3)
    callback = TeamMetrics()
    logger = _Logger()
    callback.model = SimpleNamespace(logger=logger)  # BaseCallback.logger reads model.logger
    try:
        venv.reset()
        callback._on_rollout_start()
        teams = []
        for _ in range(cycles):
            _, _, _, infos = venv.step(np.zeros((venv.num_envs, *venv.action_space.shape), dtype=np.float32))
            callback.locals = {"infos": infos}
            callback._on_step()
            teams += [info["team"] for info in infos if "team" in info]
        callback._on_rollout_end()
    finally:
        venv.close()
    return logger.records, teams


def test_tensorboard_logs_the_training_episodes_metrics_by_type():
    records, teams = _log_training_episodes("hetero_10", 6)
    assert len(teams) == 2
    kinds = ("large", "small", "leader")
    for team in teams:
        contacts = sum(v for k, v in team.items() if k.startswith("collisions_type_"))
        assert contacts == team["collisions"]
    for name in typed_episode_metrics(kinds):
        assert records[f"team/{name}"] == pytest.approx(np.mean([team[name] for team in teams]))
    assert records["team/collisions"] == pytest.approx(np.mean([team["collisions"] for team in teams]))
    # one type: the team's scalars alone, as before
    plain, _ = _log_training_episodes("four_nodes_10", 3)
    assert not any("_type_" in key for key in plain) and "team/deviation_m" in plain
