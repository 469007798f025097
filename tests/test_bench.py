from __future__ import annotations

import json

import pytest

from swarm_env import bench


def test_bench_rows_with_the_dynamic_model(tmp_path, capsys):
    out = tmp_path / "bench.json"
    bench.main(["--robots", "4", "--seconds", "0.05", "--with-dynamic", "--vector-envs", "3", "--json", str(out)])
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
    bench.main(["--robots", "4", "--seconds", "0.05", "--with-radio", "--vector-envs", "2", "--json", str(out)])
    data = json.loads(out.read_text())
    (row,) = data["rows"]
    assert data["radio_overrides"] == bench.RADIO_OVERRIDES
    for mac in ("aloha", "tdma"):
        assert row[f"{mac}_cost_ratio"] == pytest.approx(row["env_steps_per_s"] / row[f"{mac}_env_steps_per_s"], abs=0.011)
        assert row[f"vector_{mac}_cost_ratio"] == pytest.approx(
            row["vector_env_steps_per_s"] / row[f"vector_{mac}_env_steps_per_s"], abs=0.011
        )
    assert "aloha cost" in capsys.readouterr().out
