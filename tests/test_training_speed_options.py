"""The training loop's speed options: the engine choice ``physics`` (hyperparameter and
``swarm-train --physics``), the sensing path ``sensing`` (hyperparameter and ``swarm-train
--sensing``), ``--update-threads``, and the breakdown arithmetic of
``tools/train_throughput.py``.  The defaults must leave the documented runs as they were."""

from __future__ import annotations

import functools
import importlib.util
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")
pytest.importorskip("torch")

import torch  # noqa: E402

import swarm_env  # noqa: E402
from training import hyperparameters  # noqa: E402
from training import train as train_cli  # noqa: E402
from training.sb3_adapter import SwarmVecEnv  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TINY_SB3 = ["--scenario", "one_node_4", "--timesteps", "256", "--seed", "0", "--n-envs", "2", "--set", "max_cycles=30",
            "--hp", "ppo.n_steps=32", "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=2", "--hp", "eval.episodes=1",
            "--no-progress", "--no-tb"]
"""Two rollouts of 32 steps x 2 copies x 4 robots, two epochs each."""


def _cfg(**overrides):
    return swarm_env.make_config("one_node_4", **{"max_cycles": 30, **overrides})


def _rollout(venv: SwarmVecEnv, steps: int) -> np.ndarray:
    """Observations of ``steps`` steps with fixed pseudo-random actions, stacked."""
    rng = np.random.default_rng(4)
    frames = [venv.reset()]
    for _ in range(steps):
        frames.append(venv.step(rng.uniform(-1, 1, (venv.num_envs, 2)).astype(np.float32))[0])
    venv.close()
    return np.stack(frames)


def _weights(folder: Path) -> bytes:
    with zipfile.ZipFile(folder / "model.zip") as archive:
        return archive.read("policy.pth")


# -- physics ------------------------------------------------------------------------------------


def test_exact_physics_is_the_default_path_bit_for_bit():
    default = _rollout(SwarmVecEnv(_cfg(), 3, seed=9), 12)
    assert _rollout(SwarmVecEnv(_cfg(), 3, seed=9, physics="exact"), 12).tobytes() == default.tobytes()
    hp = hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "four_nodes_10")
    assert hp["physics"] == "exact"


def test_shared_physics_is_reproducible_and_tracks_the_exact_path():
    exact = _rollout(SwarmVecEnv(_cfg(), 3, seed=9), 12)
    shared = _rollout(SwarmVecEnv(_cfg(), 3, seed=9, physics="shared"), 12)
    assert shared.tobytes() == _rollout(SwarmVecEnv(_cfg(), 3, seed=9, physics="shared"), 12).tobytes()
    # copies sharing a space: the same motion up to rounding, not the same bits in general
    np.testing.assert_allclose(shared, exact, atol=1e-5)


def test_shared_physics_in_workers_is_the_shared_path_in_process_when_one_worker_holds_every_copy():
    local = _rollout(SwarmVecEnv(_cfg(), 2, seed=5, physics="shared"), 8)
    remote = _rollout(SwarmVecEnv(_cfg(), 2, seed=5, physics="shared", workers=1), 8)
    assert local.tobytes() == remote.tobytes()


def test_bad_physics_values_are_refused_naming_the_field(capsys):
    with pytest.raises(ValueError, match=r"physics = 'fast' is invalid: must be one of exact, shared"):
        SwarmVecEnv(_cfg(), 2, physics="fast")
    with pytest.raises(ValueError, match=r"physics = 'fast' is invalid: must be one of exact, shared"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("physics", "fast")])
    with pytest.raises(SystemExit):
        train_cli.main(["--out", "unused", "--physics", "fast"])
    assert "invalid choice: 'fast'" in capsys.readouterr().err


# -- sensing ------------------------------------------------------------------------------------


@pytest.fixture
def engine_sensing(monkeypatch) -> list[tuple[int, str]]:
    """(copies, sensing) of every SwarmVectorEnv built in this process from now on."""
    built: list[tuple[int, str]] = []
    init = swarm_env.SwarmVectorEnv.__init__

    @functools.wraps(init)  # its signature stays readable (the training code asks it for sensing=)
    def recording(self, *args, **kwargs):
        init(self, *args, **kwargs)
        built.append((self.n_envs, self.sensing))

    monkeypatch.setattr(swarm_env.SwarmVectorEnv, "__init__", recording)
    return built


@pytest.mark.parametrize("workers", [0, 1])
def test_fast_sensing_reaches_the_sb3_engine(workers):
    default = SwarmVecEnv(_cfg(), 3, seed=9)
    assert default.get_attr("sensing") == ["exact"] * default.num_envs  # one slot per robot of each copy
    default.close()
    venv = SwarmVecEnv(_cfg(), 3, seed=9, sensing="fast", workers=workers)
    assert venv.sensing == "fast" and venv.get_attr("sensing") == ["fast"] * venv.num_envs  # asked of the engines
    fast = _rollout(venv, 12)
    assert fast.tobytes() == _rollout(SwarmVecEnv(_cfg(), 3, seed=9, sensing="fast"), 12).tobytes()
    # another noise stream: other observations than the exact path's (the noise is on in one_node_4)
    assert not np.array_equal(fast, _rollout(SwarmVecEnv(_cfg(), 3, seed=9), 12))


def test_fast_sensing_without_noise_is_the_exact_path_to_float32_rounding():
    exact = _rollout(SwarmVecEnv(_cfg(noise=False), 3, seed=9), 12)
    np.testing.assert_allclose(_rollout(SwarmVecEnv(_cfg(noise=False), 3, seed=9, sensing="fast"), 12), exact, atol=1e-5)


def test_bad_sensing_values_are_refused_naming_the_field(capsys):
    with pytest.raises(ValueError, match=r"sensing = 'slow' is invalid: must be one of exact, fast"):
        SwarmVecEnv(_cfg(), 2, sensing="slow")
    with pytest.raises(ValueError, match=r"sensing = 'slow' is invalid: must be one of exact, fast"):
        hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4", [("sensing", "slow")])
    assert hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "four_nodes_10")["sensing"] == "exact"
    with pytest.raises(SystemExit):
        train_cli.main(["--out", "unused", "--sensing", "slow"])
    assert "argument --sensing: invalid choice: 'slow'" in capsys.readouterr().err


def test_an_sb3_fast_sensing_run_trains_on_it_evaluates_exact_and_resumes_with_it(tmp_path, engine_sensing):
    out = tmp_path / "fast"
    assert train_cli.main([*TINY_SB3, "--out", str(out), "--sensing", "fast", "--hp", "eval.freq_timesteps=128"]) == 0
    # the training copies' engine (one group of 2 copies) senses fast; every evaluation env exactly
    assert engine_sensing.count((2, "fast")) == 1 and [s for _, s in engine_sensing].count("fast") == 1
    assert len(engine_sensing) > 1
    args = yaml.safe_load((out / "args.yml").read_text())
    assert args["sensing"] == "fast" and yaml.safe_load((out / "hyperparams.yml").read_text())["sensing"] == "exact"
    parser = train_cli.build_parser()
    assert train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out)])).sensing == "fast"
    with pytest.raises(SystemExit):  # another sensing path is another run
        train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out), "--sensing", "exact"]))
    assert train_cli.main(["--resume", "--out", str(out), "--timesteps", "512", "--no-progress", "--no-tb"]) == 0
    assert yaml.safe_load((out / "status.yml").read_text())["timesteps"] >= 512


def _as_recorded_before_sensing(out: Path, **args_changes) -> None:
    """Rewrite a run's args.yml and hyperparams.yml as a run from before --sensing existed wrote
    them (no ``sensing`` key), with ``args_changes``, and re-record their sha256 in status.yml."""
    from training import run_folder

    for name, changes in (("args.yml", args_changes), ("hyperparams.yml", {})):
        record = yaml.safe_load((out / name).read_text())
        record.pop("sensing", None)
        record.update(changes)
        (out / name).write_text(yaml.safe_dump(record, sort_keys=False))
    status = yaml.safe_load((out / "status.yml").read_text())
    status["records"] = {name: run_folder.sha256_of(out / name) for name in run_folder.CHECKED_RECORDS}
    (out / "status.yml").write_text(yaml.safe_dump(status, sort_keys=False))


def test_a_run_recorded_before_sensing_existed_resumes_exact_even_with_fast_loop(tmp_path, engine_sensing):
    out = tmp_path / "old"
    assert train_cli.main([*TINY_SB3, "--out", str(out), "--fast-tanh"]) == 0
    _as_recorded_before_sensing(out, fast_loop=True)  # a --fast-loop run from before: it sensed exactly
    parser = train_cli.build_parser()
    resumed = train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out)]))
    assert (resumed.sensing, resumed.fast_loop, resumed.physics) == ("exact", True, "exact")
    with pytest.raises(SystemExit):
        train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out), "--sensing", "fast"]))
    engine_sensing.clear()
    assert train_cli.main(["--resume", "--out", str(out), "--timesteps", "512", "--no-progress", "--no-tb"]) == 0
    assert all(sensing == "exact" for _, sensing in engine_sensing)
    _as_recorded_before_sensing(out, backend="rllib", fast_loop=False)  # rllib has no --sensing: it stays unset
    assert train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out)])).sensing is None


@pytest.mark.parametrize(("extra", "message"), [
    (["--backend", "rllib", "--physics", "shared"], "--physics is for --backend sb3 and benchmarl"),
    (["--backend", "rllib", "--sensing", "fast"], "--sensing is for --backend sb3 and benchmarl"),
    (["--backend", "rllib", "--sensing", "exact"], "--sensing is for --backend sb3 and benchmarl"),
    (["--backend", "rllib", "--update-threads", "2"], "--update-threads: an integer >= 1, for --backend sb3 and benchmarl"),
    (["--update-threads", "0"], "--update-threads must be >= 1"),
    (["--backend", "benchmarl", "--algo", "mappo", "--update-threads", "0"], "--update-threads: an integer >= 1"),
])
def test_bad_speed_options_stop_before_training(tmp_path, capsys, extra, message):
    with pytest.raises(SystemExit) as info:
        train_cli.main(["--timesteps", "64", "--out", str(tmp_path / "run"), "--no-progress", *extra])
    assert info.value.code == 2 and message in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


# -- swarm-train runs ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def default_weights(tmp_path_factory) -> bytes:
    out = tmp_path_factory.mktemp("speed") / "default"
    assert train_cli.main([*TINY_SB3, "--out", str(out)]) == 0
    return _weights(out)


def test_the_explicit_defaults_train_the_same_weights(default_weights, tmp_path):
    out = tmp_path / "explicit"
    assert train_cli.main([*TINY_SB3, "--out", str(out), "--physics", "exact", "--update-threads", "1"]) == 0
    assert _weights(out) == default_weights
    args = yaml.safe_load((out / "args.yml").read_text())
    assert args["physics"] == "exact" and args["update_threads"] == 1


def test_update_threads_apply_to_the_gradient_steps_only(tmp_path, monkeypatch):
    from stable_baselines3 import PPO
    from stable_baselines3.common.policies import ActorCriticPolicy

    seen: dict[str, set[int]] = {"update": set(), "collect": set()}
    train, forward = PPO.train, ActorCriticPolicy.forward

    def recording_train(self):
        seen["update"].add(torch.get_num_threads())
        return train(self)

    def recording_forward(self, *args, **kwargs):
        seen["collect"].add(torch.get_num_threads())
        return forward(self, *args, **kwargs)

    monkeypatch.setattr(PPO, "train", recording_train)
    monkeypatch.setattr(ActorCriticPolicy, "forward", recording_forward)
    before = torch.get_num_threads()
    out = tmp_path / "threads"
    assert train_cli.main([*TINY_SB3, "--out", str(out), "--physics", "shared", "--update-threads", "2"]) == 0
    assert seen == {"update": {2}, "collect": {1}}
    assert torch.get_num_threads() == 1  # --torch-threads after the run, not the update's count
    torch.set_num_threads(before)
    timing = yaml.safe_load((out / "timing.yml").read_text())
    args = yaml.safe_load((out / "args.yml").read_text())
    assert (timing["torch_threads"], timing["update_threads"]) == (1, 2)
    assert args["physics"] == "shared" and yaml.safe_load((out / "hyperparams.yml").read_text())["physics"] == "exact"


def test_a_shared_physics_run_repeats_itself(tmp_path):
    runs = []
    for name in ("a", "b"):
        assert train_cli.main([*TINY_SB3, "--out", str(tmp_path / name), "--physics", "shared"]) == 0
        runs.append(_weights(tmp_path / name))
    assert runs[0] == runs[1]


# -- BenchMARL ----------------------------------------------------------------------------------


def test_benchmarl_task_builds_the_training_env_with_its_physics_and_evaluates_exact():
    pytest.importorskip("benchmarl")
    from training.benchmarl_tasks import task_for

    task = task_for("one_node_4", {"max_cycles": 20, "physics": "shared"})
    assert task.swarm_config().episode.max_cycles == 20  # physics is no env config field
    evaluation = task.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")()
    training = task.get_env_fun(num_envs=3, continuous_actions=True, seed=0, device="cpu")()
    assert (evaluation.engine.physics, training.engine.physics) == ("exact", "shared")
    assert task_for("one_node_4").physics == "exact"
    with pytest.raises(ValueError, match="physics = 'fast' is invalid; must be one of exact, shared"):
        task_for("one_node_4", {"physics": "fast"})


def test_benchmarl_task_builds_the_training_env_with_its_sensing_and_evaluates_exact():
    pytest.importorskip("benchmarl")
    from training.benchmarl_tasks import task_for

    task = task_for("one_node_4", {"max_cycles": 20, "sensing": "fast", "physics": "shared"})
    assert task.swarm_config().episode.max_cycles == 20  # sensing is no env config field
    evaluation = task.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")()
    training = task.get_env_fun(num_envs=3, continuous_actions=True, seed=0, device="cpu")()
    assert (evaluation.engine.sensing, training.engine.sensing) == ("exact", "fast")
    assert (evaluation.engine.physics, training.engine.physics) == ("exact", "shared")
    assert task_for("one_node_4").sensing == "exact"
    with pytest.raises(ValueError, match="sensing = 'slow' is invalid; must be one of exact, fast"):
        task_for("one_node_4", {"sensing": "slow"})


def test_benchmarl_run_records_physics_sensing_and_update_threads(tmp_path, monkeypatch, engine_sensing):
    pytest.importorskip("benchmarl")
    from benchmarl.experiment import Experiment

    seen: set[int] = set()
    optimizer_loop = Experiment._optimizer_loop

    def recording(self, group):
        seen.add(torch.get_num_threads())
        return optimizer_loop(self, group)

    monkeypatch.setattr(Experiment, "_optimizer_loop", recording)
    out = tmp_path / "ippo"
    assert train_cli.main([
        "--backend", "benchmarl", "--algo", "ippo", "--scenario", "one_node_4", "--timesteps", "320", "--seed", "0",
        "--out", str(out), "--n-envs", "4", "--set", "max_cycles=20", "--no-progress", "--no-tb",
        "--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
        "--hp", "experiment.on_policy_n_minibatch_iters=1", "--hp", "eval.episodes=1",
        "--physics", "shared", "--sensing", "fast", "--update-threads", "2"]) == 0
    assert seen == {2} and torch.get_num_threads() == 1
    args = yaml.safe_load((out / "args.yml").read_text())
    timing = yaml.safe_load((out / "timing.yml").read_text())
    assert args["physics"] == "shared" and args["sensing"] == "fast" and timing["update_threads"] == 2
    # BenchMARL's training env (4 copies) senses fast; its evaluation env and the selection's exactly
    assert (4, "fast") in engine_sensing and [s for _, s in engine_sensing].count("fast") == 1
    assert any(sensing == "exact" for _, sensing in engine_sensing)


# -- tools/train_throughput.py --------------------------------------------------------------------


def _throughput_tool():
    spec = importlib.util.spec_from_file_location("train_throughput", ROOT / "tools" / "train_throughput.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_breakdown_parts_add_up_to_the_loop_and_the_bound_is_the_update_rate():
    tool = _throughput_tool()
    timing = {"learn_wall_s": 12.0, "eval_time_s": 2.0, "env_time_s": 3.0, "reference_time_s": 1.0, "env_steps": 5000,
              "n_copies": 4, "torch_threads": 1, "env_steps_per_s": 416.7}
    row = tool.breakdown(timing, {"inference": 1.5, "update": 2.5, "gae": 0.25})
    assert row["loop_s"] == 10.0 and row["env_s"] == 4.0 and row["glue_s"] == 2.0  # 10 - 4 - 1.5 - 2.5
    assert sum(row[f"{part}_fraction"] for part in tool.PARTS) == pytest.approx(1.0)
    assert row["update_bound_env_steps_per_s"] == 2000.0 and row["env_steps_per_s_loop"] == 500.0


def test_entries_take_extra_swarm_train_arguments():
    tool = _throughput_tool()
    assert tool.entry_arguments("mappo+--n-envs 128 --physics shared") == [
        "--backend", "benchmarl", "--algo", "mappo", "--n-envs", "128", "--physics", "shared"]
    assert tool.entry_arguments("sb3") == ["--backend", "sb3", "--algo", "ppo"]
    with pytest.raises(ValueError, match="unknown name 'ppo'"):
        tool.entry_arguments("ppo+--n-envs 8")
