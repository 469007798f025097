"""Reference trajectories of the tracking experiment, and the length each error is a share of.

=================  ================================================================================
name               what is tracked
=================  ================================================================================
``circle``         :class:`CircleReference`: radius 0.5 m about the arena centre (1.6, 1.0),
                   counter-clockwise at 0.1 m/s (period 31.4 s), starting at its bottom point
``figure_eight``   :class:`FigureEightReference`: lemniscate of Gerono with half-width 0.5 m and
                   period 30 s, starting at the crossing point
``formation``      the moving beacons of ``moving_four_nodes_10`` (a 12-gon of circumradius
                   :data:`FORMATION_PATH_RADIUS_M`); no reference object: the env's slots move
=================  ================================================================================

:func:`characteristic_length_m` is ``L`` in ``error_pct = 100 x RMS / L``: the half-width of the
path a robot is asked to follow.

Not here: the laws that follow them (:mod:`baselines.tracking`) or the episodes
(:mod:`experiments.tracking.episodes`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from baselines.tracking import RefState

__all__ = [
    "FORMATION_PATH_RADIUS_M",
    "REFERENCES",
    "CircleReference",
    "FigureEightReference",
    "characteristic_length_m",
]

FORMATION_PATH_RADIUS_M = 0.35
"""Circumradius of the 12-gon each beacon (and so each slot) of the formation moves on, m."""


@dataclass(frozen=True)
class CircleReference:
    """Counter-clockwise circle at constant speed, starting at its bottom point heading +x."""

    centre_m: tuple[float, float] = (1.6, 1.0)
    """Centre, m."""
    radius_m: float = 0.5
    """Radius, m: the characteristic length."""
    speed_mps: float = 0.1
    """Speed along the circle, m/s."""

    name = "circle"

    @property
    def characteristic_length_m(self) -> float:
        """The radius, m."""
        return self.radius_m

    @property
    def period_s(self) -> float:
        """Time for one lap, s."""
        return 2.0 * math.pi * self.radius_m / self.speed_mps

    def state(self, t_s: Any) -> RefState:
        """Pose and feedforward at ``t_s`` (s; scalar or array)."""
        t = np.asarray(t_s, dtype=float)
        rate = self.speed_mps / self.radius_m
        angle = rate * t - math.pi / 2.0
        return RefState(
            x=self.centre_m[0] + self.radius_m * np.cos(angle),
            y=self.centre_m[1] + self.radius_m * np.sin(angle),
            theta=angle + math.pi / 2.0,
            v=np.full_like(t, self.speed_mps),
            omega=np.full_like(t, rate),
        )

    def path_distance(self, points_m: np.ndarray) -> np.ndarray:
        """(T,) distance of (T, 2) points to the circle, m (exact)."""
        radial = np.linalg.norm(np.asarray(points_m, float) - np.asarray(self.centre_m), axis=-1)
        return np.abs(radial - self.radius_m)


@dataclass(frozen=True)
class FigureEightReference:
    """Lemniscate of Gerono: ``x = c_x + A sin(w t)``, ``y = c_y + (A / 2) sin(2 w t)``.

    Starts at the crossing point heading 45 degrees; the right lobe is run clockwise, the left
    one counter-clockwise.  Speed ``A w sqrt(cos^2(w t) + cos^2(2 w t))`` (0.66 to 1.41 ``A w``),
    turn rate up to ``w`` at the lobe tips (curvature ``1 / A`` there).
    """

    centre_m: tuple[float, float] = (1.6, 1.0)
    """Crossing point, m."""
    half_width_m: float = 0.5
    """A: half the x extent of the figure, m (the characteristic length)."""
    period_s: float = 30.0
    """Time for the whole figure, s."""

    name = "figure_eight"

    @property
    def characteristic_length_m(self) -> float:
        """The half-width A, m."""
        return self.half_width_m

    def state(self, t_s: Any) -> RefState:
        """Pose and feedforward at ``t_s`` (s; scalar or array)."""
        t = np.asarray(t_s, dtype=float)
        a, w = self.half_width_m, 2.0 * math.pi / self.period_s
        u = w * t
        dx, dy = a * w * np.cos(u), a * w * np.cos(2.0 * u)
        ddx, ddy = -a * w * w * np.sin(u), -2.0 * a * w * w * np.sin(2.0 * u)
        speed_sq = dx * dx + dy * dy
        return RefState(
            x=self.centre_m[0] + a * np.sin(u),
            y=self.centre_m[1] + 0.5 * a * np.sin(2.0 * u),
            theta=np.arctan2(dy, dx),
            v=np.sqrt(speed_sq),
            omega=(dx * ddy - dy * ddx) / speed_sq,
        )

    def path_distance(self, points_m: np.ndarray) -> np.ndarray:
        """(T,) distance of (T, 2) points to the figure-eight, m (to 0.1 mm: dense samples)."""
        distance, _ = _path_tree(self).query(np.asarray(points_m, dtype=float))
        return np.asarray(distance, dtype=float)


@functools.lru_cache(maxsize=4)
def _path_tree(reference: FigureEightReference) -> Any:
    from scipy.spatial import cKDTree

    # ~3.1 m of path sampled every ~0.15 mm: the nearest sample is within 0.08 mm of the path
    t = np.linspace(0.0, reference.period_s, 20_000, endpoint=False)
    s = reference.state(t)
    return cKDTree(np.stack([s.x, s.y], axis=1))


REFERENCES: dict[str, CircleReference | FigureEightReference] = {
    "circle": CircleReference(),
    "figure_eight": FigureEightReference(),
}
"""The single-robot reference trajectories, by name."""


def characteristic_length_m(trajectory: str) -> float:
    """L of the trajectory (see the module docstring), m."""
    if trajectory == "formation":
        return FORMATION_PATH_RADIUS_M
    return REFERENCES[trajectory].characteristic_length_m
