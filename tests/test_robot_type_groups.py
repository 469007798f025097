"""Robot types in the learning libraries: TorchRL's and BenchMARL's agent groups by type (per-type
policies, ``swarm-train --group-by type``), and SB3 / RLlib's one shared policy on a 2-type swarm."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

import swarm_env

torch = pytest.importorskip("torch")
pytest.importorskip("torchrl")
pytest.importorskip("benchmarl")

from torchrl.envs.utils import check_env_specs  # noqa: E402

from swarm_env.torchrl import GROUP, GROUP_BY, agent_groups  # noqa: E402
from training import train as train_cli  # noqa: E402
from training.hyperparameters import GROUP_BY_CHOICES  # noqa: E402

BIG = {"name": "big", "diameter_m": 0.15, "max_speed_mps": 0.15}
SMALL = {"name": "small", "diameter_m": 0.08, "max_speed_mps": 0.3}


def mixed_config(**overrides) -> swarm_env.SwarmConfig:
    """Two nodes of three robots: node 0 holds big, default, big; node 1 three small ones."""
    nodes = [
        {"beacon_xy_m": [0.9, 1.0], "n_robots": 3, "robot_types": [["big", 1], ["default", 1], ["big", 1]],
         "spacing_m": 0.4},
        {"beacon_xy_m": [2.3, 1.0], "n_robots": 3, "robot_types": [["small", 3]]},
    ]
    return swarm_env.make_config("one_node_4").with_overrides(types=[BIG, SMALL], formation={"nodes": nodes}, **overrides)


def test_the_groups_name_the_types_and_hold_their_robots_in_slot_order():
    config = mixed_config()
    groups = agent_groups(config, "type")
    assert list(groups) == ["default", "big", "small"]  # declaration order, the base robot first
    assert {k: v.tolist() for k, v in groups.items()} == {"default": [1], "big": [0, 2], "small": [3, 4, 5]}
    assert {k: v.tolist() for k, v in agent_groups(config).items()} == {GROUP: [0, 1, 2, 3, 4, 5]}
    # a type declared but held by no robot has no group
    assert list(agent_groups(config.with_overrides(types=[BIG, SMALL, {"name": "spare"}]), "type")) == list(groups)
    assert GROUP_BY == GROUP_BY_CHOICES
    with pytest.raises(ValueError, match=r"group_by = 'kind' is invalid; must be one of all, type"):
        agent_groups(config, "kind")
    clash = config.to_dict()
    clash["robot"]["types"][0]["name"] = "state"
    for node in clash["formation"]["nodes"]:
        node["robot_types"] = [["state" if name == "big" else name, count] for name, count in node["robot_types"]]
    with pytest.raises(ValueError, match=r"robot type 'state' cannot name an agent group"):
        agent_groups(swarm_env.SwarmConfig.from_dict(clash), "type")


def test_a_typed_torchrl_env_has_specs_per_group_and_is_the_vector_env_bit_for_bit():
    config = mixed_config(max_cycles=6)
    env = swarm_env.torchrl_env(n_envs=2, config=config, group_by="type")
    check_env_specs(env)
    groups = agent_groups(config, "type")
    assert env.group_map == {name: [f"robot_{i}" for i in robots] for name, robots in groups.items()}
    size = env.obs_layout.size
    for name, robots in groups.items():
        assert env.observation_spec[name, "observation"].shape == (2, len(robots), size)
        assert env.full_action_spec[name, "action"].shape == (2, len(robots), 2)
        assert env.full_reward_spec[name, "reward"].shape == (2, len(robots), 1)
        assert env.observation_spec[name, "info", "slot_distance_m"].shape == (2, len(robots))
    assert GROUP not in env.observation_spec.keys()
    env.set_seed(5)
    rollout = env.rollout(8, break_when_any_done=False)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    obs, _ = venv.reset(seed=5)
    for t in range(8):
        actions = np.empty((2, 6, 2), dtype=np.float32)
        for name, robots in groups.items():  # each group's rows are its robots' rows of the engine
            np.testing.assert_array_equal(rollout[name, "observation"][:, t].numpy(), obs[:, robots])
            actions[:, robots] = rollout[name, "action"][:, t].numpy()
        obs, rewards, terminated, truncated, _ = venv.step(actions)
        for name, robots in groups.items():
            np.testing.assert_array_equal(rollout["next", name, "reward"][:, t, :, 0].numpy(),
                                          rewards[:, robots].astype(np.float32))
        np.testing.assert_array_equal(rollout["next", "state"][:, t].numpy(), venv.state())
        if (terminated | truncated).any():
            obs, _ = venv.reset(copies=np.flatnonzero(terminated | truncated))
    with pytest.raises(ValueError, match="group_by = 'types' is invalid"):
        swarm_env.torchrl_env(n_envs=1, config=config, group_by="types")


def test_the_benchmarl_task_groups_by_type_on_request():
    from training.benchmarl_tasks import task_for

    config = mixed_config(max_cycles=10)
    base = {"swarm_config": config.to_dict()}
    shared = task_for("one_node_4", base)
    env = shared.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")()
    assert shared.group_map(env) == {GROUP: [f"robot_{i}" for i in range(6)]}
    typed = task_for("one_node_4", {**base, "group_by": "type"})
    env = typed.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")()
    assert typed.group_map(env) == {"default": ["robot_1"], "big": ["robot_0", "robot_2"],
                                    "small": ["robot_3", "robot_4", "robot_5"]}
    spec = typed.observation_spec(env)
    assert {name: spec[name, "observation"].shape for name in typed.group_map(env)} == {
        "default": (1, env.obs_layout.size), "big": (2, env.obs_layout.size), "small": (3, env.obs_layout.size)}
    assert typed.action_spec(env)["small", "action"].shape == (3, 2)
    assert typed.swarm_config() == shared.swarm_config()  # group_by is no config override
    with pytest.raises(ValueError, match="group_by = 'robot' is invalid"):
        task_for("one_node_4", {**base, "group_by": "robot"})


TINY = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
        "--hp", "experiment.on_policy_n_minibatch_iters=2", "--hp", "experiment.evaluation_episodes=2",
        "--hp", "experiment.evaluation_interval=80", "--n-envs", "4", "--no-progress", "--no-tb",
        "--hp", "eval.freq_timesteps=500", "--hp", "eval.episodes=2"]
TYPES = ["--set", "types=[{name: big, diameter_m: 0.15, max_speed_mps: 0.15}, {name: small, diameter_m: 0.08}]",
         "--set", "formation={nodes: [{beacon_xy_m: [1.6, 1.0], n_robots: 4, "
                  "robot_types: [[big, 1], [default, 2], [small, 1]]}]}", "--set", "max_cycles=20"]
"""One node of 4 robots of 3 types (slots: big, default, default, small)."""


@pytest.fixture(scope="module")
def per_type_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bm_types") / "mappo"
    assert train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "960",
                           "--seed", "0", "--group-by", "type", "--out", str(out), *TINY, *TYPES]) == 0
    return out


def _typed_config(run: Path) -> swarm_env.SwarmConfig:
    return swarm_env.SwarmConfig.from_yaml((run / "config.yml").read_text())


def test_per_type_mappo_trains_one_policy_per_type(per_type_run):
    policy = yaml.safe_load((per_type_run / "policy.yml").read_text())
    assert policy["group_by"] == "type" and policy["share_policy_params"] is True
    assert yaml.safe_load((per_type_run / "args.yml").read_text())["group_by"] == "type"
    module = torch.load(per_type_run / "policy.pt", weights_only=False, map_location="cpu")
    groups = {key[0] for key in module.out_keys if isinstance(key, tuple) and key[-1] == "action"}
    assert groups == {"big", "default", "small"}
    # three networks, not one: each group's actor has its own parameters
    config = _typed_config(per_type_run)
    sizes = {name: len(robots) for name, robots in agent_groups(config, "type").items()}
    assert sizes == {"default": 2, "big": 1, "small": 1}
    from tensordict import TensorDict
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    size = swarm_env.obs_layout(config).size
    td = TensorDict({name: TensorDict({"observation": torch.zeros((1, n, size))}, batch_size=(1, n))
                     for name, n in sizes.items()}, batch_size=(1,))
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        out = module(td)
    actions = [out[name, "action"][0, 0].numpy() for name in sorted(groups)]  # the same input to each network
    assert not np.array_equal(actions[0], actions[1]) and not np.array_equal(actions[1], actions[2])
    log = yaml.safe_load((per_type_run / "evaluations.yml").read_text())
    assert [row["timesteps"] for row in log["evaluations"]] == [640, 960]


def test_the_loader_gives_each_robot_its_types_network(per_type_run):
    """The controller's actions are the module's on the TorchRL env's groups, in slot order."""
    from tensordict import TensorDict
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from training.benchmarl_policy import load_policy

    config = _typed_config(per_type_run)
    env = swarm_env.SwarmEnv(config)
    controller = load_policy(per_type_run / "policy.pt", env)
    obs, _ = env.reset(seed=3)
    rows = np.stack([obs[a] for a in env.possible_agents])
    rng = np.random.default_rng(0)
    rows = np.clip(rows + rng.normal(0, 0.3, rows.shape).astype(np.float32), -1, 1)  # rows unlike each other
    acted = controller.act(rows)
    groups = agent_groups(config, "type")
    td = TensorDict({name: TensorDict({"observation": torch.from_numpy(rows[robots][None])}, batch_size=(1, len(robots)))
                     for name, robots in groups.items()}, batch_size=(1,))
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        out = controller.policy(td)
    for name, robots in groups.items():
        np.testing.assert_array_equal(acted[robots], np.clip(out[name, "action"][0].numpy(), -1, 1))
    # two episodes batched act as each alone
    np.testing.assert_array_equal(controller.act(np.concatenate([rows, rows[::-1]]))[:4], acted)


def test_swarm_eval_runs_the_per_type_policy_and_refuses_other_slots(per_type_run, tmp_path, capsys):
    from experiments import evaluate
    from experiments.policies import make_policy
    from training.run_folder import PolicyLayoutError

    out = tmp_path / "eval.json"
    assert evaluate.main(["--policy", f"benchmarl:{per_type_run}", "--scenario", "one_node_4", "--episodes", "2",
                          "--seed", "2000", "--workers", "1", "--no-progress", *TYPES, "--json", str(out)]) == 0
    assert f"benchmarl:{per_type_run}" in capsys.readouterr().out
    moved = _typed_config(per_type_run).to_dict()
    moved["formation"]["nodes"][0]["robot_types"] = [["small", 1], ["default", 2], ["big", 1]]  # same layout, other slots
    with pytest.raises(PolicyLayoutError, match="trained with one policy per robot type"):
        make_policy(f"benchmarl:{per_type_run}", swarm_env.SwarmEnv(swarm_env.SwarmConfig.from_dict(moved)))


@pytest.mark.parametrize(("extra", "message"), [
    (["--backend", "sb3", "--group-by", "type"], "--group-by type: per-type policies are for --backend benchmarl"),
    (["--backend", "rllib", "--algo", "ppo", "--group-by", "type"], "per-type policies are for --backend benchmarl"),
    (["--backend", "benchmarl", "--algo", "mappo", "--group-by", "type", "--policy-memory", "gru"],
     "--group-by type with --policy-memory gru"),
    (["--backend", "benchmarl", "--algo", "mappo", "--group-by", "kind"], "argument --group-by: invalid choice"),
])
def test_group_by_is_refused_where_it_does_not_apply(tmp_path, capsys, extra, message):
    with pytest.raises(SystemExit):
        train_cli.main([*extra, "--out", str(tmp_path / "run"), *TYPES])
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_sb3_trains_one_shared_policy_with_the_type_in_the_observation(tmp_path):
    out = tmp_path / "ppo"
    assert train_cli.main(["--backend", "sb3", "--scenario", "one_node_4", "--timesteps", "256", "--n-envs", "2",
                           "--hp", "ppo.n_steps=32", "--hp", "ppo.batch_size=64", "--hp", "eval.episodes=1",
                           "--no-progress", "--no-tb", "--out", str(out), *TYPES]) == 0
    fields = yaml.safe_load((out / "policy.yml").read_text())["observation"]["obs_fields"]
    assert {"type_big", "type_default", "type_small", "nbr_type_big"} <= set(fields)
    from experiments.policies import make_policy

    env = swarm_env.SwarmEnv(_typed_config(out))
    obs, _ = env.reset(seed=0)
    action = make_policy(f"ppo:{out}", env).act(np.stack([obs[a] for a in env.possible_agents]))
    assert action.shape == (4, 2) and np.isfinite(action).all()
