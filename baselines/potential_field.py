"""The paper's controller: potential fields around beacons and ghost nodes.

After "Swarm Control of Mobile Robots Using an Alternating Signal-Based Activation Algorithm"
(sections 2.2-2.3, 3, 4).  Each robot acts on its own observation row alone (read through
:class:`swarm_env.ObsLayout`): beacon attraction (eq. 5), ghost-node attraction (the second
eq. 10), repulsion (eq. 6) and the formation rule (section 3) sum to the force (eq. 7), whose
direction is the desired heading (eq. 8); heading control (eq. 9), cruise speed and parking
(eqs. 10-11), and a collision-avoidance heading sweep.  With ``activation="alternating"`` it is
the paper's method, with ``"simultaneous"`` its baseline.  Not in the paper: the slot-velocity
feed-forward (``feedforward_gain``) and the cautious variant (``caution_start_m > 0``).

Every term, the feed-forward's estimator and how the gains were chosen: docs/potential_field.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarm_env.config import SwarmConfig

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
    feedforward_compensate_turn: bool = False
    """Where the feed-forward acts, also divide the turn command by the actuation factor (an inactive robot then turns at full rate to follow its slot; not in the paper; off by default)."""
    feedforward_known_speed: bool = False
    """Rescale the estimated slot velocity to the beacons' known speed (the config's ``beacon_speed_mps``, one for all nodes): only its direction is estimated (not in the paper; off by default)."""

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


def known_beacon_speed_mps(config: SwarmConfig) -> float:
    """The one speed of ``config``'s beacons, m/s (0 for static ones); ``ValueError`` if the
    nodes' beacons move at different speeds (``feedforward_known_speed`` needs one)."""
    speeds = sorted({node.beacon_speed_mps if node.waypoints_m else 0.0 for node in config.formation.nodes})
    if len(speeds) != 1:
        raise ValueError(
            f"PotentialFieldGains.feedforward_known_speed: the beacons move at {speeds} m/s; it needs one speed for all nodes"
        )
    return speeds[0]


def to_known_speed(velocity_mps: np.ndarray, speed_mps: float, min_estimate_mps: float) -> np.ndarray:
    """(N, 2) ``velocity_mps`` rescaled to ``speed_mps`` along its own direction, m/s; rows whose
    estimated speed is below ``min_estimate_mps`` (no direction to trust yet) become 0."""
    norm = np.hypot(velocity_mps[:, 0], velocity_mps[:, 1])
    scale = np.where(norm >= max(min_estimate_mps, 1e-12), speed_mps / np.maximum(norm, 1e-12), 0.0)
    return velocity_mps * scale[:, None]


GAIN_PRESETS: dict[str, dict[str, float]] = {
    # trial 25 of the study potential-field-tuned-v2, rounded to 3 significant digits
    "tuned": {
        "cruise_speed_mps": 0.198, "park_in_m": 0.0152, "park_out_m": 0.0325, "k_theta": 0.365,
        "ghost_gain_per_m": 2.39, "repulsion_gain": 1.26, "influence_frac": 0.825, "clearance_m": 0.113,
        "lookahead_m": 0.0499, "tracker_weight": 0.297, "feedforward_park_gain_per_s": 1.14,
    },
}
"""Named gain settings of ``potential-field`` (policy spec ``potential-field@NAME``): the fields
each one changes from the defaults (the defaults stay the paper's gains).  ``tuned``: the declared
search of tools/tune_potential_field.py on the tuning seeds 1000-1999 (record and test results:
docs/potential_field.md, "The tuned setting")."""


class PotentialFieldController(FrontEndController):
    """The paper's potential-field formation controller; decentralised and vectorised.

    Per-robot state (reset per episode): the slot tracker, the close-range memory, the parking
    and formation hysteresis flags and the committed detour side.  ``last`` holds the previous
    step's internals (force, headings, parked flags) for diagnostics.
    """

    name = "potential-field"
    gains_class = PotentialFieldGains
    gain_presets = GAIN_PRESETS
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
        self._known_speed_mps = known_beacon_speed_mps(config) if g.feedforward_known_speed else None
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
        self.limits = self.row_limits(sensed)
        moved = self.odometry.update(sensed, self.limits)
        velocity = self.beacon_velocity.update(sensed, moved)
        if self._known_speed_mps is not None:
            velocity = to_known_speed(velocity, self._known_speed_mps, g.feedforward_deadband_mps)
        ff = g.feedforward_gain * velocity
        ff = np.where((np.hypot(ff[:, 0], ff[:, 1]) >= max(g.feedforward_deadband_mps, 1e-12))[:, None], ff, 0.0)
        self.feedforward_world_mps = ff
        active = np.nan_to_num(np.asarray(self.layout.get(obs, "node_active"), dtype=np.float64)) > 0.5
        self._actuation = np.where(active, 1.0, self._inactive_factor) if self._inactive_factor > 0.0 else np.ones(len(ff))
        # The slot moves with the beacon: relative to the robot it moves by the robot's
        # displacement minus its own (the tracker otherwise lags a moving slot).
        slot, beacon, known = self.tracker.update(sensed, moved - ff * self.config.physics.dt_s)
        obstacles = self.neighbours.update(sensed, moved, self.limits)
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
        influence_m = g.influence_frac * self.desired_m
        if self.limits is not None:  # pairs of other sizes: the influence grows with r_i + r_j
            influence_m = influence_m + self.pair_excess_m()
        force = force + repulsion(s, g.repulsion_gain, influence_m, self.neighbours.interpret(s, limits=self.limits))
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
        actions = self.mapping.for_rows(self.limits).actions(heading, drive)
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
        m = self.mapping.for_rows(self.limits)
        max_speed_mps = self.config.robot.max_speed_mps if self.limits is None else self.limits.max_speed_mps[:, None]
        ff = rotate(self.feedforward_world_mps, s.heading_cos, -s.heading_sin) / max_speed_mps
        ff = ff / self._actuation[:, None]
        # The feedback's intended speed, also while it turns in place (that must not become a
        # feed-forward-only heading): the mapping's cruise speed where it drives.
        fb = np.where(drive, m.cruise_frac, 0.0)
        # A parked robot would otherwise keep whatever lag it parked with (up to park_out_m).
        park = np.where(drive[:, None], 0.0, self.gains.feedforward_park_gain_per_s / max_speed_mps) * slot
        vx = fb * np.cos(heading) + ff[:, 0] + park[:, 0]
        vy = fb * np.sin(heading) + ff[:, 1] + park[:, 1]
        err = np.arctan2(vy, vx)
        speed = np.where(np.abs(err) < m.turn_in_place_rad, np.hypot(vx, vy), 0.0)
        turn = clamp(m.k_theta * err / (m.dt_s * m.max_turn_radps), -m.turn_limit_frac, m.turn_limit_frac)
        if self.gains.feedforward_compensate_turn:
            turn = turn / self._actuation
        moving = (ff[:, 0] != 0.0) | (ff[:, 1] != 0.0)
        out = clamp(stack_last(speed, turn), -1.0, 1.0).astype(np.float32)
        return np.where(moving[:, None], out, actions)


class CautiousPotentialFieldController(PotentialFieldController):
    """``potential-field-cautious``: the paper's controller slowed near neighbours (not in the
    paper): from 0.35 m down to 0.15 m of the nearest tracked neighbour the cruise speed falls
    linearly to 30 %.  It trades deviation for fewer contacts, a safer reference for residual
    learning; the three values were set before any evaluation of it."""

    name = "potential-field-cautious"
    gain_presets: dict[str, dict[str, float]] = {}  # potential-field's presets are not this controller's: its defaults differ

    @classmethod
    def default_gains(cls) -> PotentialFieldGains:
        """The paper's gains with the caution rule on from 0.35 m."""
        return PotentialFieldGains(caution_start_m=0.35)
