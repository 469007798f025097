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
activation" baseline.  The paper's terms never read the schedule (the env scales inactive
robots' commands itself); only the feed-forward reads the own node's ``node_active`` flag (below).

Not in the paper: **feed-forward of the slot's velocity** (``feedforward_gain``, 1 by default; 0
gives the controller as it was before it).  The paper's fields are static: against a moving
beacon the robot only closes in by cruising, parks, falls behind, and inactive robots (commands
scaled by ``inactive_command_scale`` = 0.25: 0.025 m/s at the 0.10 m/s cruise) are slower than
the 0.03 m/s beacons of ``moving_four_nodes_10``.  Each robot estimates its beacon's world-frame
velocity from its own row (:class:`BeaconVelocityEstimator`): the sensed beacon vector rotated to
the world frame with the magnetometer heading, ``z = R(theta) b``, satisfies
``dz/dt = v_beacon - v_robot``, so ``v_beacon = dz/dt + v_robot`` with ``v_robot`` from odometry
(the applied command).  An alpha-beta filter on ``z`` does the differentiation and filtering::

    predict   z^ <- z^ + (v^ dt - odometry displacement)
    update    r = z - z^ (gated like the slot tracker),  z^ <- z^ + alpha r,  v^ <- v^ + (beta / dt) r

Offsets are constant, so the slot moves with the beacon: ``v_slot = v^``.  The feed-forward
``v_ff = k_ff v^`` (0 while ``|k_ff v^|`` is below ``feedforward_deadband_mps``: with ideal
sensors static beacons give exactly the old controller; with the default noise the estimate on
static beacons has a median of 2 mm/s but exceeds the 0.02 m/s dead band in about 4 % of
robot-steps, during RSSI fall-back drifts and contacts) enters in two places:

* the commanded velocity, ``V = s_fb u(h) + v_ff / a (+ k_park p_slot while parked)`` with
  ``s_fb`` the eqs. (10)-(11) cruise speed (0 when parked), ``u(h)`` the unit vector along the
  collision-free heading, ``p_slot`` the slot estimate (the parked robot's small pull removes
  the lag it parked with, up to ``park_out_m``) and ``a`` the robot's actuation factor (``inactive_command_scale`` while its node is
  inactive in ``inactive_mode="scale"``, read from the ``node_active`` field; 1 otherwise, and
  with ``feedforward_compensate_inactive`` off).  The robot steers to ``atan2(V)`` and drives at
  ``|V|`` while aligned within ``turn_in_place_rad``, so a robot parked on a moving slot keeps
  moving with it, and an inactive robot still makes only ``a`` of its feedback adjustments
  (the paper's "smaller adjustments") while carried along at the slot's speed;
* the slot tracker's prediction (the slot moves ``v_ff dt`` per period, not 0), which removes
  its lag of ``v dt (1 - w) / w`` (7 mm at 0.03 m/s) behind a moving slot.

In ``inactive_mode`` ``hold`` and ``turn_only`` inactive robots cannot advance at all: there the
formation falls behind by construction (see docs/results.md, "Trajectory tracking under
uncertainty").  The feed-forward's values (alpha 0.1, beta 0.005, dead band 0.02 m/s, park
pull 0.5 1/s, compensation on) were chosen on tuning seeds 1000-1019 of
``moving_four_nodes_10`` (alternating and simultaneous, u = 0.2, d = 0.3) and ``four_nodes_10``.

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
    rotate,
    stack_last,
    unpack,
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
    feedforward_gain: float = 1.0
    """Feed-forward (not in the paper): share of the estimated slot velocity added to the command, 1 (0 = off)."""
    feedforward_alpha: float = 0.1
    """Beacon-velocity alpha-beta filter: share of the position innovation applied per period, 1."""
    feedforward_beta: float = 0.005
    """... share of the innovation per period turned into velocity (beta / dt per second), 1."""
    feedforward_deadband_mps: float = 0.02
    """Feed-forward below this speed is taken as 0 (static beacons: the old controller exactly), m/s."""
    feedforward_max_mps: float = 0.1
    """Cap on the estimated beacon speed (outliers that pass the gate), m/s."""
    feedforward_park_gain_per_s: float = 0.5
    """While parked on a moving slot (feed-forward on) the robot also closes its slot estimate at this rate, 1/s."""
    feedforward_compensate_inactive: bool = True
    """Divide the feed-forward by ``inactive_command_scale`` while the own node is inactive in ``inactive_mode="scale"``."""

    def __post_init__(self) -> None:
        if self.caution_start_m < 0.0 or (self.caution_start_m > 0.0 and not 0.0 <= self.caution_stop_m < self.caution_start_m):
            raise ValueError(
                f"PotentialFieldGains.caution_start_m = {self.caution_start_m!r}, caution_stop_m = "
                f"{self.caution_stop_m!r}: need caution_start_m = 0 (off) or 0 <= caution_stop_m < caution_start_m"
            )
        if not 0.0 <= self.caution_floor <= 1.0:
            raise ValueError(f"PotentialFieldGains.caution_floor = {self.caution_floor!r}: must be in [0, 1]")
        if self.feedforward_gain < 0.0 or self.feedforward_deadband_mps < 0.0 or self.feedforward_max_mps <= 0.0:
            raise ValueError(
                f"PotentialFieldGains: feedforward_gain = {self.feedforward_gain!r}, feedforward_deadband_mps = "
                f"{self.feedforward_deadband_mps!r} must be >= 0 and feedforward_max_mps = {self.feedforward_max_mps!r} > 0"
            )
        if not (0.0 < self.feedforward_alpha <= 1.0 and 0.0 <= self.feedforward_beta < 2.0):
            raise ValueError(
                f"PotentialFieldGains: feedforward_alpha = {self.feedforward_alpha!r} must be in (0, 1] and "
                f"feedforward_beta = {self.feedforward_beta!r} in [0, 2)"
            )



class BeaconVelocityEstimator(PerRobotState):
    """Per-robot alpha-beta filter of the own beacon: its vector from the robot in the world
    frame (``relative_world_m``) and its world-frame velocity (``velocity_world_mps``).

    The measured vector ``z = R(theta) b`` (body-frame beacon vector rotated by the sensed
    heading) changes by ``(v_beacon - v_robot) dt`` per period; the robot's part is the
    odometry displacement, so the filter's velocity state is the beacon's own.  Measurements
    whose innovation exceeds ``gate_m`` are rejected (RSSI fall-backs, IR fold-back), and after
    ``reacquire_steps`` consecutive rejections the track restarts from the measurement, keeping
    its velocity.  With a noise-free stream of a beacon at constant velocity the estimate
    converges to that velocity exactly (the filter has a double integrator).
    """

    state_names = ("relative_world_m", "velocity_world_mps", "known", "rejections")

    def __init__(self, alpha: float, beta: float, gate_m: float, reacquire_steps: int, dt_s: float, max_mps: float) -> None:
        self.alpha = alpha
        self.beta = beta
        self.gate_m = gate_m
        self.reacquire_steps = reacquire_steps
        self.dt_s = dt_s
        self.max_mps = max_mps
        self.reset(0)

    def reset(self, n_robots: int) -> None:
        self.relative_world_m = np.zeros((n_robots, 2))
        self.velocity_world_mps = np.zeros((n_robots, 2))
        self.known = np.zeros(n_robots, dtype=bool)
        self.rejections = np.zeros(n_robots, dtype=np.int64)

    def update(self, s: Sensed, displacement_m: np.ndarray) -> np.ndarray:
        """(N, 2) estimated beacon velocity, world frame, m/s, after this step's observation
        (``displacement_m``: the robot's odometry displacement since the previous one)."""
        dt = self.dt_s
        predicted = self.relative_world_m + self.velocity_world_mps * dt - displacement_m
        z = rotate(s.beacon_body_m, s.heading_cos, s.heading_sin)
        valid = s.beacon_valid
        innovation = z - predicted
        inside = np.hypot(innovation[:, 0], innovation[:, 1]) <= self.gate_m
        accept = valid & self.known & inside
        reject = valid & self.known & ~inside
        self.rejections = np.where(reject, self.rejections + 1, np.where(accept, 0, self.rejections))
        take = (valid & ~self.known) | (self.rejections >= self.reacquire_steps)
        velocity = np.where(accept[:, None], self.velocity_world_mps + (self.beta / dt) * innovation, self.velocity_world_mps)
        # A first sighting knows no motion yet; a re-acquired track keeps its velocity.
        velocity = np.where((valid & ~self.known)[:, None], 0.0, velocity)
        speed = np.hypot(velocity[:, 0], velocity[:, 1])
        velocity = velocity * np.minimum(1.0, self.max_mps / np.maximum(speed, 1e-12))[:, None]
        relative = np.where(take[:, None], z, np.where(accept[:, None], predicted + self.alpha * innovation, predicted))
        self.known = self.known | valid
        self.relative_world_m = np.where(self.known[:, None], relative, 0.0)
        self.velocity_world_mps = np.where(self.known[:, None], velocity, 0.0)
        self.rejections = np.where(take, 0, self.rejections)
        return self.velocity_world_mps.copy()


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
        g, config = self.gains, self.config
        self.mapping = steering(g.k_theta, g.turn_in_place_rad, g, config)
        self.formed = Hysteresis()
        self.beacon_velocity = BeaconVelocityEstimator(
            g.feedforward_alpha, g.feedforward_beta, g.tracker_gate_m, g.tracker_reacquire_steps,
            config.physics.dt_s, g.feedforward_max_mps,
        )
        activation = config.activation
        # The env multiplies an inactive robot's commands by this factor ("scale" mode); the
        # feed-forward divides by it so that the robot is still carried at the slot's speed.
        scaled = activation.inactive_mode.value == "scale" and g.feedforward_compensate_inactive
        self._inactive_factor = float(activation.inactive_command_scale) if scaled else 1.0
        self.feedforward_world_mps = np.zeros((0, 2))
        """(N, 2) the latest step's feed-forward velocity, world frame, m/s (0 inside the dead band)."""

    def _state_parts(self) -> tuple[PerRobotState, ...]:
        return (*super()._state_parts(), self.formed, self.beacon_velocity)

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.atleast_2d(obs)
        if obs.shape[0] != self._n:
            self.reset(obs.shape[0])
        g = self.gains
        sensed = unpack(self.layout, obs)
        moved = self.odometry.update(sensed)
        velocity = self.beacon_velocity.update(sensed, moved)
        ff = g.feedforward_gain * velocity
        ff = np.where((np.hypot(ff[:, 0], ff[:, 1]) >= max(g.feedforward_deadband_mps, 1e-12))[:, None], ff, 0.0)
        self.feedforward_world_mps = ff
        active = np.nan_to_num(np.asarray(self.layout.get(obs, "node_active"), dtype=np.float64)) > 0.5
        self._actuation = np.where(active, 1.0, self._inactive_factor) if self._inactive_factor > 0.0 else np.ones(len(ff))
        # The slot moves with the beacon: relative to the robot it moves by the robot's
        # displacement minus its own (the tracker otherwise lags a moving slot).
        slot, beacon, known = self.tracker.update(sensed, moved - ff * self.config.physics.dt_s)
        obstacles = self.neighbours.update(sensed, moved)
        return self._control(sensed, slot, beacon, known, obstacles)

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
        if g.feedforward_gain > 0.0:
            actions = self._feed_forward(actions, s, heading, drive, slot)
        # Never advance along a blocked heading: turn (on the spot) instead.
        actions[:, 0] = np.where(forward_free, actions[:, 0], 0.0)
        if g.caution_start_m > 0.0:
            nearest = np.min(np.where(obstacles.valid, obstacles.range_m, np.inf), axis=1, initial=np.inf)
            span = g.caution_start_m - g.caution_stop_m
            scale = clamp((nearest - g.caution_stop_m) / span, g.caution_floor, 1.0)
            actions[:, 0] = (actions[:, 0] * scale).astype(np.float32)
        self.last = {"force": force, "desired": desired, "heading": heading, "forward_free": forward_free, "parked": parked, "slot": slot}
        return actions

    def _feed_forward(
        self, actions: np.ndarray, s: Sensed, heading: np.ndarray, drive: np.ndarray, slot: np.ndarray
    ) -> np.ndarray:
        """Actions for the commanded velocity ``V = s_fb u(heading) + v_ff / a`` (module docstring),
        plus ``k_park slot`` for parked robots, where the feed-forward is non-zero; the others
        keep ``actions`` unchanged."""
        m = self.mapping
        robot = self.config.robot
        ff = rotate(self.feedforward_world_mps, s.heading_cos, -s.heading_sin) / robot.max_speed_mps
        ff = ff / self._actuation[:, None]
        # The feedback's intended speed, also while it turns in place (that must not become a
        # feed-forward-only heading): the mapping's cruise speed where it drives.
        fb = np.where(drive, m.cruise_frac, 0.0)
        # A parked robot would otherwise keep whatever lag it parked with (up to park_out_m).
        park = np.where(drive, 0.0, self.gains.feedforward_park_gain_per_s / robot.max_speed_mps)[:, None] * slot
        vx = fb * np.cos(heading) + ff[:, 0] + park[:, 0]
        vy = fb * np.sin(heading) + ff[:, 1] + park[:, 1]
        err = np.arctan2(vy, vx)
        speed = np.where(np.abs(err) < m.turn_in_place_rad, np.hypot(vx, vy), 0.0)
        turn = clamp(m.k_theta * err / (m.dt_s * m.max_turn_radps), -m.turn_limit_frac, m.turn_limit_frac)
        moving = (ff[:, 0] != 0.0) | (ff[:, 1] != 0.0)
        out = clamp(stack_last(speed, turn), -1.0, 1.0).astype(np.float32)
        return np.where(moving[:, None], out, actions)


class CautiousPotentialFieldController(PotentialFieldController):
    """``potential-field-cautious``: the paper's controller slowed near neighbours (not in the
    paper): from 0.35 m down to 0.15 m of the nearest tracked neighbour the cruise speed falls
    linearly to 30 %.  It trades deviation for fewer contacts, a safer reference for residual
    learning; the three values were set before any evaluation of it."""

    name = "potential-field-cautious"

    @classmethod
    def default_gains(cls) -> PotentialFieldGains:
        """The paper's gains with the caution rule on from 0.35 m."""
        return PotentialFieldGains(caution_start_m=0.35)
