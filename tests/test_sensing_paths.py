"""The vector env's sensing paths: ``sensing="exact"`` (copy m is one env with its seed) and the
opt-in ``sensing="fast"`` (one noise stream for all copies, arithmetic wraps, float32 trigonometry)."""

from __future__ import annotations

import functools
import hashlib
import math
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

import swarm_env
from baselines import make_controller
from swarm_env import sensors
from swarm_env.sensors import box_muller_normals, draw_shared_sensor_noise, wrap_angle, wrap_angle_fast
from swarm_env.vector import SENSING_PATHS, SwarmVectorEnv

ROOT = Path(__file__).resolve().parents[1]


def _stream_digest(sensing: str, n_envs: int, seed: int, steps: int, **overrides) -> str:
    """sha256 of the observations, rewards and infos of a random-action run (actions from
    ``seed``), copies 1 and M - 1 reset at a third and copy 0 at two thirds of the run."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=n_envs, sensing=sensing, **overrides)
    obs, _ = venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    digest = hashlib.sha256(obs.tobytes())
    for step in range(steps):
        if step == steps // 3:
            obs, info = venv.reset(seed=[seed + 1, seed + 2], copies=[1, n_envs - 1])
            digest.update(obs.tobytes())
        if step == 2 * steps // 3:  # a partial reset without seeds: the copies' sequences continue
            obs, info = venv.reset(copies=[0])
            digest.update(obs.tobytes())
        obs, rewards, _, _, info = venv.step(rng.uniform(-1, 1, (n_envs, venv.n_robots, 2)))
        digest.update(obs.tobytes())
        digest.update(rewards.tobytes())
        for key in sorted(info):
            digest.update(np.ascontiguousarray(info[key]).tobytes())
    return digest.hexdigest()


# -- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize("sensing", ["Fast", "", "shared", None, 1, True])
def test_unknown_sensing_is_refused_naming_the_field_and_the_values(sensing):
    with pytest.raises(ValueError, match=r"sensing = .* allowed: 'exact', 'fast'"):
        SwarmVectorEnv(swarm_env.make_config(), 2, sensing=sensing)
    with pytest.raises(ValueError, match="sensing"):
        swarm_env.vector_env(n_envs=2, sensing=sensing)


def test_torchrl_env_passes_sensing_to_its_engine():
    pytest.importorskip("torchrl")
    assert swarm_env.torchrl_env(n_envs=2, sensing="fast").engine.sensing == "fast"
    with pytest.raises(ValueError, match="sensing"):
        swarm_env.torchrl_env(n_envs=2, sensing="bogus")


def test_the_paths_are_named_and_exact_is_the_default():
    assert SENSING_PATHS == ("exact", "fast")
    assert swarm_env.vector_env(n_envs=2).sensing == "exact"
    default = swarm_env.vector_env(n_envs=3)
    named = swarm_env.vector_env(n_envs=3, sensing="exact")
    a, b = default.reset(seed=5), named.reset(seed=5)
    np.testing.assert_array_equal(a[0], b[0])


# -- determinism and the switch -------------------------------------------------------------


@pytest.fixture(params=["one block", "blocks of 2 copies"])
def block_size(request, monkeypatch):
    """Sense all copies in one block, and in blocks of two copies (as batches over
    ``SENSE_BLOCK_ROWS`` robots are): the blocks draw one after the other from the one stream."""
    if request.param == "blocks of 2 copies":
        monkeypatch.setattr(sensors, "SENSE_BLOCK_ROWS", 20)
    return request.param


@pytest.mark.usefixtures("block_size")
def test_fast_sensing_is_bitwise_deterministic_with_partial_resets():
    assert _stream_digest("fast", 5, 11, 30) == _stream_digest("fast", 5, 11, 30)


def test_fast_sensing_is_bitwise_deterministic_across_processes():
    code = (
        "import sys; sys.path.insert(0, 'tests'); "
        "from test_sensing_paths import _stream_digest; "
        "print(_stream_digest('fast', 5, 11, 30))"
    )
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert result.stdout.strip() == _stream_digest("fast", 5, 11, 30)


def test_fast_sensing_differs_from_exact_and_depends_on_the_seeds():
    fast = _stream_digest("fast", 3, 5, 9)
    assert fast != _stream_digest("exact", 3, 5, 9)
    assert fast != _stream_digest("fast", 3, 6, 9)


def test_a_full_reset_restarts_the_stream_and_a_partial_one_continues_it():
    venv = swarm_env.vector_env("four_nodes_10", n_envs=3, sensing="fast")
    first, _ = venv.reset(seed=[4, 5, 6])
    venv.step(np.zeros((3, 10, 2)))
    again, _ = venv.reset(seed=[4, 5, 6])
    np.testing.assert_array_equal(first, again)  # the stream is a function of the reset's seeds
    # Copy 1 reset alone with its first seed: its world is the same, its noise is the next in the
    # stream, so its observation differs from its first one; the others are untouched.
    before, _ = venv.reset(seed=[4, 5, 6])
    after, _ = venv.reset(seed=[5], copies=[1])
    np.testing.assert_array_equal(after[[0, 2]], before[[0, 2]])
    assert not np.array_equal(after[1], before[1])
    np.testing.assert_array_equal(venv.positions_m[1], _positions_at_reset([4, 5, 6])[1])


def _positions_at_reset(seeds) -> np.ndarray:
    venv = swarm_env.vector_env("four_nodes_10", n_envs=len(seeds))
    venv.reset(seed=list(seeds))
    return venv.positions_m


def test_copies_share_one_stream_on_the_fast_path_only():
    # Two copies with the same seed: the exact path gives each its own generator (identical
    # observations); the fast path draws their noise from one stream (different observations).
    exact, _ = swarm_env.vector_env("four_nodes_10", n_envs=2).reset(seed=[7, 7])
    fast, _ = swarm_env.vector_env("four_nodes_10", n_envs=2, sensing="fast").reset(seed=[7, 7])
    np.testing.assert_array_equal(exact[0], exact[1])
    assert not np.array_equal(fast[0], fast[1])


def test_without_noise_the_fast_path_is_the_exact_one_to_float32_rounding():
    # noise=False draws nothing, so the paths differ only in the wraps and the float32 sines and
    # cosines: the same trajectory (open-loop actions), observations within a few float32 ulps.
    actions = np.random.default_rng(3).uniform(-1, 1, (12, 4, 10, 2))
    runs = {}
    for sensing in SENSING_PATHS:
        venv = swarm_env.vector_env("four_nodes_10", n_envs=4, sensing=sensing, noise=False)
        obs, _ = venv.reset(seed=2)
        trace = [obs]
        for step_actions in actions:
            obs, rewards, *_ = venv.step(step_actions)
            trace.append(obs)
        runs[sensing] = (np.stack(trace), rewards, venv.positions_m)
    (obs_exact, rewards_exact, pos_exact), (obs_fast, rewards_fast, pos_fast) = runs["exact"], runs["fast"]
    np.testing.assert_array_equal(pos_fast, pos_exact)
    np.testing.assert_array_equal(rewards_fast, rewards_exact)
    np.testing.assert_allclose(obs_fast, obs_exact, rtol=0, atol=2e-5)
    assert not np.array_equal(obs_fast, obs_exact)  # float32 trigonometry: not the same bits


def test_pickle_round_trip_of_fast_sensing_continues_identically():
    venv = swarm_env.vector_env(n_envs=3, sensing="fast")
    venv.reset(seed=4)
    actions = np.random.default_rng(0).uniform(-1, 1, (6, 3, 10, 2))
    venv.step(actions[0])
    clone = pickle.loads(pickle.dumps(venv))
    for step_actions in actions[1:]:
        a, b = venv.step(step_actions), clone.step(step_actions)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])


# -- the fast path's pieces -----------------------------------------------------------------


def test_the_arithmetic_wrap_is_the_exact_one_to_rounding_and_in_range():
    edges = np.array([0.0, -0.0, math.pi, -math.pi, 2 * math.pi, -2 * math.pi, 3 * math.pi, -3 * math.pi,
                      np.nextafter(math.pi, 4), np.nextafter(-math.pi, -4), 1e-300, -1e-300])
    angles = np.concatenate([edges, np.random.default_rng(0).uniform(-10, 10, 100_000)])
    fast, exact = wrap_angle_fast(angles), wrap_angle(angles)
    assert np.all(fast > -math.pi - 1e-15) and np.all(fast <= math.pi)
    # the same angle: equal modulo 2 pi to rounding (pi and -pi are the same direction)
    np.testing.assert_allclose(np.sin(fast), np.sin(exact), rtol=0, atol=1e-14)
    np.testing.assert_allclose(np.cos(fast), np.cos(exact), rtol=0, atol=1e-14)
    inside = np.abs(exact) < math.pi - 1e-9
    np.testing.assert_allclose(fast[inside], exact[inside], rtol=0, atol=1e-14)
    assert wrap_angle_fast(np.array([math.pi]))[0] == math.pi  # (-pi, pi], as headings_rad reports


def test_box_muller_normals_are_standard_normal():
    uniform = np.random.default_rng(1).random((2, 100_000), dtype=np.float32)
    normal = box_muller_normals(uniform)
    assert normal.shape == (200_000,) and normal.dtype == np.float32
    assert stats.kstest(normal, "norm").pvalue > 1e-3
    assert abs(normal.mean()) < 5 * 1 / math.sqrt(normal.size)
    assert abs(normal.std() - 1) < 0.01
    # pairs are independent: the two halves uncorrelated
    assert abs(np.corrcoef(normal[:100_000], normal[100_000:])[0, 1]) < 0.02
    # the float32 uniforms bound the tails: sqrt(-2 ln 2^-24)
    assert np.abs(normal).max() <= math.sqrt(-2 * math.log(2.0**-24)) + 1e-5


def test_the_shared_draw_fills_every_field_from_one_stream():
    noise = draw_shared_sensor_noise(np.random.default_rng(2), 30, 8)
    fields = noise._asdict()
    assert fields.pop("heading").shape == (30,)
    for name, values in fields.items():
        assert values.shape == (30, 8), name
    for name in ("dropout", "outlier", "outlier_value"):  # uniform on [0, 1): dropouts and outliers at their rates
        values = noise._asdict()[name]
        assert 0 <= values.min() and values.max() < 1, name
        assert stats.kstest(values.reshape(-1), "uniform").pvalue > 1e-3, name
    for name in ("fading", "ir", "bearing"):
        assert stats.kstest(noise._asdict()[name].reshape(-1), "norm").pvalue > 1e-3, name
    flat = np.concatenate([v.reshape(-1) for v in noise])
    assert np.unique(flat).size > 0.99 * flat.size  # no field repeats another's numbers
    again = draw_shared_sensor_noise(np.random.default_rng(2), 30, 8)
    for a, b in zip(noise, again):
        np.testing.assert_array_equal(a, b)


# -- statistics of whole episodes -------------------------------------------------------------


@functools.lru_cache(maxsize=None)
def _controller_episodes(sensing: str, seeds: range, max_cycles: int) -> dict[str, np.ndarray]:
    venv = swarm_env.vector_env("four_nodes_10", n_envs=len(seeds), sensing=sensing, max_cycles=max_cycles)
    controller = make_controller("potential-field", venv.obs_layout, venv.config)
    obs, _ = venv.reset(seed=list(seeds))
    controller.reset(venv.n_envs * venv.n_robots)
    while True:
        actions = controller.act(obs.reshape(-1, obs.shape[-1])).reshape(venv.n_envs, venv.n_robots, 2)
        obs, _, terminated, truncated, _ = venv.step(actions)
        if (terminated | truncated).all():
            summaries = venv.episode_summaries()
            return {name: np.array([getattr(s, name) for s in summaries], dtype=float)
                    for name in ("deviation_m", "collisions", "converged")}


def test_the_paper_controller_has_the_same_episode_statistics_on_both_sensing_paths():
    # The fast path draws other noise (another stream, Box-Muller normals) and rounds its angles
    # differently: per episode the numbers move, over many seeds (tuning seeds 1000-1999) their
    # distributions must agree.  A wrong noise scale, a lost field or a wrong bearing moves the
    # deviation or the settled fraction far outside these intervals.
    seeds = range(1000, 1032)
    exact = _controller_episodes("exact", seeds, 400)
    fast = _controller_episodes("fast", seeds, 400)
    for name in ("deviation_m", "collisions"):
        a, b = exact[name], fast[name]
        # the fast path's mean inside the exact path's 99 % t-interval of the mean
        half = stats.t.ppf(0.995, len(a) - 1) * a.std(ddof=1) / np.sqrt(len(a))
        assert abs(b.mean() - a.mean()) <= half, (name, a.mean(), b.mean(), half)
        # and no difference a paired t-test sees (p uniform where they agree: 0.001 keeps false alarms rare)
        assert stats.ttest_rel(a, b).pvalue > 0.001, (name, a.mean(), b.mean())
    settled_exact, settled_fast = int(exact["converged"].sum()), int(fast["converged"].sum())
    interval = stats.binomtest(settled_exact, len(seeds)).proportion_ci(confidence_level=0.99, method="wilson")
    assert interval.low <= settled_fast / len(seeds) <= interval.high, (settled_exact, settled_fast)
    table = [[settled_exact, len(seeds) - settled_exact], [settled_fast, len(seeds) - settled_fast]]
    assert stats.fisher_exact(table).pvalue > 0.001, table
    assert 0 < settled_exact < len(seeds)  # the controller settles some episodes, not all: the comparison means something
