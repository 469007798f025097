"""Sweeps on Ray: the evaluation and experiment grids' jobs as Ray tasks give the process pool's
numbers.  The tests start a local Ray instance on loopback and stop it."""

from __future__ import annotations

import json
import subprocess

import pytest

import swarm_env
from training.ray_cluster import init_ray  # before ray: it sets Ray's environment variables

ray = pytest.importorskip("ray")

from experiments import evaluate as ev  # noqa: E402
from experiments.jobs import run_jobs, split_jobs, use_ray  # noqa: E402

VOLATILE = {"provenance", "wall_s", "cpu_s", "cpu_s_by_group", "command", "workers", "sources_changed_during_run"}


def _ray_processes() -> set[int]:
    out = subprocess.run(["ps", "-eo", "pid,args"], capture_output=True, text=True).stdout
    return {int(line.split()[0]) for line in out.splitlines()[1:] if "raylet" in line or "gcs_server" in line}


def _strip(data):
    if isinstance(data, dict):
        return {k: _strip(v) for k, v in data.items() if k not in VOLATILE}
    if isinstance(data, list):
        return [_strip(v) for v in data]
    return data


@pytest.fixture(scope="module")
def local_ray():
    before = _ray_processes()
    assert init_ray("local", num_cpus=2)
    yield
    use_ray(None)
    ray.shutdown()
    assert _ray_processes() <= before, "Ray processes left behind"


def test_ray_tasks_give_the_process_pool_results(local_ray):
    config = swarm_env.make_config("one_node_4", max_cycles=15)
    jobs = [*split_jobs(config, "potential-field", 0, 4, workers=2), *split_jobs(config, "random", 10, 3, workers=2)]
    pool = run_jobs(jobs, workers=2, progress=False)
    on_ray = run_jobs(jobs, workers=2, progress=False, ray_address="local")
    assert [[repr(r.summary) for r in results] for results in on_ray] == [[repr(r.summary) for r in results] for results in pool]
    assert [[r.seed for r in results] for results in on_ray] == [[0, 1], [2, 3], [10], [11, 12]]


def test_swarm_eval_on_ray_writes_the_process_pools_json(local_ray, tmp_path):
    common = ["--policy", "potential-field", "--policy", "random", "--scenario", "one_node_4", "--episodes", "3",
              "--set", "max_cycles=15", "--workers", "2", "--no-progress"]
    assert ev.main([*common, "--json", str(tmp_path / "pool.json")]) == 0
    assert ev.main([*common, "--ray-address", "local", "--json", str(tmp_path / "ray.json")]) == 0
    pool, on_ray = (json.loads((tmp_path / f"{name}.json").read_text()) for name in ("pool", "ray"))
    assert _strip(on_ray) == _strip(pool)


def test_the_tracking_grid_on_ray_gives_the_process_pools_rows(local_ray, tmp_path):
    from experiments.tracking.cli import main

    common = ["--episodes", "1", "--formation-episodes", "1", "--uncertainties", "0.2", "--disturbances", "0.3",
              "--duration-s", "4", "--settle-s", "1", "--formation-duration-s", "2", "--formation-settle-s", "1",
              "--trajectories", "circle", "--no-extras", "--no-progress", "--workers", "2"]
    assert main([*common, "--json", str(tmp_path / "pool.json")]) == 0
    assert main([*common, "--ray-address", "local", "--json", str(tmp_path / "ray.json")]) == 0
    pool, on_ray = (json.loads((tmp_path / f"{name}.json").read_text()) for name in ("pool", "ray"))
    assert _strip(on_ray["rows"]) == _strip(pool["rows"])


def test_paper_reduced_on_ray_gives_the_process_pools_claims(local_ray, tmp_path):
    common = ["paper", "--episodes", "2", "--reduced", "--no-progress", "--proposed", "random", "--behavior-based",
              "zero", "--leader-follower", "zero", "--workers", "2"]
    assert ev.main([*common, "--json", str(tmp_path / "pool.json")]) == 0
    assert ev.main([*common, "--ray-address", "local", "--json", str(tmp_path / "ray.json")]) == 0
    pool, on_ray = (json.loads((tmp_path / f"{name}.json").read_text()) for name in ("pool", "ray"))
    assert _strip(on_ray["claims"]) == _strip(pool["claims"])


def test_a_blank_ray_address_is_refused():
    with pytest.raises(ValueError, match="--ray-address"):
        use_ray(" ")
