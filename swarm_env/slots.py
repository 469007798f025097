"""Slot geometry: one node's slot offsets from its ghost node, from plain numbers.

Below both :mod:`swarm_env.config` (which checks at construction that every slot lies inside
the arena) and :mod:`swarm_env.formations` (which builds the formation's arrays), so neither
imports the other to reach it.  ``shape`` is a ``Shape`` value ("ring", "triangle", "square",
"line", "points"); ``Shape`` is a ``str`` enum, so a member compares equal to its value.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def shape_offsets(
    shape: str,
    n_robots: int,
    spacing_m: float,
    rotation_rad: float,
    points_m: Sequence[tuple[float, float]] = (),
) -> np.ndarray:
    """(n_robots, 2) slot offsets of one node from its ghost node, m.

    Ring: equally spaced on a circle whose chord between neighbours is ``spacing_m``.  Triangle
    and square: equally spaced along the perimeter (arc spacing ``spacing_m``), starting at the
    top vertex, so 3 robots sit on the vertices of a triangle with side ``spacing_m``.  Line:
    centred on the ghost node along x.  Points: the explicit offsets ``points_m``.  A single
    robot sits on the ghost node.  The pattern is then turned by ``rotation_rad``.
    """
    n = n_robots
    if shape == "points":
        offsets = np.asarray(points_m, dtype=np.float64).reshape(n, 2)
    elif n == 1:
        offsets = np.zeros((1, 2))
    elif shape == "ring":
        radius = spacing_m / (2.0 * math.sin(math.pi / n))
        angles = math.pi / 2 + 2 * math.pi * np.arange(n) / n
        offsets = radius * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    elif shape == "line":
        offsets = np.stack([(np.arange(n) - (n - 1) / 2) * spacing_m, np.zeros(n)], axis=1)
    else:
        sides = 3 if shape == "triangle" else 4
        offsets = _on_polygon(sides, n, spacing_m)
    c, s = math.cos(rotation_rad), math.sin(rotation_rad)
    return offsets @ np.array([[c, s], [-s, c]])


def _on_polygon(sides: int, n: int, spacing_m: float) -> np.ndarray:
    """n points equally spaced along a regular polygon's perimeter, perimeter = n * spacing."""
    side_m = n * spacing_m / sides
    circumradius = side_m / (2.0 * math.sin(math.pi / sides))
    start = math.pi / 2 if sides == 3 else math.pi / 4 + math.pi / 2
    vertex_angles = start + 2 * math.pi * np.arange(sides + 1) / sides
    vertices = circumradius * np.stack([np.cos(vertex_angles), np.sin(vertex_angles)], axis=1)
    arc = np.arange(n) * spacing_m / side_m  # position along the perimeter in units of sides
    edge = np.minimum(arc.astype(int), sides - 1)
    frac = (arc - edge)[:, None]
    return vertices[edge] * (1 - frac) + vertices[edge + 1] * frac
