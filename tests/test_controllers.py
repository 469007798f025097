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


def test_potential_field_repulsion_pushes_a_close_neighbour_away_with_a_linear_ramp():
    # eq. (6): k_r (1 - r / d_inf) away from the neighbour, d_inf = 0.8 th = 0.24 m; one robot
    # per row of one batch (each row its own answer), and beyond d_inf nothing
    cases = [(0.0, 0.12), (math.pi / 2, 0.06), (-2.5, 0.2), (1.0, 0.25)]
    force = _force(_pf(ONLY_REPULSION), [(1.0, 0.0)] * 4, [[(r, bearing, False)] for bearing, r in cases])
    want = [[-max(0.0, 1.0 - r / (0.8 * TH)) * math.cos(b), -max(0.0, 1.0 - r / (0.8 * TH)) * math.sin(b)] for b, r in cases]
    np.testing.assert_allclose(force, want, atol=1e-7)
    assert force[3].tolist() == [0.0, 0.0]


def test_potential_field_repulsion_of_two_neighbours_adds_up():
    # three robots: neighbours at 0.12 m, 60 degrees either side ahead: the sideways parts cancel
    force = _force(_pf(ONLY_REPULSION), [(1.0, 0.0)], [[(0.12, math.pi / 3, False), (0.12, -math.pi / 3, False)]])
    np.testing.assert_allclose(force, [[-2 * 0.5 * 0.5, 0.0]], atol=1e-7)


def test_potential_field_formation_rule_attracts_beyond_th_and_repels_inside():
    # section 3: k_f (r - th) towards a same-node neighbour on the left (no repulsion beyond
    # 0.24 m): rows at 0.34 m (attract) and 0.26 m (repel), and a neighbour of another node,
    # which the rule leaves alone
    rows = observation_rows(LAYOUT, [(1.0, 0.0)] * 3,
                            [[(0.34, math.pi / 2, True)], [(0.26, math.pi / 2, True)], [(0.34, math.pi / 2, False)]])
    controller = _pf(ONLY_FORMATION)
    turn = controller.act(rows)[:, 1]
    np.testing.assert_allclose(controller.last["force"], [[0.0, 0.34 - TH], [0.0, 0.26 - TH], [0.0, 0.0]], atol=1e-7)
    # turns towards (attract) or away from (repel) the neighbour, or not at all
    assert np.sign(turn).tolist() == [1.0, -1.0, 0.0]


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


def test_behavior_based_move_to_goal_is_a_unit_vector_to_the_slot_and_none_inside_the_parking_band():
    np.testing.assert_allclose(_vector(_bb(), [(0.3, 0.4)]), [[0.6, 0.8]], atol=1e-12)
    np.testing.assert_allclose(_vector(_bb(goal_gain=0.5), [(3.0, 4.0)]), [[0.3, 0.4]], atol=1e-12)
    # 0.01 m from the slot (park_in 0.02 m): no goal vector, parked, no motion
    controller = _bb()
    actions = controller.act(observation_rows(LAYOUT, [(0.01, 0.0), (0.3, 0.4)]))
    np.testing.assert_allclose(controller.last["vector"], [[0.0, 0.0], [0.6, 0.8]], atol=1e-7)
    assert controller.last["parked"].tolist() == [True, False] and actions[0].tolist() == [0.0, 0.0]


@pytest.mark.parametrize(("r", "magnitude"), [(0.2, (0.24 - 0.2) / (0.24 - 0.13)), (0.1, 2.0)])
def test_behavior_based_avoid_robot_pushes_away_linearly_and_saturates_inside_the_margin(r, magnitude):
    # sphere of influence S = 0.8 th = 0.24 m, margin M = 0.13 m; neighbour straight ahead
    vector = _vector(_bb(goal_gain=0.0, formation_gain=0.0, avoid_gain=0.4), [(1.0, 0.0)], [[(r, 0.0, False)]])
    np.testing.assert_allclose(vector, [[-min(0.4 * magnitude, 1.0), 0.0]], atol=1e-7)


def test_behavior_based_maintain_formation_has_the_sign_of_the_range_error_by_zone():
    # e = r - th; dead |e| < 0.02, controlled 0.02..0.08 linear, ballistic beyond; reach 1.2 th
    # = 0.36 m (so 0.41 m and 0.45 m are out of reach); one robot per row of one batch
    cases = [(0.35, 0.5), (0.25, -0.5), (0.45, 0.0), (0.41, 0.0), (0.31, 0.0), (0.21, -1.0)]
    controller = _bb(goal_gain=0.0, avoid_gain=0.0, formation_gain=0.3)
    vector = _vector(controller, [(1.0, 0.0)] * len(cases), [[(r, math.pi / 2, True)] for r, _ in cases])
    np.testing.assert_allclose(vector, [[0.0, 0.3 * zone] for _, zone in cases], atol=1e-7)


def test_behavior_based_three_robot_layout_sums_the_schemas_and_saturates():
    # goal ahead, a same-node neighbour at 0.35 m on the left (+0.5 zone), another node's robot at
    # 0.2 m on the right (avoid 0.364 pushes left): total (1, 0.3 x 0.5 + 0.364), unit length
    vector = _vector(_bb(), [(1.0, 0.0)], [[(0.35, math.pi / 2, True), (0.2, -math.pi / 2, False)]])
    raw = np.array([1.0, 0.3 * 0.5 + (0.24 - 0.2) / (0.24 - 0.13)])
    np.testing.assert_allclose(vector, [raw / np.linalg.norm(raw)], atol=1e-7)


def _world(body: np.ndarray, headings: np.ndarray) -> np.ndarray:
    """Body-frame vectors (N, 2) rotated into the arena frame by each robot's heading."""
    c, s = np.cos(headings), np.sin(headings)
    return np.stack([c * body[:, 0] - s * body[:, 1], s * body[:, 0] + c * body[:, 1]], axis=1)


def test_behavior_based_noise_is_an_arena_frame_unit_direction_held_for_its_persistence():
    # noise only (gain 0.5, held 3 steps): robots heading every way sense a vector of length 0.5
    # whose arena-frame direction is the same for three steps, then redrawn for every robot;
    # the same seed gives the same arena-frame directions whatever the headings
    headings = np.linspace(-math.pi, math.pi, 8, endpoint=False)
    gains = dict(goal_gain=0.0, avoid_gain=0.0, formation_gain=0.0, noise_gain=0.5, noise_persistence_steps=3)
    turned, straight = _bb(**gains), _bb(**gains)
    turned.reset(8, seed=4)
    straight.reset(8, seed=4)
    obs = observation_rows(LAYOUT, [(1.0, 0.0)] * 8, headings_rad=headings.tolist())
    directions = []
    for _ in range(4):
        turned.act(obs)
        straight.act(observation_rows(LAYOUT, [(1.0, 0.0)] * 8))
        body = turned.last["vector"]
        np.testing.assert_allclose(np.hypot(body[:, 0], body[:, 1]), 0.5, atol=1e-6)
        world = _world(body, headings)
        np.testing.assert_allclose(world, straight.last["vector"], atol=1e-6)
        directions.append(world)
    np.testing.assert_allclose(directions[1], directions[0], atol=1e-12)
    np.testing.assert_allclose(directions[2], directions[0], atol=1e-12)
    assert np.all(np.hypot(*(directions[3] - directions[0]).T) > 1e-3)


def test_behavior_based_noise_directions_are_spread_over_the_circle():
    # uniform angles: every quadrant is drawn and 400 unit vectors nearly cancel (mean length
    # about 1 / sqrt(400) = 0.05 for a uniform draw)
    controller = _bb(goal_gain=0.0, avoid_gain=0.0, formation_gain=0.0, noise_gain=1.0)
    controller.reset(400, seed=1)
    world = _vector(controller, [(1.0, 0.0)] * 400)
    quadrants = {(bool(x > 0), bool(y > 0)) for x, y in world}
    assert len(quadrants) == 4
    assert np.hypot(*world.mean(axis=0)) < 0.15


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


def _l_psi_actions(beacon: tuple[float, float], slot: tuple[float, float]) -> list[float]:
    """The l-psi law of the module docstring, by hand, for a robot at the origin heading east:
    q = -beacon + d e_h, desired (slot - beacon) + d e_h, q' = a1 (l_d - l) e_l + min(l, reach)
    a2 psi_err e_psi capped at cruise speed; v = q'_x, omega = q'_y / d."""
    a1, a2, reach, d, cruise = 2.0, 0.3, 0.6, 0.03, 0.1
    qx, qy = -beacon[0] + d, -beacon[1]
    ox, oy = slot[0] - beacon[0] + d, slot[1] - beacon[1]
    l, l_d = math.hypot(qx, qy), math.hypot(ox, oy)
    psi_err = math.remainder(math.atan2(oy, ox) - math.atan2(qy, qx), 2 * math.pi)
    e_l = (qx / l, qy / l)
    e_psi = (-e_l[1], e_l[0])
    vx = a1 * (l_d - l) * e_l[0] + min(l, reach) * a2 * psi_err * e_psi[0]
    vy = a1 * (l_d - l) * e_l[1] + min(l, reach) * a2 * psi_err * e_psi[1]
    scale = min(1.0, cruise / math.hypot(vx, vy))
    return [vx * scale / 0.2, vy * scale / d / 3.6]


def test_leader_follower_keeps_separation_and_bearing_to_a_slot_off_its_beacon():
    # beacon 1 m ahead, slot 0.3 m beside it (left, and the mirror image right): both the
    # separation and the bearing term act (the slot is 0.3 m from its beacon, beyond min_offset)
    obs = observation_rows(LAYOUT, [(1.0, 0.3), (1.0, -0.3)], beacon_body_m=[(1.0, 0.0), (1.0, 0.0)])
    want = [_l_psi_actions((1.0, 0.0), (1.0, 0.3)), _l_psi_actions((1.0, 0.0), (1.0, -0.3))]
    assert want[0][0] > 0.4 and want[0][1] > 0.1  # forward and left: the bearing term is not negligible
    np.testing.assert_allclose(_lf(obs), want, atol=1e-5)


def test_leader_follower_guard_deflects_only_a_blocked_direction():
    # Slot on its beacon 0.5 m away: q' points at it, at cruise speed (0.1 m/s).  An other-node
    # neighbour 0.15 m away blocks the headings within 45 degrees of it (clearance 0.12 m,
    # lookahead 0.05 m).  Row 0: slot at 60 degrees, neighbour at 65: the nearest free heading
    # is 15 degrees (swept right), so v = 0.1 cos 15 and omega = 0.1 / d_off.  Row 1: slot at
    # 10 degrees, neighbour at 90 (blocking 45..135): the direction of q' is free, so the law is
    # undisturbed: v = 0.1 cos 10, omega = 0.1 sin 10 / d_off.
    slots = [(0.5 * math.cos(math.radians(a)), 0.5 * math.sin(math.radians(a))) for a in (60.0, 10.0)]
    neighbours = [[(0.15, math.radians(65.0), False)], [(0.15, math.radians(90.0), False)]]
    actions = _lf(observation_rows(LAYOUT, slots, neighbours))
    want = [[0.1 * math.cos(math.radians(15.0)) / 0.2, min(1.0, 0.1 / 0.03 / 3.6)],
            [0.1 * math.cos(math.radians(10.0)) / 0.2, 0.1 * math.sin(math.radians(10.0)) / 0.03 / 3.6]]
    np.testing.assert_allclose(actions, want, atol=1e-5)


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


FACTORIES = [PotentialFieldController, lambda *a: BehaviorBasedController(*a, BehaviorBasedGains(**QUIET)),
             LeaderFollowerController]


@pytest.mark.parametrize("factory", FACTORIES, ids=["potential-field", "behavior-based", "leader-follower"])
def test_without_a_slot_estimate_a_robot_heads_for_its_neighbours_and_alone_it_waits(factory):
    # Row 0: beacon never sensed, no neighbours: no motion at all.  Row 1: beacon never sensed,
    # two other-node neighbours 0.5 m away at 0 and 60 degrees: it heads for their centroid at
    # 30 degrees (forward, turning left).  Row 2: its slot 1 m ahead: it drives straight.
    neighbours = [[], [(0.5, 0.0, False), (0.5, math.pi / 3, False)], []]
    controller = factory(LAYOUT, CONFIG)
    controller.reset(3, seed=0)
    actions = controller.act(observation_rows(LAYOUT, [None, None, (1.0, 0.0)], neighbours))
    assert actions[0].tolist() == [0.0, 0.0]
    assert actions[1, 0] > 0.3 and actions[1, 1] > 0.1
    assert actions[2, 0] > 0.3 and abs(actions[2, 1]) < 1e-6
    if isinstance(controller, LeaderFollowerController):  # q' = cruise speed towards the centroid
        want = [0.1 * math.cos(math.pi / 6) / 0.2, 0.1 * math.sin(math.pi / 6) / 0.03 / 3.6]
    else:  # eq. (9): the heading error turned per period, at cruise speed
        want = [0.5, K_TURN * math.pi / 6]
    np.testing.assert_allclose(actions[1], want, atol=1e-5)


@pytest.mark.parametrize("factory", FACTORIES, ids=["potential-field", "behavior-based", "leader-follower"])
def test_the_diagnostics_report_the_slot_heading_and_parking_the_step_used(factory):
    # a fresh track takes the measured slot vector; parked inside park_in (0.02 m) only; with
    # nothing in the way the heading steered by is the slot's bearing and forward is free
    controller = factory(LAYOUT, CONFIG)
    controller.reset(2, seed=0)
    controller.act(observation_rows(LAYOUT, [(0.4, -0.1), (0.01, 0.005)]))
    last = controller.last
    np.testing.assert_allclose(last["slot"], [[0.4, -0.1], [0.01, 0.005]], atol=1e-7)
    assert last["parked"].tolist() == [False, True]
    assert last["heading"][0] == pytest.approx(math.atan2(-0.1, 0.4), abs=1e-6)
    assert last["forward_free"].tolist() == [True, True]


@pytest.mark.parametrize(
    ("factory", "key"),
    [(lambda *a: PotentialFieldController(*a, ONLY_FORMATION), "force"),
     (lambda *a: BehaviorBasedController(*a, BehaviorBasedGains(goal_gain=0.0, avoid_gain=0.0, noise_gain=0.0)), "vector")],
    ids=["potential-field", "behavior-based"],
)
def test_the_formation_rule_reaches_neighbours_strictly_closer_than_th_times_one_plus_reach(factory, key):
    # "acts on same-node neighbours closer than th (1 + 0.2)": with th = 0.3125 m the reach is
    # 0.375 m exactly (a float32 value): a neighbour there is out of reach, one a float32 step
    # closer is inside (range error 0.0625 m: beyond both rules' bands)
    config = line_config(1, 3, spacing_m=0.3125)
    layout = swarm_env.SwarmEnv(config).obs_layout
    controller = factory(layout, config)
    controller.reset(2, seed=0)
    inside = float(np.nextafter(np.float32(0.375), np.float32(0.0)))
    controller.act(observation_rows(layout, [(1.0, 0.0)] * 2, [[(0.375, math.pi / 2, True)], [(inside, math.pi / 2, True)]]))
    vector = controller.last[key]
    assert vector[0].tolist() == [0.0, 0.0] and vector[1, 1] > 0.05
