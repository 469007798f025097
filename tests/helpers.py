"""Helpers shared by the behaviour tests: canonical small layouts and hand-built observations.

Nothing here calls the code under test to compute an expected value: the layouts are plain
configs, and :func:`observation_rows` writes observation fields by name so that a controller
test states its input geometry directly (body frame: x forward, y left); :func:`tb_scalars`
reads a run's TensorBoard scalars.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

import swarm_env
from swarm_env.config import FormationConfig, NodeSpec, Shape, SwarmConfig


def line_config(
    n_nodes: int = 1,
    robots_per_node: int = 2,
    *,
    spacing_m: float = 0.3,
    **overrides,
) -> SwarmConfig:
    """``n_nodes`` nodes of ``robots_per_node`` robots on a line each, beacons 0.8 m apart along x,
    noise off unless overridden; the rest is ``one_node_4``'s (arena 3.2 x 2.0 m, dt 0.1 s)."""
    nodes = tuple(
        NodeSpec(beacon_xy_m=(0.6 + 0.8 * k, 1.0), n_robots=robots_per_node, shape=Shape.LINE, spacing_m=spacing_m)
        for k in range(n_nodes)
    )
    formation = FormationConfig(nodes=nodes, spawn_region_m=(0.4, 0.4, 2.8, 1.6))
    base = swarm_env.make_config("one_node_4")
    config = SwarmConfig(scenario="line_test", arena=base.arena, formation=formation)
    return config.with_overrides(**{"noise": False, **overrides})


def by_hand_distances(positions_m: np.ndarray, slots_m: np.ndarray) -> list[float]:
    """Each robot's distance to its slot, with ``math.hypot`` (no metrics code)."""
    return [math.hypot(float(p[0] - s[0]), float(p[1] - s[1])) for p, s in zip(positions_m, slots_m)]


def observation_rows(
    layout: swarm_env.ObsLayout,
    slots_body_m: Sequence[tuple[float, float] | None],
    neighbours: Sequence[Sequence[tuple[float, float, bool]]] = (),
    *,
    beacon_body_m: Sequence[tuple[float, float] | None] | None = None,
    headings_rad: Sequence[float] | None = None,
) -> np.ndarray:
    """(N, size) float32 observations of N robots heading east (heading 0), or ``headings_rad``.

    ``slots_body_m[i]`` is robot i's slot vector in its body frame (None: beacon not sensed);
    ``beacon_body_m[i]`` its beacon vector (default: the slot vector, a slot on the beacon);
    ``neighbours[i]`` lists (range m, bearing rad, same node) of its sensed neighbours.
    """
    n = len(slots_body_m)
    obs = np.zeros((n, layout.size), dtype=np.float32)
    s = layout.slices
    beacons = beacon_body_m if beacon_body_m is not None else slots_body_m
    for i in range(n):
        heading = 0.0 if headings_rad is None else headings_rad[i]
        obs[i, s["heading_cos"]], obs[i, s["heading_sin"]] = math.cos(heading), math.sin(heading)
        if slots_body_m[i] is not None:
            bx, by = beacons[i]
            rng = math.hypot(bx, by)
            obs[i, s["beacon_valid"]] = 1.0
            obs[i, s["beacon_range_m"]] = rng
            obs[i, s["beacon_bearing_cos"]] = bx / rng if rng > 0 else 1.0
            obs[i, s["beacon_bearing_sin"]] = by / rng if rng > 0 else 0.0
            obs[i, s["slot_body_x_m"]], obs[i, s["slot_body_y_m"]] = slots_body_m[i]
        row = neighbours[i] if i < len(neighbours) else ()
        for k, (rng, bearing, same) in enumerate(row):
            obs[i, s["nbr_range_m"].start + k] = rng
            obs[i, s["nbr_bearing_cos"].start + k] = math.cos(bearing)
            obs[i, s["nbr_bearing_sin"].start + k] = math.sin(bearing)
            obs[i, s["nbr_valid"].start + k] = 1.0
            obs[i, s["nbr_same_node"].start + k] = float(same)
    return obs


def pursuit_actions(positions_m: np.ndarray, headings_rad: np.ndarray) -> np.ndarray:
    """Actions (..., 2, 2) of two robots (positions (..., 2, 2), headings (..., 2)) driving at full
    speed, each steering at the other (a proportional pursuit law): a head-on collision."""
    to_other = positions_m[..., ::-1, :] - positions_m
    bearing = np.arctan2(to_other[..., 1], to_other[..., 0]) - headings_rad
    turn = np.clip(2 * np.angle(np.exp(1j * bearing)), -1, 1)
    return np.stack([np.ones_like(turn), turn], axis=-1)


def tb_scalars(folder: Path) -> dict[str, list[tuple[int, float]]]:
    """Every scalar in the TensorBoard event files under ``folder``: tag -> [(step, value)]."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    scalars: dict[str, list[tuple[int, float]]] = {}
    for events in sorted(folder.rglob("events.out.tfevents.*")):
        accumulator = EventAccumulator(str(events.parent))
        accumulator.Reload()
        for tag in accumulator.Tags()["scalars"]:
            scalars.setdefault(tag, []).extend((e.step, e.value) for e in accumulator.Scalars(tag))
    return scalars


def git_repo(path: Path) -> Path:
    """A new git repository at ``path`` with one empty commit and a committer (for the runners' --commit)."""
    import subprocess

    path.mkdir(parents=True)
    for args in (["init", "-q"], ["config", "user.email", "t@example.com"], ["config", "user.name", "t"],
                 ["commit", "-q", "--allow-empty", "-m", "root"]):
        subprocess.run(["git", "-C", str(path), *args], check=True, capture_output=True)
    return path
