"""The shared radio channel: which packets get through this step (between proximity and sensing).

RSSI and a sender's identity (node, ID) reach a robot only in packets.  With ``radio_mac =
"ideal"`` (the default) every listed link is heard at every step and this stage does nothing
(no random number is drawn: ideal runs keep their numbers bit for bit).  Otherwise, every step:

1. **Transmit.**  Each robot sends at most one packet: with probability ``radio_active_tx_hz *
   dt`` if its node is active, ``radio_inactive_tx_hz * dt`` if not (capped at 1); each beacon
   with ``radio_beacon_tx_hz * dt``.  A robot whose battery is empty (energy depletion) is silent.
2. **Slots.**  The step holds ``S = radio_slots_per_step`` slots.
   - ``aloha``: each packet takes a uniformly random slot.
   - ``tdma``: the activation schedule owns the frame.  The A packets of the active nodes
     (their beacons first, then their robots in index order, the order rotated by one place
     per step) take slots ``0, 1, ...`` of the frame and never collide.  When there are more
     than S of them (e.g. every node active), those past the end of the frame wait: the frame
     spans several steps, and the rotation gives each its slot in turn.  The inactive nodes'
     packets take random slots among the ``F = S - A`` slots left (ALOHA among themselves), and
     wait when none is left.
3. **Loss.**  A packet from sender j is lost at receiver i when
   - another transmitter within ``radio_interference_range_m`` of i used the same slot
     (a collision; beacons count when ``radio_beacons_share_channel``), or
   - i itself transmitted in that slot (half duplex), or
   - the link budget fails: the link's mean RSSI ``A - 10 n log10(d) + shadowing`` (the sensors'
     log-distance model with its static shadowing) passes the soft threshold
     ``P(ok) = 1 / (1 + exp(-(RSSI - radio_sensitivity_dbm) / radio_sensitivity_width_db))``,
     so links near the edge are lossy.  (Fast fading is the sensors' business; the logistic
     width stands in for it here.)

Only links the sensors list (each robot's K nearest robots within ``comm_range_m``, and its own
beacon) are evaluated, so the cost and the memory are O(N K) per copy, plus the transmitter
pairs within the interference range (from :mod:`swarm_env.proximity`).  The draws come from a
generator of the radio's own, fixed-size per copy (so the sensor stream never moves).

What the sensors do with it (``sensors.sense``): a heard link takes an RSSI sample and updates
its Kalman filter; an unheard one predicts only (its variance grows); a link not heard for
``radio_expire_s`` leaves the neighbour table (invalid in the observation).  IR ranging is an
independent sensor and is not lost with packets.  The observation reports each link's packet
age (``nbr_age_s``, ``beacon_age_s``).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree

from .arrays import row_counts
from .config import RadioConfig, RadioMac

__all__ = [
    "RadioInputs", "RadioNoise", "RadioStep", "Transmissions", "aloha_delivery_ratio", "deliver", "draw_radio_noise",
    "hear", "robot_beacon_pairs", "transmit",
]


class RadioNoise(NamedTuple):
    """One step's uniform draws of the radio, fixed-size per copy (rows copy by copy)."""

    robot_tx: np.ndarray
    """(M N,) decides whether each robot transmits."""
    robot_slot: np.ndarray
    """(M N,) places each robot's packet in a slot."""
    beacon_tx: np.ndarray
    """(M B,) decides whether each beacon transmits (B beacons per copy)."""
    beacon_slot: np.ndarray
    """(M B,) places each beacon's packet in a slot."""
    link: np.ndarray
    """(M N, K + 1) decides each link's budget (neighbours, then the own beacon)."""


class Transmissions(NamedTuple):
    """Who transmits in which slot this step."""

    robot_tx: np.ndarray
    """(M N,) bool: the robot sent a packet."""
    robot_slot: np.ndarray
    """(M N,) its slot (int; meaningless where it did not send)."""
    beacon_tx: np.ndarray
    """(M B,) bool: the beacon sent a packet."""
    beacon_slot: np.ndarray
    """(M B,) its slot."""


class RadioStep(NamedTuple):
    """What the channel delivered this step."""

    heard: np.ndarray
    """(M N, K + 1) bool: a packet of the link's sender reached the robot (columns as the links)."""
    packets_sent: np.ndarray
    """(M N,) int: packets each robot transmitted (0 or 1)."""
    packets_received: np.ndarray
    """(M N,) int: packets each robot received on its listed links."""
    packets_offered: np.ndarray
    """(M N,) int: packets sent on each robot's listed links (received or not)."""


def draw_radio_noise(rngs: Sequence[np.random.Generator], n_robots: int, n_beacons: int, n_links: int) -> RadioNoise:
    """One step's draws, copy m from ``rngs[m]`` (one call per copy, whatever is valid)."""
    n, b = n_robots, n_beacons
    size = 2 * n + 2 * b + n * n_links
    flat = np.empty((len(rngs), size))
    for rng, row in zip(rngs, flat):  # into its row: the stream of rng.random(size), without a stack
        rng.random(out=row)
    return RadioNoise(
        robot_tx=flat[:, :n].reshape(-1),
        robot_slot=flat[:, n : 2 * n].reshape(-1),
        beacon_tx=flat[:, 2 * n : 2 * n + b].reshape(-1),
        beacon_slot=flat[:, 2 * n + b : 2 * n + 2 * b].reshape(-1),
        link=flat[:, 2 * n + 2 * b :].reshape(-1, n_links),
    )


def _send_probability(rate_hz: float | np.ndarray, dt_s: float) -> float | np.ndarray:
    """Chance of one packet in a step at ``rate_hz`` (at most one packet per step)."""
    return min(1.0, rate_hz * dt_s) if isinstance(rate_hz, float) else np.minimum(1.0, rate_hz * dt_s)


def transmit(
    cfg: RadioConfig,
    noise: RadioNoise,
    *,
    dt_s: float,
    robot_active: np.ndarray,
    beacon_active: np.ndarray,
    silent: np.ndarray | None,
    n_copies: int,
    step: np.ndarray | int = 0,
    robot_tx_hz: tuple[float | np.ndarray, float | np.ndarray] | None = None,
) -> Transmissions:
    """Step 1-2 of the module docstring: the transmitters and their slots.

    ``robot_active`` (M N,) and ``beacon_active`` (M B,) are the activity flags of each robot's
    and beacon's node; ``silent`` (M N,) marks robots that cannot transmit (or None); ``step``
    (M,) each copy's step count (it rotates the TDMA order); ``robot_tx_hz`` the (active,
    inactive) packet rates, Hz, floats or (M N,) each robot's (None: ``cfg``'s).
    """
    slots = cfg.radio_slots_per_step
    active_hz, inactive_hz = (cfg.radio_active_tx_hz, cfg.radio_inactive_tx_hz) if robot_tx_hz is None else robot_tx_hz
    robot_p = np.where(robot_active, _send_probability(active_hz, dt_s), _send_probability(inactive_hz, dt_s))
    robot_tx = noise.robot_tx < robot_p
    if silent is not None:
        robot_tx &= ~silent
    beacon_tx = noise.beacon_tx < min(1.0, cfg.radio_beacon_tx_hz * dt_s)
    if cfg.radio_mac is RadioMac.ALOHA:
        robot_slot = (noise.robot_slot * slots).astype(np.intp)
        beacon_slot = (noise.beacon_slot * slots).astype(np.intp)
        return Transmissions(robot_tx, robot_slot, beacon_tx, beacon_slot)
    # TDMA: per copy, the active transmitters (beacons first, then robots) in frame order.
    n_beacons = beacon_tx.size // n_copies
    shares = cfg.radio_beacons_share_channel
    robot_owned = (robot_tx & robot_active).reshape(n_copies, -1)
    no_beacons, on_channel = _tdma_tables(n_copies, n_beacons, robot_owned.shape[1], shares)
    beacon_owned = (beacon_tx & beacon_active).reshape(n_copies, n_beacons) if shares else no_beacons
    owned = np.concatenate([beacon_owned, robot_owned], axis=1)
    count = np.add.accumulate(owned, axis=1, dtype=np.intp)  # 1, 2, ... along each copy's owned packets
    n_owned = count[:, -1:]
    # rotate the order by one place per step: in an over-full frame each packet gets its turn
    rank = (count + (np.asarray(step).reshape(-1, 1) - 1)) % np.maximum(n_owned, 1)
    in_frame = np.minimum(n_owned, slots)  # owned packets sent this step
    free = slots - in_frame  # slots left to the inactive nodes, per copy
    uniform = np.concatenate([noise.beacon_slot.reshape(n_copies, -1), noise.robot_slot.reshape(n_copies, -1)], axis=1)
    shared = (in_frame + uniform * free).astype(np.intp)  # the inactive packets' slots: in_frame .. S - 1
    slot = np.where(owned, rank, shared) % slots  # (the slot of a packet that waits is never used)
    robot_slot, beacon_slot = slot[:, n_beacons:].reshape(-1), slot[:, :n_beacons].reshape(-1)
    if np.logical_and.reduce(n_owned < slots, axis=None):  # the usual frame: nobody waits (ndarray.all, unwrapped)
        return Transmissions(robot_tx, robot_slot, beacon_tx, beacon_slot)
    # waiting: owned packets past the frame's end, and inactive ones when no slot is left
    waits = np.where(owned, rank >= slots, on_channel & (free == 0))
    return Transmissions(robot_tx & ~waits[:, n_beacons:].reshape(-1), robot_slot,
                         beacon_tx & ~waits[:, :n_beacons].reshape(-1), beacon_slot)


def deliver(
    cfg: RadioConfig,
    tx: Transmissions,
    noise: RadioNoise,
    *,
    link_valid: np.ndarray,
    link_dist_m: np.ndarray,
    link_rssi_dbm: np.ndarray,
    neighbour_idx: np.ndarray,
    own_beacon: np.ndarray,
    robot_pairs: np.ndarray,
    robot_beacon_pairs: np.ndarray,
) -> RadioStep:
    """Step 3 of the module docstring: which listed links hear their sender this step.

    ``link_valid``, ``link_dist_m`` and ``link_rssi_dbm`` (M N, K + 1) are the sensors' links
    (K listed neighbours, then the own beacon; the RSSI without fast fading);
    ``neighbour_idx`` (M N, K) lists the neighbours as rows (-1 = none); ``own_beacon`` (M N,)
    is each robot's beacon as an index into the (M B,) beacons; ``robot_pairs`` (P, 2) the
    robot pairs (rows) within the interference range; ``robot_beacon_pairs`` (Q, 2) the
    (robot row, beacon index among the M B beacons) pairs of a copy within the interference
    range (see :func:`robot_beacon_pairs`).
    """
    rows, k = neighbour_idx.shape
    slots = cfg.radio_slots_per_step
    shares = cfg.radio_beacons_share_channel
    # Every transmitter by one index: the robots' rows, then rows + each beacon's index.
    sent = np.concatenate([tx.robot_tx, tx.beacon_tx])
    slot_of = np.concatenate([tx.robot_slot, tx.beacon_slot])
    # Transmitters heard in each (receiver, slot), from the (receiver row, transmitter) pairs in
    # interference range: the robot pairs in both directions, the beacons when they share the
    # channel, and each robot with itself twice (half duplex: its own packet outweighs the
    # sender's own subtraction below, so nothing it hears in its sending slot gets through).
    beacon_shift, pair_shift = _beacon_shifts(rows)
    heard_by = [robot_pairs, robot_pairs[:, ::-1], _self_pairs_twice(rows)]
    if shares:
        heard_by.append(robot_beacon_pairs + pair_shift)
    receiver, transmitter = np.concatenate([pairs.T for pairs in heard_by], axis=1)  # two contiguous rows
    # (bool weights: the counts are sums of ones, exact in any order)
    counts = np.bincount(receiver * slots + slot_of[transmitter], sent[transmitter], minlength=rows * slots)

    # Each link's sender.  Padding (-1) indexes the last beacon: a valid index, and link_valid
    # masks it out.
    sender = np.concatenate([neighbour_idx, own_beacon[:, None] + beacon_shift], axis=1)
    offered = link_valid & sent[sender]
    # The sender itself is among the counted transmitters when it is within the interference range.
    heard_in_slot = counts[_receiver_base(rows, slots) + slot_of[sender]] - (link_dist_m <= cfg.radio_interference_range_m)
    if not shares:  # the beacon's channel is its own: no collision, no half duplex
        heard_in_slot[:, k] = 0.0
    budget = 1.0 / (1.0 + np.exp((cfg.radio_sensitivity_dbm - link_rssi_dbm) / cfg.radio_sensitivity_width_db))
    heard = offered & (heard_in_slot <= 0.0) & (noise.link < budget)
    return RadioStep(
        heard=heard,
        packets_sent=tx.robot_tx.astype(np.int64),
        packets_received=row_counts(heard),
        packets_offered=row_counts(offered),
    )


@functools.lru_cache(maxsize=32)
def _tdma_tables(n_copies: int, n_beacons: int, n_robots: int, shares: bool) -> tuple[np.ndarray, np.ndarray]:
    """(M, B) no beacon owning a slot (beacons off the channel), and (M, B + N) which packets use
    the shared channel at all (read-only, cached per shape)."""
    no_beacons = np.zeros((n_copies, n_beacons), bool)
    on_channel = np.concatenate([np.full((n_copies, n_beacons), shares), np.ones((n_copies, n_robots), bool)], axis=1)
    no_beacons.flags.writeable = False
    on_channel.flags.writeable = False
    return no_beacons, on_channel


@functools.lru_cache(maxsize=32)
def _self_pairs_twice(rows: int) -> np.ndarray:
    """(2 rows, 2) each robot row paired with itself, twice over (read-only, cached per shape)."""
    pairs = np.repeat(np.arange(rows), 2)[:, None].repeat(2, axis=1)
    pairs.flags.writeable = False
    return pairs


@functools.lru_cache(maxsize=32)
def _beacon_shifts(rows: int) -> tuple[np.ndarray, np.ndarray]:
    """``rows`` as a 0-d array and (0, ``rows``): what turns a beacon index into a transmitter index,
    for a link and for a (robot row, beacon) pair (read-only, cached per shape; numpy takes an
    array operand faster than a Python int, with the same result)."""
    shifts = np.array(rows), np.array([0, rows])
    for shift in shifts:
        shift.flags.writeable = False
    return shifts


@functools.lru_cache(maxsize=32)
def _receiver_base(rows: int, slots: int) -> np.ndarray:
    """(rows, 1) each robot's first entry in the flat (rows, slots) count table (read-only,
    cached per shape)."""
    receiver_base = np.arange(rows)[:, None] * slots
    receiver_base.flags.writeable = False
    return receiver_base


_DENSE_BEACON_PAIRS = 1 << 16
"""Up to this many robot-beacon distances per copy they are all computed; above, a k-d tree
finds the beacons within range first (the robots' count grows with the beacons' in tiled
formations, so the dense table grows as N^2)."""


def robot_beacon_pairs(
    positions_m: np.ndarray, beacons_m: np.ndarray, reach_m: float, robot_trees: Sequence[cKDTree] = ()
) -> np.ndarray:
    """(Q, 2) the (robot row, beacon index) pairs with centre distance <= ``reach_m``, for M
    copies: ``positions_m`` (M, N, 2), ``beacons_m`` (M, B, 2); rows count M N, beacons M B.
    ``robot_trees``: each copy's k-d tree of ``positions_m[m]`` if the caller has them (the
    proximity query's), else empty.

    The distance is ``sqrt(dx^2 + dy^2)`` in every case (the k-d tree only shortlists pairs), so
    the pairs do not depend on which way they were found.  Order: copy by copy (copies
    ascending), unspecified within a copy.
    """
    copies, n = positions_m.shape[:2]
    n_beacons = beacons_m.shape[1]
    if n * n_beacons <= _DENSE_BEACON_PAIRS:
        # x and y apart (a broadcast over a trailing axis of 2 costs several times more), in place
        # from contiguous columns: the same sqrt(dx dx + dy dy) <= reach
        gap_x = (np.ascontiguousarray(positions_m[..., 0]).reshape(copies, n, 1)
                 - np.ascontiguousarray(beacons_m[..., 0]).reshape(copies, 1, n_beacons))
        gap_x *= gap_x
        gap_y = (np.ascontiguousarray(positions_m[..., 1]).reshape(copies, n, 1)
                 - np.ascontiguousarray(beacons_m[..., 1]).reshape(copies, 1, n_beacons))
        gap_y *= gap_y
        gap_x += gap_y
        near = (np.sqrt(gap_x, out=gap_x) <= reach_m).reshape(-1).nonzero()[0]  # np.flatnonzero, unwrapped
        robot, beacon = np.divmod(near, n_beacons)  # (robot row, beacon of its copy), row-major
        if copies > 1:  # the beacon's index among all copies' beacons
            beacon += robot // n * n_beacons
        return np.array((robot, beacon)).T
    found = []
    # a margin far above rounding: the exact test below decides
    shortlist_m = reach_m * (1.0 + 1e-9) + 1e-12
    for copy in range(copies):
        # the quick build: the shortlist's order does not matter
        if robot_trees:
            robots = robot_trees[copy]
        else:
            robots = cKDTree(positions_m[copy], balanced_tree=False, compact_nodes=False)
        beacons = _beacon_tree(beacons_m[copy])
        close = robots.sparse_distance_matrix(beacons, shortlist_m, output_type="ndarray")
        robot, beacon = close["i"].astype(np.intp), close["j"].astype(np.intp)
        gap_x = positions_m[copy, robot, 0] - beacons_m[copy, beacon, 0]
        gap_y = positions_m[copy, robot, 1] - beacons_m[copy, beacon, 1]
        keep = np.sqrt(gap_x * gap_x + gap_y * gap_y) <= reach_m
        found.append(np.stack([robot[keep] + copy * n, beacon[keep] + copy * n_beacons], axis=1))
    return np.concatenate(found)


_BEACON_TREES: dict[bytes, cKDTree] = {}
"""The last few beacon layouts' k-d trees by the layouts' bytes (the beacons of a fixed
formation stand still, and the copies of a vector env share them)."""
_BEACON_TREES_KEPT = 8


def _beacon_tree(beacons_m: np.ndarray) -> cKDTree:
    """A k-d tree of the (B, 2) ``beacons_m``, built the quick way (the shortlist's order does
    not matter), reused while the same layout comes back."""
    key = np.ascontiguousarray(beacons_m, dtype=np.float64).tobytes()
    tree = _BEACON_TREES.get(key)
    if tree is None:
        if len(_BEACON_TREES) >= _BEACON_TREES_KEPT:
            _BEACON_TREES.pop(next(iter(_BEACON_TREES)))
        tree = _BEACON_TREES[key] = cKDTree(beacons_m, balanced_tree=False, compact_nodes=False)
    return tree


def aloha_delivery_ratio(slots: int, contenders: int) -> float:
    """Probability that one packet of ``contenders`` transmitters in mutual range survives
    slotted ALOHA with ``slots`` slots (no half duplex): ``(1 - 1/S) ** (k - 1)``."""
    return (1.0 - 1.0 / slots) ** (contenders - 1)


class RadioInputs(NamedTuple):
    """What the sensing stage needs to run the channel for M copies (built by the engine)."""

    config: RadioConfig
    rngs: Sequence[np.random.Generator]
    """The radio's generator of each copy."""
    dt_s: float
    """Control period, s."""
    robot_active: np.ndarray
    """(M N,) bool: each robot's node is active."""
    beacon_active: np.ndarray
    """(M B,) bool: each beacon's node is active."""
    own_beacon: np.ndarray
    """(M N,) each robot's own beacon as an index into the M B beacons."""
    silent: np.ndarray | None
    """(M N,) bool: robots that cannot transmit (empty battery), or None."""
    step: np.ndarray
    """(M,) each copy's step count."""
    robot_pairs: np.ndarray
    """(P, 2) robot pairs (rows) within the interference range."""
    robot_beacon_pairs: np.ndarray
    """(Q, 2) (robot row, beacon index among the M B) pairs within the interference range
    (:func:`robot_beacon_pairs`)."""
    robot_tx_hz: tuple[float | np.ndarray, float | np.ndarray] | None = None
    """Packet rates of active and inactive robots, Hz: floats, or (M N,) each robot's (None: ``config``'s)."""
    pair_starts: tuple[np.ndarray, np.ndarray] | None = None
    """(M + 1,) where each copy's entries start in ``robot_pairs`` and in ``robot_beacon_pairs``
    (and where they end), when both lists hold their copies' pairs copy by copy in copy order;
    None: :meth:`copies` finds a block's pairs by a mask."""

    def copies(self, first: int, stop: int, n_robots: int) -> RadioInputs:
        """The inputs of copies ``first .. stop - 1`` alone (rows, beacons and pairs local to them)."""
        n_copies = len(self.rngs)
        n_beacons = self.beacon_active.size // n_copies
        start, end = first * n_robots, stop * n_robots
        pairs = self.robot_pairs
        beacon_pairs = self.robot_beacon_pairs
        pair_starts = self.pair_starts
        if pair_starts is None:
            inside = (pairs[:, 0] >= start) & (pairs[:, 0] < end)  # a pair never spans two copies
            beacon_inside = (beacon_pairs[:, 0] >= start) & (beacon_pairs[:, 0] < end)  # a robot's beacons are its copy's
        else:  # the same entries in the same order: the lists hold them copy by copy
            robot_starts, beacon_starts = pair_starts
            inside = slice(robot_starts[first], robot_starts[stop])
            beacon_inside = slice(beacon_starts[first], beacon_starts[stop])
            pair_starts = (robot_starts[first : stop + 1] - robot_starts[first],
                           beacon_starts[first : stop + 1] - beacon_starts[first])
        return self._replace(
            rngs=self.rngs[first:stop],
            robot_active=self.robot_active[start:end],
            beacon_active=self.beacon_active[first * n_beacons : stop * n_beacons],
            own_beacon=self.own_beacon[start:end] - first * n_beacons,
            silent=None if self.silent is None else self.silent[start:end],
            step=self.step[first:stop],
            robot_pairs=pairs[inside] - start,
            robot_beacon_pairs=(beacon_pairs[beacon_inside] - (start, first * n_beacons)),
            robot_tx_hz=None if self.robot_tx_hz is None else tuple(
                hz if isinstance(hz, float) else hz[start:end] for hz in self.robot_tx_hz
            ),
            pair_starts=pair_starts,
        )

    @property
    def expire_steps(self) -> float:
        """``radio_expire_s`` in steps."""
        return self.config.radio_expire_s / self.dt_s


def hear(
    inputs: RadioInputs, *, link_valid: np.ndarray, link_dist_m: np.ndarray, link_rssi_dbm: np.ndarray,
    neighbour_idx: np.ndarray,
) -> RadioStep:
    """Run the channel for one step: draws, transmissions, delivery (see the module docstring)."""
    rows, k = neighbour_idx.shape
    n_copies = len(inputs.rngs)
    n_beacons = inputs.beacon_active.size // n_copies
    noise = draw_radio_noise(inputs.rngs, rows // n_copies, n_beacons, k + 1)
    tx = transmit(
        inputs.config, noise, dt_s=inputs.dt_s, robot_active=inputs.robot_active,
        beacon_active=inputs.beacon_active, silent=inputs.silent, n_copies=n_copies, step=inputs.step,
        robot_tx_hz=inputs.robot_tx_hz,
    )
    return deliver(
        inputs.config, tx, noise, link_valid=link_valid, link_dist_m=link_dist_m, link_rssi_dbm=link_rssi_dbm,
        neighbour_idx=neighbour_idx, own_beacon=inputs.own_beacon, robot_pairs=inputs.robot_pairs,
        robot_beacon_pairs=inputs.robot_beacon_pairs,
    )
