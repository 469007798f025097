"""Behaviour-based formation control with motor schemas, after Balch & Arkin (1998).

T. Balch and R. C. Arkin, "Behavior-based formation control for multirobot teams", IEEE Trans.
Robotics and Automation 14(6), 1998.  Each robot sums the vectors of independent motor schemas,
weighted by their gains, saturates the sum and steers along it.  Every robot uses only its own
observation row (through :class:`swarm_env.ObsLayout`); body frame: x forward, y left.

==================  ==============================================================================
schema              vector
==================  ==============================================================================
move-to-goal        unit vector to the own slot (the robot's goal), magnitude ``goal_gain``; zero
                    inside the parking band
avoid-robot         for every sensed neighbour closer than the sphere of influence ``S``: away
                    from it with magnitude ``(S - d) / (S - M)`` (1 at the safety margin ``M``,
                    ``avoid_max`` inside it), times ``avoid_gain``
maintain-formation  neighbour-referenced (B&A section III): for each same-node neighbour within
                    reach of the desired distance ``th``, along the bearing with the sign of the
                    range error ``e = d - th`` and a magnitude by zone: *dead* ``|e| < dead`` -> 0,
                    *controlled* ``dead..ballistic`` -> linear 0..1, *ballistic* beyond -> 1;
                    summed over those neighbours, times ``formation_gain``
noise               a random unit direction from the controller's own generator (seeded by
                    ``reset``), held for ``noise_persistence_steps`` steps, times ``noise_gain``:
                    B&A's remedy for local minima
==================  ==============================================================================

The weighted sum is saturated to unit length, and the robot steers along it with the mapping
shared with the potential-field controller: eq. (9) proportional heading control, a constant
cruise speed, turning in place for large heading errors, parking inside a hysteresis band around
the slot, and the same collision guard (no advance along a heading that passes a neighbour too
closely; see :func:`baselines.perception.avoid_heading`).  Perception (slot tracking, fold-back
aware close-range memory) is the same front end as the potential-field controller's.

Gains: the schema weights were chosen by a grid over ``avoid_gain`` {0.5, 1} x ``formation_gain``
{0.1, 0.3} x ``noise_gain`` {0.05, 0.15} on ``four_nodes_10`` tuning seeds 1000-1009 under both
activations (the same budget as the potential-field and leader-follower grids); the guard,
tracker and memory values are the potential-field controller's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import FrontEndController, steering
from .perception import (
    FrontEndGains,
    Sensed,
    avoid_heading,
    clamp,
    nbr_vectors,
    stack_last,
)


@dataclass(frozen=True)
class BehaviorBasedGains(FrontEndGains):
    """Schema gains and zones of the behaviour-based controller (SI units)."""

    goal_gain: float = 1.0
    """Weight of move-to-goal (unit vector to the own slot), 1."""
    avoid_gain: float = 1.0
    """Weight of avoid-robot, 1."""
    avoid_influence_frac: float = 0.8
    """Sphere of influence S of avoid-robot as a fraction of the desired distance th, 1."""
    avoid_margin_m: float = 0.13
    """Safety margin M of avoid-robot: full repulsion closer than this, m."""
    avoid_max: float = 2.0
    """Magnitude of avoid-robot inside the safety margin (B&A: 'infinite'), 1."""
    formation_gain: float = 0.3
    """Weight of maintain-formation, 1."""
    formation_reach_frac: float = 0.2
    """maintain-formation acts on same-node neighbours closer than th (1 + this), 1."""
    formation_dead_m: float = 0.02
    """maintain-formation dead zone: range errors below this give no vector, m."""
    formation_ballistic_m: float = 0.08
    """maintain-formation ballistic zone starts at this range error (controlled zone below), m."""
    noise_gain: float = 0.15
    """Weight of the noise schema, 1."""
    noise_persistence_steps: int = 10
    """Control periods the noise direction is held, steps."""
    k_theta: float = 0.5
    """Heading gain of eq. (9): fraction of the heading error corrected per control period, 1."""
    turn_in_place_rad: float = 0.8
    """Heading error above which the robot turns on the spot, rad."""


class BehaviorBasedController(FrontEndController):
    """Motor-schema formation controller (Balch & Arkin 1998); decentralised and vectorised."""

    name = "behavior-based"
    gains_class = BehaviorBasedGains
    rows_independent = False  # one noise stream for the whole batch
    gains: BehaviorBasedGains

    def _build(self) -> None:
        self.mapping = steering(self.gains.k_theta, self.gains.turn_in_place_rad, self.gains, self.config)

    def _reset_state(self, n_robots: int, seed: int | None) -> None:
        self._rng = np.random.default_rng(seed)
        self._step = 0
        self._noise = np.zeros((n_robots, 2))

    def _noise_world(self, n: int) -> np.ndarray:
        """(N, 2) arena-frame unit noise directions, redrawn every ``noise_persistence_steps``."""
        if self._step % max(self.gains.noise_persistence_steps, 1) == 0 or self._noise.shape[0] != n:
            angle = self._rng.uniform(-np.pi, np.pi, size=n)
            self._noise = stack_last(np.cos(angle), np.sin(angle))
        self._step += 1
        return self._noise

    def _control(
        self, s: Sensed, slot: np.ndarray, beacon: np.ndarray, known: np.ndarray, obstacles: np.ndarray
    ) -> np.ndarray:
        g = self.gains
        dist = np.hypot(slot[:, 0], slot[:, 1])
        parked = self.parked.update(np.where(known, dist, np.inf), g.park_in_m, g.park_out_m)

        # move-to-goal: unit vector to the own slot (none inside the parking band).
        to_goal = np.where((dist > g.park_in_m)[:, None], slot / np.maximum(dist, 1e-9)[:, None], 0.0)
        total = g.goal_gain * to_goal

        # avoid-robot: linear inside the sphere of influence, saturated inside the margin.
        ranges = self.neighbours.interpret(s, limits=self.limits)
        influence = g.avoid_influence_frac * self.desired_m
        margin = min(g.avoid_margin_m, 0.999 * influence)
        if self.limits is not None:  # pairs of other sizes: sphere and margin grow with r_i + r_j
            influence, margin = influence + self.pair_excess_m(), margin + self.pair_excess_m()
        inside = s.nbr_valid & (ranges < influence)
        mag = np.where(ranges <= margin, g.avoid_max, (influence - ranges) / (influence - margin))
        mag = np.where(inside, mag, 0.0)
        total = total - g.avoid_gain * stack_last(np.sum(mag * s.nbr_cos, axis=1), np.sum(mag * s.nbr_sin, axis=1))

        # maintain-formation (neighbour-referenced) with dead, controlled and ballistic zones.
        th = self.desired_m
        relevant = s.nbr_same_node & (s.nbr_range_m < th * (1.0 + g.formation_reach_frac))
        err = np.where(relevant, s.nbr_range_m - th, 0.0)
        span = max(g.formation_ballistic_m - g.formation_dead_m, 1e-9)
        zone = clamp((np.abs(err) - g.formation_dead_m) / span, 0.0, 1.0)
        fmag = np.where(relevant, np.sign(err) * zone, 0.0)
        total = total + g.formation_gain * stack_last(np.sum(fmag * s.nbr_cos, axis=1), np.sum(fmag * s.nbr_sin, axis=1))

        # noise: arena-frame direction held for a few steps, rotated into the body frame.
        nw = self._noise_world(s.heading_cos.shape[0])
        hc, hs = s.heading_cos, s.heading_sin
        noise_body = stack_last(hc * nw[:, 0] + hs * nw[:, 1], -hs * nw[:, 0] + hc * nw[:, 1])
        total = total + g.noise_gain * noise_body

        # No slot estimate yet (beacon never sensed): head for the neighbours' centroid.
        total = np.where(known[:, None], total, np.sum(nbr_vectors(s), axis=1))
        # Saturate to unit length (B&A normalise a sum longer than the maximum).
        norm = np.hypot(total[:, 0], total[:, 1])
        total = total / np.maximum(norm, 1.0)[:, None]

        desired = np.arctan2(total[:, 1], total[:, 0])
        heading, forward_free, self.side = avoid_heading(obstacles, desired, self.side, g.clearance_m, g.lookahead_m)
        drive = ~parked & (known | np.any(s.nbr_valid, axis=1))
        actions = self.mapping.for_rows(self.limits).actions(heading, drive)
        actions[:, 0] = np.where(forward_free, actions[:, 0], 0.0)
        self.last = {"vector": total, "heading": heading, "forward_free": forward_free, "parked": parked, "slot": slot}
        return actions
