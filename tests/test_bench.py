from __future__ import annotations

import json

from swarm_env import bench


def test_bench_rows_with_the_dynamic_model(tmp_path, capsys):
    out = tmp_path / "bench.json"
    bench.main(["--robots", "4", "--seconds", "0.05", "--with-dynamic", "--json", str(out)])
    data = json.loads(out.read_text())
    (row,) = data["rows"]
    assert data["dynamic_overrides"] == bench.DYNAMIC_OVERRIDES
    assert row["n_robots"] == 4 and row["env_steps_per_s"] > 0 and row["dynamic_env_steps_per_s"] > 0
    assert row["dynamic_cost_ratio"] == round(row["env_steps_per_s"] / row["dynamic_env_steps_per_s"], 2)
    assert "dynamic" in capsys.readouterr().out
