"""Formation metrics: what "good formation control" means, in numbers (SI units).

Pure numpy / scipy, no physics engine.  The environment calls the per-step functions every
control step; the evaluation CLI calls the trajectory functions on whole episodes.  The
definitions below follow the design notes (section 3) exactly; thresholds come from
:class:`swarm_env.config.MetricsConfig`.

Notation: ``p_i(t)`` is the centre of robot ``i`` and ``s_i(t)`` the ghost slot it is assigned to
(both in the arena frame, metres), ``N`` robots, ``T`` samples, sample ``k`` taken at time
``t_k = k * dt_s`` (sample 0 is the first one recorded, normally the state after reset).

=============================  =================================================================
metric                         definition
=============================  =================================================================
slot distance ``e_i``          ``||p_i - s_i||``, m
deviation (fixed assignment)   ``D = (1/N) sum_i ||p_i - s_i||``, m: the paper's "deviation from
                               the ideal positions"; robot ``i`` is judged against its own slot
deviation (optimal)            ``D* = (1/N) min_pi sum_i ||p_i - s_pi(i)||`` over permutations
                               ``pi`` (Hungarian method on the ``N x N`` distance matrix; it
                               minimises the sum of distances, not of squares).  ``D* <= D``;
                               ``D - D*`` is the part of the error due to robots in wrong slots.
                               Above 4,096 robots the Hungarian method runs in spatial blocks
                               (:mod:`swarm_env.assignment`): optimal within each block, so an
                               upper bound on ``D*`` there, at O(N) memory
shape error                    centre both point sets, rotate the robots' set onto the slots'
                               by the Kabsch rotation with ``det(R) = +1`` (no reflection, no
                               scaling), keep robot ``i`` matched to slot ``i``, then
                               ``sqrt((1/N) sum_i ||R (p_i - p_bar) - (s_i - s_bar)||^2)``, m.
                               Invariant to translation and rotation of the whole formation; a
                               mirror image or a scaled copy is *not* a match
convergence time               the first sample time ``t_k`` such that ``D(t_j) < tol`` for every
                               ``j >= k`` up to and including the last sample; if the last
                               sample is not below ``tol`` the episode is *censored*: time
                               ``nan``, converged ``False``.  Default ``tol`` 0.05 m
near-miss event                a pair's centre distance drops below ``near_miss_m`` (0.15 m);
                               counted once per entry, and the pair can count again only after
                               its distance has exceeded ``near_miss_rearm_m`` (0.17 m)
                               (hysteresis, so jitter around the threshold is not recounted).
                               An event counts once for the team and once for each of its two
                               robots
collision                      centre distance below one robot diameter (counted by the env,
                               together with physical contacts from the engine)
minimum separation             ``min_{i<j} ||p_i - p_j||``, m (``inf`` for fewer than 2 robots)
distance travelled             ``L_i = sum_k ||p_i(t_{k+1}) - p_i(t_k)||`` per robot; team total
                               ``sum_i L_i``, m.  Sampled at the control period, so motion
                               between samples is taken as straight
node centroid                  ``c_n = mean of p_i over the robots of node n``, m
inter-node distance            ``||c_a - c_b||`` for node pairs ``a < b`` (``np.triu_indices``
                               order), m
inter-node stability           population standard deviation over time (``ddof=0``) of each
                               inter-node distance, averaged over node pairs, m; 0 for one node.
                               Computed over the samples given: pass ``positions_t[k:]`` to leave
                               out the transient before sample ``k``
by type (several types only)   ``collisions_type_A_B``: robot-robot contacts begun between a
                               robot of type A and one of type B; ``energy_j_type_A``: the
                               energy of the robots of type A, J (:func:`typed_episode_metrics`;
                               they sum to ``collisions`` and ``energy_j``);
                               ``success_rate_type_A``: whether the robots of type A settled,
                               the convergence rule above applied to the deviation of type A
                               (:func:`group_deviation`: ``D`` over A's robots only), so the
                               group of every robot gives ``success_rate``.  With typed slots
                               the optimal deviation ``D*`` minimises over the permutations that
                               keep every robot on a slot of its type
=============================  =================================================================

Episode summary (:class:`EpisodeLedger`, streaming; fed by the engine): the end-of-episode deviation, optimal deviation and
shape error are means over the samples of the last ``final_window_s`` seconds (default 1 s, i.e.
``round(final_window_s / dt_s)`` samples, at least one): a single last sample is dominated by
sensor noise and by whichever node happens to be moving, while a 1 s window is short enough to
still describe the final formation.

Registry (:data:`EPISODE_METRICS`, :class:`EpisodeMetric`): every metric of the summary with its
output name, unit, table label, which way is better, its name in the experiments' per-episode
numbers and the summary attribute it is read from.  The ``swarm-eval`` JSON, tables and CSV,
checkpoint selection (:data:`SCORED_METRICS`), the TensorBoard scalars and the experiments take
their names from it.  Each metric has two spellings, both fields of its one registry entry, so
they map 1:1 and are defined once (code never spells one from the other by hand):

- :attr:`EpisodeMetric.name` (``near_miss_events``, ``distance_travelled_m``, ``success_rate``,
  ``convergence_time_s``): the env's per-step infos (as ``team_<name>``, e.g.
  ``team_near_miss_events``; :mod:`swarm_env.infos`), the training adapters' end-of-episode
  ``infos[slot]["team"]``, the ``swarm-eval`` JSON and tables, ``evaluations.yml`` rows and
  budget, the TensorBoard ``team/`` and ``eval/`` scalars;
- :attr:`EpisodeMetric.key` (``near_misses``, ``distance_m``, ``success``, ``time_s``; the other
  metrics' key is their name): the experiments' per-episode numbers and what is built on them:
  the job cache, ``experiments/grids/study.yml`` (``test.metrics``, goals), ``study.json``,
  ``frontier.json``, ``mechanisms.json`` and the v2 grids' endpoints.  The study reads
  ``evaluations.yml`` rows by ``name`` and writes ``study.json`` by ``key`` of the same entry;
- :attr:`EpisodeMetric.attribute` (``converged`` for ``success_rate``, else the name): the
  :class:`EpisodeSummary` field, and the ``swarm-eval`` CSV columns.  :func:`restricted_convergence_times` is the one definition of the
convergence time restricted to the horizon (a censored episode counts as the horizon).

Across episodes (means with 95 % confidence intervals over seeds, censored convergence times,
paired differences) is the experiments' business: :mod:`experiments.stats`.
"""

from __future__ import annotations

import collections
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from .assignment import DENSE_ASSIGNMENT_MAX_POINTS, blocked_assignment, typed_assignment

__all__ = [
    "EPISODE_METRICS",
    "SCORED_METRICS",
    "TEAM_METRICS",
    "episode_metrics",
    "episode_team",
    "group_deviation",
    "settled_at_end",
    "unsettled_through",
    "type_pairs",
    "typed_episode_metrics",
    "EpisodeMetric",
    "restricted_convergence_times",
    "formation_tracking_error_series",
    "rms_after",
    "EpisodeSummary",
    "NearMissTracker",
    "convergence_time",
    "deviation_fixed",
    "deviation_optimal",
    "deviation_optimal_series",
    "deviation_series",
    "inter_node_distance_series",
    "inter_node_distances",
    "inter_node_stability",
    "min_separation",
    "node_centroids",
    "pair_events",
    "path_length",
    "shape_error",
    "shape_error_series",
    "slot_distances",
    "EpisodeLedger",
]

# ----------------------------------------------------------------------------------------------
# Input checks (cheap: they run every env step, and a silent broadcast would corrupt a metric)
# ----------------------------------------------------------------------------------------------


def _points(values: np.ndarray, name: str) -> np.ndarray:
    """``values`` as a float array of shape (N, 2), N >= 1."""
    points = np.asarray(values, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2 or points.shape[0] == 0:
        raise ValueError(f"{name} must have shape (N, 2) with N >= 1, got {points.shape}")
    return points


def _matched_points(positions_m: np.ndarray, slots_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    positions = _points(positions_m, "positions_m")
    slots = _points(slots_m, "slots_m")
    if positions.shape != slots.shape:
        raise ValueError(
            f"positions_m {positions.shape} and slots_m {slots.shape} must have the same shape"
        )
    return positions, slots


def _trajectory(values: np.ndarray, name: str) -> np.ndarray:
    """``values`` as a float array of shape (T, N, 2), T >= 1, N >= 1."""
    traj = np.asarray(values, dtype=float)
    if traj.ndim != 3 or traj.shape[2] != 2 or traj.shape[0] == 0 or traj.shape[1] == 0:
        raise ValueError(f"{name} must have shape (T, N, 2) with T, N >= 1, got {traj.shape}")
    return traj


def _matched_trajectories(
    positions_t: np.ndarray, slots_t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (T, N, 2) and slots broadcast to the same shape.

    ``slots_t`` may also be (N, 2): static slots, the same at every sample.
    """
    positions = _trajectory(positions_t, "positions_t")
    slots = np.asarray(slots_t, dtype=float)
    if slots.ndim == 2:
        slots = slots[np.newaxis]
    if slots.ndim != 3 or slots.shape[1:] != positions.shape[1:] or slots.shape[0] not in (
        1,
        positions.shape[0],
    ):
        raise ValueError(
            f"slots_t {np.shape(slots_t)} must have shape (T, N, 2) or (N, 2) matching "
            f"positions_t {positions.shape}"
        )
    return positions, np.broadcast_to(slots, positions.shape)


def _pair_array(pairs: np.ndarray, pair_dist_m: np.ndarray, n_robots: int):
    """Pairs as an int64 (P, 2) array and distances as a float (P,) array, checked."""
    pair_idx = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    dist = np.asarray(pair_dist_m, dtype=float).reshape(-1)
    if dist.shape[0] != pair_idx.shape[0]:
        raise ValueError(
            f"pairs has {pair_idx.shape[0]} rows but pair_dist_m has {dist.shape[0]} values"
        )
    if pair_idx.size and (
        pair_idx.min() < 0 or pair_idx.max() >= n_robots or np.any(pair_idx[:, 0] == pair_idx[:, 1])
    ):
        raise ValueError(f"pairs must hold two different robot indices in [0, {n_robots})")
    return pair_idx, dist


def _node_membership(node_of_robot: np.ndarray, n_robots: int, n_nodes: int) -> np.ndarray:
    """Node index per robot as int64 (N,), every node with at least one robot."""
    nodes = np.asarray(node_of_robot)
    if nodes.shape != (n_robots,) or not np.issubdtype(nodes.dtype, np.integer):
        raise ValueError(
            f"node_of_robot must be an integer array of shape ({n_robots},), got "
            f"{nodes.dtype} {nodes.shape}"
        )
    if n_nodes < 1 or nodes.min() < 0 or nodes.max() >= n_nodes:
        raise ValueError(f"node_of_robot must hold node indices in [0, n_nodes={n_nodes})")
    counts = np.bincount(nodes, minlength=n_nodes)
    if np.any(counts == 0):
        # an empty node has no centroid; the config forbids it, so this is a caller bug
        raise ValueError(f"nodes {np.flatnonzero(counts == 0).tolist()} have no robots")
    return nodes.astype(np.int64, copy=False)


# ----------------------------------------------------------------------------------------------
# Per step (cheap; called every env step)
# ----------------------------------------------------------------------------------------------


def slot_distances(positions_m: np.ndarray, slots_m: np.ndarray) -> np.ndarray:
    """Distance of each robot to its own slot, ``||p_i - s_i||``, m, shape (N,)."""
    positions, slots = _matched_points(positions_m, slots_m)
    gap = positions - slots
    # np.linalg.norm's arithmetic (x x + y y), by columns: its sum over axis 1 loops per row
    return np.sqrt(gap[:, 0] * gap[:, 0] + gap[:, 1] * gap[:, 1])


def deviation_fixed(positions_m: np.ndarray, slots_m: np.ndarray) -> float:
    """Mean distance of the robots to their own slots, m (the paper's deviation)."""
    return float(slot_distances(positions_m, slots_m).mean())


def group_deviation(slot_distance_m: np.ndarray, group_members: Sequence[np.ndarray]) -> np.ndarray:
    """(M, G) deviation of each robot group, m: ``D`` restricted to the group, the mean over the
    group's robots of their slot distances (the same reduction as the team's ``D``, so a group of
    every robot in index order gives the team's deviation of C-ordered rows bit for bit).

    ``slot_distance_m``: (M, N) slot distances ``e_i`` of M copies, m; ``group_members``: G index
    arrays into the N robots (each group's robots, in index order).  An empty group gets nan
    (never settled)."""
    distances = np.asarray(slot_distance_m)
    out = np.empty((distances.shape[0], len(group_members)))
    for column, members in enumerate(group_members):  # a loop over the few groups (robot types)
        with np.errstate(invalid="ignore"):  # an empty group: 0 / 0 = nan, said above
            # C order as the team's (M, N) rows: fancy indexing gives F order, whose sums round otherwise
            out[:, column] = np.add.reduce(np.ascontiguousarray(distances[:, members]), axis=1) / len(members)
    return out


def unsettled_through(last_unsettled: np.ndarray | int, deviation: np.ndarray, tol_m: float,
                      sample: np.ndarray | int) -> np.ndarray:
    """The streaming form of :func:`convergence_time`: the index of the last sample not below
    ``tol_m`` after sample ``sample`` of deviation ``deviation`` (m), given the index before it
    (-1: none yet).  A sample at or above the tolerance (or nan) unsettles the episode up to it.
    Any shape that broadcasts (the team's (M,), the groups' (M, G) with ``sample`` (M, 1))."""
    return np.where(deviation < tol_m, last_unsettled, sample)


def settled_at_end(last_unsettled: np.ndarray | int, samples: np.ndarray | int) -> np.ndarray:
    """Whether an episode of ``samples`` samples settled (:func:`convergence_time`'s converged
    flag): its last sample is below the tolerance, given :func:`unsettled_through`'s index."""
    return np.asarray(last_unsettled) != np.asarray(samples) - 1


def deviation_optimal(
    positions_m: np.ndarray, slots_m: np.ndarray, robot_type: np.ndarray | None = None, slot_type: np.ndarray | None = None
) -> float:
    """Mean robot-slot distance under the assignment that minimises the total distance, m.

    With ``slot_type`` (N,), the type index slot ``i`` (row ``i`` of ``slots_m``) asks for
    (``assignment.ANY_TYPE``: any), and ``robot_type`` (N,) each robot's, only assignments that
    put every robot on a slot of its type count (:func:`swarm_env.assignment.typed_assignment`).
    """
    positions, slots = _matched_points(positions_m, slots_m)
    return _optimal_mean_distance(positions, slots, robot_type, slot_type)


def _optimal_mean_distance(
    positions: np.ndarray, slots: np.ndarray, robot_type: np.ndarray | None = None, slot_type: np.ndarray | None = None
) -> float:
    if slot_type is not None:
        if robot_type is None:
            raise ValueError("deviation_optimal: slot_type needs robot_type (each robot's type index)")
        gap = positions - slots[typed_assignment(positions, slots, robot_type, slot_type)]
        return float(np.sqrt(gap[:, 0] * gap[:, 0] + gap[:, 1] * gap[:, 1]).mean())
    if positions.shape[0] > DENSE_ASSIGNMENT_MAX_POINTS:  # no N x N matrix (see the module docstring)
        return float(np.linalg.norm(positions - slots[blocked_assignment(positions, slots)], axis=1).mean())
    cost = cdist(positions, slots)
    rows, cols = linear_sum_assignment(cost)
    return float(cost[rows, cols].mean())


def shape_error(positions_m: np.ndarray, slots_m: np.ndarray) -> float:
    """RMS residual after removing translation and a proper rotation (Kabsch, det R = +1), m."""
    positions, slots = _matched_points(positions_m, slots_m)
    return float(_kabsch_rms(positions[np.newaxis], slots[np.newaxis])[0])


def _kabsch_rms(positions_t: np.ndarray, slots_t: np.ndarray) -> np.ndarray:
    """Kabsch RMS residual for every sample of (T, N, 2) arrays, shape (T,)."""
    p = positions_t - positions_t.mean(axis=1, keepdims=True)
    s = slots_t - slots_t.mean(axis=1, keepdims=True)
    # R maximising tr(R H) with H = sum_i p_i s_i^T = U S V^T is R = V diag(1, d) U^T, where
    # d = det(V U^T) = +-1 flips the weaker axis whenever the best orthogonal map is a mirror
    cross_cov = np.swapaxes(p, 1, 2) @ s
    u, _, vt = np.linalg.svd(cross_cov)
    d = np.where(np.linalg.det(u) * np.linalg.det(vt) < 0.0, -1.0, 1.0)
    u_d = u.copy()
    u_d[:, :, 1] *= d[:, np.newaxis]
    # rows are points, so p R^T = p U diag(1, d) V^T
    rotated = p @ u_d @ vt
    # residuals computed explicitly (not from singular values) so an exact match gives ~1e-16
    return np.sqrt(np.mean(np.sum((rotated - s) ** 2, axis=2), axis=1))


def pair_events(
    pairs: np.ndarray, pair_dist_m: np.ndarray, n_robots: int, threshold_m: float
) -> np.ndarray:
    """Per robot, how many of the given pairs closer than ``threshold_m`` it belongs to, (N,).

    ``pairs`` is (P, 2) robot indices (e.g. from ``cKDTree.query_pairs(r, output_type="ndarray")``
    with ``r >= threshold_m``), ``pair_dist_m`` the (P,) centre distances.  A pair counts for
    both of its robots, so the number of close pairs is ``result.sum() // 2``.
    """
    pair_idx, dist = _pair_array(pairs, pair_dist_m, n_robots)
    close = pair_idx[dist < threshold_m]
    return np.bincount(close.ravel(), minlength=n_robots)


def _sorted_contains(sorted_values: np.ndarray, queries: np.ndarray) -> np.ndarray:
    """Boolean mask: which ``queries`` occur in the sorted array ``sorted_values``."""
    if sorted_values.size == 0:
        return np.zeros(queries.shape, dtype=bool)
    idx = np.searchsorted(sorted_values, queries)
    idx[idx == sorted_values.size] = 0  # past the end: cannot match, any valid index will do
    return sorted_values[idx] == queries


class NearMissTracker:
    """Counts near-miss events with hysteresis, per robot and for the team.

    A pair is *armed* until its centre distance drops below ``near_miss_m``: that is one event,
    and the pair is *disarmed*.  It re-arms once its distance exceeds ``rearm_m``; while it
    hovers in between it is not counted again.

    Every :meth:`update` must list **all** pairs with distance ``<= rearm_m`` this step (e.g.
    ``cKDTree.query_pairs(rearm_m, output_type="ndarray")``, which is inclusive): a pair absent
    from the list is taken to be farther than ``rearm_m`` and hence re-armed.  Listing farther
    pairs as well is harmless.
    """

    def __init__(self, n_robots: int, near_miss_m: float, rearm_m: float) -> None:
        if n_robots < 1:
            raise ValueError(f"n_robots = {n_robots} must be >= 1")
        if not 0.0 < near_miss_m <= rearm_m:
            raise ValueError(
                f"need 0 < near_miss_m <= rearm_m, got near_miss_m={near_miss_m}, rearm_m={rearm_m}"
            )
        self.n_robots = int(n_robots)
        self.near_miss_m = float(near_miss_m)
        self.rearm_m = float(rearm_m)
        self.reset()

    def reset(self) -> None:
        """Re-arm every pair and zero the team total (call at episode start)."""
        # disarmed pairs as sorted unique codes i * N + j (i < j): membership by binary search
        self._disarmed = np.empty(0, dtype=np.int64)
        self._total_events = 0

    def rearm(self, robots: np.ndarray) -> None:
        """Re-arm every pair with a robot in the (N,) bool mask ``robots`` (a partial reset).

        With every robot listed this is :meth:`reset`; otherwise :attr:`total_events` is kept.
        """
        if np.all(robots):
            self.reset()
            return
        codes = self._disarmed
        self._disarmed = codes[~(robots[codes // self.n_robots] | robots[codes % self.n_robots])]

    @property
    def total_events(self) -> int:
        """Team near-miss events since the last :meth:`reset` (each pair event once)."""
        return self._total_events

    @property
    def n_disarmed(self) -> int:
        """Number of pairs currently disarmed (inside the hysteresis band or closer)."""
        return int(self._disarmed.size)

    def update(self, pairs: np.ndarray, pair_dist_m: np.ndarray, *, canonical: bool = False) -> np.ndarray:
        """Advance one step; return the (N,) int events per robot that happened in it.

        A pair event counts for both of its robots, so the team count of the step is
        ``result.sum() // 2`` (also accumulated in :attr:`total_events`).  ``canonical`` promises
        that ``pairs`` is an int array of unique rows ``i < j`` sorted by ``(i, j)``, as
        :func:`swarm_env.proximity.query` lists them: the checks and the sort are then skipped.
        """
        if len(pairs) == 0 and self._disarmed.size == 0:  # the common case: nobody close
            return np.zeros(self.n_robots, dtype=np.int64)
        if canonical:
            codes = pairs[:, 0] * self.n_robots + pairs[:, 1]
            dist = pair_dist_m
        else:
            pair_idx, dist = _pair_array(pairs, pair_dist_m, self.n_robots)
            lo = np.minimum(pair_idx[:, 0], pair_idx[:, 1])
            hi = np.maximum(pair_idx[:, 0], pair_idx[:, 1])
            # np.unique sorts the codes (needed for the next step's searchsorted) and drops a
            # pair listed twice, which would otherwise count two events
            codes, first = np.unique(lo * self.n_robots + hi, return_index=True)
            dist = dist[first]
        was_disarmed = _sorted_contains(self._disarmed, codes)
        new_event = (dist < self.near_miss_m) & ~was_disarmed
        # a pair stays disarmed until its distance exceeds rearm_m (nan: not known to be
        # close, so re-armed like an unlisted pair)
        stays_disarmed = was_disarmed & (dist <= self.rearm_m)
        self._disarmed = codes[new_event | stays_disarmed]
        if not new_event.any():  # the usual step: pairs close, none newly (bincount would give these zeros)
            return np.zeros(self.n_robots, dtype=np.int64)
        event_codes = codes[new_event]
        self._total_events += int(event_codes.size)
        robots = np.concatenate((event_codes // self.n_robots, event_codes % self.n_robots))
        return np.bincount(robots, minlength=self.n_robots)


def min_separation(positions_m: np.ndarray) -> float:
    """Smallest centre distance over all pairs of robots, m (``inf`` for fewer than 2)."""
    positions = np.asarray(positions_m, dtype=float)
    if positions.ndim == 2 and positions.shape[0] < 2 and positions.shape[1] == 2:
        return math.inf
    positions = _points(positions, "positions_m")
    # k=2: the nearest point to each robot is itself, the second nearest its closest neighbour
    dist, _ = cKDTree(positions).query(positions, k=2)
    return float(dist[:, 1].min())


def node_centroids(positions_m: np.ndarray, node_of_robot: np.ndarray, n_nodes: int) -> np.ndarray:
    """Centroid of each node's robots, m, shape (n_nodes, 2)."""
    positions = _points(positions_m, "positions_m")
    nodes = _node_membership(node_of_robot, positions.shape[0], n_nodes)
    counts = np.bincount(nodes, minlength=n_nodes)
    sum_x = np.bincount(nodes, weights=positions[:, 0], minlength=n_nodes)
    sum_y = np.bincount(nodes, weights=positions[:, 1], minlength=n_nodes)
    return np.stack((sum_x, sum_y), axis=1) / counts[:, np.newaxis]


def inter_node_distances(
    positions_m: np.ndarray, node_of_robot: np.ndarray, n_nodes: int
) -> np.ndarray:
    """Distances between node centroids, pairs ``a < b`` in ``np.triu_indices`` order, m."""
    centroids = node_centroids(positions_m, node_of_robot, n_nodes)
    a, b = np.triu_indices(n_nodes, k=1)
    return np.linalg.norm(centroids[a] - centroids[b], axis=1)


# ----------------------------------------------------------------------------------------------
# Over trajectories (evaluation; leading time axis T)
# ----------------------------------------------------------------------------------------------


def deviation_series(positions_t: np.ndarray, slots_t: np.ndarray) -> np.ndarray:
    """Fixed-assignment deviation at every sample, m, shape (T,).

    ``slots_t`` is (T, N, 2), or (N, 2) for slots that do not move.
    """
    positions, slots = _matched_trajectories(positions_t, slots_t)
    return np.linalg.norm(positions - slots, axis=2).mean(axis=1)


def deviation_optimal_series(
    positions_t: np.ndarray, slots_t: np.ndarray, robot_type: np.ndarray | None = None, slot_type: np.ndarray | None = None
) -> np.ndarray:
    """Optimal-assignment (Hungarian) deviation at every sample, m, shape (T,) (typed slots:
    :func:`deviation_optimal`)."""
    positions, slots = _matched_trajectories(positions_t, slots_t)
    # linear_sum_assignment has no batched form: one call per sample (not per robot)
    return np.array([_optimal_mean_distance(p, s, robot_type, slot_type) for p, s in zip(positions, slots)])


def shape_error_series(positions_t: np.ndarray, slots_t: np.ndarray) -> np.ndarray:
    """Kabsch shape error at every sample, m, shape (T,)."""
    positions, slots = _matched_trajectories(positions_t, slots_t)
    return _kabsch_rms(positions, slots)


def convergence_time(deviation_t: np.ndarray, dt_s: float, tol_m: float) -> tuple[float, bool]:
    """First time after which the deviation stays below ``tol_m`` to the end, s.

    Returns ``(k * dt_s, True)`` for the smallest ``k`` with ``deviation_t[k:] < tol_m``
    everywhere (the last sample included), or ``(nan, False)`` when the last sample is not
    below ``tol_m`` (censored: it never settled within the episode).  A nan deviation counts
    as not settled.
    """
    deviation = np.asarray(deviation_t, dtype=float).reshape(-1)
    if deviation.size == 0:
        raise ValueError("deviation_t is empty")
    if not dt_s > 0 or not tol_m > 0:
        raise ValueError(f"dt_s = {dt_s} and tol_m = {tol_m} must be > 0")
    outside = ~(deviation < tol_m)
    if outside[-1]:
        return math.nan, False
    unsettled = np.flatnonzero(outside)
    k = int(unsettled[-1]) + 1 if unsettled.size else 0
    return k * float(dt_s), True


def path_length(positions_t: np.ndarray) -> np.ndarray:
    """Length of each robot's sampled path, m, shape (N,); the team total is its sum."""
    positions = _trajectory(positions_t, "positions_t")
    steps = np.linalg.norm(np.diff(positions, axis=0), axis=2)
    return steps.sum(axis=0)


def inter_node_distance_series(
    positions_t: np.ndarray, node_of_robot: np.ndarray, n_nodes: int
) -> np.ndarray:
    """Inter-node centroid distances at every sample, m, shape (T, n_nodes*(n_nodes-1)/2)."""
    positions = _trajectory(positions_t, "positions_t")
    nodes = _node_membership(node_of_robot, positions.shape[1], n_nodes)
    # averaging matrix (n_nodes, N): one matmul gives every centroid at every sample
    membership = (nodes[np.newaxis, :] == np.arange(n_nodes)[:, np.newaxis]).astype(float)
    membership /= membership.sum(axis=1, keepdims=True)
    centroids = membership @ positions  # (T, n_nodes, 2)
    a, b = np.triu_indices(n_nodes, k=1)
    return np.linalg.norm(centroids[:, a] - centroids[:, b], axis=2)


def inter_node_stability(positions_t: np.ndarray, node_of_robot: np.ndarray, n_nodes: int) -> float:
    """Std over time (ddof=0) of each inter-node centroid distance, mean over node pairs, m.

    0.0 for a single node.  Uses every sample given; slice ``positions_t`` to skip a transient.
    """
    distances = inter_node_distance_series(positions_t, node_of_robot, n_nodes)
    if distances.shape[1] == 0:
        return 0.0
    return float(distances.std(axis=0).mean())


@dataclass(frozen=True)
class EpisodeSummary:
    """Team metrics of one episode (see the module docstring for the definitions)."""

    deviation_m: float
    """Fixed-assignment deviation, mean over the final window, m."""
    deviation_opt_m: float
    """Optimal-assignment (Hungarian) deviation, mean over the final window, m."""
    shape_error_m: float
    """Kabsch shape error, mean over the final window, m."""
    convergence_time_s: float
    """Time after which the deviation stays below the tolerance, s (nan if censored)."""
    converged: bool
    """Whether the deviation settled below the tolerance before the episode ended."""
    distance_travelled_m: float
    """Sum over robots of the sampled path length, m."""
    near_miss_events: int
    """Team near-miss events (each pair event once)."""
    collisions: int
    """Team collisions, as counted by the environment."""
    min_separation_m: float
    """Smallest centre distance between two robots during the episode, m."""
    inter_node_stability_m: float
    """Mean over node pairs of the std over time of the centroid distance, m."""
    energy_j: float = 0.0
    """Energy the team used over the episode, J."""
    packet_delivery_ratio: float = 1.0
    """Packets heard over packets sent on the robots' listed links, whole episode (1 on the ideal channel)."""
    age_of_information_s: float = 0.0
    """Mean over steps of the team's mean packet age in the neighbour tables, s (0 on the ideal channel)."""
    by_type: tuple[tuple[str, float], ...] = ()
    """The metrics by robot type (:func:`typed_episode_metrics`) as (name, value) pairs; () with one type."""

    def typed(self) -> dict[str, float]:
        """:attr:`by_type` as a dict by metric name."""
        return dict(self.by_type)


@dataclass(frozen=True)
class EpisodeMetric:
    """One episode metric of the registry :data:`EPISODE_METRICS`: how outputs name and read it."""

    name: str
    """Its key in the ``swarm-eval`` JSON and tables, ``evaluations.yml`` rows and TensorBoard scalars."""
    attribute: str
    """The :class:`EpisodeSummary` attribute holding its per-episode value."""
    unit: str
    """Unit of the value: ``m``, ``s``, ``J``, ``events``, ``fraction``."""
    label: str
    """Row label in the ``swarm-eval`` tables (the means and the paired differences)."""
    better: str
    """Which way is better: ``lower`` or ``higher``."""
    key: str
    """Its name in the experiments' per-episode numbers (``experiments.jobs``, mechanisms, study,
    frontier), where the convergence time (``time_s``) is restricted to the horizon
    (:func:`restricted_convergence_times`) and the converged flag (``success``) is 0 / 1."""
    description: str
    """One line for the ``metrics`` block of the experiments' JSON (frontier, study)."""
    brief: str | None = None
    """A shorter line where an output uses one (the mechanisms JSON); None: :attr:`description`."""
    digits: int = 3
    """Decimals of its means in the experiments' markdown tables (frontier, mechanisms)."""
    by_type: bool = False
    """A metric by robot type (:func:`typed_episode_metrics`): read from :attr:`EpisodeSummary.by_type`."""

    def value(self, summary: EpisodeSummary) -> float | int | bool:
        """The metric's value in one episode summary (as the summary holds it)."""
        if self.by_type:
            return summary.typed()[self.name]
        return getattr(summary, self.attribute)

    @property
    def short_description(self) -> str:
        """:attr:`brief` where there is one, else :attr:`description`."""
        return self.description if self.brief is None else self.brief


def _metric(name: str, unit: str, label: str, description: str, *, better: str = "lower",
            attribute: str | None = None, key: str | None = None, brief: str | None = None,
            digits: int = 3) -> EpisodeMetric:
    return EpisodeMetric(name, attribute or name, unit, label, better, key or name, description, brief, digits)


EPISODE_METRICS: dict[str, EpisodeMetric] = {metric.name: metric for metric in (
    _metric("deviation_m", "m", "deviation, own slot (m)",
            "final deviation (fixed assignment, mean over the last second), m", brief="final deviation, m"),
    _metric("deviation_opt_m", "m", "deviation, optimal assignment (m)",
            "final deviation under the optimal assignment (mean over the last second), m"),
    _metric("shape_error_m", "m", "shape error, Kabsch (m)", "final Kabsch shape error (mean over the last second), m"),
    _metric("convergence_time_s", "s", "conv. time, restricted (s; paired bootstrap)",
            "convergence time restricted to the horizon, s", key="time_s", digits=1),
    _metric("success_rate", "fraction", "converged fraction", "fraction of episodes that settled", better="higher",
            attribute="converged", key="success", digits=2),
    _metric("distance_travelled_m", "m", "distance travelled, team (m)", "team distance travelled, m",
            key="distance_m", digits=2),
    _metric("near_miss_events", "events", "near-miss events", "team near-miss events", key="near_misses", digits=1),
    _metric("collisions", "events", "collisions (contacts)", "team robot-robot contacts", digits=2),
    _metric("min_separation_m", "m", "min separation (m)", "smallest centre distance between two robots, m",
            better="higher"),
    _metric("inter_node_stability_m", "m", "inter-node stability (m)",
            "mean over node pairs of the std over time of the centroid distance, m"),
    _metric("energy_j", "J", "energy, team (J)", "team energy, J", digits=1),
    _metric("packet_delivery_ratio", "fraction", "packet delivery ratio",
            "packets heard over packets sent on the listed links", better="higher"),
    _metric("age_of_information_s", "s", "age of information (s)", "mean packet age in the neighbour tables, s"),
)}
"""Every episode metric, by :attr:`EpisodeMetric.name`, in the order of the :class:`EpisodeSummary`
fields: the one list that the ``swarm-eval`` JSON and tables, checkpoint selection, the TensorBoard
scalars and the experiments (study, frontier, mechanisms) take their names and labels from."""

def type_pairs(type_names: Sequence[str]) -> list[tuple[int, int]]:
    """The unordered pairs (a, b), a <= b, of indices into ``type_names``, in the order of the
    contacts-by-type-pair metrics."""
    count = len(type_names)
    return [(a, b) for a in range(count) for b in range(a, count)]


def typed_episode_metrics(type_names: Sequence[str]) -> dict[str, EpisodeMetric]:
    """The episode metrics by robot type of a swarm of the types ``type_names`` (the observed
    types, :attr:`swarm_env.ObsLayout.robot_types`): ``collisions_type_A_B``, the robot-robot
    contacts begun between a robot of type A and one of type B (A before B in ``type_names``;
    their sum is ``collisions``), ``energy_j_type_A``, the energy the robots of type A used,
    J (their sum is ``energy_j``), and ``success_rate_type_A`` (key ``success_type_A``), whether
    the robots of type A settled: ``success_rate``'s rule on their own deviation
    (:func:`group_deviation`).  Empty for one type, so a homogeneous swarm's metrics are
    :data:`EPISODE_METRICS` alone."""
    if len(type_names) < 2:
        return {}
    metrics = []
    for a, b in type_pairs(type_names):
        name = f"collisions_type_{type_names[a]}_{type_names[b]}"
        metrics.append(EpisodeMetric(
            name, "by_type", "events", f"collisions {type_names[a]}-{type_names[b]} (contacts)", "lower", name,
            f"robot-robot contacts between types {type_names[a]} and {type_names[b]}", digits=2, by_type=True))
    for kind in type_names:
        name = f"energy_j_type_{kind}"
        metrics.append(EpisodeMetric(name, "by_type", "J", f"energy, type {kind} (J)", "lower", name,
                                     f"energy of the robots of type {kind}, J", digits=1, by_type=True))
    team_success = EPISODE_METRICS["success_rate"]
    for kind in type_names:
        metrics.append(EpisodeMetric(
            f"{team_success.name}_type_{kind}", "by_type", team_success.unit, f"{team_success.label}, type {kind}",
            team_success.better, f"{team_success.key}_type_{kind}",
            f"fraction of episodes in which the robots of type {kind} settled", digits=team_success.digits, by_type=True))
    return {metric.name: metric for metric in metrics}


def episode_metrics(type_names: Sequence[str] = ()) -> dict[str, EpisodeMetric]:
    """Every episode metric of a swarm of the types ``type_names``: :data:`EPISODE_METRICS`, then
    with two types or more :func:`typed_episode_metrics` (the registry of the evaluation's outputs)."""
    return {**EPISODE_METRICS, **typed_episode_metrics(type_names)}


SCORED_METRICS: tuple[str, ...] = ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m")
"""The four figures every learned policy is judged on (names of :data:`EPISODE_METRICS`, smaller is
better for each): the ``evaluations.yml`` rows and best-checkpoint rule of ``swarm-train``, its
TensorBoard ``eval/`` scalars, and the per-episode numbers of the study and the frontier."""

TEAM_METRICS: tuple[str, ...] = (*SCORED_METRICS, "min_separation_m")
"""The registry metrics of a training episode's team figures (:func:`episode_team`): those of an
``evaluations.yml`` row."""


def episode_team(summary: EpisodeSummary, length: int) -> dict[str, float | int | bool]:
    """One finished episode's team figures, the one definition of the training adapters'
    end-of-episode ``infos[slot]["team"]`` and of the ``team/`` TensorBoard scalars of every
    ``swarm-train`` backend (SB3, RLlib, BenchMARL): :data:`TEAM_METRICS` as the summary holds
    them (m, events, counts), ``length`` (the episode's steps), then with several robot types
    the metrics by type (:meth:`EpisodeSummary.typed`: contacts by type pair, energy in J and
    settled flag by type)."""
    return {
        **{name: EPISODE_METRICS[name].value(summary) for name in TEAM_METRICS},
        "length": length,
        **summary.typed(),  # several robot types: contacts by type pair, energy by type (none with one type)
    }


def restricted_convergence_times(
    convergence_time_s: Sequence[float] | np.ndarray,
    converged: Sequence[bool] | np.ndarray,
    horizon_s: float | Sequence[float] | np.ndarray,
) -> np.ndarray:
    """Convergence times restricted to the horizon, s, float (E,): an episode's convergence time
    where it converged, the horizon where it did not (censored).

    ``convergence_time_s`` (s; ignored where not converged, e.g. nan) and ``converged`` hold one
    value per episode (E,); ``horizon_s`` is one horizon or one per episode (its duration), s.
    """
    times = np.asarray(convergence_time_s, dtype=float)
    flags = np.asarray(converged, dtype=bool)
    horizons = np.asarray(horizon_s, dtype=float)
    if times.shape != flags.shape or horizons.shape not in ((), flags.shape):
        raise ValueError(
            f"convergence_time_s {times.shape}, converged {flags.shape} and horizon_s {horizons.shape} must "
            "have one value per episode (horizon_s may be one number)"
        )
    return np.where(flags, times, horizons)


class EpisodeLedger:
    """Streaming per-copy accumulator of the team metrics of M running episodes.

    The one definition of every episode metric of :class:`EpisodeSummary` (module docstring):
    the engine feeds it (:meth:`start` with the state after a copy's reset, sample 0;
    :meth:`record` after every step), and the env's infos, the episode recorder and the
    training adapter all read it.  Cost per step: a few vectorised operations over the copies
    (the counts, the path length, the convergence bookkeeping) and references to the step's
    arrays for the final window; the Hungarian assignment and the Kabsch fit run only in
    :meth:`summary`, on the last ``final_window_s`` of samples.  The inter-node stability needs
    the whole trajectory, which the ledger does not keep: its summary holds nan there (the
    episode recorder fills it in with :func:`inter_node_stability`).

    :meth:`record` keeps references to the arrays it is given (no copies): the caller must not
    change them in place afterwards (the engine builds new arrays every step).
    """

    def __init__(
        self,
        n_copies: int,
        n_robots: int,
        n_nodes: int,
        dt_s: float,
        tol_m: float,
        final_window_s: float = 1.0,
        robot_type: np.ndarray | None = None,
        type_names: Sequence[str] = (),
    ) -> None:
        """``robot_type`` (N,) is each robot's index into ``type_names``, the swarm's types (two or
        more: the summaries hold the metrics by type, :func:`typed_episode_metrics`; the types
        the slots of each episode ask for are given to :meth:`start`)."""
        if not dt_s > 0 or not tol_m > 0 or not final_window_s >= 0:
            raise ValueError(f"need dt_s > 0, tol_m > 0 and final_window_s >= 0, got {dt_s}, {tol_m}, {final_window_s}")
        m, n = int(n_copies), int(n_robots)
        self.n_copies, self.n_robots, self.n_nodes = m, n, int(n_nodes)
        self.dt_s, self.tol_m = float(dt_s), float(tol_m)
        self.window = max(1, int(round(final_window_s / dt_s)))
        """Samples in the final window (at least one)."""
        self._recent: collections.deque[tuple[np.ndarray, np.ndarray, np.ndarray]] = collections.deque(maxlen=self.window)
        """The last ``window`` steps of every copy: (M, N, 2) positions and slots, (M,) deviation."""
        self._first: list[tuple[np.ndarray, np.ndarray, float] | None] = [None] * m
        """Sample 0 of each copy's episode: its positions, slots and deviation."""
        self._samples = np.zeros(m, dtype=np.int64)
        self._last_unsettled = np.full(m, -1, dtype=np.int64)
        self._path_m = np.zeros((m, n))
        self._near_miss = np.zeros(m, dtype=np.int64)
        self._collisions = np.zeros(m, dtype=np.int64)
        self._min_separation_m = np.full(m, math.inf)
        self._energy_j = np.zeros(m)
        self._packets_received = np.zeros(m, dtype=np.int64)
        self._packets_offered = np.zeros(m, dtype=np.int64)
        self._age_sum_s = np.zeros(m)
        self.type_names = tuple(type_names) if len(type_names) > 1 else ()
        """The swarm's robot types when there are several, else () (no metrics by type)."""
        self._robot_type = None if robot_type is None else np.asarray(robot_type, dtype=np.intp)
        self._slot_type: list[np.ndarray | None] = [None] * m
        """Each copy's (N,) type index that its robots' slots ask for (None: no typed slots)."""
        t = len(self.type_names)
        self._pair_code = np.zeros((t, t), dtype=np.intp)
        """(type a, type b) -> the pair's index in :func:`type_pairs`."""
        for k, (a, b) in enumerate(type_pairs(self.type_names)):
            self._pair_code[a, b] = self._pair_code[b, a] = k
        self._type_pair_contacts = np.zeros((m, t * (t + 1) // 2), dtype=np.int64)
        self._robot_energy_j = np.zeros((m, n) if t else (m, 0))
        """Each robot's energy since its copy's start, J (summed by type in :meth:`summary`)."""
        self._type_members = ([np.flatnonzero(self._robot_type == k) for k in range(t)]
                              if t and self._robot_type is not None else [])
        """Each type's robot indices (the groups of :func:`group_deviation`)."""
        self._last_unsettled_by_type = np.full((m, t), -1, dtype=np.int64)
        """The team's ``_last_unsettled`` of each type's own deviation (its settled flag)."""

    def start(
        self,
        copies: Sequence[int] | np.ndarray,
        positions_m: np.ndarray,
        slots_m: np.ndarray,
        slot_distance_m: np.ndarray,
        nearest_m: np.ndarray,
        slot_type: Sequence[np.ndarray | None] | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Begin new episodes of ``copies`` from sample 0: their (c, N, 2) positions and slots,
        (c, N) slot distances and nearest-robot distances, and (with typed slots) each copy's
        (N,) type index that each robot's slot asks for.  Returns the (c,) deviation and
        minimum separation of sample 0."""
        index = np.asarray(copies, dtype=np.intp).reshape(-1)
        n = self.n_robots
        deviation, separation = self._deviation_and_separation(slot_distance_m, nearest_m, index.size)
        positions = np.asarray(positions_m).reshape(index.size, n, 2)
        slots = np.asarray(slots_m).reshape(index.size, n, 2)
        for row, copy in enumerate(index.tolist()):
            self._first[copy] = (positions[row].copy(), slots[row].copy(), float(deviation[row]))
        self._samples[index] = 1
        self._last_unsettled[index] = unsettled_through(-1, deviation, self.tol_m, 0)
        if self._type_members:
            by_type = group_deviation(np.asarray(slot_distance_m).reshape(index.size, n), self._type_members)
            self._last_unsettled_by_type[index] = unsettled_through(-1, by_type, self.tol_m, 0)
        self._path_m[index] = 0.0
        self._near_miss[index] = 0
        self._collisions[index] = 0
        self._min_separation_m[index] = separation
        self._energy_j[index] = 0.0
        self._packets_received[index] = 0
        self._packets_offered[index] = 0
        self._age_sum_s[index] = 0.0
        self._type_pair_contacts[index] = 0
        self._robot_energy_j[index] = 0.0
        for row, copy in enumerate(index.tolist()):
            self._slot_type[copy] = None if slot_type is None else slot_type[row]
        return deviation, separation

    def record(
        self,
        positions_m: np.ndarray,
        slots_m: np.ndarray,
        slot_distance_m: np.ndarray,
        path_increment_m: np.ndarray,
        near_miss_events: np.ndarray,
        collisions: np.ndarray,
        nearest_m: np.ndarray,
        *,
        energy_j: np.ndarray | float = 0.0,
        packets_received: np.ndarray | int = 0,
        packets_offered: np.ndarray | int = 0,
        age_of_information_s: np.ndarray | float = 0.0,
        contact_pairs: np.ndarray | None = None,
        robot_energy_j: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Add one step of every copy: (M, N, 2) positions and slots; (M, N) slot distances,
        path increments and nearest-robot distances; (M,) team near-miss events and collisions
        begun in the step (rows of M N robots copy by copy are fine as well); (M,) the team's
        energy used, packets heard and sent on listed links, and mean packet age in the step.
        With several types (:attr:`type_names`): ``contact_pairs`` (P, 2), the rows (of M N,
        copy by copy) of each robot-robot contact begun in the step, and ``robot_energy_j``
        (M N,) each robot's energy used in the step, J.
        Returns the step's (M,) deviation and minimum separation."""
        m, n = self.n_copies, self.n_robots
        if self.type_names:
            self._record_by_type(contact_pairs, robot_energy_j, slot_distance_m)
        self._path_m += np.asarray(path_increment_m).reshape(m, n)
        self._near_miss += near_miss_events
        self._collisions += collisions
        self._energy_j += energy_j
        self._packets_received += packets_received
        self._packets_offered += packets_offered
        self._age_sum_s += age_of_information_s
        deviation, separation = self._deviation_and_separation(slot_distance_m, nearest_m, m)
        self._last_unsettled = unsettled_through(self._last_unsettled, deviation, self.tol_m, self._samples)
        self._samples += 1
        np.minimum(self._min_separation_m, separation, out=self._min_separation_m)
        self._recent.append((np.asarray(positions_m).reshape(m, n, 2), np.asarray(slots_m).reshape(m, n, 2), deviation))
        return deviation, separation

    def _record_by_type(self, contact_pairs: np.ndarray | None, robot_energy_j: np.ndarray | None,
                        slot_distance_m: np.ndarray) -> None:
        """Add one step's contacts by type pair, energy by type and each type's deviation (its
        settled bookkeeping, before :meth:`record` counts the sample) of every copy."""
        m, n = self.n_copies, self.n_robots
        if self._robot_type is None or contact_pairs is None or robot_energy_j is None:
            raise ValueError("EpisodeLedger.record: a swarm of several types needs robot_type at construction and "
                             "contact_pairs and robot_energy_j every step")
        pairs = self._type_pair_contacts.shape[1]
        if len(contact_pairs):
            rows = np.asarray(contact_pairs, dtype=np.intp)
            kinds = self._robot_type[rows % n]
            code = (rows[:, 0] // n) * pairs + self._pair_code[kinds[:, 0], kinds[:, 1]]
            self._type_pair_contacts += np.bincount(code, minlength=m * pairs).reshape(m, pairs)
        self._robot_energy_j += np.asarray(robot_energy_j, dtype=np.float64).reshape(m, n)
        by_type = group_deviation(np.asarray(slot_distance_m).reshape(m, n), self._type_members)
        self._last_unsettled_by_type = unsettled_through(self._last_unsettled_by_type, by_type, self.tol_m,
                                                         self._samples[:, np.newaxis])

    def _by_type(self, copy: int) -> tuple[tuple[str, float], ...]:
        """Copy ``copy``'s metrics by type, in the order of :func:`typed_episode_metrics`."""
        if not self.type_names:
            return ()
        energy = np.bincount(self._robot_type, weights=self._robot_energy_j[copy], minlength=len(self.type_names))
        settled = settled_at_end(self._last_unsettled_by_type[copy], self._samples[copy])
        values = [*self._type_pair_contacts[copy].tolist(), *energy.tolist(), *settled.astype(float).tolist()]
        return tuple(zip(typed_episode_metrics(self.type_names), (float(v) for v in values)))

    def _deviation_and_separation(
        self, slot_distance_m: np.ndarray, nearest_m: np.ndarray, copies: int
    ) -> tuple[np.ndarray, np.ndarray]:
        """(copies,) fixed-assignment deviation D and smallest centre distance of one sample."""
        n = self.n_robots
        # the ufuncs' reduce is what ndarray.sum and .min run, without their Python-level wrappers
        deviation = np.add.reduce(np.asarray(slot_distance_m).reshape(copies, n), axis=1) / n
        return deviation, np.minimum.reduce(np.asarray(nearest_m).reshape(copies, n), axis=1)

    def samples(self, copy: int) -> int:
        """Samples recorded in copy ``copy``'s episode (steps + 1)."""
        return int(self._samples[copy])

    def _final_window(self, copy: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(W, N, 2) positions and slots and (W,) deviation of copy ``copy``'s last samples, in
        time order (W = the window, or fewer samples in a short episode)."""
        samples = int(self._samples[copy])
        steps = min(samples - 1, self.window)  # recorded steps of this episode still in the window
        recent = list(self._recent)[len(self._recent) - steps :] if steps else []
        positions = [entry[0][copy] for entry in recent]
        slots = [entry[1][copy] for entry in recent]
        deviation = [float(entry[2][copy]) for entry in recent]
        if len(recent) < self.window:  # the episode is short: sample 0 is in the window too
            first = self._first[copy]
            positions.insert(0, first[0])
            slots.insert(0, first[1])
            deviation.insert(0, first[2])
        return np.stack(positions), np.stack(slots), np.asarray(deviation)

    def summary(self, copy: int) -> EpisodeSummary:
        """The team metrics of copy ``copy``'s episode so far (see the module docstring)."""
        samples = int(self._samples[copy])
        if samples == 0:
            raise ValueError(f"copy {copy} has no episode: start() it first")
        positions, slots, deviation = self._final_window(copy)
        last_unsettled = int(self._last_unsettled[copy])
        converged = bool(settled_at_end(last_unsettled, samples))
        time_s = (last_unsettled + 1) * self.dt_s if converged else math.nan
        return EpisodeSummary(
            deviation_m=float(deviation.mean()),
            deviation_opt_m=float(deviation_optimal_series(
                positions, slots, self._robot_type, self._slot_type[copy]).mean()),
            shape_error_m=float(shape_error_series(positions, slots).mean()),
            convergence_time_s=time_s,
            converged=converged,
            distance_travelled_m=float(self._path_m[copy].sum()),
            near_miss_events=int(self._near_miss[copy]),
            collisions=int(self._collisions[copy]),
            min_separation_m=float(self._min_separation_m[copy]),
            inter_node_stability_m=math.nan,
            energy_j=float(self._energy_j[copy]),
            packet_delivery_ratio=(
                float(self._packets_received[copy] / self._packets_offered[copy]) if self._packets_offered[copy] else 1.0
            ),
            age_of_information_s=float(self._age_sum_s[copy] / (samples - 1)) if samples > 1 else 0.0,
            by_type=self._by_type(copy),
        )


# ----------------------------------------------------------------------------------------------
# Moving formations
# ----------------------------------------------------------------------------------------------


def formation_tracking_error_series(positions_t: np.ndarray, slots_t: np.ndarray) -> np.ndarray:
    """(T,) formation tracking error: mean distance of the robots to their own *moving* slots, m.

    The fixed-assignment deviation at every sample, with (T, N, 2) slots that follow the
    beacons' trajectories; lag along the trajectory counts as error.
    """
    return deviation_series(positions_t, slots_t)


def rms_after(series: np.ndarray, dt_s: float, settle_s: float) -> float:
    """RMS of a (T,) series over the samples at times ``k dt >= settle_s``.

    Raises ``ValueError`` if no sample is left (the settling window is the whole episode).
    """
    values = np.asarray(series, dtype=float).reshape(-1)
    start = int(math.ceil(settle_s / dt_s - 1e-9))
    if start >= values.size:
        raise ValueError(
            f"settling window {settle_s} s leaves no sample of {values.size} (dt = {dt_s} s): "
            "make the episode longer than the settling window"
        )
    return float(np.sqrt(np.mean(values[start:] ** 2)))
