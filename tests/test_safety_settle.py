"""The CBF filter's settling design (issue 31): the pair-radii barrier on the projected point, the
right-hand deadlock turn, per-type bodies, and the named presets (``cbf_preset``, ``+cbf@PRESET``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import swarm_env
from experiments.policies import make_policy, split_suffixes
from swarm_env.config import CBF_PRESETS, SafetyConfig
from swarm_env.observation import obs_layout
from swarm_env.safety import barrier_constraints, blocked_rows, cbf_filter, pair_safe_distance_m, safe, with_preset

CONFIG = swarm_env.make_config("four_nodes_10")
LAYOUT = obs_layout(CONFIG)
ROBOT = CONFIG.robot
SETTLE = SafetyConfig(cbf_preset="settle")


def _observations(layout, range_m: np.ndarray, bearing_rad: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """(B, size) observations with the given neighbour fields (B, K) and zeros elsewhere."""
    obs = np.zeros((range_m.shape[0], layout.size), dtype=np.float32)
    for name, value in (("nbr_range_m", range_m), ("nbr_bearing_sin", np.sin(bearing_rad) * valid),
                        ("nbr_bearing_cos", np.cos(bearing_rad) * valid), ("nbr_valid", valid)):
        obs[:, layout.slices[name]] = value
    return obs


def _sense_pair(pose: np.ndarray) -> np.ndarray:
    """Exact observations of two robots (2, 3: x, y, heading) of each other (the other in slot 0)."""
    k = LAYOUT.n_neighbours
    ranges, bearings, valid = np.zeros((2, k)), np.zeros((2, k)), np.zeros((2, k))
    for i in range(2):  # two robots: a test scene, not the hot path
        other = pose[1 - i, :2] - pose[i, :2]
        ranges[i, 0] = np.hypot(*other)
        bearings[i, 0] = np.arctan2(other[1], other[0]) - pose[i, 2]
        valid[i, 0] = 1.0
    return _observations(LAYOUT, ranges, bearings, valid)


def _go_to(pose: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """A nominal go-to-goal command (2, 2 normalised): full speed, turning toward the goal."""
    to_goal = goal - pose[:, :2]
    error = np.angle(np.exp(1j * (np.arctan2(to_goal[:, 1], to_goal[:, 0]) - pose[:, 2])))
    forward = np.clip(np.hypot(to_goal[:, 0], to_goal[:, 1]) / 0.1, 0.0, 1.0) * (np.abs(error) < 1.0)
    return np.stack([forward, np.clip(2.0 * error, -1.0, 1.0)], axis=1)


def _head_on(params: SafetyConfig, steps: int = 400, dt: float = 0.05) -> tuple[np.ndarray, float, list[np.ndarray]]:
    """Two unicycles swapping places along the x axis, exactly head-on, both filtered: their final
    poses, the smallest centre distance and the trajectory."""
    pose = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, np.pi]])
    goal = np.array([[1.0, 0.0], [0.0, 0.0]])
    closest, path = np.inf, []
    for _ in range(steps):
        action = cbf_filter(LAYOUT, _sense_pair(pose), _go_to(pose, goal), params, ROBOT, CONFIG.sensors).actions.astype(np.float64)
        v, w = action[:, 0] * ROBOT.max_speed_mps, action[:, 1] * ROBOT.max_turn_rate_radps
        pose = pose + dt * np.stack([v * np.cos(pose[:, 2]), v * np.sin(pose[:, 2]), w], axis=1)
        closest = min(closest, float(np.hypot(*(pose[0, :2] - pose[1, :2]))))
        path.append(pose.copy())
    return pose, closest, path


@pytest.mark.parametrize("preset", ["settle", "settle2"])
def test_head_on_pair_passes_on_the_right_and_keeps_its_barrier(preset: str) -> None:
    params = SafetyConfig(cbf_preset=preset)
    pose, closest, path = _head_on(params)
    goal = np.array([[1.0, 0.0], [0.0, 0.0]])
    assert np.hypot(*(pose[:, :2] - goal).T).max() < 0.05, "both robots reach the other's start"
    # the barrier on the projected point keeps the centres at least r_i + r_j + margin - l apart
    floor = 2 * ROBOT.radius_m + params.cbf_radius_margin_m - params.cbf_lookahead_m
    assert closest >= floor - 0.005
    assert closest > 2 * ROBOT.radius_m  # no contact
    # right-hand traffic: where robot 0 (driving +x) passes robot 1 it is on its right (y < 0)
    crossing = min(path, key=lambda p: abs(p[0, 0] - p[1, 0]))
    assert crossing[0, 1] < crossing[1, 1]


def test_without_the_deadlock_turn_the_head_on_pair_stalls() -> None:
    # the same scene without the turn: the QP only brakes (the neighbour is dead ahead, the turn
    # column of its row is 0), so neither robot gets past the other
    pose, closest, _ = _head_on(dataclasses.replace(SETTLE, cbf_preset="", cbf_deadlock_turn=0.0))
    assert (np.abs(pose[:, 0] - np.array([0.0, 1.0])) < 0.5).all()
    assert closest >= 2 * ROBOT.radius_m


def test_blocked_rows_in_closed_form() -> None:
    commanded = np.array([[1.0, 0.0], [1.0, 0.0], [0.05, 0.0], [-0.8, 0.3], [-0.8, 0.3]])
    filtered = np.array([[0.2, 0.0], [0.3, 0.0], [0.0, 0.0], [-0.1, 0.3], [-0.5, 0.3]])
    # ratio 0.25: 0.2 < 0.25 blocked, 0.3 not; a command below 0.1 never; reverse: 0.1 < 0.2 blocked, 0.5 not
    np.testing.assert_array_equal(blocked_rows(commanded, filtered, 0.25), [True, False, False, True, False])


def test_pair_radii_barrier_in_closed_form() -> None:
    # neighbour at bearing 90 degrees, range d: q = (-l, d); boundary where |q| = 2 r + margin
    params = SafetyConfig(cbf_pair_radii=True, cbf_radius_margin_m=0.03, cbf_lookahead_m=0.03, cbf_gamma_per_s=2.0, cbf_share=0.5)
    target = 2 * ROBOT.radius_m + 0.03
    d = np.sqrt(target**2 - 0.03**2)
    distance = pair_safe_distance_m(params, ROBOT.radius_m, ROBOT.radius_m)
    assert distance == pytest.approx(target - 0.03)
    g, h = barrier_constraints(np.array([[d]]), np.array([[1.0]]), np.array([[0.0]]), np.array([[1.0]]), params, ROBOT,
                               safe_distance_m=distance)
    assert h[0, 0] == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(g[0, 0], [2 * -0.03 * ROBOT.max_speed_mps, 2 * d * 0.03 * ROBOT.max_turn_rate_radps])
    # off: the fixed safe distance
    assert pair_safe_distance_m(SafetyConfig(), 0.1, 0.2) == SafetyConfig().cbf_safe_distance_m


def test_pair_radii_read_each_neighbours_type() -> None:
    config = swarm_env.make_config("hetero_10")
    layout = obs_layout(config)
    types = {t.name: t for t in config.robot.types}
    k = layout.n_neighbours
    # one robot of type "large" with one neighbour of type "small" dead ahead at 0.30 m, driving at it
    obs = _observations(layout, np.array([[0.30] + [0.0] * (k - 1)]), np.zeros((1, k)), np.array([[1.0] + [0.0] * (k - 1)]))
    obs[0, layout.slices["type_large"]] = 1.0
    obs[0, layout.slices["nbr_type_small"].start] = 1.0
    params = SafetyConfig(cbf_pair_radii=True, cbf_radius_margin_m=0.03, cbf_lookahead_m=0.03, cbf_gamma_per_s=2.0, cbf_share=0.5)
    out = cbf_filter(layout, obs, np.array([[1.0, 0.0]]), params, config.robot, config.sensors)
    r_large, r_small = types["large"].diameter_m / 2, types["small"].diameter_m / 2
    q = 0.30 - 0.03
    h = q**2 - (r_large + r_small + 0.03) ** 2
    # the large robot's own speed limit scales its row: forward = s gamma h / (2 q v_max,large)
    assert out.actions[0, 0] == pytest.approx(0.5 * 2.0 * h / (2 * q * types["large"].max_speed_mps), rel=1e-5)
    # a neighbour whose type is not known is taken as the largest type
    obs[0, layout.slices["nbr_type_small"].start] = 0.0
    unknown = cbf_filter(layout, obs, np.array([[1.0, 0.0]]), params, config.robot, config.sensors)
    largest = max(t.diameter_m / 2 for t in config.robot.types if t.diameter_m) 
    h_unknown = q**2 - (r_large + max(largest, ROBOT.radius_m) + 0.03) ** 2
    assert unknown.actions[0, 0] == pytest.approx(0.5 * 2.0 * h_unknown / (2 * q * types["large"].max_speed_mps), rel=1e-5)


def test_preset_sets_its_fields_and_refuses_a_conflict() -> None:
    assert CBF_PRESETS["settle"], "the settle preset names its fields"
    for name, value in CBF_PRESETS["settle"].items():
        assert getattr(SETTLE, name) == value
    field, value = next((name, value) for name, value in CBF_PRESETS["settle"].items() if isinstance(value, float))
    other = value + 0.5
    with pytest.raises(ValueError, match=f"{field}.*conflicts with cbf_preset='settle'"):
        SafetyConfig(cbf_preset="settle", **{field: other})
    assert SafetyConfig(cbf_preset="settle", **{field: value}) == SETTLE
    with pytest.raises(ValueError, match="cbf_preset.*unknown preset; known: settle"):
        SafetyConfig(cbf_preset="nope")
    assert with_preset(SafetyConfig(), "settle") == SETTLE
    config = swarm_env.make_config("four_nodes_10", cbf_preset="settle")
    assert config.safety == SETTLE


def test_preset_suffix_equals_the_config_field() -> None:
    assert split_suffixes("potential-field@tuned+cbf@settle") == ("potential-field@tuned", ("cbf@settle",))
    with pytest.raises(ValueError, match=r"unknown filter preset '\+cbf@nope'; known: \+cbf@settle"):
        split_suffixes("potential-field+cbf@nope")
    with pytest.raises(ValueError, match=r"'\+discrete' takes no preset"):
        split_suffixes("potential-field+discrete@settle")
    env = swarm_env.SwarmEnv(CONFIG)
    by_spec = make_policy("potential-field+cbf@settle", env)
    assert by_spec.params == SETTLE
    env_preset = swarm_env.SwarmEnv(swarm_env.make_config("four_nodes_10", cbf_preset="settle"))
    by_config = make_policy("potential-field+cbf", env_preset)
    assert by_config.params == SETTLE
    env.close()
    env_preset.close()


def test_default_gains_unchanged_by_the_new_fields() -> None:
    # the new fields default to off: the legacy barrier (fixed D, no turn) on random scenes
    rng = np.random.default_rng(11)
    k = LAYOUT.n_neighbours
    obs = _observations(LAYOUT, rng.uniform(0.1, 0.5, (500, k)), rng.uniform(-np.pi, np.pi, (500, k)), np.ones((500, k)))
    actions = rng.uniform(-1, 1, (500, 2))
    legacy = SafetyConfig()
    out = cbf_filter(LAYOUT, obs, actions, legacy, ROBOT, CONFIG.sensors)
    explicit = dataclasses.replace(legacy, cbf_pair_radii=False, cbf_deadlock_turn=0.0)
    np.testing.assert_array_equal(out.actions, cbf_filter(LAYOUT, obs, actions, explicit, ROBOT, CONFIG.sensors).actions)
    assert safe(object(), LAYOUT, CONFIG).params == legacy


def test_env_option_with_the_preset_matches_the_preset_suffix() -> None:
    from swarm_env.episodes import record_episode

    cfg_off = CONFIG.with_overrides(max_cycles=60)
    cfg_on = CONFIG.with_overrides(max_cycles=60, safety_filter="cbf", cbf_preset="settle")
    env_off, env_on = swarm_env.SwarmEnv(cfg_off), swarm_env.SwarmEnv(cfg_on)
    by_suffix = make_policy("potential-field@tuned+cbf@settle", env_off)
    plain = make_policy("potential-field@tuned", env_on)
    a = record_episode(cfg_off, by_suffix, 12, label="suffix", env=env_off)
    b = record_episode(cfg_on, plain, 12, label="option", env=env_on)
    np.testing.assert_array_equal(a.positions_m, b.positions_m)
    # and the preset filters differently from the default gains (it is not a no-op)
    legacy = record_episode(cfg_off, make_policy("potential-field@tuned+cbf", env_off), 12, label="legacy", env=env_off)
    assert not np.array_equal(a.positions_m, legacy.positions_m)
    env_off.close()
    env_on.close()


def test_typed_swarm_walls_use_the_own_types_limits_and_the_foldback_the_pairs_bodies() -> None:
    """Several types: the wall barrier's row scales with the robot's own speed limit (as the
    neighbour barriers do), and the fold-back band is read with the pair's radii r_i + r_j and
    the receiver's own IR minimum (the sensors' geometry), in closed form."""
    from swarm_env.safety import foldback_safe_range_m

    config = swarm_env.make_config("one_node_4", ir_static_rays=4).with_overrides(
        types=[{"name": "big", "diameter_m": 0.16, "max_speed_mps": 0.12, "ir_min_range_m": 0.06}],
        formation={"nodes": [{"beacon_xy_m": [1.6, 1.0], "n_robots": 4, "robot_types": [["big", 1], ["default", 3]]}]},
    )
    layout = obs_layout(config)
    k = layout.n_neighbours
    params = SafetyConfig()
    look = params.cbf_lookahead_m
    # the big robot, a wall point straight ahead at 0.3 m, no neighbour: the barrier binds at 0.12 m/s
    obs = np.zeros((1, layout.size), dtype=np.float32)
    obs[0, layout.slices["type_big"]] = 1.0
    obs[0, layout.slices["static_range_m"].start] = 0.3
    obs[0, layout.slices["static_valid"].start] = 1.0
    out = cbf_filter(layout, obs, np.array([[1.0, 0.0]]), params, config.robot, config.sensors)
    h = params.cbf_gamma_per_s * ((0.3 - look) ** 2 - (params.cbf_static_safe_distance_m + look) ** 2)
    assert out.actions[0, 0] == pytest.approx(h / (2 * (0.3 - look) * 0.12), rel=1e-5)  # the big type's 0.12 m/s
    # the fold-back band: a base neighbour read 5 cm above this pair's fold point r_i + r_j + ir_min
    pair = 0.08 + ROBOT.radius_m
    z = pair + 0.06 + 0.05
    nearer = pair + 0.06**2 / (z - pair)
    got = foldback_safe_range_m(np.array([[z]]), 0.2, ROBOT, config.sensors, bodies_m=np.array([[pair]]),
                                ir_min_range_m=np.array([0.06]))
    assert got[0, 0] == pytest.approx(nearer)
    ranges, valid = np.zeros((1, k)), np.zeros((1, k))
    ranges[0, 0], valid[0, 0] = z, 1.0
    nbr = _observations(layout, ranges, np.zeros((1, k)), valid)
    nbr[0, layout.slices["type_big"]] = 1.0
    nbr[0, layout.slices["nbr_type_default"].start] = 1.0
    filtered = cbf_filter(layout, nbr, np.array([[1.0, 0.0]]), dataclasses.replace(params, cbf_foldback_band_m=0.2),
                          config.robot, config.sensors)
    q = nearer - look
    h_pair = params.cbf_share * params.cbf_gamma_per_s * (q**2 - (params.cbf_safe_distance_m + look) ** 2)
    assert filtered.actions[0, 0] == pytest.approx(h_pair / (2 * q * 0.12), rel=1e-5)
