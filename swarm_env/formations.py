"""Ghost nodes, beacons and slots: formation specs turned into arrays.

A formation is a tuple of nodes (``NodeSpec``).  Each node has a ghost node - the beacon, a
reference point the robots sense - and one slot per robot, given as offsets from the ghost node
in the arena frame.  The formation's slots at time t are ``beacon(t)[node_of_slot] + offsets``;
beacons either stay put or move along waypoints at constant speed.

Robot-to-slot assignment is fixed at reset (``Assignment.INDEX`` or ``Assignment.HUNGARIAN`` on
the initial positions; above 4,096 robots the Hungarian method runs in spatial blocks, see
:mod:`swarm_env.assignment`); a robot belongs to the node of its slot.  Slots that ask for a
robot type (``NodeSpec.slot_types``) take only robots of that type: the Hungarian method then
runs within each type (:func:`swarm_env.assignment.typed_assignment`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from .assignment import DENSE_ASSIGNMENT_MAX_POINTS, blocked_assignment, typed_assignment
from .config import Assignment, NodeSpec
from .slots import shape_offsets


def slot_offsets(node: NodeSpec) -> np.ndarray:
    """(n_robots, 2) slot offsets of one node from its ghost node, m (the geometry is
    :func:`swarm_env.slots.shape_offsets`)."""
    return shape_offsets(node.shape.value, node.n_robots, node.spacing_m, node.rotation_rad, node.points_m)


@dataclass(frozen=True)
class BeaconPaths:
    """Piecewise-linear beacon trajectories of all nodes, padded to one array for speed."""

    vertices_m: np.ndarray
    """(n_nodes, V, 2) path vertices, start first; static nodes repeat their start."""
    cumulative_m: np.ndarray
    """(n_nodes, V) arc length at each vertex, m."""
    speed_mps: np.ndarray
    """(n_nodes,) beacon speed, m/s."""
    loop: np.ndarray
    """(n_nodes,) bool: restart the path after its end."""

    @functools.cached_property
    def moving(self) -> bool:
        """True if any beacon moves."""
        return bool(np.any(self.speed_mps > 0))

    def positions(self, time_s: float) -> np.ndarray:
        """(n_nodes, 2) beacon positions at ``time_s``."""
        if not self.moving:
            return self.vertices_m[:, 0]
        total = self.cumulative_m[:, -1]
        travelled = self.speed_mps * time_s
        safe_total = np.where(total > 0, total, 1.0)
        travelled = np.where(self.loop, np.mod(travelled, safe_total), np.minimum(travelled, total))
        segment = np.sum(self.cumulative_m[:, 1:] <= travelled[:, None], axis=1)
        segment = np.minimum(segment, self.vertices_m.shape[1] - 2)
        rows = np.arange(len(segment))
        seg_start = self.cumulative_m[rows, segment]
        seg_len = self.cumulative_m[rows, segment + 1] - seg_start
        frac = np.where(seg_len > 0, (travelled - seg_start) / np.where(seg_len > 0, seg_len, 1.0), 0.0)
        a = self.vertices_m[rows, segment]
        b = self.vertices_m[rows, segment + 1]
        return a + (b - a) * frac[:, None]


def beacon_paths(nodes: tuple[NodeSpec, ...]) -> BeaconPaths:
    """Build the padded path arrays of every node's beacon."""
    paths = []
    for node in nodes:
        points = [node.beacon_xy_m, *node.waypoints_m]
        if node.waypoints_m and node.loop_waypoints:
            points.append(node.beacon_xy_m)
        if len(points) == 1:
            points.append(node.beacon_xy_m)
        paths.append(np.asarray(points, dtype=np.float64))
    longest = max(len(p) for p in paths)
    vertices = np.stack([np.concatenate([p, np.repeat(p[-1:], longest - len(p), 0)]) for p in paths])
    lengths = np.linalg.norm(np.diff(vertices, axis=1), axis=2)
    cumulative = np.concatenate([np.zeros((len(paths), 1)), np.cumsum(lengths, axis=1)], axis=1)
    vertices.flags.writeable = False  # positions() hands out views of it for static beacons
    return BeaconPaths(
        vertices_m=vertices,
        cumulative_m=cumulative,
        speed_mps=np.array([n.beacon_speed_mps if n.waypoints_m else 0.0 for n in nodes]),
        loop=np.array([n.loop_waypoints for n in nodes]),
    )


@dataclass(frozen=True)
class Formation:
    """The formation of one episode, with robots already assigned to slots."""

    paths: BeaconPaths
    """Beacon trajectories."""
    node_of_robot: np.ndarray
    """(N,) node index of each robot (the node of its slot)."""
    offsets_m: np.ndarray
    """(N, 2) each robot's slot offset from its node's ghost node, m."""
    slot_type_of_robot: np.ndarray | None = None
    """(N,) the type index each robot's slot asks for (``assignment.ANY_TYPE``: any), or None
    when no slot asks for a type."""

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.paths.speed_mps.shape[0])

    def beacons(self, time_s: float) -> np.ndarray:
        """(n_nodes, 2) ghost node / beacon positions, m."""
        return self.paths.positions(time_s)

    def slots(self, beacons_m: np.ndarray) -> np.ndarray:
        """(N, 2) each robot's slot, given the beacon positions, m."""
        return beacons_m[self.node_of_robot] + self.offsets_m


def build_formation(
    nodes: tuple[NodeSpec, ...],
    assignment: Assignment,
    initial_positions_m: np.ndarray,
    robot_type: np.ndarray | None = None,
    slot_type: np.ndarray | None = None,
) -> Formation:
    """Lay out slots and assign the robots at their initial positions to them.

    ``slot_type`` (N,) is the type index each slot asks for (``assignment.ANY_TYPE``: any;
    None: no slot asks) and ``robot_type`` (N,) each robot's: the Hungarian method then puts
    every robot on a slot of its type or of any type (:func:`swarm_env.assignment.typed_assignment`).
    """
    offsets = np.concatenate([slot_offsets(node) for node in nodes])
    node_of_slot = np.repeat(np.arange(len(nodes)), [node.n_robots for node in nodes])
    paths = beacon_paths(nodes)
    if slot_type is not None:
        if robot_type is None:
            raise ValueError("build_formation: slot_type needs robot_type (each robot's type index)")
        if assignment is Assignment.HUNGARIAN:
            slots0 = paths.positions(0.0)[node_of_slot] + offsets
            slot_of_robot = typed_assignment(initial_positions_m, slots0, robot_type, slot_type)
        else:  # the config checked that robot k has the type slot k asks for
            slot_of_robot = np.arange(len(offsets))
        return Formation(paths=paths, node_of_robot=node_of_slot[slot_of_robot], offsets_m=offsets[slot_of_robot],
                         slot_type_of_robot=np.asarray(slot_type)[slot_of_robot])
    if assignment is Assignment.HUNGARIAN:
        slots0 = paths.positions(0.0)[node_of_slot] + offsets
        if len(offsets) > DENSE_ASSIGNMENT_MAX_POINTS:  # the N x N matrix would take minutes and GBs
            slot_of_robot = blocked_assignment(initial_positions_m, slots0)
        else:
            cost = np.linalg.norm(initial_positions_m[:, None, :] - slots0[None, :, :], axis=2)
            _, slot_of_robot = linear_sum_assignment(cost)
    else:
        slot_of_robot = np.arange(len(offsets))
    return Formation(
        paths=paths, node_of_robot=node_of_slot[slot_of_robot], offsets_m=offsets[slot_of_robot]
    )


def spawn_positions(
    n_robots: int,
    region_m: tuple[float, float, float, float],
    diameter_m: float,
    clearance_m: float,
    rng: np.random.Generator,
    keep_out_m: np.ndarray | None = None,
) -> np.ndarray:
    """(N, 2) random non-overlapping start positions: a jittered grid, sampled without replacement.

    Cells are one diameter plus clearance wide; each robot gets its own cell and a uniform
    jitter inside it, so bodies never overlap and no rejection loop is needed.  ``keep_out_m``
    is a (C, 3) array of circles (x, y, radius) that no robot may start inside (obstacles).
    """
    x_min, y_min, x_max, y_max = region_m
    pitch = diameter_m + clearance_m
    cols = max(int((x_max - x_min) // pitch), 0)
    rows = max(int((y_max - y_min) // pitch), 0)
    x0 = x_min + (x_max - x_min - cols * pitch) / 2.0
    y0 = y_min + (y_max - y_min - rows * pitch) / 2.0
    col, row = np.meshgrid(np.arange(cols), np.arange(rows), indexing="xy")
    centres = np.stack([x0 + (col.ravel() + 0.5) * pitch, y0 + (row.ravel() + 0.5) * pitch], axis=1)
    if keep_out_m is not None and len(keep_out_m):
        gap = np.linalg.norm(centres[:, None, :] - keep_out_m[None, :, :2], axis=2)
        centres = centres[np.all(gap > keep_out_m[None, :, 2] + pitch / 2, axis=1)]
    if len(centres) < n_robots:
        raise ValueError(
            f"FormationConfig.spawn_region_m = {region_m} holds only {len(centres)} robots "
            f"of diameter {diameter_m} m with clearance {clearance_m} m; {n_robots} are needed"
        )
    cells = rng.choice(len(centres), size=n_robots, replace=False)
    slack = (pitch - diameter_m) / 2.0
    jitter = rng.uniform(-slack, slack, size=(n_robots, 2))
    return centres[cells] + jitter
