"""Named scenario presets (the paper's experiments) and a generator that scales them.

| name            | robots | nodes | formation                                                     |
|-----------------|--------|-------|---------------------------------------------------------------|
| `one_node_4`    | 4      | 1     | one beacon, 4 robots on a ring around it (paper Fig. 2, 5, 6)   |
| `four_nodes_10` | 10     | 4     | a large triangle of small triangles: 3 + 3 + 3 corner nodes and a 1-robot centre node (Fig. 3, 7, 8) |
| `square_10`     | 10     | 4     | 4 beacons at the corners of a 1.2 m square, sub-formations of 3, 3, 2, 2 |
| `dense_20`      | 20     | 4     | 4 rings of 5 robots (0.22 m apart) on a 0.7 m grid, spawned packed in the middle |
| `moving_four_nodes_10` | 10 | 4  | `four_nodes_10` whose beacons circle the arena centre at 0.03 m/s |
| `hidden_beacons_10` | 10 | 4 | `four_nodes_10` in which only the first robot of each node hears its beacon; the other 6 (type `unaware`) never do, and can find their slots only through their neighbours (learned messages: docs/messages.md) |
| `hetero_10`     | 10     | 4     | `four_nodes_10` with three robot types and typed slots: large slow robots on the three outer corners, small fast ones inside, a long-range sensing leader in the centre node (Hungarian within each type) |
| `hetero_dense_20` | 20   | 4     | `dense_20` with two large slow robots and three small fast ones per ring: the large ones on two non-adjacent slots of each ring, the small ones on the slots of any type |

``scenario_config(name, n_robots=k)`` scales any preset: fewer robots are dealt out over the
preset's nodes; more robots tile copies of the preset's formation on a grid, the arena grows to
hold them, and slots are assigned by the Hungarian method on the initial positions.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

from .config import (
    ANY_SLOT_TYPE,
    did_you_mean,
    robot_count,
    ArenaConfig,
    Assignment,
    FormationConfig,
    NodeSpec,
    RobotType,
    Shape,
    SwarmConfig,
)

_SPACING_M = 0.30
_ARENA = ArenaConfig(width_m=3.2, height_m=2.0)


def _one_node_4() -> SwarmConfig:
    node = NodeSpec(beacon_xy_m=(1.6, 1.0), n_robots=4, shape=Shape.RING, spacing_m=_SPACING_M)
    formation = FormationConfig(nodes=(node,), spawn_region_m=(0.6, 0.3, 2.6, 1.7))
    return SwarmConfig(scenario="one_node_4", arena=_ARENA, formation=formation)


def _triangle_of_triangles(center: tuple[float, float], spacing_m: float) -> tuple[NodeSpec, ...]:
    """Ten lattice points in rows of 1, 2, 3, 4: three corner triangles and the centre point."""
    height = spacing_m * math.sqrt(3) / 2

    def lattice(row: int, col: int) -> tuple[float, float]:
        # Row 0 is the apex; the lattice centroid (row 2, col 1) lands on ``center``.
        return (center[0] + (col - row / 2) * spacing_m, center[1] + (2 - row) * height)

    corners = (((0, 0), (1, 0), (1, 1)), ((2, 0), (3, 0), (3, 1)), ((2, 2), (3, 2), (3, 3)))
    nodes = []
    for triangle in corners:
        points = [lattice(r, c) for r, c in triangle]
        beacon = (sum(p[0] for p in points) / 3, sum(p[1] for p in points) / 3)
        offsets = tuple((p[0] - beacon[0], p[1] - beacon[1]) for p in points)
        nodes.append(NodeSpec(beacon_xy_m=beacon, n_robots=3, shape=Shape.POINTS, spacing_m=spacing_m, points_m=offsets))
    nodes.append(NodeSpec(beacon_xy_m=lattice(2, 1), n_robots=1, shape=Shape.RING, spacing_m=spacing_m))
    return tuple(nodes)


def _four_nodes_10() -> SwarmConfig:
    nodes = _triangle_of_triangles((1.6, 1.0), _SPACING_M)
    formation = FormationConfig(nodes=nodes, spawn_region_m=(0.3, 0.3, 2.9, 1.7))
    return SwarmConfig(scenario="four_nodes_10", arena=_ARENA, formation=formation)


def _square_10() -> SwarmConfig:
    half = 0.6
    corners = ((1.6 - half, 1.0 - half), (1.6 + half, 1.0 - half), (1.6 + half, 1.0 + half), (1.6 - half, 1.0 + half))
    sizes = (3, 3, 2, 2)
    nodes = tuple(
        NodeSpec(
            beacon_xy_m=corner,
            n_robots=size,
            shape=Shape.TRIANGLE if size == 3 else Shape.LINE,
            spacing_m=_SPACING_M,
        )
        for corner, size in zip(corners, sizes)
    )
    formation = FormationConfig(nodes=nodes, spawn_region_m=(0.3, 0.2, 2.9, 1.8))
    return SwarmConfig(scenario="square_10", arena=_ARENA, formation=formation)


def _dense_20() -> SwarmConfig:
    half = 0.35
    centres = ((1.6 - half, 1.0 - half), (1.6 + half, 1.0 - half), (1.6 + half, 1.0 + half), (1.6 - half, 1.0 + half))
    nodes = tuple(
        NodeSpec(beacon_xy_m=c, n_robots=5, shape=Shape.RING, spacing_m=0.22) for c in centres
    )
    formation = FormationConfig(nodes=nodes, spawn_region_m=(0.95, 0.4, 2.25, 1.6), spawn_clearance_m=0.02)
    return SwarmConfig(scenario="dense_20", arena=_ARENA, formation=formation)


def _moving_four_nodes_10() -> SwarmConfig:
    base = _four_nodes_10()
    radius, centre, corners = 0.35, (1.6, 1.0), 12
    nodes = []
    for node in base.formation.nodes:
        # Every beacon follows the same circle, shifted by its own position: the formation translates.
        dx, dy = node.beacon_xy_m[0] - centre[0], node.beacon_xy_m[1] - centre[1]
        start = (centre[0] + dx + radius, centre[1] + dy)
        ring = tuple(
            (centre[0] + dx + radius * math.cos(2 * math.pi * k / corners), centre[1] + dy + radius * math.sin(2 * math.pi * k / corners))
            for k in range(1, corners)
        )
        nodes.append(dataclasses.replace(node, beacon_xy_m=start, waypoints_m=ring, beacon_speed_mps=0.03))
    formation = dataclasses.replace(base.formation, nodes=tuple(nodes))
    return dataclasses.replace(base, scenario="moving_four_nodes_10", formation=formation)


UNAWARE_TYPE = "unaware"
"""The robot type of ``hidden_beacons_10`` that never hears its beacon (``beacon_rx_range_m = 0``)."""


def _hidden_beacons_10() -> SwarmConfig:
    """Robots must share what others cannot sense: each node's first robot (slot order) hears
    the node's beacon; its other robots are blind to it.  Fixed slot assignment, so every
    robot knows which node it belongs to and which of its neighbours can tell it where the
    beacon is; the centre node's one robot hears its own."""
    base = _four_nodes_10()
    nodes = tuple(node if node.n_robots == 1 else
                  dataclasses.replace(node, robot_types=(("default", 1), (UNAWARE_TYPE, node.n_robots - 1)))
                  for node in base.formation.nodes)
    robot = dataclasses.replace(base.robot, types=(RobotType(name=UNAWARE_TYPE, beacon_rx_range_m=0.0),))
    formation = dataclasses.replace(base.formation, nodes=nodes)
    return dataclasses.replace(base, scenario="hidden_beacons_10", robot=robot, formation=formation)


HETERO_TYPES: tuple[RobotType, ...] = (
    # Large and slow: twice the base mass, a wider body, a slower drive, a larger battery.
    RobotType(name="large", diameter_m=0.16, mass_kg=0.5, max_speed_mps=0.12, max_turn_rate_radps=2.0,
              max_drive_force_n=3.0, max_drive_torque_nm=0.08, battery_capacity_j=26000.0),
    # Small and fast: a third of the base mass, a narrow body, a faster drive, a smaller battery.
    RobotType(name="small", diameter_m=0.09, mass_kg=0.15, max_speed_mps=0.26, max_turn_rate_radps=5.0,
              max_drive_force_n=1.2, max_drive_torque_nm=0.03, battery_capacity_j=8000.0),
    # The leader: the base body with a long-range, low-noise IR ring and a long radio range.
    RobotType(name="leader", ir_max_range_m=1.5, ir_noise_frac=0.015, comm_range_m=3.0),
)
"""The robot types of the heterogeneous presets (``hetero_10`` uses all three, ``hetero_dense_20``
``large`` and ``small``)."""


def _typed(node: NodeSpec, slot_types: tuple[str, ...]) -> NodeSpec:
    """``node`` with slot types ``slot_types`` and robots of those types in the same order (a
    slot of type ``"any"`` holds a ``"small"`` robot)."""
    kinds = tuple("small" if kind == ANY_SLOT_TYPE else kind for kind in slot_types)
    counts: list[list] = []
    for kind in kinds:  # runs of one type, in slot order
        if counts and counts[-1][0] == kind:
            counts[-1][1] += 1
        else:
            counts.append([kind, 1])
    return dataclasses.replace(node, robot_types=tuple((kind, count) for kind, count in counts), slot_types=slot_types)


def _hetero_10() -> SwarmConfig:
    base = _four_nodes_10()
    # Lattice corners of the large triangle: slot 0 of node 0, slot 1 of node 1, slot 2 of node 2.
    slot_types = (("large", "small", "small"), ("small", "large", "small"), ("small", "small", "large"), ("leader",))
    nodes = tuple(_typed(node, kinds) for node, kinds in zip(base.formation.nodes, slot_types))
    formation = dataclasses.replace(base.formation, nodes=nodes, assignment=Assignment.HUNGARIAN)
    robot = dataclasses.replace(base.robot, types=HETERO_TYPES)
    return dataclasses.replace(base, scenario="hetero_10", robot=robot, formation=formation)


def _hetero_dense_20() -> SwarmConfig:
    base = _dense_20()
    kinds = ("large", ANY_SLOT_TYPE, "large", ANY_SLOT_TYPE, ANY_SLOT_TYPE)
    nodes = tuple(_typed(node, kinds) for node in base.formation.nodes)
    formation = dataclasses.replace(base.formation, nodes=nodes, assignment=Assignment.HUNGARIAN)
    robot = dataclasses.replace(base.robot, types=HETERO_TYPES[:2])
    return dataclasses.replace(base, scenario="hetero_dense_20", robot=robot, formation=formation)


SCENARIOS: dict[str, Callable[[], SwarmConfig]] = {
    "one_node_4": _one_node_4,
    "four_nodes_10": _four_nodes_10,
    "square_10": _square_10,
    "dense_20": _dense_20,
    "moving_four_nodes_10": _moving_four_nodes_10,
    "hidden_beacons_10": _hidden_beacons_10,
    "hetero_10": _hetero_10,
    "hetero_dense_20": _hetero_dense_20,
}
"""Scenario presets by name."""

DEFAULT_SCENARIO = "four_nodes_10"


def unknown_scenario_message(name: str) -> str:
    """``unknown scenario 'NAME' (did you mean ...?); valid names: ...``: the one wording of every
    place that checks a scenario name."""
    return f"unknown scenario {name!r}{did_you_mean(name, SCENARIOS)}; valid names: {', '.join(sorted(SCENARIOS))}"


def scenario_config(name: str = DEFAULT_SCENARIO, n_robots: int | None = None) -> SwarmConfig:
    """The preset ``name``, scaled to ``n_robots`` if given."""
    if name not in SCENARIOS:
        raise ValueError(unknown_scenario_message(name))
    count = None if n_robots is None else robot_count(n_robots)
    config = SCENARIOS[name]()
    if count is None or count == config.n_robots:
        return config
    return scale(config, count)


def scale(config: SwarmConfig, n_robots: int) -> SwarmConfig:
    """Scale a configuration's formation to ``n_robots`` robots (see module docstring)."""
    n_robots = robot_count(n_robots)
    nodes = config.formation.nodes
    if n_robots <= config.n_robots:
        counts = _deal(n_robots, [n.n_robots for n in nodes])
        scaled = tuple(_resize(n, c) for n, c in zip(nodes, counts) if c > 0)
        formation = dataclasses.replace(config.formation, nodes=scaled)
        return dataclasses.replace(config, formation=formation)
    copies = math.ceil(n_robots / config.n_robots)
    cols = math.ceil(math.sqrt(copies * config.arena.width_m / config.arena.height_m))
    rows = math.ceil(copies / cols)
    width, height = config.arena.width_m, config.arena.height_m
    tiled: list[NodeSpec] = []
    for k in range(copies):
        dx, dy = (k % cols) * width, (k // cols) * height
        for node in nodes:
            tiled.append(
                dataclasses.replace(
                    node,
                    beacon_xy_m=(node.beacon_xy_m[0] + dx, node.beacon_xy_m[1] + dy),
                    waypoints_m=tuple((x + dx, y + dy) for x, y in node.waypoints_m),
                )
            )
    counts = _deal(n_robots, [n.n_robots for n in tiled])
    tiled_nodes = tuple(_resize(n, c) for n, c in zip(tiled, counts) if c > 0)
    arena = dataclasses.replace(config.arena, width_m=cols * width, height_m=rows * height, obstacles=())
    margin = 0.2
    # Robots spawn anywhere in the grown arena, so they take the nearest free slots (Hungarian):
    # with index assignment most would start beyond radio range of their own beacon.
    formation = dataclasses.replace(
        config.formation,
        nodes=tiled_nodes,
        spawn_region_m=(margin, margin, arena.width_m - margin, arena.height_m - margin),
        assignment=Assignment.HUNGARIAN,
    )
    return dataclasses.replace(config, arena=arena, formation=formation)


def _deal(total: int, capacities: list[int]) -> list[int]:
    """Spread ``total`` robots over nodes in proportion to their capacities (largest remainder)."""
    capacity = sum(capacities)
    exact = [total * c / capacity for c in capacities]
    counts = [int(math.floor(e)) for e in exact]
    by_remainder = sorted(range(len(exact)), key=lambda i: (counts[i] - exact[i], i))
    for i in by_remainder[: total - sum(counts)]:
        counts[i] += 1
    return counts


def _resize_types(robot_types: tuple[tuple[str, int], ...], n_robots: int) -> tuple[tuple[str, int], ...]:
    """The types of a node's first ``n_robots`` slots (slot order); more slots take the last type."""
    resized, left = [], n_robots
    for name, count in robot_types:
        if left:
            resized.append((name, min(count, left)))
            left -= resized[-1][1]
    if left and resized:
        resized[-1] = (resized[-1][0], resized[-1][1] + left)
    return tuple(resized)


def _resize(node: NodeSpec, n_robots: int) -> NodeSpec:
    if n_robots == node.n_robots:
        return node
    typed = {}
    if node.robot_types or node.slot_types:
        # the first slots keep their types; more slots hold robots of the last type, on slots of any type
        extra = (ANY_SLOT_TYPE,) * max(0, n_robots - node.n_robots)
        typed = {"robot_types": _resize_types(node.robot_types, n_robots),
                 "slot_types": node.slot_types[:n_robots] + extra if node.slot_types else ()}
    if node.shape is Shape.POINTS:
        if n_robots < node.n_robots:
            return dataclasses.replace(node, n_robots=n_robots, points_m=node.points_m[:n_robots], **typed)
        return dataclasses.replace(node, n_robots=n_robots, shape=Shape.RING, points_m=(), **typed)
    return dataclasses.replace(node, n_robots=n_robots, **typed)
