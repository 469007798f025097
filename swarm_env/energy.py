"""Energy: what each robot spends per step, and its battery (config section ``energy``).

Per robot and step of ``dt`` seconds::

    E = energy_per_metre_j * (path length this step)
      + energy_drive_power_w * dt * (1 if commanded to move, else 0)
      + energy_idle_power_w * dt
      + energy_per_packet_sent_j * (packets sent) + energy_per_packet_received_j * (packets received)

Robot i's battery holds its own capacity at reset (``RobotParams.battery_capacity_j``, today
``battery_capacity_j`` for every robot); ``battery_frac = max(0, 1 - used / capacity)``.
With ``battery_depletion`` a robot whose battery is empty gets zero commands and does not
transmit, from the next step on.  Pure numpy; the engine keeps the used energy per robot.
"""

from __future__ import annotations

import numpy as np

from .config import EnergyConfig

__all__ = ["battery_fraction", "depleted", "step_energy_j"]


def step_energy_j(
    cfg: EnergyConfig,
    *,
    path_increment_m: np.ndarray,
    commanded: np.ndarray,
    packets_sent: np.ndarray,
    packets_received: np.ndarray,
    dt_s: float,
) -> np.ndarray:
    """(N,) energy each robot used in one step, J (module docstring); ``commanded`` (N, 2) are
    the applied normalised commands (a robot drives when either is non-zero)."""
    driving = (commanded[:, 0] != 0.0) | (commanded[:, 1] != 0.0)  # by columns: any(axis=1) loops per row
    return (
        cfg.energy_per_metre_j * path_increment_m
        + (cfg.energy_drive_power_w * dt_s) * driving
        + cfg.energy_idle_power_w * dt_s
        + cfg.energy_per_packet_sent_j * packets_sent
        + cfg.energy_per_packet_received_j * packets_received
    )


def battery_fraction(used_j: np.ndarray, capacity_j: np.ndarray) -> np.ndarray:
    """(N,) charge left, as a fraction of each robot's (N,) ``capacity_j``, in [0, 1]."""
    return np.maximum(1.0 - used_j / capacity_j, 0.0)


def depleted(cfg: EnergyConfig, used_j: np.ndarray, capacity_j: np.ndarray) -> np.ndarray | None:
    """(N,) bool: robots that have used their (N,) ``capacity_j`` and stopped, or None without depletion."""
    if not cfg.battery_depletion:
        return None
    return used_j >= capacity_j
