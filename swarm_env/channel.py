"""The engine's radio channel strategies: what the vector env asks of the channel, per ``radio_mac``.

:class:`IdealChannel` (``radio_mac="ideal"``): every listed link is heard every step; no radio
stage runs and no radio generator exists (ideal runs draw no radio number).  A robot whose
battery is empty is silent: it is not heard (dropped from the sensed candidates) and reports
no packet sent.  :class:`SharedChannel` (``"aloha"`` / ``"tdma"``): the radio stage of
:mod:`swarm_env.radio` decides which packets get through, with a generator of its own per copy.

Both answer the same questions, so the engine has no branch on the channel: the interference
range proximity looks for (None: none needed), the observation's packet-age bound, the radio
inputs of the sensing stage, the team delivery ratio and age of information, and each copy's
radio generator at its reset.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .config import RadioConfig, RadioMac
from .proximity import Proximity
from .radio import RadioInputs, robot_beacon_pairs
from .sensors import Readings

__all__ = ["Channel", "IdealChannel", "SharedChannel", "channel_age_bound_s", "make_channel"]


class Channel:
    """What every channel holds: its config and each copy's radio generator."""

    def __init__(self, config: RadioConfig, n_copies: int) -> None:
        self.config = config
        self.rngs: list[np.random.Generator | None] = [None] * n_copies
        """Each copy's radio generator (None until its reset; always None on the ideal channel)."""


class IdealChannel(Channel):
    """``radio_mac="ideal"``: nothing is lost, nothing is drawn."""

    @property
    def interference_range_m(self) -> float | None:
        """Range within which transmitters interfere, m; None: no pairs to look for."""
        return None

    @property
    def age_bound_s(self) -> float | None:
        """Bound of the observation's packet-age fields, s; None: the observation has none."""
        return None

    def reset_copy(self, copy: int, sensor_seq: np.random.SeedSequence) -> None:
        """Copy ``copy``'s radio generator at its reset, from its sensor stream's seed (none here)."""

    def heard_candidates(self, neighbour_idx: np.ndarray, silent: np.ndarray | None) -> np.ndarray:
        """The sensing candidates (rows, K) a robot can hear: a silent robot is not heard."""
        if silent is not None and silent.any():
            return np.where((neighbour_idx >= 0) & silent[neighbour_idx], -1, neighbour_idx)
        return neighbour_idx

    def radio_inputs(self, first: int, stop: int, **_: object) -> RadioInputs | None:
        """The radio stage's inputs for copies ``first .. stop - 1``: none, no radio stage runs."""
        return None

    def sent_readings(self, readings: Readings, silent: np.ndarray | None) -> Readings:
        """The readings with the packets sent this channel reports: a silent robot sent none."""
        if silent is not None and silent.any():
            return dataclasses.replace(readings, packets_sent=(~silent).astype(np.int64))
        return readings

    def team_delivery(self, readings: Readings, n_copies: int, n_robots: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M,) packets heard and sent on the listed links, and their ratio: the ideal channel
        loses nothing, so its ratio is 1 without counting (the ledger then reports 1)."""
        none = np.zeros(n_copies, dtype=np.int64)
        return none, none, np.ones(n_copies)

    def team_age_s(self, readings: Readings, n_copies: int) -> np.ndarray:
        """(M,) mean packet age over the links in the robots' tables, s: 0 on the ideal channel."""
        return np.zeros(n_copies)


class SharedChannel(Channel):
    """``radio_mac="aloha"`` / ``"tdma"``: the radio stage decides which packets get through."""

    @property
    def interference_range_m(self) -> float | None:
        return self.config.radio_interference_range_m

    @property
    def age_bound_s(self) -> float | None:
        return self.config.radio_expire_s

    def reset_copy(self, copy: int, sensor_seq: np.random.SeedSequence) -> None:
        # a grandchild: the layout, sensor and control streams are those of the ideal channel
        self.rngs[copy] = np.random.Generator(np.random.PCG64(sensor_seq.spawn(1)[0]))

    def heard_candidates(self, neighbour_idx: np.ndarray, silent: np.ndarray | None) -> np.ndarray:
        return neighbour_idx  # the radio stage silences the robots with an empty battery

    def radio_inputs(
        self, first: int, stop: int, *, dt_s: float, positions_m: np.ndarray, beacons_m: np.ndarray,
        robot_active: np.ndarray, active_nodes: np.ndarray, copy_of_row: np.ndarray, node: np.ndarray,
        silent: np.ndarray | None, step: np.ndarray, proximity: Proximity,
        robot_tx_hz: tuple[float | np.ndarray, float | np.ndarray] | None = None,
    ) -> RadioInputs | None:
        """The radio stage's view of copies ``first .. stop - 1`` (indices local to them):
        ``positions_m`` (rows, 2) and ``beacons_m`` (copies, n_nodes, 2), m; ``copy_of_row`` and
        ``node`` (rows,) each robot's copy (in the whole batch) and node; ``robot_tx_hz`` the
        (active, inactive) packet rates, Hz, floats or (rows,) each robot's (None: the config's)."""
        copies = stop - first
        n_nodes = active_nodes.shape[1]
        beacon_pairs = robot_beacon_pairs(
            positions_m.reshape(copies, -1, 2), beacons_m.reshape(copies, n_nodes, 2),
            self.config.radio_interference_range_m, proximity.trees,
        )
        # Both lists come copy by copy in copy order (the query's and robot_beacon_pairs'), so a
        # block of copies is a slice of each: where each copy's entries start (one copy is never split).
        pair_starts = None
        if copies > 1:
            copy_first_rows = np.arange(copies + 1) * (positions_m.shape[0] // copies)
            pair_starts = (np.searchsorted(proximity.radio_pairs[:, 0], copy_first_rows),
                           np.searchsorted(beacon_pairs[:, 0], copy_first_rows))
        return RadioInputs(
            config=self.config,
            rngs=self.rngs[first:stop],
            dt_s=dt_s,
            robot_active=robot_active,
            beacon_active=active_nodes.reshape(-1),
            own_beacon=(copy_of_row - first) * n_nodes + node,
            silent=silent,
            step=step,
            robot_pairs=proximity.radio_pairs,
            robot_beacon_pairs=beacon_pairs,
            robot_tx_hz=robot_tx_hz,
            pair_starts=pair_starts,
        )

    def sent_readings(self, readings: Readings, silent: np.ndarray | None) -> Readings:
        return readings  # the radio stage counted the packets

    def team_delivery(self, readings: Readings, n_copies: int, n_robots: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M,) packets heard and sent on the listed links, and their ratio (1 with none sent)."""
        # np.add.reduce: ndarray.sum's own reduction, without its Python wrapper
        received = np.add.reduce(readings.packets_received.reshape(n_copies, n_robots), axis=1)
        offered = np.add.reduce(readings.packets_offered.reshape(n_copies, n_robots), axis=1)
        return received, offered, np.where(offered > 0, received / np.maximum(offered, 1), 1.0)

    def team_age_s(self, readings: Readings, n_copies: int) -> np.ndarray:
        """(M,) mean packet age over the links in the robots' tables, s."""
        m = n_copies
        add = np.add.reduce  # ndarray.sum's own reduction, without its Python wrapper
        total = add(readings.nbr_age_s.reshape(m, -1), axis=1) + add(readings.beacon_age_s.reshape(m, -1), axis=1)
        count = add(readings.nbr_valid.reshape(m, -1), axis=1) + add(readings.beacon_valid.reshape(m, -1), axis=1)
        return total / np.maximum(count, 1)


def make_channel(config: RadioConfig, n_copies: int = 1) -> IdealChannel | SharedChannel:
    """The channel strategy of ``config.radio_mac`` for ``n_copies`` copies."""
    return IdealChannel(config, n_copies) if config.radio_mac is RadioMac.IDEAL else SharedChannel(config, n_copies)


def channel_age_bound_s(config: RadioConfig) -> float | None:
    """The observation's packet-age bound under ``config``'s channel, s (None: no age fields)."""
    return make_channel(config, 0).age_bound_s

