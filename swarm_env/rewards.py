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

The total is ``(1 - team_mix) * own + team_mix * mean over robots``.
"""

from __future__ import annotations

import functools

import numpy as np

from .config import RewardConfig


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
) -> dict[str, np.ndarray]:
    """Each reward term as an (N,) array, by name; ``success`` (N,) bool marks the robots whose
    episode terminated on success this step."""
    shaping = config.shaping_gamma * -slot_distance_m + slot_distance_before_m
    return {
        "formation": config.formation_weight * shaping,
        "deviation": -config.deviation_weight * slot_distance_m * dt_s,
        "distance": -config.distance_weight * path_increment_m,
        # -0.0 * e = -0.0 for weight 0 and e >= 0, and x + -0.0 = x: a zero weight changes no sum
        "energy": -config.energy_weight * np.asarray(energy_j),
        "near_miss": -config.near_miss_weight * near_miss_events,
        "collision": -config.collision_weight * contacts,
        "success": np.where(success, config.success_bonus, 0.0),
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
