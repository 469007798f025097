"""Each robot type's settled fraction (issue 35's measurement by type): ``success_rate_type_A`` is
the team's convergence rule (``success_rate``) applied to the deviation of type A's robots
alone, so the group of every robot gives the team's flag exactly; and the training episodes'
metrics by type reach the TensorBoard ``team/`` scalars of RLlib and BenchMARL as they reach SB3's
(the tiny runs themselves are in ``tests/test_selection_by_type.py`` for BenchMARL and here for
RLlib)."""

from __future__ import annotations

import os
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest

import swarm_env
from experiments.configs import build_config
from experiments.evaluate import aggregate, format_table
from experiments.policies import run_episodes
from experiments.study.numbers import by_type_keys, full_numbers
from swarm_env.metrics import (EPISODE_METRICS, TEAM_METRICS, EpisodeLedger, group_deviation, settled_at_end,
                               typed_episode_metrics, unsettled_through)

TOL_M = 0.05
"""The ledger's tolerance in these tests, m."""


def _ledger(distances: np.ndarray, robot_type: np.ndarray | None = None, type_names: tuple[str, ...] = ()) -> EpisodeLedger:
    """A ledger of one episode per copy fed the (T, M, N) slot distances ``distances`` (sample 0
    first; robots on the x axis at that distance from their slots at the origin, no contacts,
    no energy): the rest of its inputs as the engine would give them."""
    samples, m, n = distances.shape
    ledger = EpisodeLedger(m, n, 1, dt_s=0.1, tol_m=TOL_M, robot_type=robot_type, type_names=type_names)
    slots = np.zeros((m, n, 2))

    def positions(d: np.ndarray) -> np.ndarray:
        return np.stack([d, np.zeros_like(d)], axis=-1)

    ledger.start(range(m), positions(distances[0]), slots, distances[0], np.ones((m, n)))
    typed = {"contact_pairs": np.zeros((0, 2), dtype=np.intp), "robot_energy_j": np.zeros(m * n)} if type_names else {}
    for d in distances[1:]:
        ledger.record(positions(d), slots, d, np.zeros((m, n)), np.zeros(m, dtype=np.int64), np.zeros(m, dtype=np.int64),
                      np.ones((m, n)), **typed)
    return ledger


def test_one_type_settles_and_the_other_does_not():
    # 4 robots, types a = robots 0 and 2, b = robots 1 and 3; 3 samples
    kinds, names = np.array([0, 1, 0, 1]), ("a", "b")
    d = np.zeros((3, 1, 4))
    d[:, 0, [0, 2]] = [[0.2, 0.2], [0.04, 0.0], [0.01, 0.03]]  # a: deviation 0.2, 0.02, 0.02: settled from sample 1
    d[:, 0, [1, 3]] = [[0.0, 0.0], [0.0, 0.0], [0.08, 0.04]]  # b: 0, 0, 0.06: above the tolerance at the end
    summary = _ledger(d, kinds, names).summary(0)
    assert summary.typed()["success_rate_type_a"] == 1.0 and summary.typed()["success_rate_type_b"] == 0.0
    # the team's deviation at the end is (0.01 + 0.08 + 0.03 + 0.04) / 4 = 0.04 < 0.05: settled, though b is not
    assert summary.converged and summary.convergence_time_s == pytest.approx(0.1)
    # both types settled at the end, though the team was above the tolerance before: flags 1, 1
    d[2, 0, [1, 3]] = [0.0, 0.02]
    assert [_ledger(d, kinds, names).summary(0).typed()[f"success_rate_type_{k}"] for k in names] == [1.0, 1.0]
    # a type whose last sample is at the tolerance exactly has not settled (the team's rule: strictly below)
    d[2, 0, [1, 3]] = [TOL_M, TOL_M]
    assert _ledger(d, kinds, names).summary(0).typed()["success_rate_type_b"] == 0.0


def test_a_group_of_every_robot_is_the_teams_deviation_and_flag_bit_for_bit():
    rng = np.random.default_rng(7)
    for n in (3, 9, 37):  # below and above numpy's pairwise-summation block
        # the copies' deviations about 0.5, 0.9, 1.1 and 1.5 times the tolerance: some settle, some do not
        d = rng.uniform(0.0, 2 * TOL_M, size=(25, 4, n)) * np.array([0.5, 0.9, 1.1, 1.5])[:, np.newaxis]
        ledger = _ledger(d)
        last = np.full(4, -1)
        for k, sample in enumerate(d):
            deviation = group_deviation(sample, [np.arange(n)])[:, 0]
            team = np.add.reduce(sample, axis=1) / n  # the ledger's team deviation
            assert np.array_equal(deviation, team)
            last = unsettled_through(last, deviation, TOL_M, k)
        flags = settled_at_end(last, len(d))
        assert flags.tolist() == [ledger.summary(c).converged for c in range(4)]
        assert 0 < flags.sum() < 4  # both outcomes occur, so the comparison says something


def test_a_groups_deviation_is_the_mean_over_its_robots():
    d = np.array([[0.1, 0.2, 0.3, 0.6], [1.0, 0.0, 0.0, 0.0]])
    out = group_deviation(d, [np.array([0, 3]), np.array([1, 2]), np.array([], dtype=np.intp)])
    assert out[:, :2] == pytest.approx(np.array([[0.35, 0.25], [0.5, 0.0]]))
    assert np.isnan(out[:, 2]).all()  # an empty group never settles


def test_the_registry_has_a_settled_fraction_per_type_after_the_other_metrics_by_type():
    team = EPISODE_METRICS["success_rate"]
    metrics = typed_episode_metrics(("big", "small"))
    assert list(metrics)[-2:] == ["success_rate_type_big", "success_rate_type_small"]
    assert list(metrics)[:5] == ["collisions_type_big_big", "collisions_type_big_small", "collisions_type_small_small",
                                 "energy_j_type_big", "energy_j_type_small"]
    big = metrics["success_rate_type_big"]
    assert (big.key, big.unit, big.better, big.digits, big.by_type) == ("success_type_big", "fraction", "higher", team.digits, True)
    assert typed_episode_metrics(("default",)) == {}  # one type: the team's metrics alone


def test_every_output_by_type_carries_each_types_settled_fraction():
    config = build_config("hetero_10", [("max_cycles", 30), ("convergence_tol_m", 0.6)])
    results = run_episodes(config, "potential-field", [10100, 10101, 10102])
    kinds = results[0].type_names
    flags = {kind: [r.summary.typed()[f"success_rate_type_{kind}"] for r in results] for kind in kinds}
    assert all(set(values) <= {0.0, 1.0} for values in flags.values())
    # swarm-eval's aggregate: the team's Wilson block, per type
    block = aggregate(results)
    for kind in kinds:
        entry = block[f"success_rate_type_{kind}"]
        assert entry["interval"] == "wilson" and entry["n_episodes"] == 3
        assert entry["n_converged"] == sum(flags[kind]) and entry["mean"] == pytest.approx(sum(flags[kind]) / 3)
    assert set(block["success_rate"]) == set(block[f"success_rate_type_{kinds[0]}"])
    table = format_table({"pf": block}).splitlines()
    for kind in kinds:  # the table's row, with the counts as the team's row has them
        (row,) = [line for line in table if line.startswith(f"success_rate_type_{kind} ")]
        assert f" {sum(flags[kind]):.0f}/3 = " in row
    # the study's per-episode numbers and its table by type: each type's settled flag after the team's two rows
    numbers = full_numbers(results)
    assert [numbers[f"success_type_{kind}"] for kind in kinds] == [flags[kind] for kind in kinds]
    assert by_type_keys(numbers)[:2 + len(kinds)] == ["success", "deviation_m", *(f"success_type_{k}" for k in kinds)]


def test_one_type_adds_no_settled_fraction_anywhere():
    results = run_episodes(build_config("four_nodes_10", [("max_cycles", 5)]), "zero", [10100])
    assert results[0].summary.typed() == {}
    assert not any("_type_" in name for name in aggregate(results))
    assert by_type_keys(full_numbers(results)) == ["success", "deviation_m"]


# ------------------------------------------------------------------------------------------------
# The training episodes' metrics by type: RLlib's env and its env runner, the TorchRL env
# ------------------------------------------------------------------------------------------------


def _end_episodes(env, cycles: int) -> None:
    env.reset(seed=3)
    for _ in range(cycles):
        env.step(np.zeros((env.num_envs, 2), dtype=np.float32))


def test_the_rllib_env_keeps_each_ended_episodes_team_figures_until_the_runner_takes_them():
    from training.rllib_env import SwarmRobotsVectorEnv

    config = swarm_env.make_config("hetero_10", max_cycles=4)
    env = SwarmRobotsVectorEnv(config, n_copies=2)
    _end_episodes(env, 4)
    assert env.episode_teams is None  # not asked for: nothing kept (an env stepped outside swarm-train)
    env.episode_teams = []  # as SwarmEnvRunner.sample sets it
    _end_episodes(env, 4)
    kept = list(env.episode_teams)
    assert kept == env.engine.episode_teams()  # one per copy, read at the end
    assert list(kept[0]) == [*TEAM_METRICS, "length", *typed_episode_metrics(("large", "small", "leader"))]
    assert [team["length"] for team in kept] == [4, 4]
    pytest.importorskip("ray.rllib")
    from training.rllib_runner import SwarmEnvRunner

    runner = SimpleNamespace(env=env)  # what swarm_episode_teams reads of the runner
    assert SwarmEnvRunner.swarm_episode_teams(runner) == kept
    assert SwarmEnvRunner.swarm_episode_teams(runner) == [] and env.episode_teams == []  # taken once
    # one type: the team totals alone
    plain = SwarmRobotsVectorEnv(swarm_env.make_config("one_node_4", max_cycles=3), n_copies=1)
    plain.episode_teams = []
    _end_episodes(plain, 3)
    assert [list(team) for team in SwarmEnvRunner.swarm_episode_teams(SimpleNamespace(env=plain))] == [
        [*TEAM_METRICS, "length"]]


class _OppositeDrives:
    """Even robots drive full reverse, odd ones full forward: the robots run into each other."""

    def actions(self, n_copies: int, n_robots: int) -> np.ndarray:
        actions = np.zeros((n_copies, n_robots, 2), dtype=np.float32)
        actions[:, :, 0] = 1.0
        actions[:, ::2, 0] = -1.0
        return actions


def _ledger_free_collisions(config, n_copies: int, seed: int, cycles: int) -> np.ndarray:
    """Each copy's collisions of one episode, summed from the engine's per-step ``team_collisions``
    infos (the step counter, not the episode ledger that :func:`episode_team` reads)."""
    engine = swarm_env.SwarmVectorEnv(config, n_copies)
    engine.reset(seed=seed)
    total = np.zeros(n_copies)
    for _ in range(cycles):
        total += engine.step(_OppositeDrives().actions(n_copies, engine.n_robots))[4]["team_collisions"]
    return total


@pytest.mark.parametrize("scenario", ["hetero_10", "four_nodes_10"])
def test_every_backends_training_episodes_carry_sb3s_team_figures(scenario):
    """The RLlib env and the TorchRL env (BenchMARL's) keep, for the same seed and actions, the very
    dicts SB3's adapter puts in ``infos[slot]["team"]``, whose collisions are the per-step count's."""
    pytest.importorskip("stable_baselines3")
    torch = pytest.importorskip("torch")
    pytest.importorskip("torchrl")
    from training.rllib_env import SwarmRobotsVectorEnv
    from training.sb3_adapter import SwarmVecEnv

    cycles, copies, seed = 20, 2, 3
    config = build_config(scenario, [("max_cycles", cycles)])
    n = config.n_robots
    actions = _OppositeDrives().actions(copies, n)
    sb3 = SwarmVecEnv(config, n_copies=copies, seed=seed)
    sb3.reset()
    sb3_teams = []
    for _ in range(cycles):
        sb3_teams += [info["team"] for info in sb3.step(actions.reshape(copies * n, 2))[3] if "team" in info]
    sb3.close()
    rllib = SwarmRobotsVectorEnv(config, n_copies=copies)
    rllib.reset(seed=seed)
    assert rllib.episode_teams is None  # nothing kept until a consumer (the env runner) asks
    rllib.episode_teams = []
    for _ in range(cycles):
        rllib.step(actions.reshape(copies * n, 2))
    torchrl = swarm_env.torchrl_env(n_envs=copies, config=config)
    torchrl.set_seed(seed)
    torchrl.episode_teams = []

    def drive(td):
        td.set(("robots", "action"), torch.from_numpy(actions))
        return td

    torchrl.rollout(cycles, policy=drive, break_when_any_done=False)
    assert len(sb3_teams) == copies
    assert rllib.episode_teams == sb3_teams and torchrl.episode_teams == sb3_teams
    assert [team["collisions"] for team in sb3_teams] == _ledger_free_collisions(config, copies, seed, cycles).tolist()
    assert sum(team["collisions"] for team in sb3_teams) > 0  # the drives make contacts: a real comparison
    assert all(team["length"] == cycles and team["distance_travelled_m"] > 0.0 for team in sb3_teams)


class _Writer:
    def __init__(self) -> None:
        self.scalars: dict[str, tuple[float, int]] = {}

    def add_scalar(self, tag: str, value: float, step: int) -> None:
        self.scalars[tag] = (value, step)


def test_rllib_logs_the_means_of_the_training_episodes_by_type_under_team():
    pytest.importorskip("ray.rllib")
    from training.rllib_backend import log_training_episodes

    writer = _Writer()
    teams = [{"collisions_type_a_b": 1.0, "success_rate_type_a": 1.0}, {"collisions_type_a_b": 4.0, "success_rate_type_a": 0.0}]
    log_training_episodes(writer, teams, 480)
    assert writer.scalars == {"team/collisions_type_a_b": (2.5, 480), "team/success_rate_type_a": (0.5, 480)}
    log_training_episodes(writer := _Writer(), [], 480)  # an iteration without a finished episode, or one type
    assert writer.scalars == {}


def test_the_torchrl_env_keeps_the_team_figures_only_when_asked():
    pytest.importorskip("torchrl")
    config = swarm_env.make_config("hetero_10", max_cycles=4)
    env = swarm_env.torchrl_env(n_envs=2, config=config)
    env.rollout(4, break_when_any_done=False)
    assert env.episode_teams is None  # the default: nothing kept
    env.episode_teams = []
    env.rollout(8, break_when_any_done=False)  # two episodes of each copy end
    assert len(env.episode_teams) == 4
    assert list(env.episode_teams[0]) == [*TEAM_METRICS, "length", *typed_episode_metrics(("large", "small", "leader"))]
    plain = swarm_env.torchrl_env(n_envs=1, config=swarm_env.make_config("one_node_4", max_cycles=2))
    plain.episode_teams = []
    plain.rollout(2, break_when_any_done=False)
    assert [list(team) for team in plain.episode_teams] == [[*TEAM_METRICS, "length"]]  # one type: nothing by type


RLLIB_TINY = ["--hp", "ppo.train_batch_size_per_learner=160", "--hp", "ppo.minibatch_size=80", "--hp", "ppo.num_epochs=1",
              "--hp", "eval.episodes=1", "--set", "max_cycles=10", "--env-runners", "1", "--n-envs", "2"]
"""``tests/test_rllib.py``'s tiny run with episodes of 10 steps: 8 env-steps of 2 copies per
iteration, so the second and the third iterations end episodes."""


def test_a_tiny_rllib_run_on_hetero_10_logs_the_training_episodes_team_figures_and_by_type(tmp_path):
    pytest.importorskip("ray.rllib")
    from helpers import tb_scalars

    out = tmp_path / "ppo"
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0", "RAY_AUTH_MODE": "disabled"}
    result = subprocess.run([str(os.path.join(os.path.dirname(sys.executable), "swarm-train")), "--backend", "rllib",
                             "--scenario", "hetero_10", "--timesteps", "480", "--seed", "0", "--out", str(out), *RLLIB_TINY],
                            capture_output=True, text=True, timeout=900, env=env)  # a hang guard: Ray starts slowly here
    assert result.returncode == 0, result.stderr[-3000:]
    scalars = tb_scalars(out / "tb")
    team = {tag[len("team/"):]: values for tag, values in scalars.items() if tag.startswith("team/")}
    kinds = ("large", "small", "leader")
    assert list(team) == [*TEAM_METRICS, "length", *typed_episode_metrics(kinds)]  # SB3's team/ scalars
    steps = [step for step, _ in team["collisions"]]
    assert 1 <= len(steps) <= 2 and set(steps) <= {320, 480}
    for name, values in team.items():
        assert [step for step, _ in values] == steps
        if name.startswith("success_rate_type_"):
            assert all(value in (0.0, 0.5, 1.0) for _, value in values)  # a mean over the iteration's two episodes
    assert all(value == 10 for _, value in team["length"])  # max_cycles
    for k in range(len(steps)):  # the team's collisions are the ledger's, whose contacts by type pair add up to them
        contacts = sum(values[k][1] for name, values in team.items() if name.startswith("collisions_type_"))
        assert team["collisions"][k][1] == pytest.approx(contacts, abs=1e-5)
        assert team["deviation_m"][k][1] > 0.0 and team["distance_travelled_m"][k][1] > 0.0
