"""Metrics show types in every backend's checkpoint selection (issue 35's constraint): with several
robot types an ``evaluations.yml`` row carries the team's energy and the metrics by type
(``collisions_type_A_B``, ``energy_j_type_A``), whose sums are the row's ``collisions`` and
``energy_j``; BenchMARL logs them as ``selection/<name>`` scalars and RLlib as ``eval/<name>``,
the names of SB3's ``team/`` scalars, and BenchMARL logs its training episodes' metrics by type
under ``team/`` as SB3 does.  A homogeneous swarm's rows and scalars keep their fields."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from experiments.configs import build_config
from helpers import tb_scalars
from swarm_env.episodes import record_episodes
from swarm_env.metrics import TEAM_METRICS, typed_episode_metrics
from training import selection
from training.selection import (ENERGY_TOTAL, LOGGED_METRICS, by_type_fields, evaluation_row, logged_scalars,
                                no_budget, policy_scores)

KINDS = ("large", "small", "leader")
"""``hetero_10``'s robot types, in the order of its metrics by type."""
BY_TYPE = [ENERGY_TOTAL, *typed_episode_metrics(KINDS)]
"""The by-type block of a ``hetero_10`` row: the team's energy, 6 type pairs' contacts, 3 types' energies."""
PLAIN_ROW = ["timesteps", "deviation_m", "near_miss_events", "collisions", "distance_travelled_m", "min_separation_m",
             "excess_safety_events", "excess_distance_m"]
"""The fields of a homogeneous swarm's row, in ``evaluations.yml``'s order (as before types)."""


class OppositeDrives:
    """Even rows drive full reverse, odd rows full forward: robots of every type run into each other."""

    name = "opposite"
    rows_independent = False

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        pass

    def act(self, obs: np.ndarray) -> np.ndarray:
        actions = np.zeros((obs.shape[0], 2), dtype=np.float32)
        actions[:, 0] = 1.0
        actions[::2, 0] = -1.0
        return actions


def check_sums(values: dict[str, float]) -> None:
    """The contacts by type pair sum to the collisions, the energies by type to the team's energy."""
    contacts = [values[name] for name in BY_TYPE if name.startswith("collisions_type_")]
    energies = [values[f"energy_j_type_{kind}"] for kind in KINDS]
    assert len(contacts) == 6 and sum(contacts) == pytest.approx(values["collisions"], rel=1e-12)
    assert sum(energies) == pytest.approx(values[ENERGY_TOTAL], rel=1e-12) and min(energies) > 0.0


def test_a_typed_policys_scores_are_the_episode_means_by_type_and_add_up():
    config = build_config("hetero_10", [("max_cycles", 60)])
    seeds = [2000, 2001]
    scores = policy_scores(config, OppositeDrives(), seeds, "opposite")
    assert list(scores) == [*PLAIN_ROW[1:6], *BY_TYPE]
    summaries = [r.summary for r in record_episodes(config, OppositeDrives(), seeds, label="opposite")]
    for name in BY_TYPE[1:]:
        assert scores[name] == np.mean([s.typed()[name] for s in summaries])
    assert scores[ENERGY_TOTAL] == np.mean([s.energy_j for s in summaries])
    assert scores["collisions"] >= 2 and sum(scores[name] > 0 for name in BY_TYPE[1:7]) >= 2  # contacts of several pairs
    check_sums(scores)
    row, _ = evaluation_row(800, [scores], [no_budget()], ["hetero_10"])
    assert list(row) == [*PLAIN_ROW, *BY_TYPE] and by_type_fields(row) == BY_TYPE
    assert {name: row[name] for name in BY_TYPE} == {name: scores[name] for name in BY_TYPE}
    assert list(logged_scalars(row)) == [*LOGGED_METRICS, *BY_TYPE]


def test_a_homogeneous_row_and_its_scalars_keep_their_fields():
    config = build_config("four_nodes_10", [("max_cycles", 10)])
    scores = policy_scores(config, OppositeDrives(), [2000], "opposite")
    assert list(scores) == PLAIN_ROW[1:6]
    row, _ = evaluation_row(800, [scores], [no_budget()], ["four_nodes_10"])
    assert list(row) == PLAIN_ROW and by_type_fields(row) == []
    assert logged_scalars(row) == {name: row[name] for name in LOGGED_METRICS}
    assert by_type_fields({**row, "per_config": {}, "best": True}) == []


def test_a_mix_averages_each_value_by_type_over_the_configs_that_have_it():
    plain = {"deviation_m": 0.2, "near_miss_events": 1.0, "collisions": 2.0, "distance_travelled_m": 3.0,
             "min_separation_m": 0.1}
    typed_a = {**plain, "collisions": 4.0, ENERGY_TOTAL: 10.0, "collisions_type_a_b": 4.0, "energy_j_type_a": 10.0}
    typed_b = {**plain, ENERGY_TOTAL: 30.0, "collisions_type_a_b": 2.0, "energy_j_type_a": 30.0}
    row, _ = evaluation_row(5, [typed_a, plain, typed_b], [no_budget()] * 3, ["a", "p", "b"])
    assert row["collisions"] == pytest.approx(8.0 / 3.0)  # the team's metrics over all three
    assert {name: row[name] for name in by_type_fields(row)} == {
        ENERGY_TOTAL: 20.0, "collisions_type_a_b": 3.0, "energy_j_type_a": 20.0}
    assert by_type_fields(row) == [ENERGY_TOTAL, "collisions_type_a_b", "energy_j_type_a"]
    assert "energy_j_type_a" not in row["per_config"]["p"] and row["per_config"]["b"]["collisions_type_a_b"] == 2.0


def test_rllib_logs_the_rows_values_by_type_under_eval():
    """A fake writer stands for TensorBoard: a tiny RLlib run takes minutes to start Ray on this machine."""
    pytest.importorskip("ray.rllib")
    from training.rllib_backend import log_evaluation

    class Writer:
        def __init__(self) -> None:
            self.scalars: dict[str, tuple[float, int]] = {}

        def add_scalar(self, tag: str, value: float, step: int) -> None:
            self.scalars[tag] = (value, step)

    config = build_config("hetero_10", [("max_cycles", 60)])
    row, _ = evaluation_row(640, [policy_scores(config, OppositeDrives(), [2000], "rllib")], [no_budget()], ["h"])
    writer = Writer()
    log_evaluation(writer, row, 640)
    assert list(writer.scalars) == [f"eval/{name}" for name in (*LOGGED_METRICS, *BY_TYPE)]
    assert {tag: value for tag, (value, _) in writer.scalars.items()} == {f"eval/{k}": v for k, v in logged_scalars(row).items()}
    assert {step for _, step in writer.scalars.values()} == {640}
    check_sums({name: value for name, (value, _) in ((t[len("eval/"):], v) for t, v in writer.scalars.items())})
    plain, _ = evaluation_row(640, [policy_scores(build_config("four_nodes_10", [("max_cycles", 10)]), OppositeDrives(),
                                                  [2000], "rllib")], [no_budget()], ["p"])
    writer = Writer()
    log_evaluation(writer, plain, 640)
    assert list(writer.scalars) == [f"eval/{name}" for name in LOGGED_METRICS]


# ------------------------------------------------------------------------------------------------
# BenchMARL: a tiny MAPPO run on hetero_10 and one on a homogeneous scenario
# ------------------------------------------------------------------------------------------------

TINY = ["--hp", "experiment.on_policy_collected_frames_per_batch=40", "--hp", "experiment.on_policy_minibatch_size=20",
        "--hp", "experiment.on_policy_n_minibatch_iters=1", "--hp", "experiment.evaluation_episodes=1",
        "--hp", "experiment.evaluation_interval=40", "--n-envs", "2", "--set", "max_cycles=20", "--no-progress",
        "--hp", "eval.episodes=2"]
"""Batches of 40 frames (20 steps of 2 copies); the selection on seeds 2000 and 2001."""


def _benchmarl_run(tmp_path: Path, scenario: str, n_robots: int) -> tuple[list[dict], dict[str, list[tuple[int, float]]]]:
    """A two-batch MAPPO run (evaluations after each batch): its evaluation rows and TensorBoard scalars."""
    pytest.importorskip("benchmarl")
    from training import train as train_cli

    batch = 40 * n_robots
    out = tmp_path / scenario
    assert train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--scenario", scenario, "--timesteps",
                           str(2 * batch), "--seed", "0", "--out", str(out), "--hp", f"eval.freq_timesteps={batch}",
                           *TINY]) == 0
    rows = yaml.safe_load((out / selection.EVALUATIONS_FILE).read_text())["evaluations"]
    assert [row["timesteps"] for row in rows] == [batch, 2 * batch]
    return rows, tb_scalars(out / "tb")


def _selection_scalars(scalars: dict[str, list[tuple[int, float]]]) -> dict[str, list[tuple[int, float]]]:
    """The selection's scalars by metric name (BenchMARL's TensorBoard logger writes ``selection/x`` as ``selection_x``)."""
    return {tag[len("selection_"):]: values for tag, values in scalars.items() if tag.startswith("selection_")}


def test_benchmarl_on_hetero_10_writes_and_logs_the_values_by_type(tmp_path):
    rows, scalars = _benchmarl_run(tmp_path, "hetero_10", 10)
    for row in rows:
        assert list(row) == [*PLAIN_ROW, *BY_TYPE, "best"]
        check_sums(row)
    logged = _selection_scalars(scalars)
    assert list(logged) == [*LOGGED_METRICS, *BY_TYPE]
    for name in BY_TYPE:  # one scalar per evaluation, at BenchMARL's iterations 0 and 1, the rows' values (float32)
        assert [step for step, _ in logged[name]] == [0, 1]
        assert [value for _, value in logged[name]] == pytest.approx([row[name] for row in rows], rel=1e-6)
    for step in range(2):
        at_step = {name: values[step][1] for name, values in logged.items()}
        contacts = sum(at_step[name] for name in BY_TYPE if name.startswith("collisions_type_"))
        assert contacts == pytest.approx(at_step["collisions"], abs=1e-5)
        assert sum(at_step[f"energy_j_type_{kind}"] for kind in KINDS) == pytest.approx(at_step[ENERGY_TOTAL], rel=1e-5)
    # the training episodes' team figures and metrics by type, SB3's team/ scalars (the logger writes team/x as
    # team_x): each batch of 20 steps of 2 copies ends both copies' episodes (max_cycles 20), so a mean over 2
    # episodes at iterations 0 and 1
    team = _team_scalars(scalars)
    assert list(team) == [*TEAM_METRICS, "length", *typed_episode_metrics(KINDS)]
    for name, values in team.items():
        assert [step for step, _ in values] == [0, 1]
        if name.startswith("success_rate_type_"):
            assert all(value in (0.0, 0.5, 1.0) for _, value in values)
        if name.startswith("energy_j_type_"):
            assert all(value > 0.0 for _, value in values)
    assert [value for _, value in team["length"]] == [20, 20]
    for step in range(2):  # the team's collisions are the ledger's, whose contacts by type pair add up to them
        contacts = sum(values[step][1] for name, values in team.items() if name.startswith("collisions_type_"))
        assert team["collisions"][step][1] == pytest.approx(contacts, abs=1e-5)


def test_benchmarl_on_a_homogeneous_swarm_writes_and_logs_none(tmp_path):
    rows, scalars = _benchmarl_run(tmp_path, "one_node_4", 4)
    assert [list(row) for row in rows] == [[*PLAIN_ROW, "best"]] * 2
    assert list(_selection_scalars(scalars)) == list(LOGGED_METRICS)
    team = _team_scalars(scalars)  # the training episodes' team figures, nothing by type
    assert list(team) == [*TEAM_METRICS, "length"]
    assert all([step for step, _ in values] == [0, 1] for values in team.values())
    assert [value for _, value in team["length"]] == [20, 20]
    assert all(value > 0.0 for _, value in team["distance_travelled_m"] + team["min_separation_m"])


def _team_scalars(scalars: dict[str, list[tuple[int, float]]]) -> dict[str, list[tuple[int, float]]]:
    """The training episodes' scalars by name (BenchMARL's TensorBoard logger writes ``team/x`` as ``team_x``)."""
    return {tag[len("team_"):]: values for tag, values in scalars.items() if tag.startswith("team_")}


def test_benchmarls_callback_logs_the_means_of_the_collector_envs_episode_teams():
    """:class:`training.benchmarl_callbacks.TrainingEpisodes` on a stand-in experiment: after a batch it
    logs the means of the team figures the collector's TorchRL env kept, the ledger's, and empties them."""
    pytest.importorskip("benchmarl")
    import swarm_env
    from training.benchmarl_callbacks import TrainingEpisodes

    class Logger:
        def __init__(self) -> None:
            self.logged: list[tuple[dict[str, float], int]] = []

        def log(self, values: dict[str, float], step: int) -> None:
            self.logged.append((values, step))

    torch = pytest.importorskip("torch")
    cycles, seed = 20, 3
    config = build_config("hetero_10", [("max_cycles", cycles)])
    actions = OppositeDrives().act(np.zeros((2 * config.n_robots, 1))).reshape(2, config.n_robots, 2)
    env = swarm_env.torchrl_env(n_envs=2, config=config)
    callback = TrainingEpisodes()
    callback.experiment = SimpleNamespace(collector=SimpleNamespace(env=env), logger=Logger(), n_iters_performed=3)
    callback.on_setup()
    env.set_seed(seed)
    env.rollout(cycles, policy=lambda td: td.set(("robots", "action"), torch.from_numpy(actions)),
                break_when_any_done=False)  # both copies' episodes end
    callback.on_batch_collected(None)
    [(values, step)] = callback.experiment.logger.logged
    assert step == 3 and env.episode_teams == []
    assert list(values) == [f"team/{name}" for name in (*TEAM_METRICS, "length", *typed_episode_metrics(KINDS))]
    # the same episodes on the engine itself: the logged values are the means of its ledger's
    engine = swarm_env.SwarmVectorEnv(config, 2)
    engine.reset(seed=seed)
    for _ in range(cycles):
        engine.step(actions)
    summaries = engine.episode_summaries()
    assert sum(summary.collisions for summary in summaries) > 0  # the drives make contacts
    for name in ("collisions", "near_miss_events", "deviation_m", "distance_travelled_m"):
        assert values[f"team/{name}"] == pytest.approx(np.mean([getattr(summary, name) for summary in summaries]))
    assert values["team/length"] == cycles
    check_sums({**{name[len("team/"):]: value for name, value in values.items()},
                ENERGY_TOTAL: float(np.mean([summary.energy_j for summary in summaries]))})
    callback.on_batch_collected(None)  # a batch that ended no episode logs nothing
    assert len(callback.experiment.logger.logged) == 1


def test_sb3_logs_the_evaluations_values_by_type_under_eval(tmp_path):
    """SB3's ``eval/`` scalars of the selection take their names from the same list (``logged_scalars``)."""
    pytest.importorskip("stable_baselines3")
    from training import train as train_cli

    out = tmp_path / "ppo"
    assert train_cli.main(["--backend", "sb3", "--scenario", "hetero_10", "--timesteps", "320", "--n-envs", "1",
                           "--hp", "ppo.n_steps=32", "--hp", "ppo.batch_size=32", "--hp", "eval.episodes=2",
                           "--set", "max_cycles=20", "--no-progress", "--out", str(out)]) == 0
    (row,) = yaml.safe_load((out / selection.EVALUATIONS_FILE).read_text())["evaluations"]
    check_sums(row)
    logged = {tag[len("eval/"):]: values for tag, values in tb_scalars(out / "tb").items() if tag.startswith("eval/")}
    assert sorted(logged) == sorted([*LOGGED_METRICS, *BY_TYPE])  # SB3's logger writes its keys sorted
    assert {name: values for name, values in logged.items() if name in BY_TYPE} == {
        name: [(320, pytest.approx(row[name], rel=1e-6))] for name in BY_TYPE}
