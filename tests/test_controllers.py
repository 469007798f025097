"""The scripted controllers' vector fields on canonical two- and three-robot layouts.

Observations are written by hand (``tests/helpers.observation_rows``: a robot heading east,
body frame x forward, y left, noise-free config so the fold-back rules are off) and the
expected force, schema vector or action is worked out from the module docstrings' formulas:
repulsion pushes a close neighbour's robot away, attraction pulls towards the slot, the
formation rule attracts a same-node neighbour beyond the desired distance ``th`` and repels
one inside it (with its hysteresis band), and the potential-field, behaviour-based and
leader-follower controllers turn and drive the way those fields say.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import line_config, observation_rows

import swarm_env
from baselines.behavior_based import BehaviorBasedController, BehaviorBasedGains
from baselines.leader_follower import LeaderFollowerController
from baselines.perception import desired_distance_m
from baselines.potential_field import PotentialFieldController, PotentialFieldGains

CONFIG = line_config(1, 3)  # spacing 0.3 m: th = 0.3 m; the IR fold-back rules are off without noise
LAYOUT = swarm_env.SwarmEnv(CONFIG).obs_layout
TH = 0.3
K_TURN = 0.5 / (0.1 * 3.6)  # k_theta / (dt * max turn rate): eq. (9) as a turn fraction per radian

# Potential-field gains that leave one term at a time.
ONLY_REPULSION = PotentialFieldGains(beacon_gain=0.0, ghost_gain_per_m=0.0, formation_gain_per_m=0.0)
ONLY_FORMATION = PotentialFieldGains(beacon_gain=0.0, ghost_gain_per_m=0.0, repulsion_gain=0.0)


def _pf(gains: PotentialFieldGains | None = None, n: int = 1) -> PotentialFieldController:
    controller = PotentialFieldController(LAYOUT, CONFIG, gains)
    controller.reset(n)
    return controller


def _force(controller, slots, neighbours=(), beacons=None) -> np.ndarray:
    controller.act(observation_rows(LAYOUT, slots, neighbours, beacon_body_m=beacons))
    return controller.last["force"]


def test_the_desired_distance_is_the_formation_spacing():
    assert desired_distance_m(CONFIG) == pytest.approx(TH)


# -- potential field ---------------------------------------------------------------------------


def test_potential_field_attraction_pulls_towards_the_slot():
    # eq. (5) + section 4 with the slot on the beacon 1 m ahead: 2.0 / m x 1 m + 0.3 (fully faded in)
    np.testing.assert_allclose(_force(_pf(), [(1.0, 0.0)]), [[2.3, 0.0]], atol=1e-12)
    # near the slot the beacon term has faded out: only k_attr x the slot vector remains
    np.testing.assert_allclose(_force(_pf(), [(0.1, -0.05)]), [[0.2, -0.1]], atol=1e-12)


@pytest.mark.parametrize(("bearing", "r"), [(0.0, 0.12), (math.pi / 2, 0.06), (-2.5, 0.2)])
def test_potential_field_repulsion_pushes_a_close_neighbour_away_with_a_linear_ramp(bearing, r):
    # eq. (6): k_r (1 - r / d_inf) away from the neighbour, d_inf = 0.8 th = 0.24 m
    magnitude = 1.0 * (1.0 - r / (0.8 * TH))
    force = _force(_pf(ONLY_REPULSION), [(1.0, 0.0)], [[(r, bearing, False)]])
    np.testing.assert_allclose(force, [[-magnitude * math.cos(bearing), -magnitude * math.sin(bearing)]], atol=1e-7)
    assert _force(_pf(ONLY_REPULSION), [(1.0, 0.0)], [[(0.25, bearing, False)]]).tolist() == [[0.0, 0.0]]


def test_potential_field_repulsion_of_two_neighbours_adds_up():
    # three robots: neighbours at 0.12 m, 60 degrees either side ahead: the sideways parts cancel
    force = _force(_pf(ONLY_REPULSION), [(1.0, 0.0)], [[(0.12, math.pi / 3, False), (0.12, -math.pi / 3, False)]])
    np.testing.assert_allclose(force, [[-2 * 0.5 * 0.5, 0.0]], atol=1e-7)


@pytest.mark.parametrize(("r", "sign"), [(0.34, 1.0), (0.26, -1.0)])
def test_potential_field_formation_rule_attracts_beyond_th_and_repels_inside(r, sign):
    # section 3: k_f (r - th) towards a same-node neighbour on the left (no repulsion beyond 0.24 m)
    controller = _pf(ONLY_FORMATION)
    force = _force(controller, [(1.0, 0.0)], [[(r, math.pi / 2, True)]])
    np.testing.assert_allclose(force, [[0.0, 1.0 * (r - TH)]], atol=1e-7)
    turn = controller.act(observation_rows(LAYOUT, [(1.0, 0.0)], [[(r, math.pi / 2, True)]]))[0, 1]
    assert np.sign(turn) == sign  # turns towards (attract) or away from (repel) the neighbour
    # a neighbour of another node is left alone by the rule
    assert _force(_pf(ONLY_FORMATION), [(1.0, 0.0)], [[(r, math.pi / 2, False)]]).tolist() == [[0.0, 0.0]]


def test_potential_field_formation_rule_rests_inside_its_hysteresis_band():
    controller = _pf(ONLY_FORMATION)
    forces = [_force(controller, [(1.0, 0.0)], [[(r, 0.0, True)]])[0, 0] for r in (0.29, 0.33, 0.35, 0.33, 0.31)]
    # 0.01 m error: satisfied; 0.03 m stays satisfied (below band_out 0.04); 0.05 m breaks it,
    # after which 0.03 m acts again, until all errors are inside band_in (0.02 m)
    np.testing.assert_allclose(forces, [0.0, 0.0, 0.05, 0.03, 0.0], atol=1e-7)


def test_potential_field_steers_by_the_sum_of_its_fields():
    # slot 1 m ahead, a neighbour of another node 0.12 m behind on the left: repulsion 0.5 at -45 deg
    obs = observation_rows(LAYOUT, [(1.0, 0.0)], [[(0.12, 3 * math.pi / 4, False)]])
    force = np.array([2.3 + 0.5 * math.cos(-math.pi / 4), 0.5 * math.sin(-math.pi / 4)])
    actions = _pf().act(obs)
    np.testing.assert_allclose(actions, [[0.5, K_TURN * math.atan2(force[1], force[0])]], atol=1e-6)


# -- behaviour based ---------------------------------------------------------------------------

QUIET = dict(noise_gain=0.0)


def _bb(**gains) -> BehaviorBasedController:
    controller = BehaviorBasedController(LAYOUT, CONFIG, BehaviorBasedGains(**{**QUIET, **gains}))
    controller.reset(1, seed=0)
    return controller


def _vector(controller, slots, neighbours=()) -> np.ndarray:
    controller.act(observation_rows(LAYOUT, slots, neighbours))
    return controller.last["vector"]


def test_behavior_based_move_to_goal_is_a_unit_vector_to_the_slot():
    np.testing.assert_allclose(_vector(_bb(), [(0.3, 0.4)]), [[0.6, 0.8]], atol=1e-12)
    np.testing.assert_allclose(_vector(_bb(goal_gain=0.5), [(3.0, 4.0)]), [[0.3, 0.4]], atol=1e-12)


@pytest.mark.parametrize(("r", "magnitude"), [(0.2, (0.24 - 0.2) / (0.24 - 0.13)), (0.1, 2.0)])
def test_behavior_based_avoid_robot_pushes_away_linearly_and_saturates_inside_the_margin(r, magnitude):
    # sphere of influence S = 0.8 th = 0.24 m, margin M = 0.13 m; neighbour straight ahead
    vector = _vector(_bb(goal_gain=0.0, formation_gain=0.0, avoid_gain=0.4), [(1.0, 0.0)], [[(r, 0.0, False)]])
    np.testing.assert_allclose(vector, [[-min(0.4 * magnitude, 1.0), 0.0]], atol=1e-7)


@pytest.mark.parametrize(("r", "zone"), [(0.35, 0.5), (0.25, -0.5), (0.45, 0.0), (0.41, 1.0), (0.31, 0.0)])
def test_behavior_based_maintain_formation_has_the_sign_of_the_range_error_by_zone(r, zone):
    # e = r - th; dead |e| < 0.02, controlled 0.02..0.08 linear, ballistic beyond; reach 1.2 th = 0.36 m
    if r > 0.36:
        zone = 0.0
    vector = _vector(_bb(goal_gain=0.0, avoid_gain=0.0, formation_gain=0.3), [(1.0, 0.0)], [[(r, math.pi / 2, True)]])
    np.testing.assert_allclose(vector, [[0.0, 0.3 * zone]], atol=1e-7)


def test_behavior_based_three_robot_layout_sums_the_schemas_and_saturates():
    # goal ahead, a same-node neighbour at 0.35 m on the left (+0.5 zone), another node's robot at
    # 0.2 m on the right (avoid 0.364 pushes left): total (1, 0.3 x 0.5 + 0.364), unit length
    vector = _vector(_bb(), [(1.0, 0.0)], [[(0.35, math.pi / 2, True), (0.2, -math.pi / 2, False)]])
    raw = np.array([1.0, 0.3 * 0.5 + (0.24 - 0.2) / (0.24 - 0.13)])
    np.testing.assert_allclose(vector, [raw / np.linalg.norm(raw)], atol=1e-7)


# -- leader follower ---------------------------------------------------------------------------


def _lf(obs: np.ndarray) -> np.ndarray:
    controller = LeaderFollowerController(LAYOUT, CONFIG)
    controller.reset(obs.shape[0])
    return controller.act(obs)


def test_leader_follower_drives_at_cruise_speed_to_a_slot_ahead_without_turning():
    # slot on the beacon 0.5 m ahead: q' = a1 (offset - q) = 2 x 0.5 m/s, capped at 0.1 m/s = half speed
    np.testing.assert_allclose(_lf(observation_rows(LAYOUT, [(0.5, 0.0)])), [[0.5, 0.0]], atol=1e-6)


def test_leader_follower_turns_on_the_spot_towards_a_slot_behind_and_left():
    actions = _lf(observation_rows(LAYOUT, [(-0.5, 0.2)]))
    assert actions[0, 0] == 0.0 and actions[0, 1] == 1.0
    right = _lf(observation_rows(LAYOUT, [(-0.5, -0.2)]))
    assert right[0, 0] == 0.0 and right[0, 1] == -1.0


def test_leader_follower_steers_the_off_axis_point_to_a_slot_on_the_left():
    # slot 0.3 m to the left, on its beacon: the off-axis point q = (d_off, -0.3) must reach
    # (d_off, 0), so q' = a1 (0, 0.3) = (0, 0.6) m/s, capped at 0.1 m/s; v = q'_x = 0 and
    # omega = q'_y / d_off = 0.1 / 0.03 rad/s: it turns left on the spot
    actions = _lf(observation_rows(LAYOUT, [(0.0, 0.3)]))
    np.testing.assert_allclose(actions, [[0.0, 0.1 / 0.03 / 3.6]], atol=1e-6)
    mirrored = _lf(observation_rows(LAYOUT, [(0.0, -0.3)]))
    np.testing.assert_allclose(mirrored, [[0.0, -0.1 / 0.03 / 3.6]], atol=1e-6)


# -- every scripted controller on the two-robot line ---------------------------------------


@pytest.mark.parametrize(
    "factory",
    [PotentialFieldController, lambda *a: BehaviorBasedController(*a, BehaviorBasedGains(**QUIET)), LeaderFollowerController],
    ids=["potential-field", "behavior-based", "leader-follower"],
)
def test_two_robots_facing_their_slots_drive_to_them_and_mirror_each_other(factory):
    # robot 0's slot 0.4 m ahead-left, robot 1's the mirror image: the actions mirror too
    controller = factory(LAYOUT, CONFIG)
    controller.reset(2, seed=0)
    actions = controller.act(observation_rows(LAYOUT, [(0.4, 0.1), (0.4, -0.1)]))
    assert actions[0, 0] > 0.2 and actions[0, 1] > 0.0
    np.testing.assert_allclose(actions[1], [actions[0, 0], -actions[0, 1]], atol=1e-6)
