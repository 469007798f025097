from __future__ import annotations

import importlib.util
import json

import pytest

import swarm_env
from swarm_env import bench, config

HAS_VMAS = importlib.util.find_spec("vmas") is not None


def test_bench_rows_with_the_dynamic_model(tmp_path, capsys):
    out = tmp_path / "bench.json"
    bench.main(["--robots", "4", "--seconds", "0.05", "--with-dynamic", "--vector-envs", "3", "--json", str(out),
                "--scaling", "--large"])
    data = json.loads(out.read_text())
    (row,) = data["rows"]
    assert data["dynamic_overrides"] == bench.DYNAMIC_OVERRIDES
    assert row["n_robots"] == 4 and row["env_steps_per_s"] > 0 and row["dynamic_env_steps_per_s"] > 0
    # ratios come from the unrounded rates: equal to the printed ones up to the rounding
    assert row["dynamic_cost_ratio"] == pytest.approx(row["env_steps_per_s"] / row["dynamic_env_steps_per_s"], abs=0.011)
    assert row["vector_n_envs"] == 3 and row["vector_env_steps_per_s"] > 0
    assert row["vector_speedup"] == pytest.approx(row["vector_env_steps_per_s"] / row["env_steps_per_s"], abs=0.011)
    printed = capsys.readouterr().out
    assert "dynamic" in printed and "vector x3" in printed


def test_bench_rows_with_the_radio_channels(tmp_path, capsys):
    out = tmp_path / "bench.json"
    bench.main(["--robots", "4", "--seconds", "0.05", "--with-radio", "--vector-envs", "2", "--json", str(out),
                "--scaling", "--large"])
    data = json.loads(out.read_text())
    (row,) = data["rows"]
    assert data["radio_overrides"] == bench.RADIO_OVERRIDES
    for mac in ("aloha", "tdma"):
        assert row[f"{mac}_cost_ratio"] == pytest.approx(row["env_steps_per_s"] / row[f"{mac}_env_steps_per_s"], abs=0.011)
        assert row[f"vector_{mac}_cost_ratio"] == pytest.approx(
            row["vector_env_steps_per_s"] / row[f"vector_{mac}_env_steps_per_s"], abs=0.011
        )
    assert "aloha cost" in capsys.readouterr().out


def test_scaling_rows_time_each_physics_path_and_vmas_at_the_same_point(tmp_path, capsys):
    out = tmp_path / "bench.json"
    bench.main(["--robots", "2", "--seconds", "0.05", "--vector-envs", "0", "--scaling", "3:2", "--large",
                "--json", str(out)])
    data = json.loads(out.read_text())
    assert data["large_rows"] == [] and data["vmas_scenario"] == "navigation"
    (row,) = data["scaling_rows"]
    assert (row["n_robots"], row["n_envs"]) == (3, 2)
    assert row["env_steps_per_s"] > 0
    assert row["agent_steps_per_s"] == pytest.approx(3 * row["env_steps_per_s"], rel=1e-3)
    assert 0 < row["pymunk_c_step_fraction"] <= 1
    if bench.shared_physics_refusal() is None:
        assert row["physics_modes"] == ["exact", "shared", "shared_force", "shared_force_fast"]
        assert "shared_force_env_steps_per_s" in row or "shared_force_refused" in row
        assert row["shared_force_fast_env_steps_per_s"] > 0  # shared_force with sensing="fast"
        assert "shared_env_steps_per_s" in row or "shared_refused" in row
    else:  # the engine has no shared path yet: the row says so and times the default path only
        assert row["physics_modes"] == ["exact"] and row["shared_refused"]
    printed = capsys.readouterr().out
    assert "vector N=   3 x2" in printed and "exact" in printed
    if HAS_VMAS:
        assert row["vmas_env_steps_per_s"] > 0
        assert row["ratio_vs_vmas"] == pytest.approx(row["env_steps_per_s"] / row["vmas_env_steps_per_s"], rel=0.01)
        assert "ours/VMAS" in printed
    else:
        assert "vmas_env_steps_per_s" not in row and "VMAS not installed" in printed


def test_scaling_row_names_its_targets_and_whether_each_path_meets_them(monkeypatch, capsys):
    monkeypatch.setitem(bench.TARGETS["vector"], (2, 2), {"env_steps_per_s": 1e12})
    monkeypatch.setattr(bench, "_time_vmas", lambda *args: None)  # the targets, not the peer
    (row,) = bench.run_scaling(((2, 2),), 0.02, c_step=False)
    assert row["targets"] == {"env_steps_per_s": 1e12}
    assert row["targets_met"]["exact"] is False
    assert "pymunk_c_step_fraction" not in row
    assert "target >= 1,000,000,000,000 env-steps/s: exact NOT met" in capsys.readouterr().out


def test_targets_are_lower_bounds_on_the_measured_metrics():
    targets = {"env_steps_per_s": 30_000.0, "ratio_vs_vmas": 3.0}
    assert bench._targets_met({"env_steps_per_s": 30_000.0, "ratio_vs_vmas": 3.0}, targets) is True
    assert bench._targets_met({"env_steps_per_s": 40_000.0, "ratio_vs_vmas": 2.99}, targets) is False
    assert bench._targets_met({"env_steps_per_s": 40_000.0}, targets) is True  # no peer: that target not judged
    assert bench._targets_met({"ratio_vs_vmas": 9.0}, targets, "shared_") is None
    assert bench._targets_met({"shared_env_steps_per_s": 29_999.0}, targets, "shared_") is False


def test_large_rows_report_memory_and_a_refused_size_instead_of_raising(tmp_path, capsys):
    out = tmp_path / "bench.json"
    too_many = getattr(config, "MAX_ROBOTS", 10**9) + 1
    with pytest.raises(ValueError):  # the size the large row must report rather than raise
        swarm_env.make_config("four_nodes_10", n_robots=too_many)
    bench.main(["--robots", "2", "--seconds", "0.05", "--vector-envs", "0", "--scaling", "--large", "3",
                str(too_many), "--json", str(out)])
    small, refused = json.loads(out.read_text())["large_rows"]
    assert small["n_robots"] == 3 and small["env_steps_per_s"] > 0 and small["reset_s"] >= 0
    assert small["agent_steps_per_s"] == pytest.approx(3 * small["env_steps_per_s"], rel=1e-2)
    assert small["rss_mb"] > 0 and 0 < small["pymunk_c_step_fraction"] <= 1
    assert refused["n_robots"] == too_many and refused["refused"].startswith("ValueError: n_robots")
    assert set(refused) == {"n_robots", "refused"}
    assert f"large N={too_many:>6}  refused: ValueError: n_robots" in capsys.readouterr().out


def test_pymunk_clock_counts_one_c_step_per_substep_and_restores_pymunk():
    import pymunk.space

    lib = pymunk.space.lib
    env = swarm_env.parallel_env("four_nodes_10", n_robots=3)
    step = bench._env_stepper(env)
    with bench.pymunk_step_clock() as clock:
        for k in range(5):
            step(k)
    assert pymunk.space.lib is lib
    assert clock.calls == 5 * env.config.physics.substeps
    assert clock.seconds > 0
    step(5)  # outside the block nothing is counted
    assert clock.calls == 5 * env.config.physics.substeps


@pytest.mark.parametrize("point", ["10", "10:", "0:4", "a:b", "10:-1"])
def test_a_malformed_scaling_point_is_refused(point, capsys):
    with pytest.raises(SystemExit):
        bench.main(["--scaling", point])
    assert "ROBOTS:COPIES" in capsys.readouterr().err
