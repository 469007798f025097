"""A Ray node lost in the middle of a sweep: on a local two-node cluster (loopback, started and
stopped here, ``ray.cluster_utils.Cluster``) the worker node is killed while it runs jobs; the
sweep completes on the head node through Ray's task retries, with every job's result exactly
once and the process pool's numbers."""

from __future__ import annotations

import sys
import threading
import time
import uuid
from pathlib import Path

import pytest

from training.ray_cluster import prepare_environment  # before ray: it sets Ray's environment variables

prepare_environment()
ray = pytest.importorskip("ray")
cluster_utils = pytest.importorskip("ray.cluster_utils")

from experiments import mechanisms  # noqa: E402
from experiments.jobs import Job, run_jobs  # noqa: E402

GRID = """\
policy: potential-field
seeds: {first: 1000, count: 2}
scenarios:
  - {scenario: one_node_4, horizon_s: 1.0}
channels:
  ideal: {radio_mac: ideal}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
inactive_modes:
  scale0.25: {inactive_mode: scale, inactive_command_scale: 0.25}
inactive_tx_duty: [1.0]
schedules: [simultaneous]
"""
"""Two cells, two episodes of 10 steps each: one job for each node (the jobs' cost is not the point)."""
OBJECT_STORE_BYTES = 75 * 1024 * 1024
"""Each node's object store: Ray's smallest (the results are a few numbers)."""


def doomed_or_not(item: tuple[str, str, int, mechanisms.CellJob]) -> dict[str, list[float]]:
    """Worker: record that this attempt started (marker file: job index, node, attempt id); on the
    doomed node, wait to be killed there (so that the kill lands in the middle of a job, whatever
    the machine's speed); elsewhere, once a job has reached the doomed node (the head's CPU held
    until then, so that Ray places jobs there), the cell's numbers as the process pool computes them."""
    markers, doomed, index, cell_job = item
    node = ray.get_runtime_context().get_node_id()
    (Path(markers) / f"{index}_{node}_{uuid.uuid4().hex[:8]}").touch()
    if node == doomed:
        time.sleep(600)  # ended by the node's death
    deadline = time.monotonic() + 60
    while not any(doomed in p.name for p in Path(markers).iterdir()) and time.monotonic() < deadline:
        time.sleep(0.05)
    return mechanisms.cell_numbers(cell_job)


# the tasks' worker function lives in this test module, which Ray's workers cannot import by name
ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])


def _cell_jobs(tmp_path: Path) -> list[mechanisms.CellJob]:
    (tmp_path / "grid.yml").write_text(GRID)
    grid = mechanisms.load_grid(tmp_path / "grid.yml")
    return [mechanisms.CellJob(Job(grid.config(cell), grid.policy, grid.seeds.start, None, len(grid.seeds)), cell.horizon_s)
            for cell in grid.cells()]


@pytest.fixture()
def two_nodes():
    """A head node and a worker node (1 CPU each, the smallest object store) on loopback; both
    stopped afterwards."""
    cluster = cluster_utils.Cluster(initialize_head=True, connect=False, enable_token_auth=False,
                                    head_node_args={"num_cpus": 1, "include_dashboard": False,
                                                    "include_log_monitor": False,  # log_to_driver is off anyway
                                                    "no_monitor": True,  # no autoscaler: the nodes are fixed
                                                    "node_ip_address": "127.0.0.1",
                                                    "object_store_memory": OBJECT_STORE_BYTES,
                                                    # a dead node is noticed in about a second, not 30 s
                                                    "_system_config": {"health_check_initial_delay_ms": 0,
                                                                       "health_check_period_ms": 300,
                                                                       "health_check_failure_threshold": 3}})
    worker = cluster.add_node(num_cpus=1, node_ip_address="127.0.0.1", object_store_memory=OBJECT_STORE_BYTES,
                              include_log_monitor=False)
    cluster.wait_for_nodes()
    ray.init(address=cluster.address, log_to_driver=False, configure_logging=False)
    try:
        yield cluster, worker
    finally:
        ray.shutdown()
        cluster.shutdown()


def test_a_sweep_whose_worker_node_dies_completes_each_job_once_with_the_pools_numbers(tmp_path, two_nodes):
    cluster, worker = two_nodes
    cell_jobs = _cell_jobs(tmp_path)
    markers = tmp_path / "markers"
    markers.mkdir()
    items = [(str(markers), worker.node_id, i, job) for i, job in enumerate(cell_jobs)]

    sweep_over = threading.Event()

    def kill_the_worker_node_once_it_runs_a_job() -> None:
        while not any(worker.node_id in p.name for p in markers.iterdir()):
            if sweep_over.wait(0.05):
                return
        cluster.remove_node(worker, allow_graceful=False)  # SIGKILL of its raylet and workers

    killer = threading.Thread(target=kill_the_worker_node_once_it_runs_a_job)
    killer.start()
    try:
        on_ray = run_jobs(items, progress=False, worker=doomed_or_not, ray_address=cluster.address)
    finally:
        sweep_over.set()
        killer.join()
    # the process pool's numbers are one process's (tests/test_ray_sweeps.py, tests/test_evaluate.py):
    # computed here, without starting a pool
    pool = run_jobs(cell_jobs, workers=1, progress=False, worker=mechanisms.cell_numbers)
    assert len(cell_jobs) == 2 and pool[0] != pool[1]  # two distinct results: a swapped or repeated one shows
    assert on_ray == pool  # every job once, in job order, with the process pool's numbers
    started = [p.name.split("_") for p in markers.iterdir()]
    lost = {int(index) for index, node, _ in started if node == worker.node_id}
    assert lost, "no job ran on the killed node"
    for index in lost:  # each job caught by the kill ran again, on the head node, and counted once
        assert any(int(i) == index and node != worker.node_id for i, node, _ in started)
    assert len(on_ray) == len(cell_jobs)
