"""The paper's controller: potential fields around beacons and ghost nodes (sections 2.2-2.3, 3, 4).

Every robot computes, from its own observation row only (read through :class:`swarm_env.ObsLayout`):

==========================  =====================================================================
term                        definition (body frame: x forward, y left)
==========================  =====================================================================
beacon attraction, eq. (5)  ``k_a r_b / |r_b|`` towards the own beacon, faded in with distance
                            from the node (0 inside the node's ring, 1 beyond a ramp): the unit
                            vector brings a far robot to its node; near the node it would pull
                            the robot off its slot towards the beacon by ``k_a / k_attr`` metres
ghost-node attraction      ``k_attr (p_ghost - p)`` (section 4, the second eq. (10)): the estimated vector to the own slot
                            (section 4; the env's ``slot_body_*`` fields, filtered, see below)
repulsion, eq. (6)          ``k_r (1 - r / d_inf) u`` away from every sensed neighbour closer than
                            the influence distance ``d_inf`` (a linear ramp to 0 at ``d_inf`` so the
                            field is continuous; the paper's constant ``k_r`` is its value at contact)
formation rule (section 3)  for same-node neighbours within reach of the desired distance ``th``:
                            ``k_f (r - th) u`` towards the neighbour (positive: attract, negative:
                            repel).  The paper adds the term when the range differs from ``th``
                            and subtracts it when the range *equals* ``th``; with noisy ranges the
                            equality never happens, so "equal" is a tolerance band: the robot
                            flags its same-node distances as satisfied once every error is inside
                            ``band_in`` and keeps the flag until one leaves ``band_out``
                            (hysteresis); while flagged the formation terms are zero
total force, eq. (7)        the sum of the above
desired heading, eq. (8)    ``atan2(F_y, F_x)``; in the body frame this *is* the heading error
heading control, eq. (9)    ``theta_new = theta + k_theta (theta_d - theta)`` per control period:
                            turn rate ``k_theta wrap(theta_d - theta) / dt``, saturated
speed, eqs. (10)-(11)       constant cruise speed along the heading; turn in place while the
                            heading error exceeds ``turn_in_place_rad``; stop (park) when the slot
                            estimate is closer than ``park_in_m``, resume beyond ``park_out_m``
collision avoidance         a heading is blocked if driving ``lookahead_m`` along it would come
                            closer than ``clearance_m`` to a neighbour (fold-back-aware ranges
                            plus remembered close neighbours, see below); the robot steers to the
                            first free heading swept from the desired one towards a committed
                            side (boundary following, no dithering) and never advances while its
                            current heading is blocked (it turns on the spot)
==========================  =====================================================================

Not in the paper: with ``caution_start_m > 0`` (the ``potential-field-cautious`` variant) the
forward speed is also scaled down, to ``caution_floor`` at ``caution_stop_m``, while the nearest
tracked neighbour is closer than ``caution_start_m``.  It is off in ``potential-field``.

With the env's ``activation="alternating"`` this is the paper's method; with
``activation="simultaneous"`` and the same gains it is the paper's "without alternating
activation" baseline.  The controller never reads the schedule (the env scales inactive robots'
commands itself).

Sensing front end (shared with the other baselines, see :mod:`baselines.perception`): the slot
vector is taken from a :class:`~baselines.perception.SlotTracker` (odometry-predicted, gated
against outliers and IR fold-back), and collision avoidance and repulsion use the
:class:`~baselines.perception.CloseRangeMemory` (neighbour ranges below 0.21 m fold back and read
far).  Setting ``tracker_weight = 1`` and ``tracker_gate_m = inf`` gives the raw slot
observation; ``memory_hold_steps = 0``, ``fold_band_m = front_band_m = 0`` give face-value
neighbour ranges.  The formation rule uses the ranges as sensed, as in the paper.

Gains (defaults below) were chosen on tuning seeds 1000-1009/1000-1011 of ``four_nodes_10``
(both activations), by small grids: ghost/repulsion gains {1, 2, 4} x {0.5, 1}; clearance
{0.12, 0.13, 0.14} x lookahead {0.05, 0.1} x fold band {0, 0.04, 0.07} x memory {0, 20};
the heading, speed and parking values follow the task (0.10 m/s cruise) and the noise level
(the parking band is twice the filtered slot noise).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarm_env import ObsLayout, SwarmConfig

from .base import FrontEndController, steering
from .perception import (
    FrontEndGains,
    Hysteresis,
    PerRobotState,
    Sensed,
    avoid_heading,
    clamp,
    nbr_vectors,
    repulsion,
    stack_last,
)


@dataclass(frozen=True)
class PotentialFieldGains(FrontEndGains):
    """Gains of the paper's potential-field controller (SI units)."""

    beacon_gain: float = 0.3
    """k_a of eq. (5): magnitude of the unit attraction to the own beacon, 1 (force units)."""
    beacon_fade_start_m: float = 0.15
    """Beacon attraction is 0 up to the slot radius plus this, m."""
    beacon_fade_len_m: float = 0.3
    """... and ramps linearly to full strength over this distance, m."""
    ghost_gain_per_m: float = 2.0
    """k_attr of section 4: attraction per metre of slot vector, 1/m."""
    repulsion_gain: float = 1.0
    """k_r of eq. (6): repulsion magnitude at contact (linear ramp to 0 at the influence distance), 1."""
    influence_frac: float = 0.8
    """Influence distance of eq. (6) as a fraction of the desired distance th, 1."""
    formation_gain_per_m: float = 1.0
    """k_f of section 3: formation adjustment per metre of range error to a same-node neighbour, 1/m."""
    formation_reach_frac: float = 0.2
    """Formation rule acts on same-node neighbours closer than th (1 + this), 1."""
    formation_band_in_m: float = 0.02
    """Range error below which (for all same-node neighbours) the formation counts as satisfied, m."""
    formation_band_out_m: float = 0.04
    """Range error above which (for any same-node neighbour) it no longer does, m."""
    k_theta: float = 0.5
    """Heading gain of eq. (9): fraction of the heading error corrected per control period, 1."""
    turn_in_place_rad: float = 0.8
    """Heading error above which the robot turns on the spot, rad."""
    caution_start_m: float = 0.0
    """Caution (not in the paper; 0 = off): the cruise speed is scaled down linearly when the
    nearest tracked neighbour is closer than this, m."""
    caution_stop_m: float = 0.15
    """... reaching the floor ``caution_floor`` at this range, m."""
    caution_floor: float = 0.3
    """Smallest speed scale of the caution rule, 1."""

    def __post_init__(self) -> None:
        if self.caution_start_m < 0.0 or (self.caution_start_m > 0.0 and not 0.0 <= self.caution_stop_m < self.caution_start_m):
            raise ValueError(
                f"PotentialFieldGains.caution_start_m = {self.caution_start_m!r}, caution_stop_m = "
                f"{self.caution_stop_m!r}: need caution_start_m = 0 (off) or 0 <= caution_stop_m < caution_start_m"
            )
        if not 0.0 <= self.caution_floor <= 1.0:
            raise ValueError(f"PotentialFieldGains.caution_floor = {self.caution_floor!r}: must be in [0, 1]")



class PotentialFieldController(FrontEndController):
    """The paper's potential-field formation controller; decentralised and vectorised.

    Per-robot state (reset per episode): the slot tracker, the close-range memory, the parking
    and formation hysteresis flags and the committed detour side.  ``last`` holds the previous
    step's internals (force, headings, parked flags) for diagnostics.
    """

    name = "potential-field"
    gains_class = PotentialFieldGains
    gains: PotentialFieldGains

    def _build(self) -> None:
        self.mapping = steering(self.gains.k_theta, self.gains.turn_in_place_rad, self.gains, self.config)
        self.formed = Hysteresis()

    def _state_parts(self) -> tuple[PerRobotState, ...]:
        return (*super()._state_parts(), self.formed)

    def _control(
        self, s: Sensed, slot: np.ndarray, beacon: np.ndarray, known: np.ndarray, obstacles: np.ndarray
    ) -> np.ndarray:
        g = self.gains
        offset_m = np.hypot(self.tracker.offset_world_m[:, 0], self.tracker.offset_world_m[:, 1])

        # eq. (5): unit attraction to the beacon, faded in away from the node.
        rb = np.hypot(beacon[:, 0], beacon[:, 1])
        fade = clamp((rb - offset_m - g.beacon_fade_start_m) / g.beacon_fade_len_m, 0.0, 1.0)
        force = (g.beacon_gain * fade / np.maximum(rb, 1e-9))[:, None] * beacon
        # section 4: proportional attraction to the ghost slot.
        force = force + g.ghost_gain_per_m * slot
        # eq. (6): repulsion within the influence distance.
        force = force + repulsion(s, g.repulsion_gain, g.influence_frac * self.desired_m, self.neighbours.interpret(s))
        # section 3: formation rule around th for same-node neighbours, with a hysteretic band.
        th = self.desired_m
        relevant = s.nbr_same_node & (s.nbr_range_m < th * (1.0 + g.formation_reach_frac))
        err = np.where(relevant, s.nbr_range_m - th, 0.0)
        worst = np.max(np.abs(err), axis=1, initial=0.0)
        formed = self.formed.update(worst, g.formation_band_in_m, g.formation_band_out_m)
        term = np.where(relevant & ~formed[:, None] & (np.abs(err) >= g.formation_band_in_m), g.formation_gain_per_m * err, 0.0)
        force = force + stack_last(np.sum(term * s.nbr_cos, axis=1), np.sum(term * s.nbr_sin, axis=1))
        # No slot estimate yet (beacon never sensed): head for the neighbours' centroid.
        centroid = np.sum(nbr_vectors(s), axis=1)
        force = np.where(known[:, None], force, centroid)

        # eq. (8) in the body frame: the desired heading is the heading error.
        desired = np.arctan2(force[:, 1], force[:, 0])
        # eqs. (10)-(11): park inside the band around the slot (hysteresis).
        dist = np.hypot(slot[:, 0], slot[:, 1])
        parked = self.parked.update(np.where(known, dist, np.inf), g.park_in_m, g.park_out_m)
        heading, forward_free, self.side = avoid_heading(obstacles, desired, self.side, g.clearance_m, g.lookahead_m)
        drive = ~parked & (known | np.any(s.nbr_valid, axis=1))
        actions = self.mapping.actions(heading, drive)
        # Never advance along a blocked heading: turn (on the spot) instead.
        actions[:, 0] = np.where(forward_free, actions[:, 0], 0.0)
        if g.caution_start_m > 0.0:
            nearest = np.min(np.where(obstacles.valid, obstacles.range_m, np.inf), axis=1, initial=np.inf)
            span = g.caution_start_m - g.caution_stop_m
            scale = clamp((nearest - g.caution_stop_m) / span, g.caution_floor, 1.0)
            actions[:, 0] = (actions[:, 0] * scale).astype(np.float32)
        self.last = {"force": force, "desired": desired, "heading": heading, "forward_free": forward_free, "parked": parked, "slot": slot}
        return actions


class CautiousPotentialFieldController(PotentialFieldController):
    """``potential-field-cautious``: the paper's controller slowed near neighbours (not in the
    paper): from 0.35 m down to 0.15 m of the nearest tracked neighbour the cruise speed falls
    linearly to 30 %.  It trades deviation for fewer contacts, a safer reference for residual
    learning; the three values were set before any evaluation of it."""

    name = "potential-field-cautious"

    def __init__(self, layout: ObsLayout, config: SwarmConfig, gains: PotentialFieldGains | None = None) -> None:
        super().__init__(layout, config, gains if gains is not None else PotentialFieldGains(caution_start_m=0.35))
