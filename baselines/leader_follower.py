"""Leader-follower formation control by l-psi (separation-bearing) feedback, after Desai,
Ostrowski & Kumar (2001), with the own beacon as a virtual leader.

J. P. Desai, J. P. Ostrowski and V. Kumar, "Modeling and control of formations of nonholonomic
mobile robots", IEEE Trans. Robotics and Automation 17(6), 2001.  A follower keeps the distance
``l`` and the bearing ``psi`` of its *off-axis point* (``d_off`` ahead of its axle) relative to
its leader.  With the error dynamics ``l' = a1 (l_d - l)`` and ``psi' = a2 (psi_d - psi)`` the
off-axis point must move at ``q' = l' e_l + l psi' e_psi`` (plus the leader's own motion), and
feedback linearisation of the unicycle gives ``v = q' . e_heading`` and
``omega = q' . e_left / d_off``.

Decentralised adaptation (why a virtual leader).  In the paper's leader-follower baseline each
node's robots follow their node leader.  A robot here cannot tell which sensed neighbour is its
leader: the observation marks same-node neighbours (``nbr_same_node``) but carries no identity
or role, and guessing the leader from geometry would amount to using the slot estimate anyway.
So every robot follows the *virtual leader* its node has: the ghost node (beacon), whose range
and bearing each robot senses.  ``l_d`` and ``psi_d`` come from the formation geometry: the
polar coordinates of the robot's slot offset around its ghost node (recovered exactly from the
observation as ``slot - beacon``) plus ``d_off`` along the robot's heading, so that the robot's
centre ends on the slot, with the leader's frame fixed to the arena (a static beacon has no
heading).  The leader's velocity feed-forward of Desai's law is zero: the robot does not
sense its beacon's motion (on ``moving_four_nodes_10`` the law lags the moving beacon).  An
observation field naming the node leader among the neighbours (e.g. ``nbr_is_leader``) would
allow the paper's robot-leader variant.

As in the other baselines, the slot/beacon vector comes from the odometry-aided
:class:`~baselines.perception.SlotTracker`; a hysteresis band parks the robot at its slot; the
forward speed is limited to the cruise speed (no reverse: a target behind makes the robot turn
on the spot) and the same collision guard applies (Desai's law itself has no avoidance).

Gains: ``a1`` {0.5, 1, 2} x ``a2`` {0.3, 1} were compared on ``four_nodes_10`` tuning seeds
1000-1009 under both activations (the same budget as the other two controllers); a strong
separation and a weak bearing gain win, because a large bearing error far from the leader
otherwise makes the robot circle the beacon instead of approaching it (``bearing_reach_m``
caps that term as well).  Guard, tracker and memory values are the potential-field controller's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import FrontEndController
from .perception import (
    FrontEndGains,
    Sensed,
    avoid_heading,
    clamp,
    nbr_vectors,
    rotate,
    stack_last,
)


@dataclass(frozen=True)
class LeaderFollowerGains(FrontEndGains):
    """Gains of the l-psi leader-follower controller (SI units)."""

    separation_gain_per_s: float = 2.0
    """a1: rate of the separation error dynamics l' = a1 (l_d - l), 1/s."""
    bearing_gain_per_s: float = 0.3
    """a2: rate of the bearing error dynamics psi' = a2 (psi_d - psi), 1/s."""
    bearing_reach_m: float = 0.6
    """Bearing-error speed l psi' is computed with l capped at this, m (keeps a far robot from circling), m."""
    min_offset_m: float = 0.05
    """Slots closer than this to their beacon are reached by Cartesian control of the point (no bearing), m."""
    off_axis_m: float = 0.03
    """d_off: distance of the controlled point ahead of the axle, m."""
    turn_limit_frac: float = 1.0
    """Largest turn-rate command, fraction of the limit, 1."""


class LeaderFollowerController(FrontEndController):
    """l-psi leader-follower control with the beacon as virtual leader; decentralised, vectorised."""

    name = "leader-follower"
    gains_class = LeaderFollowerGains
    gains: LeaderFollowerGains

    def _build(self) -> None:
        robot = self.config.robot
        self.max_speed_mps = robot.max_speed_mps
        self.max_turn_radps = robot.max_turn_rate_radps

    def _control(
        self, s: Sensed, slot: np.ndarray, beacon: np.ndarray, known: np.ndarray, obstacles: np.ndarray
    ) -> np.ndarray:
        g = self.gains
        hc, hs = s.heading_cos, s.heading_sin
        limits = self.limits
        # Several types: each robot's own limits, and the cruise speed scaled to its speed limit.
        max_speed_mps = self.max_speed_mps if limits is None else limits.max_speed_mps
        max_turn_radps = self.max_turn_radps if limits is None else limits.max_turn_radps
        cruise_mps = g.cruise_speed_mps if limits is None else g.cruise_speed_mps * limits.speed_scale
        # Off-axis point relative to the virtual leader, arena frame: q = -beacon + d_off e_h.
        beacon_w = rotate(beacon, hc, hs)
        heading_w = stack_last(hc, hs)
        q = -beacon_w + g.off_axis_m * heading_w
        # Desired q: the slot's offset from the beacon, shifted by d_off along the heading so that
        # the robot's centre (not the off-axis point) ends on the slot.
        offset = self.tracker.offset_world_m + g.off_axis_m * heading_w
        l = np.hypot(q[:, 0], q[:, 1])
        l_d = np.hypot(offset[:, 0], offset[:, 1])
        psi = np.arctan2(q[:, 1], q[:, 0])
        psi_d = np.where(l_d > 1e-6, np.arctan2(offset[:, 1], offset[:, 0]), psi)
        e_l = np.where(l > 1e-9, 1.0, 0.0)[:, None] * q / np.maximum(l, 1e-9)[:, None]
        e_psi = stack_last(-e_l[:, 1], e_l[:, 0])
        psi_err = np.angle(np.exp(1j * (psi_d - psi)))
        # l-psi error dynamics -> velocity of the off-axis point (leader feed-forward = 0).
        q_dot = (g.separation_gain_per_s * (l_d - l))[:, None] * e_l + (
            np.minimum(l, g.bearing_reach_m) * g.bearing_gain_per_s * psi_err
        )[:, None] * e_psi
        # A slot on the leader itself (a one-robot node) has no bearing to keep, and a robot at
        # the leader has no bearing at all: plain proportional control of the point instead.
        no_bearing = (np.hypot(*self.tracker.offset_world_m.T) < g.min_offset_m) | (l < 1e-3)
        q_dot = np.where(no_bearing[:, None], g.separation_gain_per_s * (offset - q), q_dot)
        speed = np.hypot(q_dot[:, 0], q_dot[:, 1])
        q_dot = q_dot * np.minimum(1.0, cruise_mps / np.maximum(speed, 1e-9))[:, None]
        # No slot estimate yet: head for the neighbours' centroid at cruise speed.
        centroid = rotate(np.sum(nbr_vectors(s), axis=1), hc, hs)
        cn = np.hypot(centroid[:, 0], centroid[:, 1])
        q_dot = np.where(known[:, None], q_dot, _column(cruise_mps) * centroid / np.maximum(cn, 1e-9)[:, None])

        # Feedback linearisation of the off-axis point: v along the heading, omega from the side.
        q_body = rotate(q_dot, hc, -hs)
        v = q_body[:, 0]
        omega = q_body[:, 1] / g.off_axis_m
        # Collision guard on the direction of q'; no advance along a blocked heading.
        desired = np.arctan2(q_body[:, 1], q_body[:, 0])
        heading, forward_free, self.side = avoid_heading(obstacles, desired, self.side, g.clearance_m, g.lookahead_m)
        deflected = np.abs(np.angle(np.exp(1j * (heading - desired)))) > 1e-9
        # Deflected by the guard: steer towards the free heading at the commanded speed.
        omega = np.where(deflected, np.sign(heading) * np.abs(np.minimum(speed, cruise_mps)) / g.off_axis_m, omega)
        v = np.where(deflected, np.minimum(speed, cruise_mps) * np.cos(heading), v)
        # No reverse: a target behind makes the robot turn on the spot towards it.
        behind = v < 0.0
        omega = np.where(behind, np.sign(np.where(heading == 0.0, 1.0, heading)) * max_turn_radps, omega)
        v = np.where(forward_free, clamp(v, 0.0, cruise_mps), 0.0)

        dist = np.hypot(slot[:, 0], slot[:, 1])
        parked = self.parked.update(np.where(known, dist, np.inf), g.park_in_m, g.park_out_m)
        drive = ~parked & (known | np.any(s.nbr_valid, axis=1))
        turn = clamp(omega / max_turn_radps, -g.turn_limit_frac, g.turn_limit_frac)
        actions = stack_last(np.where(drive, v / max_speed_mps, 0.0), np.where(drive, turn, 0.0))
        self.last = {"q_dot": q_dot, "heading": heading, "forward_free": forward_free, "parked": parked, "slot": slot}
        return clamp(actions, -1.0, 1.0).astype(np.float32)


def _column(values: float | np.ndarray) -> float | np.ndarray:
    """A per-row value as a column against (N, 2) arrays (a float stays a float)."""
    return values[:, None] if isinstance(values, np.ndarray) else values
