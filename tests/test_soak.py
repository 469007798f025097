"""Memory across resets, and the soak tool: no leak, no NaN, everything inside its space."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import swarm_env
from swarm_env import soak
from swarm_env.files import atomic_path, atomic_write_text

pytestmark = pytest.mark.skipif(math.isnan(soak.rss_mb()), reason="needs /proc/self/statm")


_MEASURE = """
import gc, sys
import numpy as np
import swarm_env
from swarm_env.soak import rss_mb
kind, warm_up, measured = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
if kind == "single":
    env = swarm_env.parallel_env(max_cycles=5)
    zero = {a: np.zeros(2) for a in env.possible_agents}
    def reset_and_step(k):
        env.reset(seed=k)
        env.step(zero)
else:
    env = swarm_env.vector_env(n_envs=4, max_cycles=5)
    zero = np.zeros((4, env.n_robots, 2))
    def reset_and_step(k):
        env.reset(seed=k)
        env.step(zero)
for k in range(warm_up):  # the allocator's pools fill first, then RSS must stay flat
    reset_and_step(k)
gc.collect()
before = rss_mb()
for k in range(measured):
    reset_and_step(warm_up + k)
gc.collect()
print(rss_mb() - before)
"""


def _growth_mb(kind: str, warm_up: int, measured: int) -> float:
    """RSS growth over ``measured`` resets (each with one step) after ``warm_up`` ones, in a fresh
    process: in the test process, other tests' garbage and fragmentation would blur it."""
    result = subprocess.run([sys.executable, "-c", _MEASURE, kind, str(warm_up), str(measured)],
                            capture_output=True, text=True, timeout=600, check=True)
    return float(result.stdout.strip())


def test_resets_of_the_single_env_do_not_leak():
    # A world built per reset leaked 3-5 KB per reset (4.5-7.5 MB here); what remains is the
    # allocator growing its pools in 1 MiB steps, which levels off after about 2,000 resets.
    assert _growth_mb("single", 400, 1500) < 2.5


def test_resets_of_the_vector_env_do_not_leak():
    assert _growth_mb("vector", 150, 400) < 2.5  # 1,600 copy resets (the old worlds: 5-8 MB)


def test_soak_reports_valid_values_and_a_flat_memory_curve():
    report = soak.soak(3_000, n_envs=4, max_cycles=20, report_every=500, quiet=True)
    assert report["env_steps"] == 3_000 and report["resets"] == 4 * (750 // 20)  # 750 steps per copy
    assert report["non_finite"] == 0 and report["out_of_space"] == 0
    assert len(report["samples"]) == 6 and report["samples"][-1]["env_steps"] == 3_000


def test_soak_cli_exit_status_and_json(tmp_path):
    out = tmp_path / "soak.json"
    assert soak.main(["--steps", "200", "--n-envs", "0", "--max-cycles", "30", "--report-every", "100", "--json", str(out)]) == 0
    assert '"resets": 6' in out.read_text()


def test_atomic_writes_leave_the_old_file_or_the_new_one(tmp_path):
    target = tmp_path / "out.json"
    atomic_write_text(target, "old")
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(target) as temporary:
            temporary.write_text("half")
            raise KeyboardInterrupt
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]  # no temporary left
    atomic_write_text(target, "new")
    assert target.read_text() == "new" and oct(target.stat().st_mode & 0o777) != "0o600"


def test_soak_with_everything_on_checks_the_arena_and_runs_batteries_empty():
    report = soak.soak(400, n_envs=2, max_cycles=100, report_every=200, quiet=True, overrides=soak.EVERYTHING)
    assert report["overrides"] == soak.EVERYTHING and report["resets"] == 2 * 2  # 200 steps per copy
    assert report["non_finite"] == 0 and report["out_of_space"] == 0 and report["out_of_arena"] == 0
    # 5 J at >= 0.2 W idle lasts at most 25 s: some robot-steps, not all, are spent empty
    assert 0 < report["empty_battery_robot_steps"] < 400 * 10


def test_soak_counts_robots_outside_the_arena(monkeypatch):
    # a planted escape: positions shifted past the arena's width must be counted and fail the CLI
    from swarm_env.vector import SwarmVectorEnv

    true_positions = SwarmVectorEnv.positions_m.fget
    monkeypatch.setattr(SwarmVectorEnv, "positions_m", property(lambda self: true_positions(self) + [100.0, 0.0]))
    report = soak.soak(20, n_envs=2, max_cycles=10, report_every=10, quiet=True)
    assert report["out_of_arena"] == 20 * 10  # every robot of every copy, every step
    assert soak.main(["--steps", "4", "--n-envs", "2", "--report-every", "2"]) == 1
