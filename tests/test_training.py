"""Training stack: the SB3 adapter, SuperSuit's conversion, swarm-train and the policy loader."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")
pytest.importorskip("torch")

import swarm_env  # noqa: E402
from helpers import tb_scalars  # noqa: E402
from stable_baselines3 import PPO  # noqa: E402
from training import callbacks  # noqa: E402
from training import hyperparameters  # noqa: E402
from training import run_folder  # noqa: E402
from training import train as train_cli  # noqa: E402
from training import warm_start as warm  # noqa: E402
from training.policies import load_policy  # noqa: E402
from training.residual import ParkedGate  # noqa: E402
from training.run_folder import PolicyLayoutError, model_file  # noqa: E402
from training.sb3_adapter import SwarmVecEnv  # noqa: E402
from training.supersuit_fixes import make_supersuit_vec_env  # noqa: E402

from swarm_env.vector import copy_seeds  # noqa: E402

BIN = Path(sys.executable).parent
TINY_PPO = dict(n_steps=16, batch_size=32, n_epochs=1, device="cpu")


def _cfg(scenario="one_node_4", **overrides):
    return swarm_env.make_config(scenario, **{"max_cycles": 30, **overrides})


def _script(name: str) -> list[str]:
    path = BIN / name
    if path.exists():
        return [str(path)]
    found = shutil.which(name)
    return [found] if found else []


# ------------------------------------------------------------------------------------------------
# swarm-train end to end (one tiny run shared by several tests)
# ------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "tiny"
    command = _script("swarm-train")
    assert command, "the swarm-train console script is not installed (pip install -e .)"
    result = subprocess.run(
        [*command, "--scenario", "one_node_4", "--algo", "ppo", "--timesteps", "512", "--seed", "0",
         "--n-envs", "2", "--out", str(out), "--set", "max_cycles=40", "--hp", "ppo.n_steps=32",
         "--hp", "ppo.batch_size=64", "--hp", "eval.episodes=1"],
        capture_output=True, text=True, timeout=240,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "env-steps/s" in result.stdout and "env share" in result.stdout
    assert "512/512" in result.stderr  # the tqdm progress bar ran to the end
    return out


def test_the_final_evaluation_reaches_tensorboard(run_dir):
    """The run (512 steps) is shorter than eval.freq_timesteps: its one evaluation is the final one."""
    scalars = tb_scalars(run_dir / "tb")
    evaluations = yaml.safe_load((run_dir / "evaluations.yml").read_text())["evaluations"]
    assert [step for step, _ in scalars["eval/deviation_m"]] == [row["timesteps"] for row in evaluations]
    assert scalars["eval/deviation_m"][-1][1] == pytest.approx(evaluations[-1]["deviation_m"], rel=1e-6)


def _rewrite_args(folder: Path, args: dict) -> None:
    """Write ``args.yml`` as a run of these arguments would have: status.yml records its sha256
    (a record changed after the run wrote it is refused, so an edit must look like a run's own)."""
    (folder / "args.yml").write_text(yaml.safe_dump(args))
    status = yaml.safe_load((folder / "status.yml").read_text())
    status.setdefault("records", {})["args.yml"] = run_folder.sha256_of(folder / "args.yml")
    (folder / "status.yml").write_text(yaml.safe_dump(status))


def _as_residual_run(run_dir: Path, tmp_path: Path, reference: str, scale: float) -> Path:
    """A copy of the tiny run folder whose args.yml says it learned a residual on ``reference``."""
    residual_dir = tmp_path / "residual"
    shutil.copytree(run_dir, residual_dir, ignore=shutil.ignore_patterns("tb"))
    args = yaml.safe_load((residual_dir / "args.yml").read_text())
    args.update(residual=True, reference=reference, residual_scale=scale)
    _rewrite_args(residual_dir, args)
    return residual_dir


def test_swarm_train_writes_the_run_folder(run_dir):
    for name in ("config.yml", "args.yml", "command.txt", "hyperparams.yml", "policy.yml", "model.zip",
                 "best_model.zip", "vecnormalize.pkl", "best_vecnormalize.pkl", "timing.yml", "evaluations.yml"):
        assert (run_dir / name).is_file(), name
    assert any((run_dir / "tb").rglob("events.out.tfevents.*"))
    config = swarm_env.SwarmConfig.from_yaml((run_dir / "config.yml").read_text())
    assert config == swarm_env.make_config("one_node_4", max_cycles=40)
    args = yaml.safe_load((run_dir / "args.yml").read_text())
    assert args["timesteps"] == 512 and args["n_envs"] == 2 and args["residual"] is False
    assert (run_dir / "command.txt").read_text().startswith("swarm-train --scenario one_node_4")
    hp = yaml.safe_load((run_dir / "hyperparams.yml").read_text())
    assert hp["ppo"]["n_steps"] == 32 and hp["policy"]["activation_fn"] == "tanh"
    timing = yaml.safe_load((run_dir / "timing.yml").read_text())
    assert timing["agent_steps"] >= 512 and timing["env_steps"] * 4 == timing["agent_steps"]
    assert 0.0 < timing["env_fraction"] < 1.0 and timing["env_steps_per_s"] > 0
    assert timing["reference_time_s"] == 0.0 and timing["env_and_reference_fraction"] == timing["env_fraction"]
    evaluations = yaml.safe_load((run_dir / "evaluations.yml").read_text())
    assert evaluations["evaluations"][-1]["best"] is True
    policy = yaml.safe_load((run_dir / "policy.yml").read_text())
    assert policy["observation"]["obs_size"] == swarm_env.parallel_env("one_node_4").obs_layout.size
    assert policy["backend"] == "sb3"  # every backend's policy.yml names it (training.run_loop)


def test_swarm_eval_scores_the_saved_model_as_its_episodes_in_process(run_dir, tmp_path):
    import json

    from swarm_env.episodes import record_episodes

    command = _script("swarm-eval")
    if not command:
        pytest.skip("swarm-eval console script not installed yet (evaluation engineer's entry point)")
    spec = f"ppo:{run_dir / 'model.zip'}"
    out = tmp_path / "eval.json"
    result = subprocess.run(
        [*command, "--policy", spec, "--policy", "zero", "--scenario", "one_node_4",
         "--episodes", "2", "--seed", "3", "--set", "max_cycles=40", "--json", str(out), "--no-progress"],
        capture_output=True, text=True, timeout=240,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    assert "ppo:" in result.stdout
    scores = json.loads(out.read_text())["policies"][spec]
    # the CLI's numbers are those of the loaded policy's episodes on seeds 3 and 4, run here
    config = swarm_env.make_config("one_node_4", max_cycles=40)
    controller = load_policy(str(run_dir / "model.zip"), swarm_env.SwarmEnv(config))
    summaries = [r.summary for r in record_episodes(config, controller, [3, 4], label="ppo")]
    for key in ("deviation_m", "distance_travelled_m", "near_miss_events", "collisions"):
        assert scores[key]["mean"] == pytest.approx(np.mean([getattr(s, key) for s in summaries]), rel=1e-9), key
    assert scores["distance_travelled_m"]["mean"] > 0.0  # the policy moved the robots


def test_loader_is_registered_and_acts(run_dir):
    from experiments.policies import policy_loader

    assert policy_loader("ppo") is load_policy  # the entry point declared in pyproject.toml
    env = swarm_env.parallel_env("four_nodes_10")  # 10 robots, same layout: a per-robot policy runs
    obs, _ = env.reset(seed=3)
    controller = load_policy(str(run_dir / "model.zip"), env)
    controller.reset(env.num_agents_total, seed=3)
    batch = np.stack([obs[a] for a in env.agents])
    first, second = controller.act(batch), controller.act(batch)
    assert first.shape == (10, 2) and first.dtype == np.float32
    assert np.array_equal(first, second) and np.all(np.abs(first) <= 1.0)


def test_ppo_episodes_batched_in_a_vector_env_are_the_single_episodes(run_dir, tmp_path):
    """Torch's CPU kernels round by matrix shape (30 rows need not round as 10 rows do on every
    CPU), so the guarantee is that the network only ever sees one episode's 10 rows per call: the
    same shapes batched as alone, hence the same numbers on any machine."""
    import torch

    from swarm_env import episodes

    residual_dir = _as_residual_run(run_dir, tmp_path, "potential-field", 0.3)
    config = swarm_env.make_config("four_nodes_10", max_cycles=60)
    env = swarm_env.SwarmEnv(config)
    for folder in (run_dir, residual_dir):
        controller = load_policy(str(folder / "model.zip"), env)
        assert episodes.rows_independent(controller) and controller.block_rows == 10
        rows_seen = set()
        hooks = [module.register_forward_pre_hook(lambda _, inputs: rows_seen.add(inputs[0].shape[0]))
                 for module in controller.model.policy.modules() if isinstance(module, torch.nn.Linear)]
        batched = episodes.record_episodes(config, controller, [0, 1, 2], label="ppo")
        for hook in hooks:
            hook.remove()
        assert rows_seen == {10}  # never the 30 rows of the three episodes in one product
        for seed, result in zip([0, 1, 2], batched):
            (alone,) = episodes.record_episodes(config, controller, [seed], label="ppo")
            assert result.equals(alone)


def test_act_in_blocks_calls_the_network_on_fixed_blocks_and_drops_the_padding():
    from training.policies import act_in_blocks

    calls = []

    def network(rows):  # an output that would reveal the call's row count or a row's position
        calls.append(rows.copy())
        return rows * len(rows) + np.arange(len(rows))[:, None]

    rows = np.arange(14.0).reshape(7, 2)
    out = act_in_blocks(network, rows, 3)
    assert [len(c) for c in calls] == [3, 3, 3] and np.array_equal(calls[-1][1:], np.zeros((2, 2)))
    assert np.array_equal(out, rows * 3 + (np.arange(7) % 3)[:, None])
    calls.clear()
    assert np.array_equal(act_in_blocks(network, rows, 7), rows * 7 + np.arange(7)[:, None]) and len(calls) == 1
    with pytest.raises(ValueError, match="block_rows"):
        act_in_blocks(network, rows, 0)


def test_layout_mismatch_fails_clearly(run_dir):
    env = swarm_env.parallel_env("one_node_4", n_neighbours=4)
    with pytest.raises(PolicyLayoutError, match=r"n_neighbours 6 \(model\) != 4 \(env\)"):
        load_policy(str(run_dir / "model.zip"), env)


# ------------------------------------------------------------------------------------------------
# The adapter
# ------------------------------------------------------------------------------------------------


def _weights(model) -> np.ndarray:
    return np.concatenate([p.detach().numpy().ravel() for p in model.policy.parameters()])


def _tiny_learn(seed: int) -> np.ndarray:
    venv = SwarmVecEnv(_cfg(max_cycles=20), n_copies=2)
    model = PPO("MlpPolicy", venv, seed=seed, **TINY_PPO)
    model.learn(64)
    venv.close()
    return _weights(model)


def test_same_seed_same_weights_different_seed_different_weights():
    a, b, c = _tiny_learn(1), _tiny_learn(1), _tiny_learn(2)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_copies_get_distinct_reproducible_seeds():
    seeds = copy_seeds(7, 4)
    assert len(set(seeds)) == 4 and seeds == copy_seeds(7, 4)
    assert not set(seeds) & set(copy_seeds(8, 4))  # neighbouring run seeds share no copy seed
    venv = SwarmVecEnv(_cfg(), n_copies=3, seed=7)
    obs = venv.reset().reshape(3, 4, -1)
    assert not np.array_equal(obs[0], obs[1]) and not np.array_equal(obs[1], obs[2])
    again = SwarmVecEnv(_cfg(), n_copies=3)
    assert venv.seed(7)[0] == again.seed(7)[0] == copy_seeds(7, 3)[0]
    assert np.array_equal(again.reset(), venv.reset())


def test_slots_carry_the_data_and_infos_of_the_single_env_copies():
    cfg = _cfg(max_cycles=6)
    venv = SwarmVecEnv(cfg, n_copies=2, seed=3, full_infos=True)
    envs = [swarm_env.SwarmEnv(cfg) for _ in range(2)]
    obs = venv.reset()
    single = [env.reset(seed=s)[0] for env, s in zip(envs, venv.copy_seed_list)]
    assert obs.tobytes() == np.concatenate([np.stack(list(o.values())) for o in single]).tobytes()
    rng = np.random.default_rng(0)
    for _ in range(5):  # the sixth step would end the episodes
        actions = rng.uniform(-1, 1, (8, 2)).astype(np.float32)
        obs, rewards, _, infos = venv.step(actions)
        for k, env in enumerate(envs):
            o, r, _, _, info = env.step(dict(zip(env.agents, actions[4 * k : 4 * k + 4].astype(np.float64))))
            assert obs[4 * k : 4 * k + 4].tobytes() == np.stack(list(o.values())).tobytes()
            assert rewards[4 * k : 4 * k + 4].tolist() == np.float32(list(r.values())).tolist()
            assert infos[4 * k : 4 * k + 4] == [info[a] for a in env.possible_agents]


def test_worker_processes_give_the_same_data():
    cfg = _cfg(max_cycles=12)
    local, remote = SwarmVecEnv(cfg, 3, seed=5), SwarmVecEnv(cfg, 3, seed=5, workers=2)
    try:
        assert np.array_equal(local.reset(), remote.reset())
        rng = np.random.default_rng(0)
        for _ in range(15):  # crosses an auto-reset
            actions = rng.uniform(-1, 1, (12, 2)).astype(np.float32)
            a, b = local.step(actions), remote.step(actions)
            for x, y in zip(a[:3], b[:3]):
                assert np.array_equal(x, y)
    finally:
        remote.close()


def _mixed_configs():
    return [_cfg("one_node_4", max_cycles=9), _cfg("four_nodes_10", max_cycles=7), _cfg("four_nodes_10", n_robots=6, max_cycles=7)]


def _steps(venv, actions_per_step):
    data = [venv.reset()]
    for actions in actions_per_step:
        data += venv.step(actions)[:3]
    return data


def test_mixed_configs_slot_their_copies_in_order_bit_for_bit():
    # Copies are dealt out over the configs in order (5 copies over 3 configs: 2, 2, 1), and every
    # copy gives the data of a one-config adapter over the same copy seed, across episode ends.
    configs = _mixed_configs()
    venv = SwarmVecEnv(configs, n_copies=5, seed=11)
    assert venv.copy_config == (0, 0, 1, 1, 2)
    assert venv.copy_n_robots == (4, 4, 10, 10, 6)
    assert venv.num_envs == 34
    seeds = copy_seeds(11, 5)
    assert venv.seed(11)[:8] == [seeds[0]] * 4 + [seeds[1]] * 4
    rng = np.random.default_rng(3)
    actions = [rng.uniform(-1, 1, (34, 2)).astype(np.float32) for _ in range(12)]
    mixed = _steps(venv, actions)
    offset = 0
    for config_index, copies in ((0, [0, 1]), (1, [2, 3]), (2, [4])):
        rows = sum(venv.copy_n_robots[k] for k in copies)
        alone = SwarmVecEnv(configs[config_index], n_copies=len(copies))
        alone._pending_seeds = [seeds[k] for k in copies]
        single = _steps(alone, [a[offset : offset + rows] for a in actions])
        for x, y in zip(mixed, single):
            assert np.array_equal(np.asarray(x)[offset : offset + rows], y)
        offset += rows
    assert offset == venv.num_envs
    # attribute access maps slots to their copies across the configs
    assert venv.get_attr("n_robots", indices=[0, 8, 33]) == [4, 10, 6]


def test_mixed_configs_in_worker_processes_give_the_same_data():
    configs = _mixed_configs()
    rng = np.random.default_rng(4)
    actions = [rng.uniform(-1, 1, (34, 2)).astype(np.float32) for _ in range(10)]
    local = _steps(SwarmVecEnv(configs, 5, seed=2, reference="potential-field", residual_scale=0.2), actions)
    remote_env = SwarmVecEnv(configs, 5, seed=2, reference="potential-field", residual_scale=0.2, workers=2)
    try:
        remote = _steps(remote_env, actions)  # worker 0 holds copies 0-2 (two configs), worker 1 copies 3-4
        for x, y in zip(local, remote):
            assert np.array_equal(x, y)
    finally:
        remote_env.close()


def test_mixed_configs_need_one_layout_and_a_copy_each():
    with pytest.raises(ValueError, match="one policy needs one layout"):
        SwarmVecEnv([_cfg(), _cfg(n_neighbours=4)], n_copies=2)
    with pytest.raises(ValueError, match="number of configs"):
        SwarmVecEnv(_mixed_configs(), n_copies=2)
    with pytest.raises(ValueError, match="sequence of them"):
        SwarmVecEnv([], n_copies=2)


def test_time_limit_sets_truncation_and_terminal_observation():
    venv = SwarmVecEnv(_cfg(max_cycles=5), n_copies=2, seed=0)
    engine = swarm_env.SwarmVectorEnv(_cfg(max_cycles=5), n_envs=2)
    venv.reset()
    engine.reset(seed=copy_seeds(0, 2))
    zeros = np.zeros((8, 2), dtype=np.float32)
    for _ in range(4):
        _, _, dones, infos = venv.step(zeros)
        engine.step(np.zeros((2, 4, 2)))
        assert not dones.any() and all(not info for info in infos)
    obs, _, dones, infos = venv.step(zeros)
    last = engine.step(np.zeros((2, 4, 2))).observations.reshape(8, -1).astype(np.float32)
    assert dones.all()
    assert all(info["TimeLimit.truncated"] is True for info in infos)
    terminal = np.stack([info["terminal_observation"] for info in infos])
    assert terminal.tobytes() == last.tobytes()  # the observation of the fifth step itself
    assert obs.tobytes() == engine.reset(copies=[0, 1])[0].reshape(8, -1).astype(np.float32).tobytes()  # the next episode's first
    teams = [info["team"] for info in infos if "team" in info]
    assert len(teams) == 2 and all(t["length"] == 5 and t["deviation_m"] > 0 for t in teams)


def test_success_termination_is_not_a_truncation():
    venv = SwarmVecEnv(_cfg(terminate_on_success=True, convergence_tol_m=100.0), n_copies=1, seed=0)
    venv.reset()
    _, _, dones, infos = venv.step(np.zeros((4, 2), dtype=np.float32))
    assert dones.all() and all(info["TimeLimit.truncated"] is False for info in infos)


def test_residual_mode_adds_the_scaled_policy_to_the_controller():
    cfg = _cfg(activation="simultaneous")
    venv = SwarmVecEnv(cfg, n_copies=1, seed=0, reference="zero", residual_scale=0.25)
    venv.reset()
    venv.step(np.ones((4, 2), dtype=np.float32))
    (commands,) = venv.get_attr("commands", indices=[0])
    np.testing.assert_allclose(commands.normalised, 0.25)

    from baselines import REGISTRY, make_controller

    if "potential-field" not in REGISTRY:
        pytest.skip("potential-field controller not registered yet")
    venv = SwarmVecEnv(cfg, n_copies=1, seed=0, reference="potential-field", residual_scale=0.5)
    obs = venv.reset()
    env = swarm_env.SwarmEnv(cfg)
    controller = make_controller("potential-field", env.obs_layout, cfg)
    controller.reset(4, seed=None)
    expected = np.clip(controller.act(obs) + 0.5 * 0.4, -1, 1)
    venv.step(np.full((4, 2), 0.4, dtype=np.float32))
    (commands,) = venv.get_attr("commands", indices=[0])
    np.testing.assert_allclose(commands.normalised, expected, atol=1e-6)


def test_residual_actions_leave_parked_rows_to_the_reference():
    from training.residual import residual_actions

    reference = np.array([[0.2, -0.1], [0.9, 0.0], [0.0, 0.0]])
    policy = np.array([[2.0, 1.0], [1.0, -1.0], [0.5, 0.5]])
    parked = np.array([False, False, True])
    np.testing.assert_array_equal(
        residual_actions(reference, policy, 0.5, parked), [[0.7, 0.4], [1.0, -0.5], [0.0, 0.0]]
    )
    np.testing.assert_array_equal(residual_actions(reference, policy, 0.5)[2], [0.25, 0.25])


def test_parked_gate_exempts_parked_robots_with_a_close_neighbour():
    layout = swarm_env.SwarmEnv(_cfg(n_neighbours=3)).obs_layout
    obs = np.zeros((3, layout.size), dtype=np.float32)
    obs[:, layout.slices["nbr_valid"]] = [[1, 1, 0], [1, 0, 0], [0, 0, 0]]
    obs[:, layout.slices["nbr_range_m"]] = [[0.5, 0.25, 0.1], [0.15, 0.0, 0.0], [0.0, 0.0, 0.0]]
    parked = np.array([True, True, True])
    np.testing.assert_array_equal(ParkedGate().rows(parked, obs, layout), [True, True, True])
    # Row 0's 0.1 m entry is an empty slot (nbr_valid 0); row 2 senses no one.
    np.testing.assert_array_equal(ParkedGate(0.2).rows(parked, obs, layout), [True, False, True])
    np.testing.assert_array_equal(ParkedGate(0.3).rows(parked, obs, layout), [False, False, True])
    np.testing.assert_array_equal(ParkedGate(0.3).rows(~parked, obs, layout), [False, False, False])
    for bad in (-0.1, float("nan"), True, "0.2"):
        with pytest.raises(ValueError, match="clearance_m"):
            ParkedGate(bad)


@pytest.mark.parametrize("clearance_m", [0.0, 0.2])
def test_gated_residual_keeps_parked_robots_on_the_reference_action(clearance_m):
    # Lockstep with a second potential-field instance: once robots park, a correction of 1 reaches
    # only the robots that the controller has not parked, or that have a neighbour within the
    # clearance (worked out here from the fields, not by the gate).
    from baselines import make_controller

    cfg = _cfg(activation="simultaneous", max_cycles=600)
    venv = SwarmVecEnv(cfg, n_copies=1, seed=0, reference="potential-field", residual_scale=0.3,
                       residual_gate=ParkedGate(clearance_m))
    obs = venv.reset()
    layout = venv.obs_layout
    twin = make_controller("potential-field", layout, cfg)
    twin.reset(4)
    for _ in range(599):
        expected = twin.act(obs)
        parked = twin.parked_now
        crowded = np.any((layout.get(obs, "nbr_valid") > 0.5) & (layout.get(obs, "nbr_range_m") < clearance_m), axis=1)
        gated = parked & ~crowded
        if gated.any() and not gated.all() and (clearance_m == 0.0 or (parked & crowded).any()):
            break
        obs = venv.step(np.zeros((4, 2), dtype=np.float32))[0]
    else:
        pytest.fail("no step with gated and corrected robots (and, with a clearance, a crowded parked one)")
    venv.step(np.ones((4, 2), dtype=np.float32))
    (commands,) = venv.get_attr("commands", indices=[0])
    np.testing.assert_allclose(commands.normalised[gated], expected[gated], atol=1e-6)
    np.testing.assert_allclose(commands.normalised[~gated], np.clip(expected[~gated] + 0.3, -1, 1), atol=1e-6)


def test_gate_needs_a_reference_that_parks(run_dir, tmp_path):
    with pytest.raises(ValueError, match="needs residual mode"):
        SwarmVecEnv(_cfg(), n_copies=1, residual_gate=ParkedGate())
    with pytest.raises(ValueError, match="must be a ParkedGate"):
        SwarmVecEnv(_cfg(), n_copies=1, reference="potential-field", residual_scale=0.2, residual_gate=True)
    with pytest.raises(ValueError, match="'zero' does not"):
        SwarmVecEnv(_cfg(), n_copies=1, reference="zero", residual_scale=0.2, residual_gate=ParkedGate())
    residual_dir = _as_residual_run(run_dir, tmp_path, "potential-field", 0.5)
    args = yaml.safe_load((residual_dir / "args.yml").read_text())
    env = swarm_env.parallel_env("one_node_4")
    _rewrite_args(residual_dir, {**args, "residual_gate_parked": True})
    assert load_policy(str(residual_dir / "model.zip"), env).gate == ParkedGate(0.0)  # run folders from before the clearance
    _rewrite_args(residual_dir, {**args, "residual_gate_parked": True, "residual_gate_clearance_m": 0.25})
    assert load_policy(str(residual_dir / "model.zip"), env).gate == ParkedGate(0.25)


@pytest.mark.parametrize("workers", [0, 1])
def test_timing_splits_the_reference_controller_from_the_env(workers):
    plain = SwarmVecEnv(_cfg(), n_copies=2, seed=0, workers=workers)
    residual = SwarmVecEnv(_cfg(), n_copies=2, seed=0, workers=workers, reference="potential-field", residual_scale=0.2)
    try:
        for venv in (plain, residual):
            venv.reset()
            for _ in range(5):
                venv.step(np.zeros((8, 2), dtype=np.float32))
        for venv in (plain, residual):
            timing = venv.timing()
            assert timing["env_steps"] == 10
            assert timing["env_time_s"] + timing["reference_time_s"] == pytest.approx(timing["call_time_s"])
            assert timing["env_time_s"] > 0.0
        assert plain.timing()["reference_time_s"] == 0.0
        assert 0.0 < residual.timing()["reference_time_s"] < residual.timing()["call_time_s"]
    finally:
        plain.close()
        residual.close()


def test_shared_reference_controller_gives_the_data_of_one_per_copy(monkeypatch):
    # In residual mode one potential-field instance serves all copies of a group (its rows are
    # independent); forcing one instance per copy must not change a bit of the data, across
    # episode ends (max_cycles=7: copies reset twice in 16 steps).
    from baselines.potential_field import PotentialFieldController

    def run():
        venv = SwarmVecEnv(_cfg(max_cycles=7), 3, seed=2, reference="potential-field", residual_scale=0.3)
        data = [venv.reset()]
        rng = np.random.default_rng(1)
        for _ in range(16):
            data += venv.step(rng.uniform(-1, 1, (venv.num_envs, 2)).astype(np.float32))[:3]
        return venv._groups[0].groups[0].shared_controller, data

    shared, shared_data = run()
    monkeypatch.setattr(PotentialFieldController, "rows_independent", False)
    per_copy, per_copy_data = run()
    assert shared is not None and per_copy is None
    assert len(shared_data) == len(per_copy_data)
    for x, y in zip(shared_data, per_copy_data):
        assert np.array_equal(x, y)


def test_supersuit_conversion_trains_a_few_ppo_steps():
    cfg = _cfg(max_cycles=10)
    venv = make_supersuit_vec_env(cfg, n_copies=2)
    model = PPO("MlpPolicy", venv, seed=0, **TINY_PPO)  # seed= works through SuperSuitFixes
    model.learn(64)
    assert model.num_timesteps >= 64
    venv.reset()
    for _ in range(10):
        _, _, dones, infos = venv.step(np.zeros((venv.num_envs, 2), dtype=np.float32))
    assert dones.all() and all(info["TimeLimit.truncated"] for info in infos)
    assert all("terminal_observation" in info for info in infos)


# ------------------------------------------------------------------------------------------------
# Hyperparameters and behaviour cloning
# ------------------------------------------------------------------------------------------------


def test_hyperparams_merge_and_reject_unknown_keys(tmp_path):
    hp = hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("ppo.n_epochs", 3)])
    assert hp["ppo"]["n_epochs"] == 3 and hp["ppo"]["batch_size"] == 512  # scenario key over default
    with pytest.raises(ValueError, match="unknown key 'n_epoch'"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("ppo.n_epoch", 3)])
    with pytest.raises(ValueError, match="residual.gate_parked = 1: must be true or false"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("residual.gate_parked", 1)])
    with pytest.raises(ValueError, match=r"residual.gate_clearance_m = -0.2: must be a finite number of metres >= 0"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4",
                                   [("residual.gate_parked", True), ("residual.gate_clearance_m", -0.2)])
    with pytest.raises(ValueError, match="residual.gate_clearance_m = 0.2 needs residual.gate_parked: true"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("residual.gate_clearance_m", 0.2)])
    bad = tmp_path / "bad.yml"
    bad.write_text("default:\n  ppo: {learning_rate: 'lambda f: f', clip_range: 0.2}\n  policy: {activation_fn: tanh}\n")
    with pytest.raises(ValueError, match=r"ppo.learning_rate = .* is invalid: must be a number in \(0, 1\]"):
        hyperparameters.load_hyperparams(bad, "one_node_4")


def _fails_with(capsys, message: str, argv: list[str]) -> None:
    """swarm-train stops with exit status 2 and one line holding ``message``."""
    with pytest.raises(SystemExit) as info:
        train_cli.main(argv)
    err = capsys.readouterr().err.strip()
    assert info.value.code == 2 and message in err and len(err.splitlines()) == 1, err


def test_unknown_budget_controller_fails_before_training(tmp_path, capsys):
    _fails_with(capsys, "eval.budget_from = 'nowhere' is not in baselines.REGISTRY",
                ["--scenario", "one_node_4", "--algo", "ppo", "--timesteps", "64", "--out", str(tmp_path / "run"),
                 "--hp", "eval.budget_from=nowhere", "--no-progress"])
    assert not (tmp_path / "run" / "model.zip").exists()


@pytest.mark.parametrize("folder", ["shipped", "shipped_v3", "shipped_base", "shipped_v2"])
def test_the_committed_models_load_with_their_residual_settings(folder):
    # The run folders in git must keep loading as the code changes (layout, gate, residual).
    path = Path(__file__).resolve().parents[1] / "runs" / folder / "best_model.zip"
    args = yaml.safe_load((path.parent / "args.yml").read_text())
    for scenario in ("four_nodes_10", "dense_20"):
        env = swarm_env.parallel_env(scenario)
        controller = load_policy(path, env)
        assert controller.residual_scale == args["residual_scale"]
        assert controller.gate == (ParkedGate() if args.get("residual_gate_parked") else None)
        obs, _ = env.reset(seed=0)
        actions = controller.act(np.stack(list(obs.values())))
        assert actions.shape == (env.num_agents, 2) and np.all(np.abs(actions) <= 1.0)
    assert (folder == "shipped_v3") == (controller.gate is not None)


def test_a_run_folder_means_its_kept_model_for_evaluation_and_its_final_one_for_a_warm_start():
    import torch as th

    folder = Path(__file__).resolve().parents[1] / "runs" / "shipped"  # its kept and final models differ
    env = swarm_env.parallel_env("four_nodes_10")
    loaded = load_policy(folder, env).model.policy.state_dict()
    for name, kept_value in PPO.load(folder / "best_model.zip", device="cpu").policy.state_dict().items():
        th.testing.assert_close(loaded[name], kept_value, rtol=0, atol=0, msg=name)
    final = PPO.load(folder / "model.zip", device="cpu").policy.state_dict()
    assert any(not th.equal(loaded[name], final[name]) for name in final)
    assert model_file(folder) == folder / "model.zip"  # what --init-from folder continues


def test_init_from_loads_the_saved_parameters_and_statistics(run_dir):
    import pickle

    import torch as th
    from stable_baselines3.common.vec_env import VecNormalize

    args = train_cli.build_parser().parse_args(["--scenario", "one_node_4", "--out", "unused", "--init-from", str(run_dir)])
    layout = swarm_env.SwarmEnv(_cfg()).obs_layout
    source = warm.check_warm_start(args.init_from, layout, args.residual, None, "potential-field", normalise=True)
    assert source.model_path == run_dir / "model.zip" and source.stats_path == run_dir / "vecnormalize.pkl"
    saved = PPO.load(run_dir / "model.zip", device="cpu")
    venv = VecNormalize(SwarmVecEnv(_cfg(), n_copies=2), norm_reward=False)
    model = PPO("MlpPolicy", venv, seed=1, policy_kwargs=saved.policy_kwargs, device="cpu")
    warm.warm_start(model, venv, source)
    for name, value in saved.policy.state_dict().items():
        th.testing.assert_close(model.policy.state_dict()[name], value, rtol=0, atol=0, msg=name)
    assert model.policy.optimizer.state_dict()["state"]  # Adam's moments came along
    with open(run_dir / "vecnormalize.pkl", "rb") as handle:
        stats = pickle.load(handle)
    np.testing.assert_array_equal(venv.obs_rms.mean, stats.obs_rms.mean)
    np.testing.assert_array_equal(venv.obs_rms.var, stats.obs_rms.var)


def test_init_from_fine_tunes_into_a_new_run_folder(run_dir, tmp_path):
    out = tmp_path / "tuned"
    # seed 1: a fresh network (the source's seed is 0) would differ from the source entirely
    train_cli.main(["--scenario", "one_node_4", "--timesteps", "256", "--n-envs", "2", "--seed", "1", "--out", str(out),
                    "--set", "max_cycles=40", "--set", "collision_weight=50", "--hp", "ppo.n_steps=32",
                    "--hp", "ppo.batch_size=64", "--hp", "eval.episodes=1", "--init-from", str(run_dir / "model.zip"),
                    "--no-progress", "--no-tb"])
    assert yaml.safe_load((out / "args.yml").read_text())["init_from"] == str(run_dir / "model.zip")
    tuned = PPO.load(out / "model.zip", device="cpu")
    assert tuned.num_timesteps == 256  # counted afresh, not continued from the source's 512
    saved = PPO.load(run_dir / "model.zip", device="cpu")
    tuned_state, saved_state = tuned.policy.state_dict(), saved.policy.state_dict()
    difference = sum(float((tuned_state[k] - v).abs().sum()) for k, v in saved_state.items())
    assert 0 < difference < 0.1 * sum(float(v.abs().sum()) for v in saved_state.values())


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--residual"], "the model's actions mean something else: it was trained with residual=False"),
        (["--set", "n_neighbours=3"], "n_neighbours 6 (model) != 3 (env)"),
        (["--hp", "normalize=null"], "does not normalise observations but"),
        (["--hp", "policy.net_arch=[8]"], "its network differs from this run's policy hyperparameters"),
        (["--bc-steps", "5"], "the warm start would overwrite the cloned policy"),
    ],
)
def test_init_from_rejects_a_source_that_does_not_fit(run_dir, tmp_path, capsys, extra, message):
    _fails_with(capsys, message, ["--scenario", "one_node_4", "--timesteps", "64", "--out", str(tmp_path / "run"),
                                  "--set", "max_cycles=40", "--init-from", str(run_dir), "--no-progress", "--no-tb",
                                  *extra])
    assert not (tmp_path / "run" / "model.zip").exists()


def test_init_from_a_missing_model_names_the_path(tmp_path, capsys):
    _fails_with(capsys, f"no model file at '{tmp_path / 'nowhere'}'",
                ["--scenario", "one_node_4", "--timesteps", "64", "--out", str(tmp_path / "run"),
                 "--init-from", str(tmp_path / "nowhere"), "--no-progress", "--no-tb"])


def test_mix_trains_on_every_config_and_scores_each_against_its_budget(tmp_path):
    out = tmp_path / "mixed"
    train_cli.main(["--scenario", "one_node_4", "--mix", "four_nodes_10:6", "--algo", "ppo", "--timesteps", "256",
                    "--n-envs", "3", "--out", str(out), "--set", "max_cycles=20", "--hp", "ppo.n_steps=16",
                    "--hp", "ppo.batch_size=56", "--hp", "eval.episodes=1", "--residual", "--no-progress", "--no-tb"])
    mix = yaml.safe_load((out / "mix.yml").read_text())
    assert [(m["label"], m["copies"]) for m in mix] == [("one_node_4:4", 2), ("four_nodes_10:6", 1)]
    assert swarm_env.SwarmConfig.from_dict(mix[1]["config"]).n_robots == 6
    assert yaml.safe_load((out / "timing.yml").read_text())["robots_per_copy"] == [4, 4, 6]
    assert yaml.safe_load((out / "policy.yml").read_text())["also_trained_on"] == ["four_nodes_10:6"]
    log = yaml.safe_load((out / "evaluations.yml").read_text())
    assert set(log["budget"]) == {"one_node_4:4", "four_nodes_10:6"}
    for row in log["evaluations"]:
        per_config = row["per_config"]
        assert row["deviation_m"] == pytest.approx(np.mean([r["deviation_m"] for r in per_config.values()]))
        assert row["excess_safety_events"] == pytest.approx(sum(r["excess_safety_events"] for r in per_config.values()))
    # the model runs on either config
    for scenario, n in (("one_node_4", None), ("four_nodes_10", 6)):
        env = swarm_env.parallel_env(scenario, n_robots=n)
        obs, _ = env.reset(seed=0)
        assert load_policy(str(out / "best_model.zip"), env).act(np.stack(list(obs.values()))).shape == (env.num_agents, 2)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--mix", "nowhere"], "unknown scenario 'nowhere'"),
        (["--mix", "square_10:0"], "N_ROBOTS must be an integer >= 1"),
        (["--mix", "one_node_4"], "one_node_4:4 listed twice"),
        (["--mix", "square_10", "--mix", "dense_20", "--n-envs", "2"], "fewer than the 3 configs"),
    ],
)
def test_mix_rejects_bad_entries_before_training(tmp_path, capsys, extra, message):
    with pytest.raises(SystemExit):
        train_cli.main(["--scenario", "one_node_4", "--timesteps", "64", "--out", str(tmp_path / "run"), *extra])
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_behaviour_cloning_fits_the_reference():
    from stable_baselines3.common.vec_env import VecNormalize

    from baselines import REGISTRY

    reference = "potential-field" if "potential-field" in REGISTRY else "random"
    cfg = _cfg(max_cycles=25)
    hp = hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4")
    venv = VecNormalize(SwarmVecEnv(cfg, n_copies=2), norm_reward=False)
    model = PPO("MlpPolicy", venv, seed=0, **TINY_PPO)
    info = warm.behaviour_clone(model, venv, [cfg], 2, reference, 60, hp, seed=0)
    assert info["samples"] == 2 * 25 * 4
    assert info["action_mse_last"] < info["action_mse_first"]
    assert np.allclose(model.policy.log_std.detach().numpy(), hp["bc"]["log_std_init"])


def test_residual_run_folder_loads_as_controller_plus_scaled_policy(run_dir, tmp_path):
    residual_dir = _as_residual_run(run_dir, tmp_path, "zero", 0.5)
    env = swarm_env.parallel_env("one_node_4")
    obs, _ = env.reset(seed=0)
    batch = np.stack([obs[a] for a in env.agents])
    plain = load_policy(str(run_dir / "model.zip"), env)
    residual = load_policy(str(residual_dir / "model.zip"), env)
    residual.reset(4, seed=0)
    np.testing.assert_allclose(residual.act(batch), 0.5 * plain.act(batch), atol=1e-6)


def test_checkpoint_rule_puts_safety_then_distance_budget_before_deviation():
    budget = {"collisions": 3.0, "near_miss_events": 6.0, "distance_travelled_m": 12.0}

    def key(collisions, near_misses, distance, deviation):
        row = {"collisions": collisions, "near_miss_events": near_misses,
               "distance_travelled_m": distance, "deviation_m": deviation}
        return callbacks.checkpoint_key(row, budget)

    safe_short_poor = key(3.0, 6.0, 11.0, 0.08)
    safe_long_good = key(2.0, 5.0, 13.5, 0.03)
    unsafe_short_best = key(4.0, 6.0, 10.0, 0.01)
    safe_short_good = key(1.0, 2.0, 12.0, 0.04)
    assert safe_short_good < safe_short_poor < safe_long_good < unsafe_short_best
    assert safe_long_good[:2] == (0.0, 1.5) and unsafe_short_best[:2] == (1.0, 0.0)


def test_train_assignments_use_the_shared_parser(capsys):
    parser = train_cli.build_parser()
    args = parser.parse_args(["--out", "unused", "--set", "activation_order=[0, 2, 1, 3]", "--hp", "ppo.n_steps=64"])
    assert args.overrides == [("activation_order", [0, 2, 1, 3])]
    assert args.hp_overrides == [("ppo.n_steps", 64)]
    assert train_cli.training_configs(args)[0].activation.activation_order == (0, 2, 1, 3)
    with pytest.raises(SystemExit) as info:
        parser.parse_args(["--out", "unused", "--hp", "ppo n_steps=64"])
    assert info.value.code == 2
    assert "--hp: 'ppo n_steps=64' is not KEY=VALUE" in capsys.readouterr().err
