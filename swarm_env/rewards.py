"""Rewards: per-robot terms computed from the step's metrics, each returned under its own name.

| term          | value per robot and step                                                    |
|---------------|-----------------------------------------------------------------------------|
| `formation`   | `formation_weight * (gamma * Phi(s') - Phi(s))`, `Phi = -(own slot distance)`: potential-based shaping, so it does not change the optimal policy (Ng et al., 1999) |
| `deviation`   | `-deviation_weight * (own slot distance) * dt`                               |
| `distance`    | `-distance_weight * (path length this step)`                                  |
| `energy`      | `-energy_weight * (energy the robot used this step, J)` (weight 0 by default) |
| `near_miss`   | `-near_miss_weight * (near-miss events the robot took part in)`               |
| `collision`   | `-collision_weight * (physical robot-robot contacts begun)`                   |
| `success`     | `success_bonus` on the step the episode terminates on success                 |

Preset ``v2`` (``reward_preset="v2"``) adds three terms after these (docs/training.md, "Reward v2"),
``tol`` being ``MetricsConfig.convergence_tol_m``:

| term             | value per robot and step                                                 |
|------------------|--------------------------------------------------------------------------|
| `settled`        | `settled_bonus * dt` while own slot distance < `tol` and speed < `settled_speed_mps` |
| `in_slot_distance` | `-in_slot_distance_weight * (path length this step)` while own slot distance < `tol` |
| `final_deviation` | `-final_deviation_weight * (own slot distance)` on the step the episode ends |

The total is ``(1 - team_mix) * own + team_mix * mean over robots``.
"""

from __future__ import annotations

import functools

import numpy as np

from .config import RewardConfig, RewardPreset


def reward_terms(
    config: RewardConfig,
    *,
    slot_distance_before_m: np.ndarray,
    slot_distance_m: np.ndarray,
    path_increment_m: np.ndarray,
    near_miss_events: np.ndarray,
    contacts: np.ndarray,
    success: np.ndarray,
    dt_s: float,
    energy_j: np.ndarray | float = 0.0,
    episode_end: np.ndarray | bool = False,
    slot_tolerance_m: float = 0.05,
) -> dict[str, np.ndarray]:
    """Each reward term as an (N,) array, by name; ``success`` (N,) bool marks the robots whose
    episode terminated on success this step, ``episode_end`` (N,) bool those whose episode ended
    (success or time limit), ``slot_tolerance_m`` is the settled tolerance (v2's terms)."""
    shaping = config.shaping_gamma * -slot_distance_m + slot_distance_before_m
    terms = {
        "formation": config.formation_weight * shaping,
        "deviation": -config.deviation_weight * slot_distance_m * dt_s,
        "distance": -config.distance_weight * path_increment_m,
        # -0.0 * e = -0.0 for weight 0 and e >= 0, and x + -0.0 = x: a zero weight changes no sum
        "energy": -config.energy_weight * np.asarray(energy_j),
        "near_miss": -config.near_miss_weight * near_miss_events,
        "collision": -config.collision_weight * contacts,
        "success": np.where(success, config.success_bonus, 0.0),
    }
    if config.reward_preset is RewardPreset.V2:
        terms.update(v2_terms(config, slot_distance_m=slot_distance_m, path_increment_m=path_increment_m,
                              episode_end=episode_end, dt_s=dt_s, slot_tolerance_m=slot_tolerance_m))
    return terms


def v2_terms(
    config: RewardConfig,
    *,
    slot_distance_m: np.ndarray,
    path_increment_m: np.ndarray,
    episode_end: np.ndarray | bool,
    dt_s: float,
    slot_tolerance_m: float,
) -> dict[str, np.ndarray]:
    """The terms preset ``v2`` adds, each (N,): they pay for what the evaluation scores, the
    deviation at the horizon, and for stopping in the slot rather than jittering there."""
    in_slot = slot_distance_m < slot_tolerance_m
    still = path_increment_m < config.settled_speed_mps * dt_s
    return {
        "settled": np.where(in_slot & still, config.settled_bonus * dt_s, 0.0),
        "in_slot_distance": np.where(in_slot, -config.in_slot_distance_weight * path_increment_m, 0.0),
        "final_deviation": np.where(episode_end, -config.final_deviation_weight * slot_distance_m, 0.0),
    }


def total_reward(config: RewardConfig, terms: dict[str, np.ndarray], team_size: int) -> np.ndarray:
    """(N,) reward: the sum of the terms, mixed by ``team_mix`` with the mean over each team.

    Teams are consecutive runs of ``team_size`` robots (the copies of a batch of swarms).
    """
    own = functools.reduce(np.add, terms.values())  # in term order, as np.sum over axis 0 adds
    if config.team_mix == 0.0:
        return own
    team_mean = own.reshape(-1, team_size).mean(axis=1, keepdims=True)
    return ((1.0 - config.team_mix) * own.reshape(-1, team_size) + config.team_mix * team_mean).reshape(-1)
