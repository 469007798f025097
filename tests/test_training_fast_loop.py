"""The fast training loop (issue 28 item 3): ``--fast-tanh`` (:mod:`training.fast_ops`), the
loss-keys selection of BenchMARL's on-policy batch (bit-identical by design) and the
``--fast-loop`` preset, and the ``--bound`` entries of ``tools/train_throughput.py``."""

from __future__ import annotations

import argparse
import importlib.util
import zipfile
from pathlib import Path

import pytest
import yaml

torch = pytest.importorskip("torch")

from training import train as train_cli  # noqa: E402
from training.fast_ops import FastTanh, fast_tanh, swap_tanh  # noqa: E402
from training.run_loop import FAST_LOOP_COPIES, apply_fast_loop  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TINY_BENCHMARL = ["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "480",
                  "--seed", "0", "--n-envs", "4", "--set", "max_cycles=20", "--no-progress", "--no-tb",
                  "--hp", "experiment.on_policy_collected_frames_per_batch=40",
                  "--hp", "experiment.on_policy_minibatch_size=20", "--hp", "experiment.on_policy_n_minibatch_iters=2",
                  "--hp", "experiment.evaluation=false", "--hp", "eval.episodes=1"]
"""Three batches of 10 steps x 4 copies x 4 robots, two epochs of two minibatches each."""


# -- FastTanh -----------------------------------------------------------------------------------


# The bound on |fast_tanh - tanh|: a few float32 roundings of values up to 1 (2.4e-7 on this
# project's CPU); eight of them, so that another CPU's sigmoid and tanh kernels (scalar, AVX2,
# AVX-512: their own last-bit errors) pass too, while a wrong formula errs by 1e-2 or more.
TANH_BOUND = 8 * torch.finfo(torch.float32).eps


def _inputs() -> torch.Tensor:
    generator = torch.Generator().manual_seed(5)
    return torch.cat([torch.randn(20_000, generator=generator) * scale for scale in (1e-6, 1e-2, 0.5, 2.0, 8.0, 40.0)])


def test_fast_tanh_is_tanh_within_float32_rounding():
    x = _inputs()
    assert (fast_tanh(x) - torch.tanh(x)).abs().max().item() <= TANH_BOUND
    exact = torch.tanh(x.double())
    assert (fast_tanh(x).double() - exact).abs().max().item() <= TANH_BOUND
    assert fast_tanh(torch.tensor([0.0, float("inf"), -float("inf")])).tolist() == [0.0, 1.0, -1.0]
    assert fast_tanh(torch.tensor([1e4, -1e4])).tolist() == [1.0, -1.0]  # saturates, no NaN


def test_fast_tanh_gradient_is_one_minus_its_square():
    x = _inputs().requires_grad_(True)
    grad_out = torch.linspace(-3.0, 3.0, x.numel())
    (grad,) = torch.autograd.grad(fast_tanh(x), x, grad_out)
    y = fast_tanh(x.detach())
    assert torch.equal(grad, grad_out * (1 - y * y)) or (grad - grad_out * (1 - y * y)).abs().max() <= 3 * TANH_BOUND
    (reference,) = torch.autograd.grad(torch.tanh(x), x, grad_out)
    assert (grad - reference).abs().max().item() <= 3 * 2 * TANH_BOUND  # |d(1 - y^2)| <= 2 |dy|, |grad_out| <= 3


def test_fast_tanh_runs_under_vmap_and_leaves_its_input_alone():
    x = torch.randn(3, 5, 4, generator=torch.Generator().manual_seed(3))
    before = x.clone()
    assert torch.allclose(torch.vmap(fast_tanh)(x), torch.tanh(x), atol=TANH_BOUND, rtol=0)
    assert torch.equal(x, before)


def test_swap_tanh_replaces_every_tanh_module_and_keeps_the_weights():
    net = torch.nn.Sequential(torch.nn.Linear(3, 4), torch.nn.Tanh(), torch.nn.Sequential(torch.nn.Linear(4, 4),
                                                                                          torch.nn.Tanh()), torch.nn.ReLU())
    generator = torch.Generator().manual_seed(11)
    with torch.no_grad():  # weights of at most 0.5: a tanh's rounding moves the output by at most 2 x its own
        for parameter in net.parameters():
            parameter.copy_(torch.rand(parameter.shape, generator=generator) - 0.5)
    state = {key: value.clone() for key, value in net.state_dict().items()}
    x = torch.randn(7, 3, generator=generator)
    before = net(x)
    assert swap_tanh(net) == 2
    assert [type(module).__name__ for module in net.modules()].count("FastTanh") == 2
    assert not any(isinstance(module, torch.nn.Tanh) for module in net.modules())
    assert all(torch.equal(state[key], value) for key, value in net.state_dict().items())
    assert (net(x) - before).abs().max().item() <= 4 * TANH_BOUND
    assert list(FastTanh().parameters()) == []


# -- --fast-loop ---------------------------------------------------------------------------------


def _namespace(**given) -> argparse.Namespace:
    values = {"fast_loop": True, "fast_tanh": False, "physics": None, "sensing": None, "n_envs": None, "backend": "benchmarl",
              **given}
    return argparse.Namespace(**values)


@pytest.mark.parametrize("backend", ["benchmarl", "sb3"])
def test_fast_loop_fills_only_what_the_command_left_unset(backend):
    args = _namespace(backend=backend)
    apply_fast_loop(args)
    assert (args.fast_tanh, args.physics, args.sensing, args.n_envs) == (True, "shared", "fast", FAST_LOOP_COPIES[backend])
    given = _namespace(backend=backend, physics="exact", sensing="exact", n_envs=8)
    apply_fast_loop(given)
    assert (given.fast_tanh, given.physics, given.sensing, given.n_envs) == (True, "exact", "exact", 8)
    only_sensing = _namespace(backend=backend, sensing="exact")  # each default filled on its own
    apply_fast_loop(only_sensing)
    assert (only_sensing.physics, only_sensing.sensing) == ("shared", "exact")
    off = _namespace(backend=backend, fast_loop=False)
    apply_fast_loop(off)
    assert (off.fast_tanh, off.physics, off.sensing, off.n_envs) == (False, None, None, None)


@pytest.mark.parametrize("option", ["--fast-tanh", "--fast-loop"])
def test_rllib_refuses_the_fast_options(tmp_path, capsys, option):
    with pytest.raises(SystemExit) as info:
        train_cli.main(["--backend", "rllib", "--timesteps", "64", "--out", str(tmp_path / "run"), "--no-progress", option])
    assert info.value.code == 2 and f"{option} is for --backend sb3 and benchmarl" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_sb3_fast_tanh_run_builds_fast_tanh_networks_and_records_it(tmp_path):
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    out = tmp_path / "sb3"
    assert train_cli.main(["--scenario", "one_node_4", "--timesteps", "256", "--seed", "0", "--n-envs", "2", "--set",
                           "max_cycles=30", "--hp", "ppo.n_steps=32", "--hp", "ppo.batch_size=64", "--hp",
                           "ppo.n_epochs=1", "--hp", "eval.episodes=1", "--no-progress", "--no-tb", "--fast-tanh",
                           "--out", str(out)]) == 0
    args = yaml.safe_load((out / "args.yml").read_text())
    assert args["fast_tanh"] is True and args["fast_loop"] is False and args["physics"] == "exact"
    assert args["sensing"] == "exact"  # --fast-tanh alone leaves the sensing as it was
    model = PPO.load(out / "model.zip", device="cpu")
    kinds = [type(module).__name__ for module in model.policy.modules()]
    assert kinds.count("FastTanh") == 4 and "Tanh" not in kinds  # two hidden layers each of actor and critic
    with zipfile.ZipFile(out / "model.zip") as archive:
        assert "policy.pth" in archive.namelist()
    # --resume takes the run's --fast-tanh from its args.yml (the networks' kernel is part of the run)
    parser = train_cli.build_parser()
    resumed = train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out)]))
    assert resumed.fast_tanh is True and resumed.fast_loop is False
    with pytest.raises(SystemExit):  # a different kernel is a different run
        train_cli.resumed_args(parser, parser.parse_args(["--resume", "--out", str(out), "--fast-loop"]))


# -- BenchMARL: the loss-keys selection and --fast-loop ------------------------------------------


def _policy_tensors(folder: Path) -> dict[str, torch.Tensor]:
    state = torch.load(folder / "policy.pt", weights_only=False, map_location="cpu").state_dict()
    return {key: value for key, value in state.items() if isinstance(value, torch.Tensor)}


def test_the_slim_batch_trains_the_same_weights_as_the_whole_batch(tmp_path, monkeypatch):
    pytest.importorskip("benchmarl")
    import training.benchmarl_backend as backend

    seen_keys: list[set] = []
    slim = backend.slim_on_policy_batch

    def recording(process_batch, losses):
        call = slim(process_batch, losses)

        def wrapped(group, batch):
            result = call(group, batch)
            seen_keys.append(set(result.keys(True, True)))
            return result

        return wrapped

    monkeypatch.setattr(backend, "slim_on_policy_batch", recording)
    assert train_cli.main([*TINY_BENCHMARL, "--out", str(tmp_path / "slim")]) == 0
    assert seen_keys and seen_keys[0] == {("robots", "observation"), "state", ("robots", "action"),
                                          ("robots", "log_prob"), ("robots", "advantage"),
                                          ("robots", "value_target"), ("robots", "state_value")}
    monkeypatch.setattr(backend, "slim_on_policy_batch", lambda process_batch, losses: process_batch)
    assert train_cli.main([*TINY_BENCHMARL, "--out", str(tmp_path / "whole")]) == 0
    slimmed, whole = _policy_tensors(tmp_path / "slim"), _policy_tensors(tmp_path / "whole")
    assert slimmed.keys() == whole.keys() and all(torch.equal(slimmed[key], whole[key]) for key in whole)
    assert (tmp_path / "slim" / "evaluations.yml").read_text() == (tmp_path / "whole" / "evaluations.yml").read_text()


def test_benchmarl_fast_loop_run_records_its_choices_and_loads_as_a_controller(tmp_path):
    pytest.importorskip("benchmarl")
    from training.benchmarl_policy import load_policy

    out = tmp_path / "fast"
    command = [argument for argument in TINY_BENCHMARL if argument not in ("--n-envs", "4")]
    assert train_cli.main([*command, "--fast-loop", "--hp", "experiment.on_policy_collected_frames_per_batch=256",
                           "--timesteps", "1024", "--out", str(out)]) == 0
    args = yaml.safe_load((out / "args.yml").read_text())
    assert (args["fast_loop"], args["fast_tanh"], args["physics"], args["n_envs"]) == (True, True, "shared", 128)
    assert args["sensing"] == "fast"
    policy = torch.load(out / "policy.pt", weights_only=False, map_location="cpu")
    kinds = [type(module).__name__ for module in policy.modules()]
    assert kinds.count("FastTanh") == 2 and "Tanh" not in kinds
    # the saved FastTanh policy loads as a controller and plays its recorded evaluation again (selection seed 2000)
    import swarm_env
    from training.selection import policy_scores

    config = swarm_env.SwarmConfig.from_yaml((out / "config.yml").read_text())
    row = yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"][-1]
    controller = load_policy(out / "policy.pt", swarm_env.SwarmEnv(config))
    names = ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m", "min_separation_m")
    assert policy_scores(config, controller, [2000], "benchmarl") == {name: row[name] for name in names}


# -- tools/train_throughput.py --bound -----------------------------------------------------------


def _throughput_tool():
    spec = importlib.util.spec_from_file_location("train_throughput", ROOT / "tools" / "train_throughput.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_bound_entries_name_an_algorithm_and_its_variants():
    tool = _throughput_tool()
    assert tool.parse_bound_entry("mappo") == ("mappo", set())
    assert tool.parse_bound_entry("ippo+fast-tanh+unslimmed") == ("ippo", {"fast-tanh", "unslimmed"})
    assert tool.parse_bound_entry("sb3+fast-tanh") == ("sb3", {"fast-tanh"})
    with pytest.raises(ValueError, match="unknown variant 'unslimmed'"):
        tool.parse_bound_entry("sb3+unslimmed")
    with pytest.raises(ValueError, match="unknown algorithm 'ppo'"):
        tool.parse_bound_entry("ppo")


def test_cpu_breakdown_parts_add_up_to_the_loop_less_the_evaluations():
    tool = _throughput_tool()
    row = tool.cpu_breakdown(6000, {"learn": 5.0, "eval": 1.0, "env": 1.0, "inference": 0.5, "update": 2.0, "gae": 0.1})
    assert row["loop_cpu_s"] == 4.0 and row["glue_cpu_s"] == 0.5  # 4 - 1 - 0.5 - 2
    assert sum(row[f"{part}_cpu_fraction"] for part in tool.CPU_PARTS) == pytest.approx(1.0)
    assert (row["env_steps_per_cpu_s_loop"], row["env_steps_per_cpu_s_update"], row["env_steps_per_cpu_s_env"]) == (
        1500.0, 3000.0, 6000.0)


def test_stopwatch_leaves_out_calls_made_inside_the_excluded_part():
    tool = _throughput_tool()
    watch = tool._Stopwatch()
    step = watch.wrap("env", lambda: sum(range(20_000)), unless="eval")
    evaluation = watch.wrap("eval", lambda: [step() for _ in range(3)])
    step()
    evaluation()
    assert watch.calls == {"env": 1, "eval": 1}  # the three steps inside the evaluation are not the loop's env
    assert set(watch.cpu_seconds) == {"env", "eval"} and all(value >= 0 for value in watch.cpu_seconds.values())


def test_append_session_keeps_what_the_file_holds(tmp_path):
    import json

    tool = _throughput_tool()
    path = tmp_path / "throughput.json"
    path.write_text(json.dumps({"timesteps": 256000, "rows": [{"entry": "sb3"}]}))
    tool.append_session(path, {"when": "a", "rows": [1]})
    tool.append_session(path, {"when": "b", "rows": [2]})
    record = json.loads(path.read_text())
    assert record["rows"] == [{"entry": "sb3"}] and record["timesteps"] == 256000
    assert [session["when"] for session in record["sessions"]] == ["a", "b"]
    tool.append_session(tmp_path / "new.json", {"when": "c"})
    assert json.loads((tmp_path / "new.json").read_text()) == {"sessions": [{"when": "c"}]}
