"""tools/ab_speed.py: the base checkout loads as a second package beside swarm_env, and its envs
are independent of this checkout's (the same seed gives the same numbers when both are this code)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

import swarm_env

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("ab_speed", ROOT / "tools" / "ab_speed.py")
ab_speed = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(ab_speed)


@pytest.fixture()
def base_package(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "path", list(sys.path))
    package = ab_speed.load_base(ROOT, tmp_path)
    yield package
    for name in [m for m in sys.modules if m == ab_speed.BASE_PACKAGE or m.startswith(ab_speed.BASE_PACKAGE + ".")]:
        del sys.modules[name]


def test_the_base_is_a_separate_package_with_the_same_numbers(base_package):
    assert base_package.__name__ == ab_speed.BASE_PACKAGE
    assert base_package.SwarmEnv is not swarm_env.SwarmEnv
    assert Path(base_package.__file__).parent != Path(swarm_env.__file__).parent
    ours = swarm_env.parallel_env("one_node_4", max_cycles=5)
    theirs = base_package.parallel_env("one_node_4", max_cycles=5)
    obs_a, _ = ours.reset(seed=3)
    obs_b, _ = theirs.reset(seed=3)
    actions = {agent: np.array([0.5, -0.25]) for agent in ours.agents}
    for _ in range(3):
        obs_a, rew_a, *_ = ours.step(actions)
        obs_b, rew_b, *_ = theirs.step(actions)
    for agent in ours.possible_agents:
        np.testing.assert_array_equal(obs_a[agent], obs_b[agent])
        assert rew_a[agent] == rew_b[agent]


def test_a_checkout_without_the_package_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no swarm_env package"):
        ab_speed.load_base(tmp_path, tmp_path / "scratch")


def test_bad_work_names_are_refused():
    with pytest.raises(SystemExit, match="singleN or vecM"):
        ab_speed.main(["--base", str(ROOT), "--work", "single"])
